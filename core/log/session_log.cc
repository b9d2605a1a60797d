#include "core/log/session_log.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <vector>

#include <spdlog/logger.h>
#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/dist_sink.h>

#include "core/common/errors.h"

namespace colorscan::core::log {
namespace {

namespace fs = std::filesystem;
constexpr std::size_t kKeptSessionLogs = 100;

struct Session {
  std::mutex mutex;  // guards the fields below; the logger itself is thread-safe
  std::shared_ptr<spdlog::sinks::dist_sink_mt> sinks;
  std::shared_ptr<spdlog::logger> logger;
  std::shared_ptr<spdlog::sinks::sink> project_sink;  // one project at a time
  std::string program, path, project_path;
};

Session& TheSession() {
  static Session session;
  return session;
}

std::string UtcStamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &utc);
  return text;
}

std::shared_ptr<spdlog::sinks::basic_file_sink_mt> OpenFileSink(const std::string& path) {
  try {
    auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, false);
    sink->set_formatter(std::make_unique<spdlog::pattern_formatter>("%Y-%m-%dT%H:%M:%S.%eZ %-5l [%t] %v",
                                                                     spdlog::pattern_time_type::utc));
    return sink;
  } catch (const spdlog::spdlog_ex& e) {
    throw RuntimeError("session log " + path + ": cannot be written (" + e.what() + ")");
  }
}

std::string CreateLogDirectory(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw RuntimeError("session log folder " + dir + ": cannot be created (" + error.message() + ")");
  return dir;
}

// The newest kKeptSessionLogs stay; names start with their UTC time, so names sort by age.
void RemoveOldSessionLogs(const std::string& dir, const std::string& program) {
  std::vector<fs::path> logs;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(program + "-", 0) == 0 && entry.path().extension() == ".log") logs.push_back(entry.path());
  }
  if (logs.size() <= kKeptSessionLogs) return;
  std::sort(logs.begin(), logs.end());
  for (std::size_t i = 0; i + kKeptSessionLogs < logs.size(); ++i) fs::remove(logs[i], error);
}

void Write(spdlog::level::level_enum level, const std::string& message) {
  Session& s = TheSession();
  std::shared_ptr<spdlog::logger> logger;
  {
    std::lock_guard lock(s.mutex);
    logger = s.logger;
  }
  if (logger) logger->log(level, message);
}

}  // namespace

std::string DefaultLogDir() {
  if (const char* dir = std::getenv("COLORSCAN_LOG_DIR"); dir && *dir) return dir;
  if (const char* state = std::getenv("XDG_STATE_HOME"); state && *state) return std::string(state) + "/colorscan/logs";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.local/state/colorscan/logs";
  return (fs::temp_directory_path() / "colorscan-logs").string();
}

std::string StartSessionLog(const std::string& program, const std::string& dir) {
  CreateLogDirectory(dir);
  const std::string path = dir + "/" + program + "-" + UtcStamp() + "-" + std::to_string(getpid()) + ".log";
  auto file = OpenFileSink(path);
  Session& s = TheSession();
  std::lock_guard lock(s.mutex);
  s.sinks = std::make_shared<spdlog::sinks::dist_sink_mt>();
  s.sinks->add_sink(file);
  s.logger = std::make_shared<spdlog::logger>(program, s.sinks);
  s.logger->set_level(spdlog::level::debug);
  s.logger->flush_on(spdlog::level::debug);  // every line on disk at once: a crash loses none
  s.program = program;
  s.path = path;
  s.project_sink.reset();
  s.project_path.clear();
  RemoveOldSessionLogs(dir, program);
  return path;
}

std::string AddProjectLog(const std::string& project_dir) {
  Session& s = TheSession();
  std::lock_guard lock(s.mutex);
  if (!s.logger) return "";
  const std::string dir = CreateLogDirectory(project_dir + "/logs");
  const std::string path = dir + "/" + fs::path(s.path).filename().string();
  if (path == s.project_path) return path;  // already added
  if (s.project_sink) s.sinks->remove_sink(s.project_sink);  // the session moved to another project
  s.project_sink.reset();
  s.project_path.clear();
  s.logger->flush();
  {
    std::ifstream earlier(s.path, std::ios::binary);
    std::ofstream copy(path, std::ios::binary);
    copy << earlier.rdbuf();
    if (!copy) throw RuntimeError("session log " + path + ": cannot be written");
  }
  s.project_sink = OpenFileSink(path);
  s.sinks->add_sink(s.project_sink);
  s.project_path = path;
  return path;
}

std::string SessionLogPath() {
  Session& s = TheSession();
  std::lock_guard lock(s.mutex);
  return s.path;
}

void Debug(const std::string& message) { Write(spdlog::level::debug, message); }
void Info(const std::string& message) { Write(spdlog::level::info, message); }
void Warn(const std::string& message) { Write(spdlog::level::warn, message); }
void Error(const std::string& message) { Write(spdlog::level::err, message); }

void EndSessionLog() {
  Session& s = TheSession();
  std::lock_guard lock(s.mutex);
  if (s.logger) s.logger->flush();
  s.logger.reset();
  s.sinks.reset();
  s.project_sink.reset();
  s.path.clear();
  s.project_path.clear();
}

}  // namespace colorscan::core::log

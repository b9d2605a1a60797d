#include "app/cli/session_log_cli.h"

#include <iostream>
#include <string>

#include "core/log/session_log.h"

namespace colorscan::app::cli {

void StartCliSessionLog(int argc, char** argv) {
  try {
    core::log::StartSessionLog("colorscan-cli", core::log::DefaultLogDir());
  } catch (const std::exception& e) {
    std::cerr << "colorscan-cli: warning: no session log: " << e.what() << "\n";
    return;
  }
  std::string line = "colorscan-cli";
  for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
  core::log::Info("command: " + line);
}

int LogExit(int code, const char* error) {
  if (error) core::log::Error(error);
  core::log::Info("exit " + std::to_string(code));
  core::log::EndSessionLog();
  return code;
}

}  // namespace colorscan::app::cli

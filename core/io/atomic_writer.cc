#include "core/io/atomic_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

constexpr std::size_t kBufferBytes = 1 << 20;  // write in 1 MB pieces

std::string ErrnoText() { return std::strerror(errno); }

}  // namespace

void SyncDirectoryOf(const std::string& path) {
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  temp_path_ = path_ + ".partial-XXXXXX";
  fd_ = ::mkstemp(temp_path_.data());
  if (fd_ < 0) throw RuntimeError("cannot create a file beside " + path_ + ": " + ErrnoText());
  buffer_.reserve(kBufferBytes);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temp_path_.c_str());
}

void AtomicFileWriter::Write(std::string_view bytes) {
  if (committed_) throw RuntimeError("cannot write " + path_ + ": it was already committed");
  buffer_.append(bytes);
  if (buffer_.size() >= kBufferBytes) Flush();
}

void AtomicFileWriter::Flush() {
  std::size_t written = 0;
  while (written < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + written, buffer_.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw RuntimeError("cannot write " + path_ + ": " + ErrnoText());
    written += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void AtomicFileWriter::Commit() {
  Flush();
  if (::fsync(fd_) != 0) throw RuntimeError("cannot flush " + path_ + ": " + ErrnoText());
  ::fchmod(fd_, 0644);
  ::close(fd_);
  fd_ = -1;
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0)
    throw RuntimeError("cannot replace " + path_ + ": " + ErrnoText());
  committed_ = true;
  SyncDirectoryOf(path_);
}

}  // namespace colorscan::core

#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

void WriteAll(int fd, std::string_view bytes, const std::string& path) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw RuntimeError("cannot write " + path + ": " + ErrnoText());
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace

void WriteFileAtomically(const std::string& path, std::string_view bytes) {
  std::string temp = path + ".partial-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) throw RuntimeError("cannot create a file beside " + path + ": " + ErrnoText());
  try {
    WriteAll(fd, bytes, path);
    if (::fsync(fd) != 0) throw RuntimeError("cannot flush " + path + ": " + ErrnoText());
  } catch (...) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw;
  }
  ::fchmod(fd, 0644);
  ::close(fd);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = ErrnoText();
    ::unlink(temp.c_str());
    throw RuntimeError("cannot replace " + path + ": " + reason);
  }
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open " + path + ": " + ErrnoText());
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw InputError("cannot read " + path);
  return std::move(content).str();
}

}  // namespace colorscan::core

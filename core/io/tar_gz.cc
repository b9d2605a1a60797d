#include "core/io/tar_gz.h"

#include <zlib.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

constexpr std::size_t kBlock = 512;

void CheckName(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.size() > 100 || name.find("..") != std::string::npos)
    throw InputError("archive entry '" + name + "': expected a relative path of 1..100 bytes without '..'");
}

// An octal field of `width` bytes: digits, then a NUL.
void Octal(char* field, std::size_t width, unsigned long long value) {
  std::snprintf(field, width, "%0*llo", int(width - 1), value);
}

// The ustar header of one regular file (POSIX.1-1988 layout; checksum over the header with the
// checksum field read as spaces).
std::array<char, kBlock> Header(const TarEntry& entry, long long mtime) {
  std::array<char, kBlock> h{};
  std::memcpy(h.data(), entry.name.data(), entry.name.size());
  Octal(&h[100], 8, 0644);                   // mode
  Octal(&h[108], 8, 0);                      // uid
  Octal(&h[116], 8, 0);                      // gid
  Octal(&h[124], 12, entry.contents.size()); // size
  Octal(&h[136], 12, (unsigned long long)mtime);
  h[156] = '0';                              // a regular file
  std::memcpy(&h[257], "ustar", 6);          // magic "ustar\0", version "00"
  std::memcpy(&h[263], "00", 2);
  std::memset(&h[148], ' ', 8);
  unsigned sum = 0;
  for (char c : h) sum += static_cast<unsigned char>(c);
  std::snprintf(&h[148], 8, "%06o", sum);    // six digits, NUL, then the space already there
  return h;
}

std::string Tar(const std::vector<TarEntry>& entries) {
  const long long now =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::string tar;
  for (const TarEntry& entry : entries) {
    CheckName(entry.name);
    const auto header = Header(entry, now);
    tar.append(header.data(), header.size());
    tar += entry.contents;
    tar.append((kBlock - entry.contents.size() % kBlock) % kBlock, '\0');
  }
  tar.append(2 * kBlock, '\0');  // the end of the archive: two zero blocks
  return tar;
}

std::string Gzip(const std::string& bytes) {
  if (bytes.size() > 0xFFFFFFFFu) throw RuntimeError("gzip: the archive is over 4 GB");
  z_stream z{};
  // windowBits 15 + 16: a gzip header and trailer instead of zlib's.
  if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw RuntimeError("gzip: zlib could not start");
  std::string out(deflateBound(&z, bytes.size()), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (status != Z_STREAM_END) throw RuntimeError("gzip: zlib could not compress the archive");
  return out;
}

}  // namespace

std::string TarGz(const std::vector<TarEntry>& entries) { return Gzip(Tar(entries)); }

}  // namespace colorscan::core

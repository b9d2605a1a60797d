#pragma once
// Streaming atomic file writing: the bytes go, in chunks, to a temporary file beside the
// target; Commit() flushes it to disk, renames it over the target and flushes the folder, so
// a reader (or a program started after a power cut) sees either the old file or the complete
// new one, never a torn write. A writer destroyed without Commit() removes its temporary file.
// For files too large to build in memory first (a 5-million-point cloud); small files can use
// WriteFileAtomically (core/io/atomic_file.h).

#include <string>
#include <string_view>

namespace colorscan::core {

class AtomicFileWriter {
 public:
  // Throws RuntimeError naming the path when the temporary file cannot be created.
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  // Buffered; throws RuntimeError when the disk refuses the bytes.
  void Write(std::string_view bytes);
  // Flush, fsync, rename over the target, fsync the folder. Throws RuntimeError.
  void Commit();

  const std::string& path() const { return path_; }

 private:
  void Flush();

  std::string path_;
  std::string temp_path_;
  int fd_ = -1;
  std::string buffer_;
  bool committed_ = false;
};

// Flushes a folder's entry list to disk (after a rename into it). Errors are ignored: some
// file systems cannot sync a folder, and the rename itself has happened.
void SyncDirectoryOf(const std::string& path);

}  // namespace colorscan::core

#pragma once
// A file mapped read-only into memory: large model files are read without copying them into
// a string first (the kernel pages them in as the parser walks forward).

#include <string>
#include <string_view>

namespace colorscan::core {

class MappedFile {
 public:
  // Throws InputError naming the path when it cannot be opened or mapped.
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = "";
  std::size_t size_ = 0;
  bool mapped_ = false;
};

}  // namespace colorscan::core

#pragma once
// Reading the body of a PLY file value by value, in either encoding, with every value checked
// against the end of the file. Internal to core/io (ply.cc).

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>
#include <string_view>

#include "core/io/ply_header.h"

namespace colorscan::core::ply {

class BodyReader {
 public:
  BodyReader(std::string_view bytes, const Header& header, const std::string& path)
      : bytes_(bytes), pos_(header.body_offset), format_(header.format), path_(path) {}

  // The element being read, for messages.
  void SetElement(const std::string& name) { element_ = name; }
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - std::min(pos_, bytes_.size()); }
  Format format() const { return format_; }
  const char* data() const { return bytes_.data() + pos_; }
  void Advance(std::size_t n) { pos_ += n; }

  double Read(Scalar type) { return format_ == Format::kAscii ? ReadAscii() : ReadBinary(type); }

  // A list's length, refused when the rest of the file cannot hold that many items.
  std::size_t ReadListCount(Scalar count_type, Scalar item_type);

  [[noreturn]] void Fail(const std::string& what) const;

 private:
  double ReadAscii();
  double ReadBinary(Scalar type);

  template <typename T>
  T Load() {
    if (pos_ + sizeof(T) > bytes_.size()) Fail("the file is truncated");
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    if (format_ == Format::kBinaryBig) value = Swapped(value);
    return value;
  }

 public:
  template <typename T>
  static T Swapped(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    std::reverse(raw, raw + sizeof(T));
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

 private:
  std::string_view bytes_;
  std::size_t pos_;
  Format format_;
  const std::string& path_;
  std::string element_;
};

static_assert(std::endian::native == std::endian::little, "the PLY code assumes a little-endian machine");

}  // namespace colorscan::core::ply

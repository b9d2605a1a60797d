#pragma once
// The header of a PLY file (http://paulbourke.net/dataformats/ply/), parsed into elements and
// their properties. Internal to core/io: the reader (ply.cc) and the fuzz target use it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace colorscan::core::ply {

enum class Format { kAscii, kBinaryLittle, kBinaryBig };
enum class Scalar : std::uint8_t { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

std::size_t SizeOf(Scalar s);
inline bool IsFloat(Scalar s) { return s == Scalar::kFloat32 || s == Scalar::kFloat64; }

struct Property {
  std::string name;
  Scalar type = Scalar::kFloat32;
  bool is_list = false;
  Scalar count_type = Scalar::kUint8;  // for lists
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;  // first byte after the "end_header" line
};

// The header may be at most this long: a damaged file without "end_header" is refused after
// reading this much, not scanned to its end.
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

// Throws InputError "PATH: not a valid PLY file: WHAT" naming the offending header line.
Header ParseHeader(std::string_view bytes, const std::string& path);

// The fewest bytes one record of `element` can take in `format` (lists empty, ASCII values one
// digit and a separator): a declared count above remaining / this cannot be in the file.
std::size_t MinRecordBytes(const Element& element, Format format);

}  // namespace colorscan::core::ply

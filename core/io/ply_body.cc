#include "core/io/ply_body.h"

#include <cctype>
#include <charconv>

#include "core/common/errors.h"

namespace colorscan::core::ply {

void BodyReader::Fail(const std::string& what) const {
  throw InputError(path_ + ": " + what + " in element '" + element_ + "' (at byte " + std::to_string(pos_) +
                   " of " + std::to_string(bytes_.size()) + ")");
}

std::size_t BodyReader::ReadListCount(Scalar count_type, Scalar item_type) {
  const double value = Read(count_type);
  // An ASCII count may be anything a number can be ("nan", "1e30"): only 0..2^32 is a length.
  if (!(value >= 0 && value <= 4294967295.0)) Fail("a bad list length");
  const std::size_t count = static_cast<std::size_t>(value);
  const std::size_t item_bytes = format_ == Format::kAscii ? 2 : SizeOf(item_type);
  if (count > remaining() / item_bytes + 1)
    Fail("a list of " + std::to_string(count) + " items, more than the rest of the file holds");
  return count;
}

double BodyReader::ReadAscii() {
  while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
  if (pos_ >= bytes_.size()) Fail("the file is truncated");
  double value = 0;
  const char* begin = bytes_.data() + pos_;
  const auto [ptr, ec] = std::from_chars(begin, bytes_.data() + bytes_.size(), value);
  if (ec != std::errc()) {
    const std::size_t shown = std::min<std::size_t>(16, bytes_.size() - pos_);
    Fail("a bad number '" + std::string(begin, shown) + "'");
  }
  pos_ += static_cast<std::size_t>(ptr - begin);
  return value;
}

double BodyReader::ReadBinary(Scalar type) {
  switch (type) {
    case Scalar::kInt8: return Load<std::int8_t>();
    case Scalar::kUint8: return Load<std::uint8_t>();
    case Scalar::kInt16: return Load<std::int16_t>();
    case Scalar::kUint16: return Load<std::uint16_t>();
    case Scalar::kInt32: return Load<std::int32_t>();
    case Scalar::kUint32: return Load<std::uint32_t>();
    case Scalar::kFloat32: return Load<float>();
    case Scalar::kFloat64: return Load<double>();
  }
  return 0;
}

}  // namespace colorscan::core::ply

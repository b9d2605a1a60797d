#include "core/io/lzf.h"

namespace colorscan::core {

bool LzfDecompress(std::string_view in, std::size_t expected_bytes, std::string* out) {
  out->clear();
  out->reserve(expected_bytes);
  std::size_t i = 0;
  while (i < in.size()) {
    const unsigned ctrl = static_cast<unsigned char>(in[i++]);
    if (ctrl < 32) {  // literal run
      const std::size_t length = ctrl + 1;
      if (i + length > in.size() || out->size() + length > expected_bytes) return false;
      out->append(in.data() + i, length);
      i += length;
      continue;
    }
    std::size_t length = ctrl >> 5;
    if (length == 7) {
      if (i >= in.size()) return false;
      length += static_cast<unsigned char>(in[i++]);
    }
    length += 2;
    if (i >= in.size()) return false;
    const std::size_t distance = ((ctrl & 0x1f) << 8) + static_cast<unsigned char>(in[i++]) + 1;
    if (distance > out->size() || out->size() + length > expected_bytes) return false;
    // Byte by byte: the reference may overlap what it produces.
    std::size_t from = out->size() - distance;
    for (std::size_t k = 0; k < length; ++k) out->push_back((*out)[from + k]);
  }
  return out->size() == expected_bytes;
}

}  // namespace colorscan::core

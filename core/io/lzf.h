#pragma once
// LZF decompression (the format of PCD's binary_compressed data, by Marc Lehmann's liblzf
// description): a control byte below 32 starts a run of (ctrl + 1) literal bytes; otherwise
// the top 3 bits are a back-reference length (7 meaning "add the next byte"), the low 5 bits
// and the next byte the distance back minus one.

#include <string>
#include <string_view>

namespace colorscan::core {

// Returns false on data that does not decode to exactly `expected_bytes` bytes.
bool LzfDecompress(std::string_view in, std::size_t expected_bytes, std::string* out);

}  // namespace colorscan::core

#include "core/io/ply_header.h"

#include <charconv>
#include <optional>
#include <sstream>

#include "core/common/errors.h"

namespace colorscan::core::ply {
namespace {

std::optional<Scalar> ParseScalar(const std::string& word) {
  if (word == "char" || word == "int8") return Scalar::kInt8;
  if (word == "uchar" || word == "uint8") return Scalar::kUint8;
  if (word == "short" || word == "int16") return Scalar::kInt16;
  if (word == "ushort" || word == "uint16") return Scalar::kUint16;
  if (word == "int" || word == "int32") return Scalar::kInt32;
  if (word == "uint" || word == "uint32") return Scalar::kUint32;
  if (word == "float" || word == "float32") return Scalar::kFloat32;
  if (word == "double" || word == "float64") return Scalar::kFloat64;
  return std::nullopt;
}

// "element NAME COUNT" with COUNT a plain non-negative integer (no sign, no exponent).
Element ParseElement(std::istringstream& words, const std::string& line, const std::string& path) {
  Element element;
  std::string count;
  words >> element.name >> count;
  std::size_t value = 0;
  const auto [ptr, ec] = std::from_chars(count.data(), count.data() + count.size(), value);
  if (element.name.empty() || count.empty() || ec != std::errc() || ptr != count.data() + count.size())
    throw InputError(path + ": not a valid PLY file: bad element line '" + line + "'");
  element.count = value;
  return element;
}

Property ParseProperty(std::istringstream& words, const std::string& line, const std::string& path) {
  auto fail = [&](const std::string& what) { return InputError(path + ": not a valid PLY file: " + what); };
  Property property;
  std::string type;
  words >> type;
  if (type == "list") {
    std::string count_type, item_type;
    words >> count_type >> item_type >> property.name;
    const auto c = ParseScalar(count_type);
    const auto t = ParseScalar(item_type);
    if (!c || !t || IsFloat(*c)) throw fail("bad list property '" + line + "'");
    property.is_list = true;
    property.count_type = *c;
    property.type = *t;
  } else {
    const auto t = ParseScalar(type);
    if (!t) throw fail("unknown property type '" + type + "' in '" + line + "'");
    property.type = *t;
    words >> property.name;
  }
  if (property.name.empty()) throw fail("a property without a name: '" + line + "'");
  return property;
}

}  // namespace

std::size_t SizeOf(Scalar s) {
  switch (s) {
    case Scalar::kInt8: case Scalar::kUint8: return 1;
    case Scalar::kInt16: case Scalar::kUint16: return 2;
    case Scalar::kInt32: case Scalar::kUint32: case Scalar::kFloat32: return 4;
    case Scalar::kFloat64: return 8;
  }
  return 1;
}

Header ParseHeader(std::string_view bytes, const std::string& path) {
  auto fail = [&](const std::string& what) { return InputError(path + ": not a valid PLY file: " + what); };
  if (bytes.substr(0, 3) != "ply") throw fail("it does not start with 'ply'");
  const std::size_t end = bytes.substr(0, kMaxHeaderBytes).find("end_header");
  if (end == std::string_view::npos) throw fail("no 'end_header' line in its first " + std::to_string(kMaxHeaderBytes) + " bytes");
  const std::size_t newline = bytes.find('\n', end);
  if (newline == std::string_view::npos) throw fail("nothing after 'end_header'");
  Header header;
  header.body_offset = newline + 1;

  std::istringstream lines{std::string(bytes.substr(0, end))};
  std::string line;
  bool have_format = false;
  std::getline(lines, line);  // "ply"
  int line_number = 1;
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string name;
      words >> name;
      if (name == "ascii") header.format = Format::kAscii;
      else if (name == "binary_little_endian") header.format = Format::kBinaryLittle;
      else if (name == "binary_big_endian") header.format = Format::kBinaryBig;
      else throw fail("unknown format '" + name + "' (header line " + std::to_string(line_number) + ")");
      have_format = true;
    } else if (keyword == "element") {
      header.elements.push_back(ParseElement(words, line, path));
    } else if (keyword == "property") {
      if (header.elements.empty()) throw fail("a property before any element: '" + line + "'");
      header.elements.back().properties.push_back(ParseProperty(words, line, path));
    } else {
      throw fail("unknown header line " + std::to_string(line_number) + " '" + line + "'");
    }
  }
  if (!have_format) throw fail("no 'format' line");
  return header;
}

std::size_t MinRecordBytes(const Element& element, Format format) {
  std::size_t bytes = 0;
  for (const Property& p : element.properties) {
    if (format == Format::kAscii) bytes += 2;
    else bytes += SizeOf(p.is_list ? p.count_type : p.type);
  }
  return bytes;
}

}  // namespace colorscan::core::ply

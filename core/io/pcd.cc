#include "core/io/pcd.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/common/errors.h"
#include "core/io/lzf.h"
#include "core/io/mapped_file.h"

namespace colorscan::core {
namespace {

enum class Use { kSkip, kX, kY, kZ, kRgb, kNx, kNy, kNz, kCurvature };

struct Field {
  std::string name;
  int size = 4;    // bytes of one value
  char type = 'F'; // I, U or F
  int count = 1;   // values per point
  Use use = Use::kSkip;
};

enum class Data { kAscii, kBinary, kCompressed };

struct Header {
  std::vector<Field> fields;
  std::size_t points = 0;
  Data data = Data::kAscii;
  std::size_t body_offset = 0;
  std::size_t record_bytes = 0;
};

Use UseOf(const std::string& name) {
  if (name == "x") return Use::kX;
  if (name == "y") return Use::kY;
  if (name == "z") return Use::kZ;
  if (name == "rgb" || name == "rgba") return Use::kRgb;
  if (name == "normal_x") return Use::kNx;
  if (name == "normal_y") return Use::kNy;
  if (name == "normal_z") return Use::kNz;
  if (name == "curvature") return Use::kCurvature;
  return Use::kSkip;
}

std::size_t ParseCount(const std::string& word, const std::string& what, const std::string& path) {
  std::size_t value = 0;
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty() || ec != std::errc() || ptr != word.data() + word.size())
    throw InputError(path + ": not a valid PCD file: " + what + " '" + word + "' is not a count");
  return value;
}

std::vector<std::string> Words(std::istringstream& in) {
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

void CheckFields(Header& h, const std::string& path) {
  auto fail = [&](const std::string& what) { return InputError(path + ": not a valid PCD file: " + what); };
  if (h.fields.empty()) throw fail("no FIELDS line");
  bool x = false, y = false, z = false;
  for (Field& f : h.fields) {
    if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8) throw fail("field '" + f.name + "' has SIZE " + std::to_string(f.size));
    if (f.type != 'I' && f.type != 'U' && f.type != 'F') throw fail("field '" + f.name + "' has TYPE " + std::string(1, f.type));
    if (f.type == 'F' && f.size < 4) throw fail("field '" + f.name + "' is a float of " + std::to_string(f.size) + " bytes");
    if (f.count < 1 || f.count > 4096) throw fail("field '" + f.name + "' has COUNT " + std::to_string(f.count));
    f.use = f.count == 1 ? UseOf(f.name) : Use::kSkip;
    if (f.use == Use::kRgb && f.size != 4) f.use = Use::kSkip;
    x |= f.use == Use::kX, y |= f.use == Use::kY, z |= f.use == Use::kZ;
    h.record_bytes += std::size_t(f.size) * std::size_t(f.count);
  }
  if (!x || !y || !z) throw fail("no x, y, z fields");
  if (h.record_bytes > (1 << 20)) throw fail("a point of " + std::to_string(h.record_bytes) + " bytes (at most 1 MB)");
}

Header ParseHeader(std::string_view bytes, const std::string& path) {
  auto fail = [&](const std::string& what) { return InputError(path + ": not a valid PCD file: " + what); };
  Header h;
  std::size_t pos = 0, width = 0, height = 1;
  bool have_points = false;
  std::vector<std::string> sizes, types, counts;
  while (true) {
    if (pos >= bytes.size() || pos > (1 << 20)) throw fail("no DATA line");
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    std::istringstream line{std::string(bytes.substr(pos, end - pos))};
    pos = end + 1;
    std::string key;
    line >> key;
    if (key.empty() || key[0] == '#') continue;
    const std::vector<std::string> words = Words(line);
    if (key == "FIELDS") {
      for (const auto& w : words) h.fields.push_back({w});
    } else if (key == "SIZE") sizes = words;
    else if (key == "TYPE") types = words;
    else if (key == "COUNT") counts = words;
    else if (key == "WIDTH" && !words.empty()) width = ParseCount(words[0], "WIDTH", path);
    else if (key == "HEIGHT" && !words.empty()) height = ParseCount(words[0], "HEIGHT", path);
    else if (key == "POINTS" && !words.empty()) { h.points = ParseCount(words[0], "POINTS", path); have_points = true; }
    else if (key == "DATA") {
      const std::string kind = words.empty() ? "" : words[0];
      if (kind == "ascii") h.data = Data::kAscii;
      else if (kind == "binary") h.data = Data::kBinary;
      else if (kind == "binary_compressed") h.data = Data::kCompressed;
      else throw fail("unknown DATA '" + kind + "'");
      h.body_offset = std::min(pos, bytes.size());
      break;
    } else if (key != "VERSION" && key != "VIEWPOINT") {
      throw fail("unknown header line '" + key + "'");
    }
  }
  if (sizes.size() != h.fields.size() || types.size() != h.fields.size() || (!counts.empty() && counts.size() != h.fields.size()))
    throw fail("FIELDS, SIZE, TYPE and COUNT do not have the same number of entries");
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    h.fields[k].size = int(std::min<std::size_t>(ParseCount(sizes[k], "SIZE", path), 64));
    h.fields[k].type = types[k].size() == 1 ? types[k][0] : '?';
    if (!counts.empty()) h.fields[k].count = int(std::min<std::size_t>(ParseCount(counts[k], "COUNT", path), 1 << 20));
  }
  if (!have_points) {
    if (height != 0 && width > (std::size_t(1) << 40) / height) throw fail("WIDTH x HEIGHT is too large");
    h.points = width * height;
  }
  // At most 2^40 points: the products below (points x record bytes) cannot overflow.
  if (h.points > (std::size_t(1) << 40)) throw fail("POINTS " + std::to_string(h.points) + " is too large");
  CheckFields(h, path);
  return h;
}

double Decode(const char* p, const Field& f) {
  auto load = [p](auto value) { std::memcpy(&value, p, sizeof value); return double(value); };
  if (f.type == 'F') return f.size == 4 ? load(float{}) : load(double{});
  if (f.type == 'U') {
    switch (f.size) { case 1: return load(std::uint8_t{}); case 2: return load(std::uint16_t{}); case 4: return load(std::uint32_t{}); default: return load(std::uint64_t{}); }
  }
  switch (f.size) { case 1: return load(std::int8_t{}); case 2: return load(std::int16_t{}); case 4: return load(std::int32_t{}); default: return load(std::int64_t{}); }
}

Rgb8 UnpackRgb(std::uint32_t packed) {
  return {std::uint8_t(packed >> 16), std::uint8_t(packed >> 8), std::uint8_t(packed)};
}

// One point's values, field by field, in the order of the header.
struct PointValues {
  Eigen::Vector3f x = Eigen::Vector3f::Zero(), n = Eigen::Vector3f::Zero();
  Rgb8 color{0, 0, 0};
  float curvature = 0;
  void Set(Use use, double value, std::uint32_t raw) {
    switch (use) {
      case Use::kX: x.x() = float(value); break;
      case Use::kY: x.y() = float(value); break;
      case Use::kZ: x.z() = float(value); break;
      case Use::kNx: n.x() = float(value); break;
      case Use::kNy: n.y() = float(value); break;
      case Use::kNz: n.z() = float(value); break;
      case Use::kCurvature: curvature = float(value); break;
      case Use::kRgb: color = UnpackRgb(raw); break;
      case Use::kSkip: break;
    }
  }
};

class CloudBuilder {
 public:
  explicit CloudBuilder(const Header& h) {
    for (const Field& f : h.fields) {
      colors_ |= f.use == Use::kRgb;
      normals_ |= f.use == Use::kNx;
      curvature_ |= f.use == Use::kCurvature;
    }
  }
  void Add(const PointValues& v) {
    if (!v.x.allFinite()) return;  // a hole of an organized cloud
    cloud_.positions_mm.push_back(v.x);
    if (colors_) cloud_.colors.push_back(v.color);
    if (normals_) cloud_.normals.push_back(v.n);
    if (curvature_) cloud_.curvature.push_back(v.curvature);
  }
  PointCloud Take() { return std::move(cloud_); }

 private:
  bool colors_ = false, normals_ = false, curvature_ = false;
  PointCloud cloud_;
};

// Binary data as records (`field_major` false: point after point) or as PCD's compressed
// layout (field after field, all points' values of one field together).
PointCloud ReadBinaryValues(std::string_view data, const Header& h, bool field_major) {
  CloudBuilder builder(h);
  std::vector<std::size_t> offsets;
  std::size_t offset = 0;
  for (const Field& f : h.fields) {
    offsets.push_back(offset);
    offset += std::size_t(f.size) * f.count * (field_major ? h.points : 1);
  }
  for (std::size_t i = 0; i < h.points; ++i) {
    PointValues v;
    for (std::size_t k = 0; k < h.fields.size(); ++k) {
      const Field& f = h.fields[k];
      if (f.use == Use::kSkip) continue;
      const char* p = data.data() + offsets[k] + (field_major ? i * f.size : i * h.record_bytes);
      std::uint32_t raw = 0;
      if (f.size == 4) std::memcpy(&raw, p, 4);
      v.Set(f.use, Decode(p, f), raw);
    }
    builder.Add(v);
  }
  return builder.Take();
}

PointCloud ReadAscii(std::string_view body, const Header& h, const std::string& path) {
  CloudBuilder builder(h);
  std::size_t pos = 0;
  auto next = [&]() -> std::string_view {
    while (pos < body.size() && std::isspace(static_cast<unsigned char>(body[pos]))) ++pos;
    const std::size_t start = pos;
    while (pos < body.size() && !std::isspace(static_cast<unsigned char>(body[pos]))) ++pos;
    return body.substr(start, pos - start);
  };
  for (std::size_t i = 0; i < h.points; ++i) {
    PointValues v;
    for (const Field& f : h.fields)
      for (int c = 0; c < f.count; ++c) {
        const std::string_view word = next();
        if (word.empty()) throw InputError(path + ": the PCD file is truncated at point " + std::to_string(i) + " of " + std::to_string(h.points));
        if (f.use == Use::kSkip) continue;
        double value = 0;
        const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
        if (ec != std::errc() && word != "nan")
          throw InputError(path + ": point " + std::to_string(i) + ", field '" + f.name + "': '" + std::string(word.substr(0, 16)) + "' is not a number");
        if (word == "nan") value = NAN;
        std::uint32_t raw = 0;
        if (f.use == Use::kRgb) {
          if (f.type == 'F') { const float packed = float(value); std::memcpy(&raw, &packed, 4); }
          else if (std::isfinite(value)) raw = std::uint32_t(std::clamp(value, 0.0, 4294967295.0));  // NaN: found by fuzz_pcd
        }
        v.Set(f.use, value, raw);
      }
    builder.Add(v);
  }
  return builder.Take();
}

}  // namespace

PointCloud ReadPcdBytes(std::string_view bytes, const std::string& path) {
  const Header h = ParseHeader(bytes, path);
  const std::string_view body = bytes.substr(h.body_offset);
  const std::size_t min_bytes = h.data == Data::kAscii ? 2 * h.fields.size() : h.record_bytes;
  if (h.data != Data::kCompressed && h.points > body.size() / std::max<std::size_t>(min_bytes, 1))
    throw InputError(path + ": the PCD file is truncated: " + std::to_string(h.points) + " points declared, " +
                     std::to_string(body.size()) + " bytes of data");
  if (h.data == Data::kAscii) return ReadAscii(body, h, path);
  if (h.data == Data::kBinary) return ReadBinaryValues(body, h, false);
  std::uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
  if (body.size() < sizeof sizes) throw InputError(path + ": the PCD file is truncated before its compressed data");
  std::memcpy(sizes, body.data(), sizeof sizes);
  const std::size_t expected = h.points * h.record_bytes;
  if (sizes[0] > body.size() - sizeof sizes || sizes[1] != expected)
    throw InputError(path + ": the PCD file's compressed sizes (" + std::to_string(sizes[0]) + ", " + std::to_string(sizes[1]) +
                     ") do not match its " + std::to_string(body.size()) + " bytes of data and " + std::to_string(expected) +
                     " bytes of points");
  // LZF expands at most about 88 times (264 bytes from a 3-byte reference): a larger claim is
  // refused before anything is allocated.
  if (expected > std::size_t(sizes[0]) * 100 + 64)
    throw InputError(path + ": the PCD file claims " + std::to_string(expected) + " bytes from " + std::to_string(sizes[0]) + " compressed");
  std::string data;
  if (!LzfDecompress(body.substr(sizeof sizes, sizes[0]), expected, &data))
    throw InputError(path + ": the PCD file's compressed data is damaged");
  return ReadBinaryValues(data, h, true);
}

PointCloud ReadPcd(const std::string& path) {
  const MappedFile file(path);
  return ReadPcdBytes(file.bytes(), path);
}

}  // namespace colorscan::core

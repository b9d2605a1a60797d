#include "core/io/ply.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstring>
#include <functional>
#include <optional>
#include <sstream>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"

namespace colorscan::core {
namespace {

// ---------------------------------------------------------------- the header

enum class Format { kAscii, kBinaryLittle, kBinaryBig };
enum class Scalar { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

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
  std::size_t body_offset = 0;
};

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

bool IsFloat(Scalar s) { return s == Scalar::kFloat32 || s == Scalar::kFloat64; }

Header ParseHeader(const std::string& bytes, const std::string& path) {
  auto fail = [&](const std::string& what) -> InputError {
    return InputError(path + ": not a valid PLY file: " + what);
  };
  if (bytes.compare(0, 3, "ply") != 0) throw fail("it does not start with 'ply'");
  const std::size_t end = bytes.find("end_header");
  if (end == std::string::npos) throw fail("no 'end_header' line");
  Header header;
  std::size_t body = bytes.find('\n', end);
  if (body == std::string::npos) throw fail("nothing after 'end_header'");
  header.body_offset = body + 1;

  std::istringstream lines(bytes.substr(0, end));
  std::string line;
  bool have_format = false;
  std::getline(lines, line);  // "ply"
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string name, version;
      words >> name >> version;
      if (name == "ascii") header.format = Format::kAscii;
      else if (name == "binary_little_endian") header.format = Format::kBinaryLittle;
      else if (name == "binary_big_endian") header.format = Format::kBinaryBig;
      else throw fail("unknown format '" + name + "'");
      have_format = true;
    } else if (keyword == "element") {
      Element element;
      long long count = -1;
      words >> element.name >> count;
      if (element.name.empty() || count < 0) throw fail("bad element line '" + line + "'");
      element.count = static_cast<std::size_t>(count);
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty()) throw fail("a property before any element");
      Property property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> property.name;
        auto c = ParseScalar(count_type);
        auto t = ParseScalar(item_type);
        if (!c || !t || IsFloat(*c)) throw fail("bad list property '" + line + "'");
        property.is_list = true;
        property.count_type = *c;
        property.type = *t;
      } else {
        auto t = ParseScalar(type);
        if (!t) throw fail("unknown property type '" + type + "'");
        property.type = *t;
        words >> property.name;
      }
      if (property.name.empty()) throw fail("a property without a name");
      header.elements.back().properties.push_back(property);
    } else {
      throw fail("unknown header line '" + line + "'");
    }
  }
  if (!have_format) throw fail("no 'format' line");
  return header;
}

// ---------------------------------------------------------------- the body

// Reads scalars one at a time from either encoding, converting to double.
class BodyReader {
 public:
  BodyReader(const std::string& bytes, const Header& header, const std::string& path)
      : bytes_(bytes), pos_(header.body_offset), format_(header.format), path_(path) {}

  double Read(Scalar type) {
    return format_ == Format::kAscii ? ReadAscii() : ReadBinary(type);
  }

 private:
  double ReadAscii() {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    if (pos_ >= bytes_.size()) throw Truncated();
    double value = 0;
    const char* begin = bytes_.data() + pos_;
    const auto [ptr, ec] = std::from_chars(begin, bytes_.data() + bytes_.size(), value);
    if (ec != std::errc()) {
      throw InputError(path_ + ": bad number '" + std::string(begin, std::min<std::size_t>(16, bytes_.size() - pos_)) + "'");
    }
    pos_ += static_cast<std::size_t>(ptr - begin);
    return value;
  }

  template <typename T>
  T Load() {
    if (pos_ + sizeof(T) > bytes_.size()) throw Truncated();
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    const bool swap = (format_ == Format::kBinaryBig) == (std::endian::native == std::endian::little);
    if (swap) std::reverse(raw, raw + sizeof(T));
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

  double ReadBinary(Scalar type) {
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

  InputError Truncated() const { return InputError(path_ + ": the PLY file is truncated"); }

  const std::string& bytes_;
  std::size_t pos_;
  Format format_;
  const std::string& path_;
};

std::uint8_t ToColor(double value, Scalar type) {
  if (IsFloat(type)) value *= 255.0;  // float colors are 0..1
  return static_cast<std::uint8_t>(std::clamp(value + (IsFloat(type) ? 0.5 : 0.0), 0.0, 255.0));
}

// One vertex property: where it goes in the cloud.
using VertexSink = std::function<void(PointCloud&, std::size_t, double, Scalar)>;

VertexSink SinkFor(const std::string& name) {
  auto position = [](int axis) {
    return [axis](PointCloud& c, std::size_t i, double v, Scalar) { c.positions_mm[i][axis] = float(v); };
  };
  auto normal = [](int axis) {
    return [axis](PointCloud& c, std::size_t i, double v, Scalar) { c.normals[i][axis] = float(v); };
  };
  auto color = [](int channel) {
    return [channel](PointCloud& c, std::size_t i, double v, Scalar t) { c.colors[i][channel] = ToColor(v, t); };
  };
  if (name == "x") return position(0);
  if (name == "y") return position(1);
  if (name == "z") return position(2);
  if (name == "nx") return normal(0);
  if (name == "ny") return normal(1);
  if (name == "nz") return normal(2);
  if (name == "red" || name == "r" || name == "diffuse_red") return color(0);
  if (name == "green" || name == "g" || name == "diffuse_green") return color(1);
  if (name == "blue" || name == "b" || name == "diffuse_blue") return color(2);
  if (name == "curvature") return [](PointCloud& c, std::size_t i, double v, Scalar) { c.curvature[i] = float(v); };
  if (name == "quality") return [](PointCloud& c, std::size_t i, double v, Scalar) { c.quality[i] = float(v); };
  if (name == "step") return [](PointCloud& c, std::size_t i, double v, Scalar) { c.step[i] = std::int32_t(v); };
  if (name == "row") return [](PointCloud& c, std::size_t i, double v, Scalar) { c.row[i] = std::int32_t(v); };
  return nullptr;
}

bool HasProperty(const Element& e, std::initializer_list<const char*> names) {
  for (const auto& p : e.properties)
    for (const char* n : names)
      if (p.name == n) return true;
  return false;
}

void AllocateVertexAttributes(const Element& vertices, PointCloud& cloud, const std::string& path) {
  if (!HasProperty(vertices, {"x"}) || !HasProperty(vertices, {"y"}) || !HasProperty(vertices, {"z"}))
    throw InputError(path + ": the vertex element has no x, y, z properties");
  const std::size_t n = vertices.count;
  cloud.positions_mm.assign(n, Eigen::Vector3f::Zero());
  if (HasProperty(vertices, {"red", "r", "diffuse_red"})) cloud.colors.assign(n, Rgb8{0, 0, 0});
  if (HasProperty(vertices, {"nx"})) cloud.normals.assign(n, Eigen::Vector3f::Zero());
  if (HasProperty(vertices, {"curvature"})) cloud.curvature.assign(n, 0.f);
  if (HasProperty(vertices, {"quality"})) cloud.quality.assign(n, 0.f);
  if (HasProperty(vertices, {"step"}) && HasProperty(vertices, {"row"})) {
    cloud.step.assign(n, 0);
    cloud.row.assign(n, 0);
  }
}

void ReadVertices(BodyReader& body, const Element& vertices, PointCloud& cloud) {
  std::vector<VertexSink> sinks;
  for (const auto& p : vertices.properties) {
    VertexSink sink = p.is_list ? nullptr : SinkFor(p.name);
    // step/row only count as an organized index when both are present.
    if ((p.name == "step" || p.name == "row") && cloud.step.empty()) sink = nullptr;
    sinks.push_back(sink);
  }
  for (std::size_t i = 0; i < vertices.count; ++i) {
    for (std::size_t k = 0; k < vertices.properties.size(); ++k) {
      const Property& p = vertices.properties[k];
      if (p.is_list) {
        const auto count = static_cast<std::size_t>(body.Read(p.count_type));
        for (std::size_t j = 0; j < count; ++j) body.Read(p.type);
        continue;
      }
      const double value = body.Read(p.type);
      if (sinks[k]) sinks[k](cloud, i, value, p.type);
    }
  }
}

void ReadFaces(BodyReader& body, const Element& faces, PointCloud& cloud, const std::string& path) {
  const std::size_t vertex_count = cloud.positions_mm.size();
  for (std::size_t i = 0; i < faces.count; ++i) {
    for (const Property& p : faces.properties) {
      if (!p.is_list) { body.Read(p.type); continue; }
      const auto count = static_cast<std::size_t>(body.Read(p.count_type));
      std::vector<std::int32_t> polygon(count);
      for (auto& index : polygon) index = static_cast<std::int32_t>(body.Read(p.type));
      if (p.name != "vertex_indices" && p.name != "vertex_index") continue;
      for (auto index : polygon) {
        if (index < 0 || static_cast<std::size_t>(index) >= vertex_count)
          throw InputError(path + ": face " + std::to_string(i) + " names vertex " +
                           std::to_string(index) + " of " + std::to_string(vertex_count));
      }
      // Polygons become a fan of triangles.
      for (std::size_t j = 2; j < polygon.size(); ++j)
        cloud.faces.push_back({polygon[0], polygon[j - 1], polygon[j]});
    }
  }
}

void SkipElement(BodyReader& body, const Element& element) {
  for (std::size_t i = 0; i < element.count; ++i)
    for (const Property& p : element.properties) {
      if (!p.is_list) { body.Read(p.type); continue; }
      const auto count = static_cast<std::size_t>(body.Read(p.count_type));
      for (std::size_t j = 0; j < count; ++j) body.Read(p.type);
    }
}

// ---------------------------------------------------------------- writing

class BodyWriter {
 public:
  explicit BodyWriter(PlyEncoding encoding) : ascii_(encoding == PlyEncoding::kAscii) {}

  template <typename T>
  void Put(T value) {
    if (ascii_) {
      if constexpr (std::is_floating_point_v<T>) {
        char buffer[32];
        const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
        out_.append(buffer, ptr);
      } else {
        out_ += std::to_string(static_cast<long long>(value));
      }
      out_ += ' ';
    } else {
      // Little-endian on every machine we build for (checked by a static_assert below).
      const char* raw = reinterpret_cast<const char*>(&value);
      out_.append(raw, sizeof(T));
    }
  }
  void EndRecord() {
    if (ascii_) { out_.back() = '\n'; }
  }
  std::string& bytes() { return out_; }

 private:
  bool ascii_;
  std::string out_;
};
static_assert(std::endian::native == std::endian::little, "binary PLY writing assumes little endian");

std::string MakeHeader(const PointCloud& cloud, PlyEncoding encoding) {
  std::string h = "ply\n";
  h += encoding == PlyEncoding::kAscii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
  h += "comment written by colorscan; units: mm\n";
  h += "element vertex " + std::to_string(cloud.size()) + "\n";
  h += "property float x\nproperty float y\nproperty float z\n";
  if (cloud.has_colors()) h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (cloud.has_normals()) h += "property float nx\nproperty float ny\nproperty float nz\n";
  if (cloud.has_curvature()) h += "property float curvature\n";
  if (cloud.has_quality()) h += "property float quality\n";
  if (cloud.has_organized_index()) h += "property int step\nproperty int row\n";
  if (cloud.has_faces()) {
    h += "element face " + std::to_string(cloud.faces.size()) + "\n";
    h += "property list uchar int vertex_indices\n";
  }
  h += "end_header\n";
  return h;
}

void CheckAttributeSizes(const PointCloud& cloud, const std::string& path) {
  const std::size_t n = cloud.size();
  auto check = [&](std::size_t size, const char* name) {
    if (size != 0 && size != n)
      throw RuntimeError("cannot write " + path + ": " + name + " has " + std::to_string(size) +
                         " entries for " + std::to_string(n) + " points");
  };
  check(cloud.colors.size(), "colors");
  check(cloud.normals.size(), "normals");
  check(cloud.curvature.size(), "curvature");
  check(cloud.quality.size(), "quality");
  check(cloud.step.size(), "step");
  check(cloud.row.size(), "row");
}

}  // namespace

PointCloud ReadPly(const std::string& path) {
  const std::string bytes = ReadWholeFile(path);
  const Header header = ParseHeader(bytes, path);
  BodyReader body(bytes, header, path);
  PointCloud cloud;
  bool have_vertices = false;
  for (const Element& element : header.elements) {
    if (element.name == "vertex" && !have_vertices) {
      AllocateVertexAttributes(element, cloud, path);
      ReadVertices(body, element, cloud);
      have_vertices = true;
    } else if (element.name == "face" && have_vertices) {
      ReadFaces(body, element, cloud, path);
    } else {
      SkipElement(body, element);
    }
  }
  if (!have_vertices) throw InputError(path + ": the PLY file has no vertex element");
  return cloud;
}

void WritePly(const std::string& path, const PointCloud& cloud, PlyEncoding encoding) {
  CheckAttributeSizes(cloud, path);
  BodyWriter body(encoding);
  body.bytes() = MakeHeader(cloud, encoding);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int a = 0; a < 3; ++a) body.Put(cloud.positions_mm[i][a]);
    if (cloud.has_colors()) for (int c = 0; c < 3; ++c) body.Put(cloud.colors[i][c]);
    if (cloud.has_normals()) for (int a = 0; a < 3; ++a) body.Put(cloud.normals[i][a]);
    if (cloud.has_curvature()) body.Put(cloud.curvature[i]);
    if (cloud.has_quality()) body.Put(cloud.quality[i]);
    if (cloud.has_organized_index()) { body.Put(cloud.step[i]); body.Put(cloud.row[i]); }
    body.EndRecord();
  }
  for (const auto& face : cloud.faces) {
    body.Put(std::uint8_t{3});
    for (auto index : face) body.Put(index);
    body.EndRecord();
  }
  WriteFileAtomically(path, body.bytes());
}

TriangleMesh ReadPlyMesh(const std::string& path) {
  PointCloud cloud = ReadPly(path);
  TriangleMesh mesh;
  mesh.vertices_mm = std::move(cloud.positions_mm);
  mesh.colors = std::move(cloud.colors);
  mesh.faces = std::move(cloud.faces);
  return mesh;
}

void WritePlyMesh(const std::string& path, const TriangleMesh& mesh, PlyEncoding encoding) {
  PointCloud cloud;
  cloud.positions_mm = mesh.vertices_mm;
  cloud.colors = mesh.colors;
  cloud.faces = mesh.faces;
  WritePly(path, cloud, encoding);
}

}  // namespace colorscan::core

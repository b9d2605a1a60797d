#include "core/io/ply.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/common/errors.h"
#include "core/io/mapped_file.h"
#include "core/io/ply_body.h"
#include "core/io/ply_header.h"

namespace colorscan::core {
namespace {

using ply::BodyReader;
using ply::Element;
using ply::Format;
using ply::Header;
using ply::Property;
using ply::Scalar;

// Where one vertex property goes in the cloud.
enum class Target : std::uint8_t { kSkip, kX, kY, kZ, kNx, kNy, kNz, kRed, kGreen, kBlue, kCurvature, kQuality, kStep, kRow };

Target TargetFor(const std::string& name) {
  if (name == "x") return Target::kX;
  if (name == "y") return Target::kY;
  if (name == "z") return Target::kZ;
  if (name == "nx") return Target::kNx;
  if (name == "ny") return Target::kNy;
  if (name == "nz") return Target::kNz;
  if (name == "red" || name == "r" || name == "diffuse_red") return Target::kRed;
  if (name == "green" || name == "g" || name == "diffuse_green") return Target::kGreen;
  if (name == "blue" || name == "b" || name == "diffuse_blue") return Target::kBlue;
  if (name == "curvature") return Target::kCurvature;
  if (name == "quality") return Target::kQuality;
  if (name == "step") return Target::kStep;
  if (name == "row") return Target::kRow;
  return Target::kSkip;
}

std::uint8_t ToColor(double value, Scalar type) {
  if (!std::isfinite(value)) return 0;
  if (ply::IsFloat(type)) value = value * 255.0 + 0.5;  // float colors are 0..1
  return static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0));
}

// Integers read as doubles, clamped into int32 (a cast of an out-of-range double is undefined).
std::int32_t ToInt32(double value) {
  if (!std::isfinite(value)) return 0;
  return static_cast<std::int32_t>(std::clamp(value, double(std::numeric_limits<std::int32_t>::min()),
                                              double(std::numeric_limits<std::int32_t>::max())));
}

void Assign(PointCloud& c, std::size_t i, Target target, double v, Scalar type) {
  switch (target) {
    case Target::kSkip: return;
    case Target::kX: c.positions_mm[i].x() = float(v); return;
    case Target::kY: c.positions_mm[i].y() = float(v); return;
    case Target::kZ: c.positions_mm[i].z() = float(v); return;
    case Target::kNx: c.normals[i].x() = float(v); return;
    case Target::kNy: c.normals[i].y() = float(v); return;
    case Target::kNz: c.normals[i].z() = float(v); return;
    case Target::kRed: c.colors[i][0] = ToColor(v, type); return;
    case Target::kGreen: c.colors[i][1] = ToColor(v, type); return;
    case Target::kBlue: c.colors[i][2] = ToColor(v, type); return;
    case Target::kCurvature: c.curvature[i] = float(v); return;
    case Target::kQuality: c.quality[i] = float(v); return;
    case Target::kStep: c.step[i] = ToInt32(v); return;
    case Target::kRow: c.row[i] = ToInt32(v); return;
  }
}

std::string NumberText(double value) {
  char text[48];
  std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

bool HasProperty(const Element& e, std::initializer_list<const char*> names) {
  for (const auto& p : e.properties)
    for (const char* n : names)
      if (p.name == n && !p.is_list) return true;
  return false;
}

// A declared count the rest of the file cannot hold is refused before anything is allocated.
void CheckCountFits(const Element& element, const BodyReader& body) {
  const std::size_t min_bytes = ply::MinRecordBytes(element, body.format());
  if (min_bytes > 0 && element.count > body.remaining() / min_bytes)
    body.Fail("the header declares " + std::to_string(element.count) + " records, more than the " +
              std::to_string(body.remaining()) + " bytes left can hold");
}

std::vector<Target> VertexTargets(const Element& vertices, PointCloud& cloud, const BodyReader& body) {
  if (!HasProperty(vertices, {"x"}) || !HasProperty(vertices, {"y"}) || !HasProperty(vertices, {"z"}))
    body.Fail("no x, y, z properties");
  CheckCountFits(vertices, body);
  const std::size_t n = vertices.count;
  if (n == 0) return std::vector<Target>(vertices.properties.size(), Target::kSkip);
  cloud.positions_mm.resize(n);  // x, y and z are all present: every entry gets written
  if (HasProperty(vertices, {"red", "r", "diffuse_red"})) cloud.colors.assign(n, Rgb8{0, 0, 0});
  if (HasProperty(vertices, {"nx"})) cloud.normals.assign(n, Eigen::Vector3f::Zero());
  if (HasProperty(vertices, {"curvature"})) cloud.curvature.assign(n, 0.f);
  if (HasProperty(vertices, {"quality"})) cloud.quality.assign(n, 0.f);
  const bool organized = HasProperty(vertices, {"step"}) && HasProperty(vertices, {"row"});
  if (organized) {
    cloud.step.assign(n, 0);
    cloud.row.assign(n, 0);
  }
  std::vector<Target> targets;
  for (const Property& p : vertices.properties) {
    Target t = p.is_list ? Target::kSkip : TargetFor(p.name);
    if ((t == Target::kStep || t == Target::kRow) && !organized) t = Target::kSkip;
    if ((t == Target::kGreen || t == Target::kBlue) && cloud.colors.empty()) t = Target::kSkip;
    if ((t == Target::kNy || t == Target::kNz) && cloud.normals.empty()) t = Target::kSkip;
    targets.push_back(t);
  }
  return targets;
}

template <typename T>
double LoadAt(const char* p, bool swap) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  if (swap) value = BodyReader::Swapped(value);
  return double(value);
}

double Decode(const char* p, Scalar type, bool swap) {
  switch (type) {
    case Scalar::kInt8: return LoadAt<std::int8_t>(p, swap);
    case Scalar::kUint8: return LoadAt<std::uint8_t>(p, swap);
    case Scalar::kInt16: return LoadAt<std::int16_t>(p, swap);
    case Scalar::kUint16: return LoadAt<std::uint16_t>(p, swap);
    case Scalar::kInt32: return LoadAt<std::int32_t>(p, swap);
    case Scalar::kUint32: return LoadAt<std::uint32_t>(p, swap);
    case Scalar::kFloat32: return LoadAt<float>(p, swap);
    case Scalar::kFloat64: return LoadAt<double>(p, swap);
  }
  return 0;
}

// Binary vertices without list properties have a fixed record size: decode each field at its
// offset, with no per-value bounds checks (the whole element was checked once).
void ReadFixedBinaryVertices(BodyReader& body, const Element& vertices, const std::vector<Target>& targets,
                             PointCloud& cloud) {
  std::vector<std::size_t> offsets;
  std::size_t record = 0;
  for (const Property& p : vertices.properties) {
    offsets.push_back(record);
    record += ply::SizeOf(p.type);
  }
  if (vertices.count > body.remaining() / std::max<std::size_t>(record, 1)) body.Fail("the file is truncated");
  const bool swap = body.format() == Format::kBinaryBig;
  // The common case (little-endian float positions/normals, uchar colors) is copied straight
  // into place; everything else goes through the general conversion.
  struct Field {
    std::size_t offset;  // in the record
    Target target;
    Scalar type;
    char* out = nullptr;        // a direct copy: where vertex 0's bytes go, or null
    std::size_t out_stride = 0; // bytes from one vertex's destination to the next
    std::size_t bytes = 0;      // bytes copied
  };
  std::vector<Field> fields;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    if (targets[k] == Target::kSkip) continue;
    Field f{offsets[k], targets[k], vertices.properties[k].type};
    const int t = int(targets[k]);
    if (!swap && f.type == Scalar::kFloat32) {
      if (targets[k] >= Target::kX && targets[k] <= Target::kZ)
        f.out = reinterpret_cast<char*>(cloud.positions_mm.front().data() + (t - int(Target::kX))), f.out_stride = 12, f.bytes = 4;
      else if (targets[k] >= Target::kNx && targets[k] <= Target::kNz)
        f.out = reinterpret_cast<char*>(cloud.normals.front().data() + (t - int(Target::kNx))), f.out_stride = 12, f.bytes = 4;
    } else if (f.type == Scalar::kUint8 && targets[k] >= Target::kRed && targets[k] <= Target::kBlue) {
      f.out = reinterpret_cast<char*>(cloud.colors.front().data() + (t - int(Target::kRed))), f.out_stride = 3, f.bytes = 1;
    }
    // x, y, z (or nx, ny, nz, or red, green, blue) side by side in both places: one copy.
    Field* last = fields.empty() ? nullptr : &fields.back();
    if (f.out && last && last->out && last->out + last->bytes == f.out && last->offset + last->bytes == f.offset &&
        last->out_stride == f.out_stride) {
      last->bytes += f.bytes;
      continue;
    }
    fields.push_back(f);
  }
  static_assert(sizeof(Eigen::Vector3f) == 12 && sizeof(Rgb8) == 3, "packed vertex attributes");
  const char* base = body.data();
  for (std::size_t i = 0; i < vertices.count; ++i, base += record)
    for (const Field& f : fields) {
      if (f.out) std::memcpy(f.out + i * f.out_stride, base + f.offset, f.bytes);
      else Assign(cloud, i, f.target, Decode(base + f.offset, f.type, swap), f.type);
    }
  body.Advance(record * vertices.count);
}

void ReadVertices(BodyReader& body, const Element& vertices, PointCloud& cloud) {
  const std::vector<Target> targets = VertexTargets(vertices, cloud, body);
  const bool has_lists = std::any_of(vertices.properties.begin(), vertices.properties.end(),
                                     [](const Property& p) { return p.is_list; });
  if (body.format() != Format::kAscii && !has_lists) return ReadFixedBinaryVertices(body, vertices, targets, cloud);
  for (std::size_t i = 0; i < vertices.count; ++i) {
    for (std::size_t k = 0; k < vertices.properties.size(); ++k) {
      const Property& p = vertices.properties[k];
      if (p.is_list) {
        const std::size_t count = body.ReadListCount(p.count_type, p.type);
        for (std::size_t j = 0; j < count; ++j) body.Read(p.type);
        continue;
      }
      Assign(cloud, i, targets[k], body.Read(p.type), p.type);
    }
  }
}

void ReadFaces(BodyReader& body, const Element& faces, PointCloud& cloud) {
  CheckCountFits(faces, body);
  const double vertex_count = double(cloud.positions_mm.size());
  std::vector<std::int32_t> polygon;
  for (std::size_t i = 0; i < faces.count; ++i) {
    for (const Property& p : faces.properties) {
      if (!p.is_list) { body.Read(p.type); continue; }
      const std::size_t count = body.ReadListCount(p.count_type, p.type);
      const bool indices = p.name == "vertex_indices" || p.name == "vertex_index";
      polygon.clear();
      for (std::size_t j = 0; j < count; ++j) {
        const double index = body.Read(p.type);
        if (!indices) continue;
        if (!(index >= 0 && index < vertex_count))
          body.Fail("face " + std::to_string(i) + " names vertex " + NumberText(index) + " of " +
                    std::to_string(cloud.positions_mm.size()));
        polygon.push_back(std::int32_t(index));
      }
      // Polygons become a fan of triangles.
      for (std::size_t j = 2; j < polygon.size(); ++j) cloud.faces.push_back({polygon[0], polygon[j - 1], polygon[j]});
    }
  }
}

void SkipElement(BodyReader& body, const Element& element) {
  if (element.properties.empty()) return;  // nothing to read, whatever the count says
  CheckCountFits(element, body);
  for (std::size_t i = 0; i < element.count; ++i)
    for (const Property& p : element.properties) {
      if (!p.is_list) { body.Read(p.type); continue; }
      const std::size_t count = body.ReadListCount(p.count_type, p.type);
      for (std::size_t j = 0; j < count; ++j) body.Read(p.type);
    }
}

}  // namespace

PointCloud ReadPlyBytes(std::string_view bytes, const std::string& path) {
  const Header header = ply::ParseHeader(bytes, path);
  BodyReader body(bytes, header, path);
  PointCloud cloud;
  bool have_vertices = false;
  for (const Element& element : header.elements) {
    body.SetElement(element.name);
    if (element.name == "vertex" && !have_vertices) {
      ReadVertices(body, element, cloud);
      have_vertices = true;
    } else if (element.name == "face" && have_vertices) {
      ReadFaces(body, element, cloud);
    } else {
      SkipElement(body, element);
    }
  }
  if (!have_vertices) throw InputError(path + ": the PLY file has no vertex element");
  return cloud;
}

PointCloud ReadPly(const std::string& path) {
  const MappedFile file(path);
  return ReadPlyBytes(file.bytes(), path);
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

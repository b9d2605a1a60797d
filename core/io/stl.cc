#include "core/io/stl.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include <Eigen/Geometry>

#include "core/common/errors.h"
#include "core/io/atomic_writer.h"
#include "core/io/mapped_file.h"

namespace colorscan::core {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80 bytes of text, uint32 triangle count
constexpr std::size_t kBinaryFacetBytes = 50;   // normal, 3 corners (12 floats), uint16 attribute

// Merges corners with identical coordinates into one vertex.
class VertexMerger {
 public:
  explicit VertexMerger(TriangleMesh& mesh) : mesh_(mesh) {}
  std::int32_t Add(const Eigen::Vector3f& p) {
    Key key;
    std::memcpy(key.bits, p.data(), sizeof key.bits);
    auto [it, inserted] = index_.try_emplace(key, std::int32_t(mesh_.vertices_mm.size()));
    if (inserted) mesh_.vertices_mm.push_back(p);
    return it->second;
  }

 private:
  struct Key {
    std::uint32_t bits[3];
    bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return (std::size_t(k.bits[0]) * 73856093u) ^ (std::size_t(k.bits[1]) * 19349663u) ^ (std::size_t(k.bits[2]) * 83492791u);
    }
  };
  TriangleMesh& mesh_;
  std::unordered_map<Key, std::int32_t, Hash> index_;
};

TriangleMesh ReadBinary(std::string_view bytes, std::size_t count) {
  TriangleMesh mesh;
  VertexMerger merger(mesh);
  mesh.faces.reserve(count);
  const char* facet = bytes.data() + kBinaryHeaderBytes;
  for (std::size_t i = 0; i < count; ++i, facet += kBinaryFacetBytes) {
    std::array<std::int32_t, 3> face{};
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, facet + 12 + 12 * c, sizeof xyz);
      face[c] = merger.Add({xyz[0], xyz[1], xyz[2]});
    }
    mesh.faces.push_back(face);
  }
  return mesh;
}

// Words separated by white space, with the byte offset of the current one for messages.
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {}
  std::string_view Next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    start_ = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start_, pos_ - start_);
  }
  std::size_t offset() const { return start_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, start_ = 0;
};

TriangleMesh ReadAscii(std::string_view bytes, const std::string& path) {
  TriangleMesh mesh;
  VertexMerger merger(mesh);
  Words words(bytes);
  std::array<std::int32_t, 3> face{};
  int corner = 0;
  for (std::string_view word = words.Next(); !word.empty(); word = words.Next()) {
    if (word != "vertex") continue;
    float xyz[3];
    for (float& value : xyz) {
      const std::string_view number = words.Next();
      const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
      if (number.empty() || ec != std::errc() || ptr != number.data() + number.size())
        throw InputError(path + ": not a valid STL file: a bad vertex coordinate '" + std::string(number.substr(0, 16)) +
                         "' at byte " + std::to_string(words.offset()));
    }
    face[corner++] = merger.Add({xyz[0], xyz[1], xyz[2]});
    if (corner == 3) {
      mesh.faces.push_back(face);
      corner = 0;
    }
  }
  if (corner != 0) throw InputError(path + ": not a valid STL file: the last facet has " + std::to_string(corner) + " corners");
  if (mesh.faces.empty()) throw InputError(path + ": not a valid STL file: no facets");
  return mesh;
}

Eigen::Vector3f FacetNormal(const TriangleMesh& mesh, const std::array<std::int32_t, 3>& f) {
  const Eigen::Vector3f& a = mesh.vertices_mm[f[0]];
  const Eigen::Vector3f n = (mesh.vertices_mm[f[1]] - a).cross(mesh.vertices_mm[f[2]] - a);
  const float length = n.norm();
  return length > 0 ? Eigen::Vector3f(n / length) : Eigen::Vector3f::Zero();
}

void CheckFaces(const TriangleMesh& mesh, const std::string& path) {
  for (const auto& f : mesh.faces)
    for (auto index : f)
      if (index < 0 || std::size_t(index) >= mesh.vertices_mm.size())
        throw RuntimeError("cannot write " + path + ": a face names vertex " + std::to_string(index) + " of " +
                           std::to_string(mesh.vertices_mm.size()));
}

}  // namespace

TriangleMesh ReadStlBytes(std::string_view bytes, const std::string& path) {
  if (bytes.size() >= kBinaryHeaderBytes) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, sizeof count);
    if (bytes.size() == kBinaryHeaderBytes + kBinaryFacetBytes * std::size_t(count)) return ReadBinary(bytes, count);
  }
  if (bytes.substr(0, 5) == "solid") return ReadAscii(bytes, path);
  if (bytes.size() < kBinaryHeaderBytes)
    throw InputError(path + ": not a valid STL file: " + std::to_string(bytes.size()) + " bytes, shorter than a binary header");
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof count);
  throw InputError(path + ": not a valid STL file: the binary header declares " + std::to_string(count) +
                   " triangles, which need " + std::to_string(kBinaryHeaderBytes + kBinaryFacetBytes * std::size_t(count)) +
                   " bytes, but the file has " + std::to_string(bytes.size()));
}

TriangleMesh ReadStl(const std::string& path) {
  const MappedFile file(path);
  return ReadStlBytes(file.bytes(), path);
}

void WriteStl(const std::string& path, const TriangleMesh& mesh, StlEncoding encoding) {
  CheckFaces(mesh, path);
  AtomicFileWriter file(path);
  std::string out;
  if (encoding == StlEncoding::kBinary) {
    std::string header = "colorscan mesh; units: mm";
    header.resize(80, ' ');
    out = header;
    const auto count = static_cast<std::uint32_t>(mesh.faces.size());
    out.append(reinterpret_cast<const char*>(&count), 4);
  } else {
    out = "solid colorscan_units_mm\n";
  }
  char line[256];
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3f n = FacetNormal(mesh, f);
    if (encoding == StlEncoding::kBinary) {
      out.append(reinterpret_cast<const char*>(n.data()), 12);
      for (auto index : f) out.append(reinterpret_cast<const char*>(mesh.vertices_mm[index].data()), 12);
      out.append(2, '\0');
    } else {
      std::snprintf(line, sizeof line, "facet normal %.9g %.9g %.9g\n outer loop\n", n.x(), n.y(), n.z());
      out += line;
      for (auto index : f) {
        const Eigen::Vector3f& p = mesh.vertices_mm[index];
        std::snprintf(line, sizeof line, "  vertex %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
        out += line;
      }
      out += " endloop\nendfacet\n";
    }
    if (out.size() > (1 << 16)) {
      file.Write(out);
      out.clear();
    }
  }
  if (encoding == StlEncoding::kAscii) out += "endsolid colorscan_units_mm\n";
  file.Write(out);
  file.Commit();
}

}  // namespace colorscan::core

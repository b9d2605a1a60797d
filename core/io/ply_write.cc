// Writing PLY files (docs CLI.md, "Files"), streamed through an AtomicFileWriter so a cloud of
// millions of points is never held twice in memory.
#include <charconv>
#include <type_traits>

#include "core/common/errors.h"
#include "core/io/atomic_writer.h"
#include "core/io/ply.h"

namespace colorscan::core {
namespace {

class BodyWriter {
 public:
  BodyWriter(AtomicFileWriter& file, PlyEncoding encoding) : file_(file), ascii_(encoding == PlyEncoding::kAscii) {}

  template <typename T>
  void Put(T value) {
    if (ascii_) {
      char buffer[32];
      const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
      out_.append(buffer, ptr);
      out_ += ' ';
    } else {
      out_.append(reinterpret_cast<const char*>(&value), sizeof(T));  // little endian
    }
  }
  void EndRecord() {
    if (ascii_) out_.back() = '\n';
    if (out_.size() > (1 << 16)) Flush();
  }
  void Flush() {
    file_.Write(out_);
    out_.clear();
  }

 private:
  AtomicFileWriter& file_;
  bool ascii_;
  std::string out_;
};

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
      throw RuntimeError("cannot write " + path + ": " + name + " has " + std::to_string(size) + " entries for " +
                         std::to_string(n) + " points");
  };
  check(cloud.colors.size(), "colors");
  check(cloud.normals.size(), "normals");
  check(cloud.curvature.size(), "curvature");
  check(cloud.quality.size(), "quality");
  check(cloud.step.size(), "step");
  check(cloud.row.size(), "row");
  for (const auto& face : cloud.faces)
    for (auto index : face)
      if (index < 0 || std::size_t(index) >= n)
        throw RuntimeError("cannot write " + path + ": a face names vertex " + std::to_string(index) + " of " +
                           std::to_string(n));
}

}  // namespace

void WritePly(const std::string& path, const PointCloud& cloud, PlyEncoding encoding) {
  CheckAttributeSizes(cloud, path);
  AtomicFileWriter file(path);
  file.Write(MakeHeader(cloud, encoding));
  BodyWriter body(file, encoding);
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
  body.Flush();
  file.Commit();
}

}  // namespace colorscan::core

#include "core/io/obj_writer.h"

#include <cstdio>
#include <filesystem>

#include "core/common/errors.h"
#include "core/io/atomic_writer.h"

namespace colorscan::core {
namespace {

constexpr const char* kMaterial = "colorscan_vertex_colors";

void WriteMtl(const std::string& path) {
  AtomicFileWriter file(path);
  file.Write(std::string("# written by colorscan\nnewmtl ") + kMaterial +
             "\nKa 0 0 0\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 1\n");
  file.Commit();
}

void CheckCloud(const PointCloud& cloud, const std::string& path) {
  const std::size_t n = cloud.size();
  if ((cloud.has_colors() && cloud.colors.size() != n) || (cloud.has_normals() && cloud.normals.size() != n))
    throw RuntimeError("cannot write " + path + ": colors or normals do not match the " + std::to_string(n) + " points");
  for (const auto& f : cloud.faces)
    for (auto index : f)
      if (index < 0 || std::size_t(index) >= n)
        throw RuntimeError("cannot write " + path + ": a face names vertex " + std::to_string(index) + " of " +
                           std::to_string(n));
}

}  // namespace

void WriteObj(const std::string& path, const PointCloud& cloud) {
  CheckCloud(cloud, path);
  const std::filesystem::path obj(path);
  const std::filesystem::path mtl = std::filesystem::path(obj).replace_extension(".mtl");
  WriteMtl(mtl.string());

  AtomicFileWriter file(path);
  std::string out = "# written by colorscan; units: mm\nmtllib " + mtl.filename().string() + "\n";
  char line[160];
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.positions_mm[i];
    int n = std::snprintf(line, sizeof line, "v %.9g %.9g %.9g", p.x(), p.y(), p.z());
    if (cloud.has_colors()) {
      // Four decimals are enough to give each 8-bit value back exactly (1/255 > 1e-4).
      const Rgb8& c = cloud.colors[i];
      n += std::snprintf(line + n, sizeof line - n, " %.4f %.4f %.4f", c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
    }
    out.append(line, n);
    out += '\n';
    if (cloud.has_normals()) {
      const Eigen::Vector3f& v = cloud.normals[i];
      out.append(line, std::snprintf(line, sizeof line, "vn %.6g %.6g %.6g\n", v.x(), v.y(), v.z()));
    }
    if (out.size() > (1 << 16)) { file.Write(out); out.clear(); }
  }
  if (cloud.has_faces()) out += std::string("usemtl ") + kMaterial + "\n";
  for (const auto& f : cloud.faces) {
    const int a = f[0] + 1, b = f[1] + 1, c = f[2] + 1;  // OBJ counts from 1
    const int n = cloud.has_normals() ? std::snprintf(line, sizeof line, "f %d//%d %d//%d %d//%d\n", a, a, b, b, c, c)
                                      : std::snprintf(line, sizeof line, "f %d %d %d\n", a, b, c);
    out.append(line, n);
    if (out.size() > (1 << 16)) { file.Write(out); out.clear(); }
  }
  file.Write(out);
  file.Commit();
}

}  // namespace colorscan::core

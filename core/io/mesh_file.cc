#include "core/io/mesh_file.h"

#include <filesystem>
#include <algorithm>
#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tiny_obj_loader.h>

#include "core/common/errors.h"
#include "core/io/ply.h"
#include "core/io/file_extension.h"

namespace colorscan::core {
namespace {

Rgb8 ToRgb8(double r, double g, double b) {  // 0..1 each
  auto q = [](double x) { return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255)); };
  return {q(r), q(g), q(b)};
}

// Bilinear sample of a BGR texture at (s, t) in 0..1, t = 0 at the bottom (OBJ convention).
Rgb8 SampleTexture(const cv::Mat& texture, double s, double t) {
  s -= std::floor(s);
  t -= std::floor(t);
  const float x = float(s * texture.cols - 0.5), y = float((1 - t) * texture.rows - 0.5);
  cv::Mat pixel;
  cv::getRectSubPix(texture, {1, 1}, {x, y}, pixel);
  const cv::Vec3b bgr = pixel.at<cv::Vec3b>(0, 0);
  return {bgr[2], bgr[1], bgr[0]};
}

}  // namespace

TriangleMesh ReadObj(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = true;
  config.mtl_search_path = std::filesystem::path(path).parent_path().string();
  tinyobj::ObjReader reader;
  if (!std::filesystem::exists(path)) throw InputError("cannot open " + path + ": no such file");
  if (!reader.ParseFromFile(path, config))
    throw InputError(path + ": not a valid OBJ file: " + reader.Error());
  const auto& attrib = reader.GetAttrib();
  const auto& materials = reader.GetMaterials();

  std::vector<cv::Mat> textures(materials.size());
  for (std::size_t m = 0; m < materials.size(); ++m) {
    if (materials[m].diffuse_texname.empty()) continue;
    const std::string file = (std::filesystem::path(config.mtl_search_path) / materials[m].diffuse_texname).string();
    textures[m] = cv::imread(file, cv::IMREAD_COLOR);
    if (textures[m].empty()) throw InputError(path + ": cannot read its texture " + file);
  }
  // Vertex colors count only when the file gave some other than the loader's default white.
  bool has_vertex_colors = false;
  for (double c : attrib.colors) has_vertex_colors |= c != 1.0;

  TriangleMesh mesh;
  std::map<std::pair<int, int>, std::int32_t> vertex_of;  // (position, texcoord) -> mesh vertex
  // Without textures or per-material colors every position is one vertex: keep the file's
  // order (and its unreferenced vertices), so a model written and read back is the same.
  const bool any_texture = std::any_of(textures.begin(), textures.end(), [](const cv::Mat& t) { return !t.empty(); });
  if (!any_texture && (has_vertex_colors || materials.empty())) {
    for (std::size_t v = 0; 3 * v + 2 < attrib.vertices.size(); ++v) {
      vertex_of.emplace(std::make_pair(int(v), -1), std::int32_t(v));
      mesh.vertices_mm.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]);
      mesh.colors.push_back(has_vertex_colors && 3 * v + 2 < attrib.colors.size()
                                ? ToRgb8(attrib.colors[3 * v], attrib.colors[3 * v + 1], attrib.colors[3 * v + 2])
                                : Rgb8{200, 200, 200});
    }
  }
  for (const auto& shape : reader.GetShapes()) {
    const auto& indices = shape.mesh.indices;
    for (std::size_t f = 0; f * 3 + 2 < indices.size(); ++f) {
      const int material = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
      std::array<std::int32_t, 3> face{};
      for (int corner = 0; corner < 3; ++corner) {
        const tinyobj::index_t index = indices[f * 3 + corner];
        if (index.vertex_index < 0 || std::size_t(3 * index.vertex_index + 2) >= attrib.vertices.size())
          throw InputError(path + ": a face names a vertex that does not exist");
        const bool textured = material >= 0 && !textures[material].empty() && index.texcoord_index >= 0;
        const auto key = std::make_pair(index.vertex_index, textured ? index.texcoord_index : -1);
        auto [it, inserted] = vertex_of.try_emplace(key, std::int32_t(mesh.vertices_mm.size()));
        if (inserted) {
          const int v = index.vertex_index;
          mesh.vertices_mm.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]);
          if (textured) {
            mesh.colors.push_back(SampleTexture(textures[material], attrib.texcoords[2 * index.texcoord_index],
                                                attrib.texcoords[2 * index.texcoord_index + 1]));
          } else if (has_vertex_colors) {
            mesh.colors.push_back(ToRgb8(attrib.colors[3 * v], attrib.colors[3 * v + 1], attrib.colors[3 * v + 2]));
          } else if (material >= 0) {
            const auto& kd = materials[material].diffuse;
            mesh.colors.push_back(ToRgb8(kd[0], kd[1], kd[2]));
          } else {
            mesh.colors.push_back({200, 200, 200});
          }
        }
        face[corner] = it->second;
      }
      mesh.faces.push_back(face);
    }
  }
  // A file of vertices only (a point cloud, as colorscan and CloudCompare write them).
  if (mesh.faces.empty() && mesh.vertices_mm.empty()) {
    for (std::size_t v = 0; 3 * v + 2 < attrib.vertices.size(); ++v) {
      mesh.vertices_mm.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]);
      if (has_vertex_colors && 3 * v + 2 < attrib.colors.size())
        mesh.colors.push_back(ToRgb8(attrib.colors[3 * v], attrib.colors[3 * v + 1], attrib.colors[3 * v + 2]));
    }
  }
  if (mesh.vertices_mm.empty()) throw InputError(path + ": the OBJ file has no vertices");
  return mesh;
}

TriangleMesh ReadMesh(const std::string& path) {
  const std::string ext = LowerCaseExtension(path);
  if (ext == ".ply") return ReadPlyMesh(path);
  if (ext == ".obj") return ReadObj(path);
  throw InputError(path + ": unknown mesh format '" + ext + "' (expected .ply or .obj)");
}

}  // namespace colorscan::core

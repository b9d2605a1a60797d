// The mesh of the sparse TSDF: on oriented points spread over the whole figurine (ears, eye
// dents and a groove bring sheets close together), every mesh edge has at most two triangles,
// before and after the default clean-up, by our own count and by Open3D's reading of the
// written PLY (another program), and the mesh lies on the true surface.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "core/fusion/mesh_cleanup.h"
#include "core/fusion/sparse_tsdf.h"
#include "core/evaluation/mesh_distance.h"
#include "core/io/ply.h"
#include "core/registration/cloud_geometry.h"
#include "tests/core/open3d_check.h"
#include "tests/core/registration_fixtures.h"

namespace colorscan::core {
namespace {

// Points all around the figurine, normals out of it (it is star-shaped about its centre).
PointCloud AllAround(const TriangleMesh& object) {
  PointCloud cloud;
  const Eigen::Vector3f views[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Eigen::Vector3f& view : views) {
    const PointCloud part = testing_support::ViewOf(object, view, 0.3f, 0.0f, 1);
    cloud.positions_mm.insert(cloud.positions_mm.end(), part.positions_mm.begin(), part.positions_mm.end());
    cloud.colors.insert(cloud.colors.end(), part.colors.begin(), part.colors.end());
  }
  PointCloud even = VoxelDownsample(cloud, 0.3f);
  EstimateNormals(&even, {});  // no viewpoint: away from the centroid
  return even;
}

std::size_t EdgesWithMoreThanTwoFaces(const TriangleMesh& mesh) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> faces_of_edge;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++faces_of_edge[std::minmax(f[k], f[(k + 1) % 3])];
  std::size_t bad = 0;
  for (const auto& [edge, count] : faces_of_edge) bad += count > 2;
  return bad;
}

TEST(SparseTsdf, EveryEdgeHasAtMostTwoTrianglesAndTheMeshLiesOnTheSurface) {
  const TriangleMesh figurine = hw::sim::MakeFigurine();
  TriangleMesh mesh = IntegrateAndExtract(AllAround(figurine));
  ASSERT_GT(mesh.faces.size(), 100000u);
  EXPECT_EQ(EdgesWithMoreThanTwoFaces(mesh), 0u);
  // The default clean-up (small fragments dropped, small holes filled) keeps it so.
  CleanUpMesh(&mesh);
  EXPECT_EQ(EdgesWithMoreThanTwoFaces(mesh), 0u);

  PointCloud vertices;
  vertices.positions_mm = mesh.vertices_mm;
  vertices.colors = mesh.colors;
  const SurfaceAccuracy a = MeasureSurfaceAccuracy(vertices, figurine);
  EXPECT_LT(a.surface_rms_mm, 0.05);
  EXPECT_LT(a.color_rmse, 12.0);

  const std::string path =
      (std::filesystem::temp_directory_path() / ("colorscan_tsdf_" + std::to_string(::getpid()) + ".ply")).string();
  WritePlyMesh(path, mesh);
  const std::string out = testing_support::RunPython(
      "import open3d as o3d; m = o3d.io.read_triangle_mesh(\"" + path +
      "\"); print(len(m.triangles), m.is_edge_manifold(allow_boundary_edges=True))");
  std::filesystem::remove(path);
  EXPECT_EQ(out, std::to_string(mesh.faces.size()) + " True\n");
}

}  // namespace
}  // namespace colorscan::core

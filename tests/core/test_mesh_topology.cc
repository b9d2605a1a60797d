// A printable mesh (issue 5, step 6): vertices where sheets touch are split, `watertight`
// closes every hole of a mesh of the figurine seen only from its sides (top and bottom open),
// and decimation keeps it closed. Checked by our own count and by Open3D reading the written
// PLY back (is_edge_manifold, is_vertex_manifold, is_watertight, is_orientable).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/evaluation/mesh_distance.h"
#include "core/fusion/mesh_cleanup.h"
#include "core/fusion/mesh_topology.h"
#include "core/fusion/sparse_tsdf.h"
#include "core/io/ply.h"
#include "core/registration/cloud_geometry.h"
#include "tests/core/open3d_check.h"
#include "tests/core/registration_fixtures.h"

namespace colorscan::core {
namespace {

// Two triangles that share only vertex 0: a bow tie, the smallest non-manifold vertex.
TriangleMesh BowTie() {
  TriangleMesh m;
  m.vertices_mm = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  m.faces = {{0, 1, 2}, {0, 3, 4}};
  return m;
}

TEST(MeshTopology, SplitsAVertexWhereTwoSheetsTouch) {
  TriangleMesh m = BowTie();
  EXPECT_EQ(CheckTopology(m).non_manifold_vertices, 1u);
  EXPECT_EQ(SplitNonManifoldVertices(&m), 1u);
  EXPECT_EQ(m.vertices_mm.size(), 6u);
  EXPECT_EQ(CheckTopology(m).non_manifold_vertices, 0u);
  EXPECT_NE(m.faces[0][0], m.faces[1][0]);
  // The copies moved apart, into their own triangles.
  EXPECT_GT(m.vertices_mm[std::size_t(m.faces[0][0])].x(), 0.0f);
  EXPECT_LT(m.vertices_mm[std::size_t(m.faces[1][0])].x(), 0.0f);
}

// The figurine at a quarter of its size: a mesh small enough for Open3D's self-intersection
// test, which compares every pair of triangles.
TriangleMesh SmallFigurine() {
  TriangleMesh figurine = hw::sim::MakeFigurine();
  for (auto& v : figurine.vertices_mm) v *= 0.25f;
  return figurine;
}

// The figurine seen from its four sides only: its top and bottom stay open.
TriangleMesh SidesOnlyMesh(const TriangleMesh& figurine) {
  PointCloud cloud;
  const Eigen::Vector3f views[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (const Eigen::Vector3f& view : views) {
    const PointCloud part = testing_support::ViewOf(figurine, view, 0.3f, 0.0f, 1);
    cloud.positions_mm.insert(cloud.positions_mm.end(), part.positions_mm.begin(), part.positions_mm.end());
    cloud.colors.insert(cloud.colors.end(), part.colors.begin(), part.colors.end());
  }
  PointCloud even = VoxelDownsample(cloud, 0.3f);
  EstimateNormals(&even, {});
  return IntegrateAndExtract(even);
}

double SignedVolumeMm3(const TriangleMesh& m) {
  double volume = 0;
  for (const auto& f : m.faces)
    volume += double(m.vertices_mm[std::size_t(f[0])].dot(m.vertices_mm[std::size_t(f[1])].cross(m.vertices_mm[std::size_t(f[2])]))) / 6;
  return volume;
}

std::string Open3dVerdict(const TriangleMesh& mesh, const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("colorscan_" + name + "_" + std::to_string(::getpid()) + ".ply")).string();
  WritePlyMesh(path, mesh);
  const std::string out = testing_support::RunPython(
      "import open3d as o3d; m = o3d.io.read_triangle_mesh(\"" + path +
      "\"); print(len(m.triangles), m.is_edge_manifold(allow_boundary_edges=False), m.is_vertex_manifold(),"
      " m.is_watertight(), m.is_orientable())");
  std::filesystem::remove(path);
  return out;
}

void ExpectClosedAndOriented(const TriangleMesh& mesh) {
  const MeshTopology t = CheckTopology(mesh);
  EXPECT_EQ(t.edges_over_two_faces, 0u);
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.misoriented_edges, 0u);
}

TEST(MeshTopology, WatertightClosesEveryHoleAndOpen3dAgrees) {
  const TriangleMesh figurine = SmallFigurine();
  TriangleMesh mesh = SidesOnlyMesh(figurine);
  ASSERT_GT(CheckTopology(mesh).boundary_edges, 20u);  // the open top and bottom
  MeshCleanupOptions options;
  options.watertight = true;
  const MeshCleanupReport report = CleanUpMesh(&mesh, options);
  EXPECT_EQ(report.holes_left, 0);
  EXPECT_GE(report.holes_filled, 2);
  ExpectClosedAndOriented(mesh);
  // Faces turn outward: the enclosed volume is positive and near the figurine's.
  const double truth = SignedVolumeMm3(figurine);
  EXPECT_NEAR(SignedVolumeMm3(mesh), truth, 0.1 * truth);
  EXPECT_EQ(Open3dVerdict(mesh, "watertight"), std::to_string(mesh.faces.size()) + " True True True True\n");
}

TEST(MeshTopology, DecimationKeepsAWatertightMeshClosedAndOnTheSurface) {
  const TriangleMesh figurine = SmallFigurine();
  TriangleMesh mesh = SidesOnlyMesh(figurine);
  MeshCleanupOptions options;
  options.watertight = true;
  options.target_faces = mesh.faces.size() / 4;
  CleanUpMesh(&mesh, options);
  EXPECT_LE(mesh.faces.size(), options.target_faces);
  EXPECT_GT(mesh.faces.size(), options.target_faces * 9 / 10);
  ExpectClosedAndOriented(mesh);
  EXPECT_EQ(Open3dVerdict(mesh, "decimated"), std::to_string(mesh.faces.size()) + " True True True True\n");
  PointCloud vertices;
  vertices.positions_mm = mesh.vertices_mm;
  EXPECT_LT(MeasureSurfaceAccuracy(vertices, figurine).surface_rms_mm, 0.3);
}

}  // namespace
}  // namespace colorscan::core

// The merge's mesh on the simulated rig (issue 5: "mesh free of seams and of holes where some
// frame saw the surface"; a watertight option for printing): a small project is scanned, its
// ground truth hidden, merged with --mesh, and the mesh measured against the truth and read
// back by Open3D (docs/merging.md, "The mesh", gives the full-size commands).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_job.h"
#include "app/merge/mesh_accuracy.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/fusion/mesh_cleanup.h"
#include "core/fusion/mesh_topology.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/app/small_merge_project.h"
#include "tests/core/open3d_check.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

// The project of test_merge_end_to_end: frames 0-4 upright, 5-6 flipped (small_merge_project.h).
constexpr int kFrames = testing_support::kSmallMergeProjectFrames;

class MergeMesh : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = testing_support::ScanSmallMergeProject("colorscan_merge_mesh");
    const std::string project = root_ + "/project";
    MergeOptions options;
    options.project_dir = project;
    options.mesh_path = root_ + "/mesh.ply";
    core::SilentProgress progress;
    RunMerge(options, progress);
    truth_ = new GroundTruth(ReadGroundTruth(root_ + "/ground_truth"));
    frames_ = testing_support::ReadProjectFrames(project, kFrames);
    mesh_ = new core::TriangleMesh(core::ReadPlyMesh(options.mesh_path));
  }
  static void TearDownTestSuite() {
    delete truth_;
    delete mesh_;
    frames_.clear();
    fs::remove_all(root_);
  }

  // Open3D's verdicts on the mesh written to `path`: triangles, edge manifold (boundary edges
  // allowed or not), vertex manifold, orientable. (Its is_watertight also tests every pair of
  // triangles for intersection: too slow for a mesh this size; tests/core/test_mesh_topology.cc
  // runs it on a small one.)
  static std::string Open3dVerdict(const core::TriangleMesh& mesh, const std::string& name) {
    const std::string path = root_ + "/" + name + ".ply";
    core::WritePlyMesh(path, mesh);
    return testing_support::RunPython("import open3d as o3d; m = o3d.io.read_triangle_mesh(\"" + path +
                     "\"); print(len(m.triangles), m.is_edge_manifold(allow_boundary_edges=True),"
                     " m.is_edge_manifold(allow_boundary_edges=False), m.is_vertex_manifold(), m.is_orientable())");
  }

  static std::string root_;
  static GroundTruth* truth_;
  static core::TriangleMesh* mesh_;
  static std::vector<core::PointCloud> frames_;
};

std::string MergeMesh::root_;
GroundTruth* MergeMesh::truth_ = nullptr;
core::TriangleMesh* MergeMesh::mesh_ = nullptr;
std::vector<core::PointCloud> MergeMesh::frames_;

TEST_F(MergeMesh, CoversWhatTheFramesSawWithoutSeamsAtTheirBorders) {
  const MeshAccuracy a = MeasureMeshAccuracy(*mesh_, frames_, *truth_);
  EXPECT_GE(a.coverage, 0.995);  // no holes where a frame saw the surface (0.5 mm tolerance)
  ASSERT_GT(a.border_edges, 1000u);
  ASSERT_GT(a.interior_edges, 10 * a.border_edges);
  // Steps across the borders between frames' contributions against the same inside them.
  EXPECT_LT(a.border_geometry_step_mm, 1.2 * a.interior_geometry_step_mm);
  EXPECT_LT(a.border_color_step, 1.35 * a.interior_color_step);
}

TEST_F(MergeMesh, IsEdgeAndVertexManifoldAndOriented) {
  const core::MeshTopology t = core::CheckTopology(*mesh_);
  EXPECT_EQ(t.edges_over_two_faces, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.misoriented_edges, 0u);
  EXPECT_GT(t.boundary_edges, 0u);  // what no frame saw stays open without --watertight
  EXPECT_EQ(Open3dVerdict(*mesh_, "default"), std::to_string(mesh_->faces.size()) + " True False True True\n");
}

// (Decimation of a closed mesh: tests/core/test_mesh_topology.cc, on a smaller mesh.)
TEST_F(MergeMesh, WatertightItIsClosedAndOriented) {
  core::TriangleMesh mesh = *mesh_;
  core::MeshCleanupOptions options;
  options.watertight = true;
  const core::MeshCleanupReport report = core::CleanUpMesh(&mesh, options);
  EXPECT_EQ(report.holes_left, 0);
  const core::MeshTopology t = core::CheckTopology(mesh);
  EXPECT_TRUE(t.Closed());
  EXPECT_TRUE(t.Oriented());
  EXPECT_EQ(Open3dVerdict(mesh, "watertight"), std::to_string(mesh.faces.size()) + " True True True True\n");
}

}  // namespace
}  // namespace colorscan::app

#include "app/merge/mesh_accuracy.h"

#include <cmath>
#include <unordered_set>

#include "app/merge/merge_accuracy.h"
#include "core/evaluation/mesh_distance.h"
#include "core/registration/point_tree.h"

namespace colorscan::app {
namespace {

struct VertexTruth {
  std::uint64_t seen_by = 0;             // a bit per frame (the first 64)
  Eigen::Vector3f offset_mm, color_error;  // vertex minus its closest true point; mesh color minus true color
};

std::vector<VertexTruth> CompareVertices(const core::TriangleMesh& mesh, const std::vector<core::PointTree>& frames,
                                         const GroundTruth& truth, float seen_mm) {
  const core::TriangleMesh object = ObjectInModel(truth);  // MeshDistance keeps a reference
  const core::MeshDistance true_surface(object);
  std::vector<VertexTruth> out(mesh.vertices_mm.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < std::int64_t(mesh.vertices_mm.size()); ++v) {
    const Eigen::Vector3f& p = mesh.vertices_mm[std::size_t(v)];
    VertexTruth& t = out[std::size_t(v)];
    for (std::size_t f = 0; f < frames.size() && f < 64; ++f) {
      float d2 = 0;
      if (frames[f].Nearest(p, &d2) >= 0 && d2 < seen_mm * seen_mm) t.seen_by |= std::uint64_t(1) << f;
    }
    const core::ClosestPoint closest = true_surface.Closest(p);
    t.offset_mm = p - closest.point_mm;
    const auto& c = mesh.colors.empty() ? core::Rgb8{0, 0, 0} : mesh.colors[std::size_t(v)];
    t.color_error = Eigen::Vector3f(c[0], c[1], c[2]) - closest.color_srgb;
  }
  return out;
}

void MeasureSteps(const core::TriangleMesh& mesh, const std::vector<VertexTruth>& vertices, MeshAccuracy* a) {
  std::unordered_set<std::uint64_t> done;
  for (const auto& face : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const auto [i, j] = std::minmax(face[k], face[(k + 1) % 3]);
      if (!done.insert((std::uint64_t(std::uint32_t(i)) << 32) | std::uint32_t(j)).second) continue;
      const VertexTruth &vi = vertices[std::size_t(i)], &vj = vertices[std::size_t(j)];
      if (vi.seen_by == 0 || vj.seen_by == 0) continue;  // no frame saw it: no border between frames there
      const double color = (vi.color_error - vj.color_error).cwiseAbs().mean();
      const double geometry = (vi.offset_mm - vj.offset_mm).norm();
      if (vi.seen_by != vj.seen_by) {
        a->border_color_step += color, a->border_geometry_step_mm += geometry, ++a->border_edges;
      } else {
        a->interior_color_step += color, a->interior_geometry_step_mm += geometry, ++a->interior_edges;
      }
    }
  const double border = double(std::max<std::size_t>(a->border_edges, 1)), interior = double(std::max<std::size_t>(a->interior_edges, 1));
  a->border_color_step /= border, a->border_geometry_step_mm /= border;
  a->interior_color_step /= interior, a->interior_geometry_step_mm /= interior;
}

}  // namespace

MeshAccuracy MeasureMeshAccuracy(const core::TriangleMesh& mesh, const std::vector<core::PointCloud>& frames,
                                 const GroundTruth& truth, const MeshAccuracyOptions& o) {
  MeshAccuracy a;
  core::PointCloud spread;
  spread.positions_mm = SampleMeshSurface(mesh, o.mesh_sample_mm);
  CoverageOptions coverage;
  coverage.covered_mm = o.covered_mm;
  a.coverage = MeasureCoverage(spread, frames, truth, coverage);
  MeasureSteps(mesh, CompareVertices(mesh, FrameTreesAtTruePoses(frames, truth), truth, o.seen_mm), &a);
  return a;
}

}  // namespace colorscan::app

#include "bench/exact_truth.h"

#include <cmath>
#include <map>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "hardware/sim/ray_scene.h"

namespace colorscan::bench {
namespace {

// The frame's scene: the object posed for the frame (surface 0) and the support.
struct TrueScene {
  hw::sim::RayScene scene;
  int object = -1;
  TrueScene(const app::GroundTruth& truth, int frame_index) {
    core::TriangleMesh object_mesh = truth.object;
    const Eigen::Isometry3f pose = truth.world_from_object.at(frame_index).cast<float>();
    for (Eigen::Vector3f& v : object_mesh.vertices_mm) v = pose * v;
    object = scene.AddMesh(object_mesh);
    if (truth.support) scene.AddMesh(*truth.support);
    scene.Commit();
  }
};

// Point-to-plane normal equations of a small motion about `center`: rotation w, translation t
// change a point's distance by ((p - c) x n).w + n.t (the linearised ICP step).
struct PullEquations {
  Eigen::Matrix<double, 6, 6> jtj = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> jtr = Eigen::Matrix<double, 6, 1>::Zero();
  void Add(const Eigen::Vector3d& arm, const Eigen::Vector3d& normal, double distance) {
    Eigen::Matrix<double, 6, 1> j;
    j << arm.cross(normal), normal;
    jtj += j * j.transpose();
    jtr += j * distance;
  }
};

struct Sums {
  double n = 0, x = 0, xx = 0;
  void Add(double v) { n += 1, x += v, xx += v * v; }
  double Mean() const { return n ? x / n : 0; }
  double Spread() const { return n > 1 ? std::sqrt(std::max(0.0, xx / n - Mean() * Mean())) : 0; }
};

double SpreadOfStepMeans(const std::map<int, Sums>& steps, int* counted) {
  Sums means;
  for (const auto& [step, s] : steps)
    if (s.n >= 20) means.Add(s.Mean());
  *counted = int(means.n);
  return means.Spread();
}

}  // namespace

ExactFrameFigures MeasureAgainstExactSurface(const core::PointCloud& frame, const app::GroundTruth& truth,
                                             int frame_index) {
  const TrueScene scene(truth, frame_index);
  const Eigen::Vector3d camera = truth.calibration.camera_from_world.inverse().translation();
  const Eigen::Vector3d center = truth.world_from_object.at(frame_index).translation();
  const bool has_steps = frame.step.size() == frame.size();
  PullEquations pull;
  Sums all;
  std::map<int, Sums> by_step;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const Eigen::Vector3d p = frame.positions_mm[i].cast<double>();
    const hw::sim::SurfaceHit hit = scene.scene.Intersect(camera, p - camera);
    if (!hit.hit || hit.surface != scene.object) continue;
    const double distance = (p - hit.point_mm).dot(hit.normal);
    if (std::abs(distance) > 0.5) continue;  // an outlier or a point behind an edge
    all.Add(distance);
    pull.Add(p - center, hit.normal, distance);
    if (has_steps) by_step[frame.step[i]].Add(distance);
  }
  ExactFrameFigures f;
  f.points = std::size_t(all.n);
  f.mean_um = 1000 * all.Mean();
  f.spread_um = 1000 * all.Spread();
  f.step_spread_um = 1000 * SpreadOfStepMeans(by_step, &f.steps);
  if (all.n >= 6) {
    const Eigen::Matrix<double, 6, 1> x = -pull.jtj.ldlt().solve(pull.jtr);
    f.pull_deg = x.head<3>().norm() * 180 / M_PI;
    f.pull_mm = x.tail<3>().norm();
  }
  return f;
}

}  // namespace colorscan::bench

// colorscan-merge-pairs: how well pairwise ICP places each overlapping pair of a simulated
// project when started from the true relative pose (docs/merging.md, "Why the smooth bodies'
// rotations were weak"). For every pair that truly overlaps it prints the ICP result's error
// against the truth and the weakest direction of the pair's point-to-plane information.
// Evaluation only. Usage: colorscan-merge-pairs PROJECT GROUND_TRUTH_DIR [--plane] [--chroma MU] [--to-truth]
// (--plane: the tangent-plane distance on the finest level, else the quadric's; --chroma: the
// chromaticity term's weight, IcpOptions::chromaticity_weight, else the merge's default).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <exception>
#include <map>
#include <memory>

#include <Eigen/Eigenvalues>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "bench/exact_truth.h"
#include "core/io/ply.h"
#include "core/registration/cloud_geometry.h"
#include "core/registration/frame_registration.h"

namespace {

using namespace colorscan;

struct Levels {
  std::vector<std::unique_ptr<core::IcpTarget>> owned;
  std::vector<const core::IcpTarget*> ptrs;
};

Levels Prepare(const core::PointCloud& object, const core::IcpOptions& icp) {
  Levels l;
  for (const core::IcpLevel& level : icp.levels) {
    core::PointCloud c = core::VoxelDownsample(object, level.voxel_mm);
    core::EstimateNormals(&c);
    l.owned.push_back(std::make_unique<core::IcpTarget>(std::move(c)));
    l.ptrs.push_back(l.owned.back().get());
  }
  return l;
}

// The frame's signed distance from the true surface at the true pose (along the surface's
// outward normal, to its local quadric), averaged per 10-degree bin of the angle between that
// normal and the direction to the camera: a bias that grows with the slant is a depth error of
// the frame's own data, which no registration can remove.
void PrintSlantBias(const core::IcpTarget& frame, const core::IcpTarget& surface, const Eigen::Vector3d& camera_mm) {
  std::vector<double> sum(9, 0.0);
  std::vector<int> count(9, 0);
  for (const auto& p : frame.cloud.positions_mm) {
    float d2 = 0;
    const std::int32_t q = surface.tree.Nearest(p, &d2);
    if (q < 0 || d2 > 0.8f * 0.8f) continue;
    const Eigen::Vector3d qq = surface.cloud.positions_mm[q].cast<double>(), n = surface.cloud.normals[q].cast<double>();
    Eigen::Vector3d gradient;
    const double r = core::QuadricResidual(surface.quadrics[q], qq, n, p.cast<double>(), &gradient);
    const double cos_view = std::clamp(n.dot((camera_mm - qq).normalized()), -1.0, 1.0);
    const int bin = std::min(8, int(std::acos(std::abs(cos_view)) * 180 / M_PI / 10));
    sum[bin] += r, ++count[bin];
  }
  std::printf("  signed distance (um) by slant 0-10-...-90 deg:");
  for (int b = 0; b < 9; ++b) std::printf(" %+.1f(%d)", count[b] ? 1000 * sum[b] / count[b] : 0.0, count[b]);
  std::printf("\n");
}

// The same signed distances per laser step of the frame's own points: when the spread of the
// steps' means is about the points' own RMS, the error comes line by line (a laser plane off),
// not point by point.
void PrintStepSpread(const core::PointCloud& frame, const core::IcpTarget& surface) {
  if (frame.step.size() != frame.size()) return;
  std::map<int, std::pair<double, int>> by_step;
  double sum = 0, sum_sq = 0;
  int count = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    float d2 = 0;
    const std::int32_t q = surface.tree.Nearest(frame.positions_mm[i], &d2);
    if (q < 0 || d2 > 0.8f * 0.8f) continue;
    Eigen::Vector3d gradient;
    const double r = core::QuadricResidual(surface.quadrics[q], surface.cloud.positions_mm[q].cast<double>(),
                                           surface.cloud.normals[q].cast<double>(), frame.positions_mm[i].cast<double>(),
                                           &gradient);
    by_step[frame.step[i]].first += r, ++by_step[frame.step[i]].second;
    sum += r, sum_sq += r * r, ++count;
  }
  const double mean = count ? sum / count : 0.0;  // the common offset (PrintSlantBias) is left out
  double mean_sq = 0;
  int steps = 0;
  for (const auto& [step, s] : by_step)
    if (s.second >= 20) mean_sq += std::pow(s.first / s.second - mean, 2), ++steps;
  std::printf("  points' spread %.1f um; spread of the %d steps' mean offsets %.1f um\n",
              count ? 1000 * std::sqrt(std::max(0.0, sum_sq / count - mean * mean)) : 0.0,
              steps, steps ? 1000 * std::sqrt(mean_sq / steps) : 0.0);
}

// --to-truth: each frame's finest-level ICP against the true surface (its vertices, posed as in
// that frame), started from the true pose. Where the frame's own points pull it off the truth,
// its data differ systematically from the true surface (docs/merging.md, "What the frames
// themselves say"); no pair of frames can then agree on the truth either.
void FramesAgainstTruth(const std::vector<core::PointCloud>& objects, const app::GroundTruth& truth,
                        core::IcpOptions icp) {
  icp.levels = {icp.levels.back()};
  core::PointCloud surface;
  surface.positions_mm = truth.object.vertices_mm;
  surface.colors = truth.object.colors;
  for (std::size_t f = 0; f < objects.size(); ++f) {
    const core::PointCloud posed = core::Transformed(surface, truth.world_from_object.at(f));
    const Levels target = Prepare(posed, icp), source = Prepare(objects[f], icp);
    const core::IcpResult r = core::RefineIcpPrepared(source.ptrs, target.ptrs, Eigen::Isometry3d::Identity(), icp);
    const Eigen::Vector3d centre = truth.world_from_object.at(f).translation();
    std::printf("frame %2zu against the truth: fit %.2f rms %.4f mm, moved %.4f deg %.4f mm (at the centre)\n", f,
                r.fitness, r.rms_mm, core::RotationAngleDeg(r.target_from_source),
                core::TranslationAtMm(r.target_from_source, centre));
    PrintSlantBias(*source.ptrs.back(), *target.ptrs.back(), truth.calibration.camera_from_world.inverse().translation());
    PrintStepSpread(objects[f], *target.ptrs.back());
    const bench::ExactFrameFigures e = bench::MeasureAgainstExactSurface(objects[f], truth, int(f));
    std::printf("  against the exact surface: %zu points, mean %+.2f um, spread %.1f um; spread of the %d steps' means "
                "%.2f um; best fit from the truth moves %.4f deg %.4f mm\n",
                e.points, e.mean_um, e.spread_um, e.steps, e.step_spread_um, e.pull_deg, e.pull_mm);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: colorscan-merge-pairs PROJECT GROUND_TRUTH_DIR [--plane] [--chroma MU] [--to-truth]\n");
    return 2;
  }
  try {
    const std::string project = argv[1];
    const app::GroundTruth truth = app::ReadGroundTruth(argv[2]);
    const app::ProjectManifest manifest = app::ReadManifest(project);
    std::vector<core::PointCloud> frames;
    for (const auto& r : manifest.frames) frames.push_back(core::ReadPly(project + "/" + r.file));
    core::FrameRegistrationOptions options;
    options.icp.point_to_quadric = true;
    bool to_truth = false;
    for (int a = 3; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--plane") options.icp.point_to_quadric = false;  // the merge's default distance
      else if (arg == "--to-truth") to_truth = true;
      else if (arg == "--chroma" && a + 1 < argc) options.icp.chromaticity_weight = std::stod(argv[++a]);
      else return std::fprintf(stderr, "colorscan-merge-pairs: unknown argument '%s'\n", arg.c_str()), 2;
    }
    const std::vector<core::PointCloud> objects = core::ObjectPoints(frames, options);
    if (to_truth) return FramesAgainstTruth(objects, truth, options.icp), 0;
    std::vector<Levels> levels;
    for (const auto& o : objects) levels.push_back(Prepare(o, options.icp));
    const Eigen::Vector3d centre = truth.world_from_object.at(0).translation();
    const int n = int(frames.size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const Eigen::Isometry3d z = truth.model_from_frame[i].inverse() * truth.model_from_frame[j];
        core::IcpResult r = core::RefineIcpPrepared(levels[j].ptrs, levels[i].ptrs, z, options.icp);
        if (r.fitness < options.min_overlap) continue;
        const Eigen::Isometry3d error = r.target_from_source * z.inverse();
        const Eigen::Vector3d c_i = truth.model_from_frame[i].inverse() * centre;
        // The information's rotation block about the object's centre (Schur complement of
        // the translation): its smallest eigenvalue is the weakest rotation.
        Eigen::Matrix<double, 6, 6> shift = Eigen::Matrix<double, 6, 6>::Identity();
        Eigen::Matrix3d skew;
        skew << 0, -c_i.z(), c_i.y(), c_i.z(), 0, -c_i.x(), -c_i.y(), c_i.x(), 0;
        shift.block<3, 3>(3, 0) = skew;
        const Eigen::Matrix<double, 6, 6> info = shift.transpose() * r.information * shift;
        const Eigen::Matrix3d rot = info.topLeftCorner<3, 3>() -
                                    info.topRightCorner<3, 3>() * info.bottomRightCorner<3, 3>().inverse() *
                                        info.bottomLeftCorner<3, 3>();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(rot / double(std::max<std::size_t>(r.pairs, 1)));
        const Eigen::Matrix3d object_from_frame_i =
            (truth.world_from_object.at(0).inverse() * truth.model_from_frame[i]).linear();
        const Eigen::Vector3d weak = object_from_frame_i * eig.eigenvectors().col(0);
        const Eigen::Vector3d err_axis = object_from_frame_i * Eigen::AngleAxisd(error.linear()).axis();
        std::printf("weak %+.2f %+.2f %+.2f  err-axis %+.2f %+.2f %+.2f  ", weak.x(), weak.y(), weak.z(), err_axis.x(), err_axis.y(), err_axis.z());
        std::printf("pair %2d %2d fit %.2f rms %.4f err %.4f deg %.4f mm  rot-info/pair %.1f %.1f %.1f mm2\n", i, j, r.fitness,
                    r.rms_mm, core::RotationAngleDeg(error), core::TranslationAtMm(error, c_i), eig.eigenvalues()(0),
                    eig.eigenvalues()(1), eig.eigenvalues()(2));
      }
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "colorscan-merge-pairs: %s\n", ex.what());
    return 1;
  }
}

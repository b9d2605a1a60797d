#include "app/merge/manual_alignment.h"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "core/common/errors.h"
#include "core/io/ply.h"
#include "core/registration/cloud_geometry.h"
#include "core/registration/kabsch.h"

namespace colorscan::app {
namespace {

// The second standard deviation of the points (mm): zero when they lie on a line.
double SpreadAcrossLine(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  covariance /= double(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);  // ascending
  return std::sqrt(std::max(0.0, solver.eigenvalues()(1)));
}

core::PointCloud WithNormals(const core::PointCloud& points, const std::optional<Eigen::Vector3d>& camera_mm) {
  core::PointCloud cloud = points;
  core::NormalOptions normals;
  if (camera_mm) normals.viewpoint_mm = camera_mm->cast<float>();
  core::EstimateNormals(&cloud, normals);
  return cloud;
}

void Append(const core::PointCloud& part, core::PointCloud* all) {
  all->positions_mm.insert(all->positions_mm.end(), part.positions_mm.begin(), part.positions_mm.end());
  all->normals.insert(all->normals.end(), part.normals.begin(), part.normals.end());
  all->colors.insert(all->colors.end(), part.colors.begin(), part.colors.end());
}

std::string Message(const std::vector<std::string>& names) {
  std::string joined;
  for (const auto& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined.empty() ? "" : "not registered (no reliable overlap with the others): " + joined;
}

std::string Mm(double value_mm) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << value_mm << " mm";
  return out.str();
}

// The largest residual of the pairs once the frame is moved by their Kabsch solve.
double WorstResidualMm(const std::vector<Eigen::Vector3d>& frame, const std::vector<Eigen::Vector3d>& model) {
  const Eigen::Isometry3d pose = core::Kabsch(frame, model);
  double worst_mm = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) worst_mm = std::max(worst_mm, (pose * frame[i] - model[i]).norm());
  return worst_mm;
}

// The pairs do not fit one rigid motion. A least-squares solve spreads one wrong pick over all
// pairs, so the wrong one is found by leaving each out in turn: when the others then fit, it
// is named with how far it misses their solve.
std::string MisfitMessage(const std::vector<Eigen::Vector3d>& frame, const std::vector<Eigen::Vector3d>& model,
                          const ManualAlignmentOptions& options) {
  const std::string prefix = "manual alignment: the pairs do not fit one rigid motion (a pair misses by more than " +
                             Mm(options.max_pair_residual_mm) + "): ";
  if (int(frame.size()) > options.min_pairs) {
    for (std::size_t out = 0; out < frame.size(); ++out) {
      std::vector<Eigen::Vector3d> f = frame, m = model;
      f.erase(f.begin() + std::ptrdiff_t(out)), m.erase(m.begin() + std::ptrdiff_t(out));
      if (SpreadAcrossLine(f) < options.min_spread_mm || WorstResidualMm(f, m) > options.max_pair_residual_mm) continue;
      const double miss_mm = (core::Kabsch(f, m) * frame[out] - model[out]).norm();
      return prefix + "pair " + std::to_string(out + 1) + " misses the others' fit by " + Mm(miss_mm) +
             "; pick it again (the same surface point on both sides)";
    }
  }
  return prefix + "pick the pairs again (the same surface point on both sides), or add pairs";
}

}  // namespace

std::string ManualAlignmentOptions::Validate() const {
  if (min_pairs < 3) return "min_pairs must be at least 3 (three points fix a rigid motion)";
  if (!(min_spread_mm > 0)) return "min_spread_mm must be positive";
  if (!(max_pair_residual_mm > 0)) return "max_pair_residual_mm must be positive";
  if (!(min_fitness > 0 && min_fitness <= 1)) return "min_fitness must be in (0, 1]";
  if (icp.levels.empty()) return "icp.levels must not be empty";
  return {};
}

PickedPose SolvePickedPairs(const std::vector<PickedPair>& pairs, const ManualAlignmentOptions& options) {
  if (const std::string bad = options.Validate(); !bad.empty()) throw core::InputError("manual alignment: " + bad);
  if (int(pairs.size()) < options.min_pairs)
    throw core::InputError("manual alignment: " + std::to_string(pairs.size()) + " pair(s) picked; pick at least " +
                           std::to_string(options.min_pairs) + " matching pairs (a point on the frame, then the same point on the model)");
  std::vector<Eigen::Vector3d> frame, model;
  for (const PickedPair& pair : pairs) frame.push_back(pair.frame_mm), model.push_back(pair.model_mm);
  const double spread_mm = std::min(SpreadAcrossLine(frame), SpreadAcrossLine(model));
  bool ok = false;
  PickedPose pose;
  if (spread_mm >= options.min_spread_mm) pose.model_from_frame = core::Kabsch(frame, model, nullptr, &ok);
  if (!ok) {
    std::ostringstream why;
    why.precision(2);
    why << std::fixed << "manual alignment: the picks lie on a line (they spread " << spread_mm
        << " mm across it, at least " << options.min_spread_mm << " mm needed): pick points around the part, not along an edge";
    throw core::InputError(why.str());
  }
  double sum_sq = 0, worst_mm = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    pose.residual_mm.push_back((pose.model_from_frame * frame[i] - model[i]).norm());
    sum_sq += pose.residual_mm.back() * pose.residual_mm.back();
    worst_mm = std::max(worst_mm, pose.residual_mm.back());
  }
  pose.rms_mm = std::sqrt(sum_sq / double(pairs.size()));
  if (worst_mm > options.max_pair_residual_mm) throw core::InputError(MisfitMessage(frame, model, options));
  return pose;
}

core::PointCloud PlacedFrames(const MergeResult& result) {
  const core::FrameRegistrationResult& r = result.registration;
  core::PointCloud placed;
  bool colors = true;
  for (std::size_t f = 0; f < r.objects.size(); ++f) {
    if (!r.registered[f] || r.objects[f].empty()) continue;
    colors = colors && r.objects[f].has_colors();
    Append(core::Transformed(WithNormals(r.objects[f], result.camera_centre_mm), r.model_from_frame[f]), &placed);
  }
  if (!colors) placed.colors.clear();  // PointCloud's attributes are all or none
  return placed;
}

ManualPlacement PlaceFrameByHand(const MergeResult& result, int frame, const std::vector<PickedPair>& pairs,
                                 const ManualAlignmentOptions& options) {
  const core::FrameRegistrationResult& r = result.registration;
  if (frame < 0 || std::size_t(frame) >= r.objects.size())
    throw core::InputError("manual alignment: frame " + std::to_string(frame) + " is not in the merge (it has " +
                           std::to_string(r.objects.size()) + " frames)");
  if (r.registered[std::size_t(frame)])
    throw core::InputError("manual alignment: " + result.frame_files[std::size_t(frame)] + " is already placed");
  ManualPlacement placement;
  placement.picked = SolvePickedPairs(pairs, options);
  const core::PointCloud model = PlacedFrames(result);
  if (model.empty()) throw core::InputError("manual alignment: no frame is placed yet to align to");
  const core::PointCloud source = WithNormals(r.objects[std::size_t(frame)], result.camera_centre_mm);
  placement.icp = core::RefineIcp(source, model, placement.picked.model_from_frame, options.icp);
  if (placement.icp.fitness < options.min_fitness)
    throw core::RuntimeError("manual alignment: refined from the picks, " + result.frame_files[std::size_t(frame)] +
                             " overlaps the model by " + std::to_string(int(100 * placement.icp.fitness)) + " % (at least " +
                             std::to_string(int(100 * options.min_fitness)) +
                             " % needed): the picks were probably not matching points; nothing was changed");
  placement.model_from_frame = placement.icp.target_from_source;
  return placement;
}

void JoinModel(MergeResult* result, int frame, const ManualPlacement& placement, const core::CloudFusionOptions& fusion) {
  core::FrameRegistrationResult& r = result->registration;
  if (frame < 0 || std::size_t(frame) >= r.registered.size())
    throw core::InputError("manual alignment: frame " + std::to_string(frame) + " is not in the merge");
  if (const std::string bad = fusion.Validate(); !bad.empty()) throw core::InputError("manual alignment: fusion options: " + bad);
  r.registered[std::size_t(frame)] = true;
  r.model_from_frame[std::size_t(frame)] = placement.model_from_frame;
  r.rms_mm[std::size_t(frame)] = placement.icp.rms_mm;
  std::vector<std::string> unplaced;
  for (std::size_t f = 0; f < r.registered.size(); ++f)
    if (!r.registered[f]) unplaced.push_back(result->frame_files[f]);
  r.message = Message(unplaced);
  WriteRegistrationJson(result->registration_path, *result);
  const core::CloudFusionResult fused = FuseRegistered(*result, fusion);
  core::WritePly(result->model_path, fused.cloud);
  result->model_points = fused.cloud.size();
}

}  // namespace colorscan::app

// colorscan-merge-pairs: how well pairwise ICP places each overlapping pair of a simulated
// project when started from the true relative pose (docs/merging.md, "Why the smooth bodies'
// rotations were weak"). For every pair that truly overlaps it prints the ICP result's error
// against the truth and the weakest direction of the pair's point-to-plane information.
// Evaluation only. Usage: colorscan-merge-pairs PROJECT GROUND_TRUTH_DIR [--plane] [--chroma MU]
// (--plane: the tangent-plane distance on the finest level, else the quadric's; --chroma: the
// chromaticity term's weight, IcpOptions::chromaticity_weight, else the merge's default).
#include <cstdio>
#include <string>
#include <exception>
#include <memory>

#include <Eigen/Eigenvalues>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: colorscan-merge-pairs PROJECT GROUND_TRUTH_DIR [--plane] [--chroma MU]\n");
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
    for (int a = 3; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--plane") options.icp.point_to_quadric = false;  // the merge's default distance
      else if (arg == "--chroma" && a + 1 < argc) options.icp.chromaticity_weight = std::stod(argv[++a]);
      else return std::fprintf(stderr, "colorscan-merge-pairs: unknown argument '%s'\n", arg.c_str()), 2;
    }
    const std::vector<core::PointCloud> objects = core::ObjectPoints(frames, options);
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

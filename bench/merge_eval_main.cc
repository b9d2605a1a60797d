// colorscan-merge-eval: a merged project measured against its simulator ground truth (the
// figures of issue 5 and docs CLI.md, "Demo report"): pose errors at the object's centre,
// surface RMS / p95 and color RMSE of the model, coverage. Evaluation only; run after
// `colorscan-cli merge PROJECT`. Usage: colorscan-merge-eval PROJECT GROUND_TRUTH_DIR
#include <cstdio>
#include <exception>

#include <nlohmann/json.hpp>

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/project/project.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"

int main(int argc, char** argv) {
  using namespace colorscan;
  if (argc != 3) {
    std::fprintf(stderr, "usage: colorscan-merge-eval PROJECT GROUND_TRUTH_DIR\n");
    return 2;
  }
  try {
    const std::string project = argv[1];
    const app::GroundTruth truth = app::ReadGroundTruth(argv[2]);
    const nlohmann::json reg = nlohmann::json::parse(core::ReadWholeFile(project + "/registration.json"));
    std::vector<Eigen::Isometry3d> poses;
    std::vector<bool> registered;
    std::vector<core::PointCloud> frames;
    for (const auto& f : reg["frames"]) {
      Eigen::Matrix4d m;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = f["model_from_frame"][r][c].get<double>();
      poses.emplace_back(m);
      registered.push_back(f["registered"].get<bool>());
      frames.push_back(core::ReadPly(project + "/" + f["file"].get<std::string>()));
    }
    const app::PoseErrors e = app::MeasurePoseErrors(poses, registered, truth);
    const core::PointCloud model = core::ReadPly(project + "/model.ply");
    const core::SurfaceAccuracy a = core::MeasureSurfaceAccuracy(model, app::ObjectInModel(truth));
    int count = 0;
    for (const bool r : registered) count += r;
    std::printf("frames registered %d of %zu\n", count, registered.size());
    std::printf("pose_rot_err_deg_max %.4f\npose_trans_err_mm_max %.4f\n", e.max_rotation_deg, e.max_translation_mm);
    std::printf("model points %zu\nsurface_rms_mm %.4f\nsurface_p95_mm %.4f\ncolor_rmse %.2f\n", model.size(),
                a.surface_rms_mm, a.surface_p95_mm, a.color_rmse);
    std::printf("coverage %.4f\n", app::MeasureCoverage(model, frames, truth));
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "colorscan-merge-eval: %s\n", ex.what());
    return 1;
  }
}

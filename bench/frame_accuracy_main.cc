// colorscan-frame-accuracy: each frame of a simulated project against the true surface of that
// frame (the posed object and the support), the figures of docs/accuracy.md's frame rows
// (app::MeasureFrame: surface RMS and 95th percentile over every kept point, color RMSE).
// Evaluation only. Usage: colorscan-frame-accuracy PROJECT GROUND_TRUTH_DIR
#include <cstdio>
#include <exception>
#include <string>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "core/io/ply.h"

int main(int argc, char** argv) {
  using namespace colorscan;
  if (argc != 3) {
    std::fprintf(stderr, "usage: colorscan-frame-accuracy PROJECT GROUND_TRUTH_DIR\n");
    return 2;
  }
  try {
    const std::string project = argv[1];
    const app::GroundTruth truth = app::ReadGroundTruth(argv[2]);
    const app::ProjectManifest manifest = app::ReadManifest(project);
    for (std::size_t f = 0; f < manifest.frames.size(); ++f) {
      const core::SurfaceAccuracy a =
          app::MeasureFrame(core::ReadPly(project + "/" + manifest.frames[f].file), truth, int(f));
      std::printf("frame %2zu: %zu points, surface RMS %.4f mm, 95th percentile %.4f mm, color RMSE %.2f\n", f, a.points,
                  a.surface_rms_mm, a.surface_p95_mm, a.color_rmse);
    }
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "colorscan-frame-accuracy: %s\n", ex.what());
    return 1;
  }
}

#include "app/demo/demo.h"

#include <chrono>

#include <nlohmann/json.hpp>

#include "app/calibration/sim_calibration.h"
#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"
#include "core/render/point_render.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

nlohmann::json AccuracyJson(const core::SurfaceAccuracy& a) {
  return {{"points", a.points}, {"surface_rms_mm", a.surface_rms_mm}, {"surface_p95_mm", a.surface_p95_mm},
          {"color_rmse", a.color_rmse}};
}

// The service engineer's step before the scan: both calibration wizards on the simulated rig
// (9 target placements for the camera, the laser swept over the target; every other step when
// quick). The figures go into the report.
core::Calibration CalibrateBeforeScan(hw::Rig& rig, bool quick, core::Progress& progress, nlohmann::json* report) {
  SimCalibrationOptions options;
  options.target = core::TwoPlaneTargetByName("drone");
  options.laser_step_stride = quick ? 2 : 1;
  core::Calibration calibration;
  const core::CameraCalibrationResult camera = CalibrateCameraOnSim(rig, options, &calibration);
  core::LaserPlaneCalibrationResult laser;
  if (!CalibrateLaserOnSim(rig, options, progress, &calibration, &laser)) return calibration;  // cancelled: the scan stops at once
  (*report)["calibration_figures"] = {{"camera_rms_px", camera.rms_px}, {"camera_views", camera.views.size()},
                                      {"laser_model", laser.chosen}, {"laser_rms_mm", calibration.laser.rms_mm},
                                      {"laser_steps_crossing_both_planes", laser.per_step.size()}};
  return calibration;
}

}  // namespace

DemoResult RunDemo(const DemoOptions& options, core::Progress& progress) {
  PrepareOutputDirectory(options.out_dir, options.force);
  const auto start = Clock::now();
  nlohmann::json timings;

  hw::Rig rig = hw::OpenRig("sim");
  nlohmann::json calibration_report;
  const auto calibrate_start = Clock::now();
  const core::Calibration calibration = CalibrateBeforeScan(rig, options.quick, progress, &calibration_report);
  timings["calibrate"] = SecondsSince(calibrate_start);
  ScanOptions scan;
  scan.frames = options.quick ? 4 : 16;
  scan.project_dir = options.out_dir + "/project";
  scan.frame.step_stride = options.quick ? 2 : 1;
  const auto scan_start = Clock::now();
  const ScanResult scanned = ScanProject(rig, calibration, "sim", "measured (calibrate camera + laser)", scan, progress);
  timings["scan"] = SecondsSince(scan_start);

  DemoResult result;
  result.cancelled = scanned.cancelled;
  result.frames = static_cast<int>(scanned.manifest.frames.size());
  nlohmann::json report = {{"format", "colorscan-demo-report"}, {"version", 1}, {"rig", "sim"},
                           {"calibration", "measured on the simulated rig before the scan"},
                           {"frames_scanned", result.frames}, {"cancelled", scanned.cancelled}};
  report.update(calibration_report);
  if (result.frames == 0) {
    core::WriteFileAtomically(options.out_dir + "/report.json", report.dump(2) + "\n");
    return result;
  }

  // Without multi-frame merging yet, the model is frame 0 (in the model frame = frame 0's).
  const auto evaluate_start = Clock::now();
  const GroundTruth truth = ReadGroundTruth(scan.project_dir + "/ground_truth");
  nlohmann::json per_frame = nlohmann::json::array();
  core::PointCloud model;
  core::SurfaceAccuracy model_accuracy;
  for (const FrameRecord& frame : scanned.manifest.frames) {
    const core::PointCloud cloud = core::ReadPly(scan.project_dir + "/" + frame.file);
    const core::SurfaceAccuracy accuracy = MeasureFrame(cloud, truth, frame.index);
    nlohmann::json entry = AccuracyJson(accuracy);
    entry["frame"] = frame.index;
    per_frame.push_back(entry);
    if (frame.index == 0) {
      model = cloud;
      model_accuracy = accuracy;
    }
  }
  timings["evaluate"] = SecondsSince(evaluate_start);
  core::WritePly(options.out_dir + "/model.ply", model);
  core::RenderPointsToPng(model, options.out_dir + "/model.png");

  result.model_points = model.size();
  result.surface_rms_mm = model_accuracy.surface_rms_mm;
  result.color_rmse = model_accuracy.color_rmse;
  report["model"] = {{"file", "model.ply"}, {"points", model.size()},
                     {"source", "frame 0 only: multi-frame merging is not built yet"}};
  report["accuracy"] = AccuracyJson(model_accuracy);
  report["accuracy_per_frame"] = per_frame;
  timings["total"] = SecondsSince(start);
  report["timings_s"] = timings;
  core::WriteFileAtomically(options.out_dir + "/report.json", report.dump(2) + "\n");
  return result;
}

}  // namespace colorscan::app

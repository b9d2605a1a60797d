#include "app/demo/demo.h"

#include <chrono>

#include <nlohmann/json.hpp>

#include "app/calibration/color_calibration.h"
#include "app/calibration/sim_calibration.h"
#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/merge/merge_job.h"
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
// (9 target placements for the camera, the laser swept over the target at 3 placements; every
// other step when quick). The figures go into the report.
core::Calibration CalibrateBeforeScan(hw::Rig& rig, bool quick, core::Progress& progress, nlohmann::json* report) {
  SimCalibrationOptions options;
  options.target = core::TwoPlaneTargetByName("drone");
  options.laser_step_stride = quick ? 2 : 1;
  core::Calibration calibration;
  const core::CameraCalibrationResult camera = CalibrateCameraOnSim(rig, options, &calibration);
  core::LaserPlaneCalibrationResult laser;
  if (!CalibrateLaserOnSim(rig, options, progress, &calibration, &laser)) return calibration;  // cancelled: the scan stops at once
  // The color chart last: its white balance and matrix replace the plate's white balance.
  const ColorCalibrationResult color =
      CalibrateColorOnSim(rig, core::ColorChartByName("colorchecker24"), {}, &calibration);
  (*report)["color_calibration"] = {{"chart_rms", color.fit.rms},
                                    {"chart_rms_white_balance_only", color.fit.rms_white_balance_only}};
  (*report)["calibration_figures"] = {{"camera_rms_px", camera.rms_px}, {"camera_views", camera.views.size()},
                                      {"laser_model", laser.chosen}, {"laser_rms_mm", calibration.laser.rms_mm},
                                      {"laser_placements", options.laser_placements},
                                      {"laser_steps_with_own_plane", laser.per_step.size()}};
  return calibration;
}

// The merge step: registers and fuses the scanned frames (app/merge), then measures the model
// against the ground truth (docs CLI.md, "Demo report"). The ground truth is read only here,
// after the merge, for the report.
struct MergeStepOutcome {
  core::PointCloud model;
  nlohmann::json accuracy, merge;
};

MergeStepOutcome MergeStep(const std::string& project_dir, const std::string& out_dir, const GroundTruth& truth,
                           const std::vector<core::PointCloud>& frames, nlohmann::json* timings, core::Progress& progress) {
  MergeOptions options;
  options.project_dir = project_dir;
  options.model_path = out_dir + "/model.ply";
  options.mesh_path = out_dir + "/model_mesh.ply";
  options.allow_unregistered = true;  // the report says which frames did not register
  const auto start = Clock::now();
  const MergeResult merged = RunMerge(options, progress);
  (*timings)["merge"] = SecondsSince(start);
  (*timings)["merge_register"] = merged.seconds_register;
  (*timings)["merge_fuse"] = merged.seconds_fuse;
  (*timings)["merge_mesh"] = merged.seconds_mesh;
  MergeStepOutcome out;
  if (merged.cancelled) return out;
  const auto evaluate_start = Clock::now();
  out.model = core::ReadPly(options.model_path);
  const PoseErrors poses = MeasurePoseErrors(merged.registration.model_from_frame, merged.registration.registered, truth);
  const core::SurfaceAccuracy surface = core::MeasureSurfaceAccuracy(out.model, ObjectInModel(truth));
  out.accuracy = AccuracyJson(surface);
  out.accuracy["pose_rot_err_deg_max"] = poses.max_rotation_deg;
  out.accuracy["pose_trans_err_mm_max"] = poses.max_translation_mm;
  out.accuracy["coverage"] = MeasureCoverage(out.model, frames, truth);
  int registered = 0;
  for (const bool r : merged.registration.registered) registered += r;
  out.merge = {{"frames_registered", registered}, {"frames", merged.frame_files.size()},
               {"edges_kept", merged.registration.graph.edges_kept},
               {"edges_dropped", merged.registration.graph.edges_dropped},
               {"input_points", merged.input_points}, {"registration", "project/registration.json"},
               {"mesh", {{"file", "model_mesh.ply"}, {"faces", merged.mesh_faces},
                         {"holes_filled", merged.mesh_report.holes_filled}, {"holes_left", merged.mesh_report.holes_left}}}};
  if (!merged.registration.message.empty()) out.merge["message"] = merged.registration.message;
  (*timings)["evaluate_merge"] = SecondsSince(evaluate_start);
  return out;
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

  const auto evaluate_start = Clock::now();
  const GroundTruth truth = ReadGroundTruth(scan.project_dir + "/ground_truth");
  nlohmann::json per_frame = nlohmann::json::array();
  std::vector<core::PointCloud> frames;
  for (const FrameRecord& frame : scanned.manifest.frames) {
    frames.push_back(core::ReadPly(scan.project_dir + "/" + frame.file));
    nlohmann::json entry = AccuracyJson(MeasureFrame(frames.back(), truth, frame.index));
    entry["frame"] = frame.index;
    per_frame.push_back(entry);
  }
  timings["evaluate"] = SecondsSince(evaluate_start);
  const MergeStepOutcome merged = MergeStep(scan.project_dir, options.out_dir, truth, frames, &timings, progress);
  if (progress.IsCancelRequested()) {
    result.cancelled = true;
    report["cancelled"] = true;
    core::WriteFileAtomically(options.out_dir + "/report.json", report.dump(2) + "\n");
    return result;
  }
  const core::PointCloud& model = merged.model;
  core::RenderPointsToPng(model, options.out_dir + "/model.png");

  result.model_points = model.size();
  result.surface_rms_mm = merged.accuracy.value("surface_rms_mm", 0.0);
  result.color_rmse = merged.accuracy.value("color_rmse", 0.0);
  report["model"] = {{"file", "model.ply"}, {"points", model.size()}, {"source", "all frames merged"}};
  report["merge"] = merged.merge;
  report["accuracy"] = merged.accuracy;
  report["accuracy_per_frame"] = per_frame;
  timings["total"] = SecondsSince(start);
  report["timings_s"] = timings;
  core::WriteFileAtomically(options.out_dir + "/report.json", report.dump(2) + "\n");
  return result;
}

}  // namespace colorscan::app

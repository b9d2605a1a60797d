#include "app/project/reprocess.h"

#include <filesystem>

#include "app/project/raw_frame_file.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/ply.h"

namespace colorscan::app {
namespace {

void CheckRawFilesExist(const std::string& dir, const ProjectManifest& m) {
  if (m.frames.empty()) throw core::InputError(dir + ": the project has no frames to reprocess");
  for (const FrameRecord& f : m.frames)
    if (f.raw_file.empty() || !std::filesystem::exists(dir + "/" + f.raw_file))
      throw core::InputError(dir + ": frame " + std::to_string(f.index) +
                             " has no raw pictures (scan with --keep-raw to reprocess later)");
}

core::PointCloud ReprocessFrame(const std::string& dir, const FrameRecord& record, const core::Calibration& calibration,
                                const core::FramePipelineOptions& options) {
  core::FramePipeline pipeline(calibration, record.first_step, record.step_count, options);
  const std::string raw = dir + "/" + record.raw_file;
  auto check_size = [&](const core::Image8& picture) {
    if (picture.width != calibration.camera.width_px || picture.height != calibration.camera.height_px)
      throw core::InputError("--calibration: it is for a " + std::to_string(calibration.camera.width_px) + "x" +
                             std::to_string(calibration.camera.height_px) + " camera, the pictures in " + raw + " are " +
                             std::to_string(picture.width) + "x" + std::to_string(picture.height));
  };
  RawFrameCallbacks callbacks;
  callbacks.color = [&](const core::Image8& picture, core::PixelFormat format) {
    check_size(picture);
    pipeline.SetColorPicture(picture, format);
  };
  callbacks.laser = [&](int step, const core::Image8& picture, core::PixelFormat format) {
    check_size(picture);
    pipeline.AddLaserPicture(step, picture, format);
  };
  ReadRawFrame(raw, callbacks);
  return pipeline.frame().ToPointCloud();
}

}  // namespace

ReprocessResult ReprocessProject(const std::string& project_dir, const core::Calibration& calibration,
                                 const std::string& calibration_source, const core::FramePipelineOptions& options,
                                 core::Progress& progress) {
  ReprocessResult result;
  result.manifest = ReadManifest(project_dir);
  CheckRawFilesExist(project_dir, result.manifest);
  for (const FrameRecord& f : result.manifest.frames) result.points_before += f.points;
  bool calibration_written = false;
  for (std::size_t i = 0; i < result.manifest.frames.size(); ++i) {
    if (progress.IsCancelRequested()) {
      result.cancelled = true;
      break;
    }
    FrameRecord& record = result.manifest.frames[i];
    const core::PointCloud cloud = ReprocessFrame(project_dir, record, calibration, options);
    if (!calibration_written) {  // only once the first frame has shown the calibration fits
      core::WriteCalibration(project_dir + "/calibration.json", calibration);
      result.manifest.calibration_source = calibration_source;
      calibration_written = true;
    }
    core::WritePly(project_dir + "/" + record.file, cloud);
    record.points = cloud.size();
    progress.Report("reprocess", i + 1, result.manifest.frames.size());
  }
  for (const FrameRecord& f : result.manifest.frames) result.points_after += f.points;
  WriteManifest(project_dir, result.manifest);
  return result;
}

}  // namespace colorscan::app

#include "core/pipeline/frame_pipeline.h"

#include <Eigen/Geometry>

#include "core/common/errors.h"
#include "core/image/bayer.h"

namespace colorscan::core {

FramePipeline::FramePipeline(const Calibration& calibration, int first_step, int step_count,
                             FramePipelineOptions options)
    : calibration_(calibration),
      options_(options),
      frame_(first_step, step_count,
             options.line.orientation == LineOrientation::kVertical ? calibration.camera.height_px
                                                                     : calibration.camera.width_px),
      triangulator_(calibration, {4, options.line.orientation}) {
  if (const std::string problem = options_.line.Validate(); !problem.empty())
    throw InputError("laser line options: " + problem);
  frame_.set_geometry_options(options_.geometry);
  frame_.set_viewpoint_mm(calibration.camera_from_world.inverse().translation().cast<float>());
}

void FramePipeline::SetColorPicture(const Image8& picture, PixelFormat format) {
  Image8 rgb = ToRgb(picture, format);
  // The same picture's corrected red takes the paint out of the laser lines' profiles
  // (laser_line.h, rule 10); the laser pictures see it shifted by the closed filter's glass. A
  // picture of another size than the laser pictures' (CheckPicture) gives none.
  const bool same_size = picture.width == calibration_.camera.width_px && picture.height == calibration_.camera.height_px;
  albedo_ = options_.paint_correction && same_size ? LaserAlbedo(rgb, format, calibration_.color, calibration_.filter_shift_px.x(),
                                    calibration_.filter_shift_px.y())
                      : LaserAlbedo();
  color_ = std::make_unique<ColorPicture>(std::move(rgb), calibration_.color);
}

void FramePipeline::CheckPicture(const Image8& picture) const {
  if (picture.height != calibration_.camera.height_px || picture.width != calibration_.camera.width_px)
    throw InputError("laser picture of " + std::to_string(picture.width) + "x" + std::to_string(picture.height) +
                     " px does not match the calibrated camera's " + std::to_string(calibration_.camera.width_px) +
                     "x" + std::to_string(calibration_.camera.height_px));
}

std::size_t FramePipeline::AddLaserPicture(int step, const Image8& picture, PixelFormat format) {
  if (!frame_.Contains(step, 0)) return 0;
  CheckPicture(picture);
  return AddSamples(step, ExtractLaserLine(picture, albedo_, format, options_.line));
}

std::size_t FramePipeline::AddLaserPictures(int step, const std::vector<Image8>& pictures,
                                            const std::vector<double>& exposures_us, PixelFormat format) {
  if (pictures.size() != exposures_us.size())
    throw InputError("laser pictures of step " + std::to_string(step) + ": " + std::to_string(pictures.size()) +
                     " pictures but " + std::to_string(exposures_us.size()) + " exposures");
  if (!frame_.Contains(step, 0)) return 0;
  std::vector<std::vector<LineSample>> lines;
  for (const Image8& picture : pictures) {
    CheckPicture(picture);
    lines.push_back(ExtractLaserLine(picture, albedo_, format, options_.line));
  }
  return AddSamples(step, MergeExposures(lines, exposures_us));
}

std::size_t FramePipeline::AddLaserPicture(int step, const Image8& picture, const Image8& laser_off,
                                           PixelFormat format) {
  return AddLaserPicture(step, SubtractAmbient(picture, laser_off), format);
}

std::size_t FramePipeline::AddSamples(int step, const std::vector<LineSample>& samples) {
  const std::vector<TriangulatedSample> points = triangulator_.Triangulate(step, samples);
  for (const TriangulatedSample& p : points) {
    const LineSample& s = samples[p.sample_index];
    FramePoint& cell = frame_.at(step, s.row);
    cell.x_in_world_mm = p.x_in_world_mm;
    cell.quality = s.quality;
    cell.u_px = s.u_px;
    double u = 0, v = 0;
    SamplePixel(s, options_.line.orientation, &u, &v);
    // The color picture is taken with the filter open: the laser picture's pixel minus the shift.
    u -= calibration_.filter_shift_px.x();
    v -= calibration_.filter_shift_px.y();
    cell.color = color_ ? color_->At(u, v) : Rgb8{255, 255, 255};
    cell.valid = true;
  }
  return points.size();
}

}  // namespace colorscan::core

#include "core/image/bayer.h"

#include <opencv2/imgproc.hpp>

#include "core/common/errors.h"

namespace colorscan::core {

Image8 ToRgb(const Image8& picture, PixelFormat format) {
  if (format == PixelFormat::kRgb8) return picture;
  if (picture.channels != 1) throw InputError("a Bayer or mono picture must have one channel");
  Image8 rgb(picture.width, picture.height, 3);
  const cv::Mat in(picture.height, picture.width, CV_8UC1, const_cast<std::uint8_t*>(picture.pixels.data()));
  cv::Mat out(rgb.height, rgb.width, CV_8UC3, rgb.pixels.data());
  if (format == PixelFormat::kMono8) {
    cv::cvtColor(in, out, cv::COLOR_GRAY2RGB);
  } else {
    // OpenCV names a mosaic by its second row's second and third sites: an RGGB sensor
    // (R at row 0, column 0) is OpenCV's "BayerBG".
    cv::demosaicing(in, out, cv::COLOR_BayerBG2RGB_EA);
  }
  return rgb;
}

}  // namespace colorscan::core

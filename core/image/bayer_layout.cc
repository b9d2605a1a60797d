#include "core/image/bayer_layout.h"

#include <opencv2/imgproc.hpp>

#include "core/common/errors.h"

namespace colorscan::core {

Image8 DemosaicToRgb(const Image8& mosaic, BayerLayout layout) {
  if (mosaic.channels != 1) throw InputError("a Bayer mosaic must have one channel");
  // OpenCV names a mosaic by its second row's second and third sites, so GenICam's RG (R at
  // row 0, column 0) is OpenCV's BG, GR is GB, BG is RG and GB is GR.
  int code = cv::COLOR_BayerBG2RGB_EA;
  if (layout == BayerLayout::kGR) code = cv::COLOR_BayerGB2RGB_EA;
  if (layout == BayerLayout::kBG) code = cv::COLOR_BayerRG2RGB_EA;
  if (layout == BayerLayout::kGB) code = cv::COLOR_BayerGR2RGB_EA;
  Image8 rgb(mosaic.width, mosaic.height, 3);
  const cv::Mat in(mosaic.height, mosaic.width, CV_8UC1, const_cast<std::uint8_t*>(mosaic.pixels.data()));
  cv::Mat out(rgb.height, rgb.width, CV_8UC3, rgb.pixels.data());
  cv::demosaicing(in, out, code);
  return rgb;
}

}  // namespace colorscan::core

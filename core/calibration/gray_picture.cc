#include "core/calibration/gray_picture.h"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/image/bayer.h"

namespace colorscan::core {

cv::Mat GrayPicture(const Image8& picture, PixelFormat format) {
  if (format == PixelFormat::kBayerRG8) {
    cv::Mat raw(picture.height, picture.width, CV_8U, const_cast<std::uint8_t*>(picture.pixels.data()));
    cv::Mat gray;
    raw.convertTo(gray, CV_32F);
    float level[4];
    for (int phase = 0; phase < 4; ++phase) {
      std::vector<float> values;
      for (int v = phase / 2; v < gray.rows; v += 2)
        for (int u = phase % 2; u < gray.cols; u += 2) values.push_back(gray.at<float>(v, u));
      auto at = values.begin() + std::ptrdiff_t(values.size() * 9 / 10);
      std::nth_element(values.begin(), at, values.end());
      level[phase] = std::max(1.f, *at);
    }
    const float reference = 0.25f * (level[0] + level[1] + level[2] + level[3]);
    for (int v = 0; v < gray.rows; ++v)
      for (int u = 0; u < gray.cols; ++u) gray.at<float>(v, u) *= reference / level[(v % 2) * 2 + u % 2];
    return gray;
  }
  const Image8 rgb = ToRgb(picture, format);
  cv::Mat wrapped(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.pixels.data()));
  cv::Mat gray;
  cv::cvtColor(wrapped, gray, cv::COLOR_RGB2GRAY);
  cv::Mat gray_float;
  gray.convertTo(gray_float, CV_32F);
  return gray_float;
}

}  // namespace colorscan::core

#include "core/image/png_codec.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>

#include "core/common/errors.h"

namespace colorscan::core {

std::string EncodePng(const Image8& picture) {
  if (picture.channels != 1 && picture.channels != 3) throw RuntimeError("PNG: pictures of 1 or 3 channels only");
  if (picture.empty()) return {};
  cv::Mat mat(picture.height, picture.width, picture.channels == 1 ? CV_8UC1 : CV_8UC3,
              const_cast<std::uint8_t*>(picture.pixels.data()));
  cv::Mat bgr;
  if (picture.channels == 3) cv::cvtColor(mat, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> bytes;
  // Level 3: most of the size gain of level 9 at a fraction of its time.
  if (!cv::imencode(".png", picture.channels == 3 ? bgr : mat, bytes, {cv::IMWRITE_PNG_COMPRESSION, 3}))
    throw RuntimeError("PNG: the encoder failed");
  return std::string(bytes.begin(), bytes.end());
}

Image8 DecodePng(std::string_view bytes, const std::string& source) {
  if (bytes.empty()) return {};
  const cv::Mat data(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  cv::Mat mat = cv::imdecode(data, cv::IMREAD_UNCHANGED);
  if (mat.empty() || mat.depth() != CV_8U || (mat.channels() != 1 && mat.channels() != 3))
    throw InputError(source + ": not a PNG picture of 1 or 3 8-bit channels");
  if (mat.channels() == 3) cv::cvtColor(mat, mat, cv::COLOR_BGR2RGB);
  Image8 picture(mat.cols, mat.rows, mat.channels());
  for (int r = 0; r < mat.rows; ++r)
    std::memcpy(picture.row(r), mat.ptr(r), std::size_t(mat.cols) * mat.channels());
  return picture;
}

}  // namespace colorscan::core

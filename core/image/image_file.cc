#include "core/image/image_file.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"

namespace colorscan::core {

void WritePng(const std::string& path, const Image8& picture) {
  if (picture.channels != 1 && picture.channels != 3)
    throw InputError(path + ": a PNG picture needs 1 or 3 channels (got " + std::to_string(picture.channels) + ")");
  const cv::Mat in(picture.height, picture.width, picture.channels == 1 ? CV_8UC1 : CV_8UC3,
                   const_cast<std::uint8_t*>(picture.pixels.data()));
  cv::Mat bgr = in;
  if (picture.channels == 3) cv::cvtColor(in, bgr, cv::COLOR_RGB2BGR);  // OpenCV writes BGR order
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", bgr, bytes)) throw RuntimeError(path + ": PNG encoding failed");
  WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Image8 ReadPng(const std::string& path) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty() || m.depth() != CV_8U || (m.channels() != 1 && m.channels() != 3))
    throw InputError(path + ": not a readable 8-bit gray or RGB PNG");
  cv::Mat rgb = m;
  if (m.channels() == 3) cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
  Image8 out(m.cols, m.rows, m.channels());
  for (int v = 0; v < m.rows; ++v)
    std::copy(rgb.ptr<std::uint8_t>(v), rgb.ptr<std::uint8_t>(v) + std::size_t(m.cols) * m.channels(), out.row(v));
  return out;
}

}  // namespace colorscan::core

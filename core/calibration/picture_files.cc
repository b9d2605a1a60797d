#include "core/calibration/picture_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/errors.h"
#include "core/io/file_extension.h"

namespace colorscan::core {

std::vector<std::string> ListPictureFiles(const std::string& directory) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(directory)) throw InputError("--images " + directory + ": no such folder");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = LowerCaseExtension(entry.path().string());
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError("--images " + directory + ": the folder holds no .png, .jpg or .jpeg picture");
  return files;
}

Image8 ReadPictureRgb(const std::string& path) {
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw InputError(path + ": not a readable PNG or JPEG picture");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Image8 image(rgb.cols, rgb.rows, 3);
  for (int v = 0; v < rgb.rows; ++v) std::copy_n(rgb.ptr<std::uint8_t>(v), std::size_t(rgb.cols) * 3, image.row(v));
  return image;
}

}  // namespace colorscan::core

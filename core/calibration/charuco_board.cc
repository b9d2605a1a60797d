#include "core/calibration/charuco_board.h"

#include <utility>

#include "core/common/errors.h"

namespace colorscan::core {

cv::Ptr<cv::aruco::Dictionary> CharucoDictionary(const std::string& name, const std::string& source_name) {
  using D = cv::aruco::PREDEFINED_DICTIONARY_NAME;
  static const std::pair<const char*, D> kNames[] = {
      {"DICT_4X4_50", D::DICT_4X4_50},     {"DICT_4X4_100", D::DICT_4X4_100},   {"DICT_4X4_250", D::DICT_4X4_250},
      {"DICT_4X4_1000", D::DICT_4X4_1000}, {"DICT_5X5_50", D::DICT_5X5_50},     {"DICT_5X5_100", D::DICT_5X5_100},
      {"DICT_5X5_250", D::DICT_5X5_250},   {"DICT_5X5_1000", D::DICT_5X5_1000}, {"DICT_6X6_50", D::DICT_6X6_50},
      {"DICT_6X6_100", D::DICT_6X6_100},   {"DICT_6X6_250", D::DICT_6X6_250},   {"DICT_6X6_1000", D::DICT_6X6_1000},
      {"DICT_7X7_50", D::DICT_7X7_50},     {"DICT_7X7_100", D::DICT_7X7_100},   {"DICT_7X7_250", D::DICT_7X7_250},
      {"DICT_7X7_1000", D::DICT_7X7_1000}, {"DICT_ARUCO_ORIGINAL", D::DICT_ARUCO_ORIGINAL}};
  for (const auto& [known, id] : kNames)
    if (name == known) return cv::aruco::getPredefinedDictionary(id);
  throw InputError(source_name + ": dictionary: \"" + name +
                   "\" is not an OpenCV predefined dictionary (DICT_4X4_50 .. DICT_7X7_1000, DICT_ARUCO_ORIGINAL)");
}

cv::Ptr<cv::aruco::CharucoBoard> MakeCharucoBoard(const PlanarTarget& target) {
  return cv::aruco::CharucoBoard::create(target.columns, target.rows, float(target.square_mm), float(target.marker_mm),
                                         CharucoDictionary(target.dictionary, target.name));
}

}  // namespace colorscan::core

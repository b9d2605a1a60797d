// The camera as OpenCV FileStorage YAML, checked with a real other reader and writer:
// cv::FileStorage reads the file we write, and we read the file cv::FileStorage writes.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>

#include <opencv2/core.hpp>

#include "core/calibration/opencv_yaml.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"

namespace colorscan::core {
namespace {

class OpenCvYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/colorscan_yaml_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

CameraIntrinsics SomeCamera() {
  CameraIntrinsics c;
  c.width_px = 1280, c.height_px = 1024;
  c.fx_px = 3018.8679245283, c.fy_px = 3019.1234567, c.cx_px = 645.5, c.cy_px = 508.25;
  c.distortion = {-0.12, 0.09, 0.0004, -0.0003, 1e-17};
  return c;
}

TEST_F(OpenCvYaml, FileStorageReadsWhatWeWrite) {
  const CameraIntrinsics c = SomeCamera();
  WriteOpenCvYaml(Path("cam.yml"), c, 0.0437);
  cv::FileStorage fs(Path("cam.yml"), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  EXPECT_EQ(int(fs["image_width"]), 1280);
  EXPECT_EQ(int(fs["image_height"]), 1024);
  cv::Mat k, d;
  fs["camera_matrix"] >> k;
  fs["distortion_coefficients"] >> d;
  ASSERT_EQ(k.rows, 3);
  ASSERT_EQ(d.total(), 5u);
  EXPECT_EQ(k.at<double>(0, 0), c.fx_px);  // 17 significant digits: the same double
  EXPECT_EQ(k.at<double>(1, 1), c.fy_px);
  EXPECT_EQ(k.at<double>(0, 2), c.cx_px);
  EXPECT_EQ(k.at<double>(1, 2), c.cy_px);
  EXPECT_EQ(k.at<double>(2, 2), 1.0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(d.at<double>(i), c.distortion[std::size_t(i)]);
  EXPECT_DOUBLE_EQ(double(fs["avg_reprojection_error"]), 0.0437);
}

TEST_F(OpenCvYaml, WeReadWhatFileStorageWrites) {
  const CameraIntrinsics c = SomeCamera();
  {
    cv::FileStorage fs(Path("theirs.yml"), cv::FileStorage::WRITE);
    fs << "calibration_time" << "Sat Dec 12 2026";  // as OpenCV's calibration sample writes
    fs << "nr_of_frames" << 14;
    fs << "image_width" << c.width_px << "image_height" << c.height_px;
    fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
    fs << "distortion_coefficients"
       << (cv::Mat_<double>(1, 5) << c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3], c.distortion[4]);
    fs << "avg_reprojection_error" << 0.25;
    fs << "per_view_reprojection_errors" << cv::Mat(cv::Mat::ones(14, 1, CV_32F));
  }
  double rms = 0;
  const CameraIntrinsics read = ReadOpenCvYaml(Path("theirs.yml"), &rms);
  EXPECT_EQ(read.width_px, c.width_px);
  EXPECT_EQ(read.height_px, c.height_px);
  EXPECT_DOUBLE_EQ(read.fx_px, c.fx_px);
  EXPECT_DOUBLE_EQ(read.fy_px, c.fy_px);
  EXPECT_DOUBLE_EQ(read.cx_px, c.cx_px);
  EXPECT_DOUBLE_EQ(read.cy_px, c.cy_px);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(read.distortion[i], c.distortion[i]);
  EXPECT_DOUBLE_EQ(rms, 0.25);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseOpenCvYaml(text, "cam.yml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OpenCvYamlErrors, NameTheField) {
  const std::string k = "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n";
  const std::string d = "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]\n";
  const std::string size = "image_width: 640\nimage_height: 480\n";
  EXPECT_EQ(ErrorOf("%YAML:1.0\n---\n" + size + k + d), "(no error)");
  EXPECT_NE(ErrorOf("{\"K\": 1}").find("%YAML"), std::string::npos);  // not a FileStorage file
  EXPECT_NE(ErrorOf("%YAML:1.0\n" + size + d).find("camera_matrix"), std::string::npos);
  EXPECT_NE(ErrorOf("%YAML:1.0\n" + size + k).find("distortion_coefficients"), std::string::npos);
  EXPECT_NE(ErrorOf("%YAML:1.0\nimage_width: 640\n" + k + d).find("image_height"), std::string::npos);
  EXPECT_NE(ErrorOf("%YAML:1.0\n" + size + k + "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 8\n"
                    "   dt: d\n   data: [ 0., 0., 0., 0., 0., 0.5, 0., 0. ]\n")
                .find("rational"),
            std::string::npos);
  EXPECT_NE(ErrorOf("%YAML:1.0\n" + size + "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                    "   data: [ 500., 0., 320., 0., 500., 240., 0., 0. ]\n" + d)
                .find("camera_matrix"),
            std::string::npos);
}

}  // namespace
}  // namespace colorscan::core

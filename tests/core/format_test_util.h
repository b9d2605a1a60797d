#pragma once
// Shared by the format tests: a scratch folder per test, and small models with known content.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/geometry/point_cloud.h"

namespace colorscan::core::testing {

class ScratchDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("colorscan_fmt_") + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  void WriteBytes(const std::string& name, const std::string& bytes) const {
    std::ofstream(Path(name), std::ios::binary) << bytes;
  }
  std::filesystem::path dir_;
};

// A colored tetrahedron with outward normals at its corners; faces counter-clockwise outside.
inline PointCloud Tetrahedron() {
  PointCloud c;
  c.positions_mm = {{0, 0, 0}, {10.5f, 0, 0}, {0, 20.25f, 0}, {0, 0, 30.125f}};
  c.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {17, 128, 254}};
  c.normals = {{-0.57735f, -0.57735f, -0.57735f}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  c.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return c;
}

// A point cloud without faces: n points on a spiral with distinct colors.
inline PointCloud Spiral(int n) {
  PointCloud c;
  for (int i = 0; i < n; ++i) {
    const float t = 0.1f * i;
    c.positions_mm.emplace_back(50 * std::cos(t), 50 * std::sin(t), 0.37f * i - 12.f);
    c.colors.push_back({std::uint8_t(i % 256), std::uint8_t((7 * i) % 256), std::uint8_t(255 - i % 256)});
    c.normals.emplace_back(std::cos(t), std::sin(t), 0.f);
  }
  return c;
}

}  // namespace colorscan::core::testing

#include "hardware/sim/speckle.h"

#include <cmath>
#include <complex>
#include <random>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"

namespace colorscan::hw::sim {
namespace {

constexpr int kWaves = 32;     // enough for near-exponential intensity statistics
constexpr int kSubsamples = 4;  // per pixel and axis: the intensity has up to 2 cycles/px

}  // namespace

double SpeckleCutoffCyclesPerPx(const SimRigConfig& rig) {
  const auto& c = rig.camera;
  const double magnification = c.focal_mm / (c.distance_mm - c.focal_mm);
  const double image_na = 1.0 / (2 * c.f_number * (1 + magnification));
  const double wavelength_mm = rig.laser.wavelength_nm * 1e-6;
  return image_na / wavelength_mm * c.pixel_um * 1e-3;
}

std::vector<float> SpecklePattern(const SimRigConfig& rig, const std::vector<char>& wanted, std::uint64_t seed) {
  const int width = rig.camera.width_px, height = rig.camera.height_px;
  const double cutoff = SpeckleCutoffCyclesPerPx(rig);
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  double kx[kWaves], ky[kWaves], phase[kWaves];
  for (int j = 0; j < kWaves; ++j) {
    const double r = cutoff * std::sqrt(uniform(generator)), a = 2 * M_PI * uniform(generator);
    kx[j] = 2 * M_PI * r * std::cos(a);
    ky[j] = 2 * M_PI * r * std::sin(a);
    phase[j] = 2 * M_PI * uniform(generator);
  }
  // The field is separable per wave: exp(i(kx x + ky y + phase)) = exp(i kx x) exp(i(ky y + phase)).
  const int columns = width * kSubsamples;
  std::vector<std::complex<float>> along_x(std::size_t(columns) * kWaves);
  for (int s = 0; s < columns; ++s) {
    const double x = (s + 0.5) / kSubsamples - 0.5;
    for (int j = 0; j < kWaves; ++j) along_x[std::size_t(s) * kWaves + j] = std::polar(1.f, float(kx[j] * x));
  }
  std::vector<float> pattern(std::size_t(width) * height, 1.f);
#pragma omp parallel for schedule(dynamic, 4)
  for (int v = 0; v < height; ++v) {
    std::complex<float> along_y[kSubsamples][kWaves];
    for (int t = 0; t < kSubsamples; ++t) {
      const double y = v + (t + 0.5) / kSubsamples - 0.5;
      for (int j = 0; j < kWaves; ++j) along_y[t][j] = std::polar(1.f, float(ky[j] * y + phase[j]));
    }
    for (int u = 0; u < width; ++u) {
      if (!wanted[std::size_t(v) * width + u]) continue;
      float sum = 0;
      for (int s = 0; s < kSubsamples; ++s) {
        const std::complex<float>* ax = &along_x[std::size_t(u * kSubsamples + s) * kWaves];
        for (int t = 0; t < kSubsamples; ++t) {
          std::complex<float> field = 0;
          for (int j = 0; j < kWaves; ++j) field += ax[j] * along_y[t][j];
          sum += std::norm(field);
        }
      }
      pattern[std::size_t(v) * width + u] = sum / (kSubsamples * kSubsamples * kWaves);
    }
  }
  return pattern;
}

SpeckleLimit RigSpeckleLimit(const SimRigConfig& rig, const core::Calibration& truth) {
  const Eigen::Vector3d target(rig.camera.look_at_mm[0], rig.camera.look_at_mm[1], rig.camera.look_at_mm[2]);
  const Eigen::Vector3d camera = truth.camera_from_world.inverse().translation();
  const Eigen::Vector3d emitter = truth.laser.rotating->axis_point_mm;
  SpeckleLimit limit;
  const double theta = std::acos((camera - target).normalized().dot((emitter - target).normalized()));
  limit.triangulation_deg = theta * 180 / M_PI;
  limit.sin_u = rig.camera.focal_mm / (2 * rig.camera.f_number) / (camera - target).norm();
  limit.depth_mm = rig.laser.wavelength_nm * 1e-6 / (2 * M_PI * limit.sin_u * std::sin(theta));
  return limit;
}

void WriteSpeckleTruth(const std::string& path, const SimRigConfig& rig, const core::Calibration& truth) {
  const SpeckleLimit limit = RigSpeckleLimit(rig, truth);
  const nlohmann::json j = {{"speckle", rig.speckle},
                            {"speckle_limit_mm", limit.depth_mm},
                            {"sin_u", limit.sin_u},
                            {"triangulation_deg", limit.triangulation_deg},
                            {"wavelength_nm", rig.laser.wavelength_nm},
                            {"f_number", rig.camera.f_number},
                            {"formula", "lambda / (2 pi sin_u sin theta)"}};
  core::WriteFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace colorscan::hw::sim

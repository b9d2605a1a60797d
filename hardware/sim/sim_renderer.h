#pragma once
// Renders the pictures of the simulated camera: the color picture (uniform diffuse light, plus
// the lamp's highlight on glossy surfaces, sim_gloss.h) and
// the laser pictures (the light plane of stepper step k with a Gaussian profile across it,
// shadowed where the laser cannot reach), through the lens distortion, on a Bayer RG8 or mono
// sensor, with shot and read noise, 8-bit.
//
// A view is prepared once per object pose (one camera ray per pixel, one shadow ray per hit),
// so each laser picture only touches the pixels its plane can light.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/calibration.h"
#include "core/image/image.h"
#include "hardware/sim/ray_scene.h"
#include "hardware/sim/sim_rig_config.h"

namespace colorscan::hw::sim {

// The camera's sensor, one model for the object's and the calibration targets' pictures:
// shot and read noise drawn from a table of standard normal samples, then 8-bit quantization.
class SensorNoise {
 public:
  SensorNoise(int table_bits, std::uint64_t seed);
  // `signal`: width x height expected values above black, in DN. Row v of picture
  // `picture_index` reads its own run of the table, from splitmix64(picture_index * stride + v).
  core::Image8 Expose(const std::vector<float>& signal, int width, int height, const SimCameraConfig& camera,
                      std::uint64_t picture_index, std::uint64_t stride) const;

 private:
  std::vector<float> table_;  // standard normal samples
};

// The ray (x, y, 1) of every pixel centre of the camera, row by row; with `shift_px` the rays
// pixel (u, v) sees through the closed filter's glass, those of (u, v) - shift (sim_rig_config.h).
// Shared by the calibration targets' renderers.
std::vector<Eigen::Vector3d> PixelRayGrid(const core::CameraIntrinsics& camera,
                                          const Eigen::Vector2d& shift_px = Eigen::Vector2d::Zero());

struct Lighting {
  bool laser_on = false;
  int laser_step = 0;
  bool filter_closed = false;
  double exposure_scale = 1.0;  // exposure relative to the rig's configured one
};

class SimRenderer {
 public:
  SimRenderer(const SimRigConfig& rig, const core::Calibration& truth);

  // Casts the view of `scene` (kept by pointer until the next call). Call again after the
  // object moved.
  void PrepareView(const RayScene& scene);

  // The expected value above black of every pixel, in DN, before noise and quantization,
  // for the pixel's own sensor site (Bayer channel or mono).
  std::vector<float> ExpectedSignal(const Lighting& lighting) const;
  // The picture the camera delivers: expected signal + shot and read noise, 8-bit.
  core::Image8 Render(const Lighting& lighting, std::uint64_t picture_index) const;

  // The exact surface point seen by a pixel centre, if any (tests compare it with geometry).
  bool SurfacePoint(int u, int v, Eigen::Vector3d* point_mm) const;
  core::PixelFormat Format() const;

 private:
  struct PixelView {
    Eigen::Vector3d point_mm;   // world
    Eigen::Vector3f d_point_du = Eigen::Vector3f::Zero();  // mm per pixel along the image row, on the tangent plane
    Eigen::Vector3f d_point_dv = Eigen::Vector3f::Zero();  // ... down the column (with a filter shift only)
    Eigen::Vector3f albedo;      // linear RGB
    // Under the rig's light, relative to a white matt surface: the albedo, or with gloss
    // (1 - k_s) albedo + the lobe's white light (sim_gloss.h). Made once per view: the camera
    // and the light do not move, so the ambient sites made from it stay right for every picture.
    Eigen::Vector3f ambient_rgb = Eigen::Vector3f::Zero();
    float laser_reflectance = 0;  // the red albedo, or with gloss (1 - k_s) albedo + the laser's lobe
    float laser_gain = 0;        // cos(incidence) * distance falloff; 0 when shadowed
    bool hit = false;
  };

  int Channel(int u, int v) const;  // 0, 1, 2 = R, G, B; -1 = mono
  float SiteValue(const Eigen::Vector3f& rgb, int channel) const;
  // The ambient radiance (background where no surface) seen at image position (u, v), bilinear.
  Eigen::Vector3f AmbientRadiance(double u, double v) const;
  // The pixel's ambient_rgb and laser_reflectance from its hit's albedo and gloss.
  void ShadeReflectance(const RayScene& scene, const SurfaceHit& hit, const Eigen::Vector3d& to_camera,
                        PixelView* pixel) const;
  // Every site's value under the ambient light at unit exposure and transmission, seen through
  // an image shift of `shift_px`.
  std::vector<float> AmbientSites(const Eigen::Vector2d& shift_px) const;
  void BucketPixelsBySteps();

  SimRigConfig rig_;
  core::Calibration truth_;
  Eigen::Isometry3d world_from_camera_;
  int width_, height_;
  std::vector<PixelView> view_;
  std::vector<std::vector<std::int32_t>> pixels_of_step_;  // pixels each sweep step can light
  // AmbientSites of the view with the filter open and closed, made once per view: every laser
  // picture scales them instead of shading each pixel again.
  std::vector<float> ambient_open_, ambient_closed_;
  SensorNoise sensor_{22, 12345};
  std::vector<float> speckle_;       // per pixel, mean 1 (speckle.h); empty when off
  std::uint64_t views_prepared_ = 0;  // a new pose draws a new speckle pattern
};

}  // namespace colorscan::hw::sim

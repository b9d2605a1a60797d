#include "hardware/sim/sim_renderer.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "core/camera/camera_model.h"
#include "hardware/sim/sim_color_response.h"
#include "hardware/sim/sim_gloss.h"
#include "hardware/sim/speckle.h"

namespace colorscan::hw::sim {
namespace {


// The mean of a Gaussian line profile exp(-s^2 / 2 sigma^2) over one pixel, across which the
// distance s to the light plane changes by `ds_per_px` (the pixel integrates the light it
// receives, which keeps the simulated line centre exact even when it is only ~2 px wide).
double PixelIntegratedProfile(double s, double ds_per_px, double sigma) {
  const double g = std::abs(ds_per_px);
  if (g < 1e-6 * sigma) return std::exp(-0.5 * s * s / (sigma * sigma));
  const double k = 1.0 / (std::sqrt(2.0) * sigma);
  return std::sqrt(M_PI / 2) * sigma / g * (std::erf((s + g / 2) * k) - std::erf((s - g / 2) * k));
}

std::uint64_t Mix64(std::uint64_t x) {  // splitmix64 finalizer
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

SimRenderer::SimRenderer(const SimRigConfig& rig, const core::Calibration& truth)
    : rig_(rig),
      truth_(truth),
      world_from_camera_(truth.camera_from_world.inverse()),
      width_(rig.camera.width_px),
      height_(rig.camera.height_px) {
}

core::PixelFormat SimRenderer::Format() const {
  return rig_.camera.bayer ? core::PixelFormat::kBayerRG8 : core::PixelFormat::kMono8;
}

int SimRenderer::Channel(int u, int v) const {
  if (!rig_.camera.bayer) return -1;
  if (v % 2 == 0) return u % 2 == 0 ? 0 : 1;  // R G
  return u % 2 == 0 ? 1 : 2;                  // G B
}

float SimRenderer::SiteValue(const Eigen::Vector3f& rgb, int channel) const {
  if (channel >= 0) return rgb[channel];
  return 0.25f * rgb[0] + 0.5f * rgb[1] + 0.25f * rgb[2];
}

void SimRenderer::PrepareView(const RayScene& scene) {
  const auto& k = truth_.camera;
  const Eigen::Vector3d camera_center = world_from_camera_.translation();
  const Eigen::Matrix3d world_from_camera_rotation = world_from_camera_.linear();
  const Eigen::Vector3d emitter = truth_.laser.rotating->axis_point_mm;
  const Eigen::Vector3d look_at(rig_.camera.look_at_mm[0], rig_.camera.look_at_mm[1], rig_.camera.look_at_mm[2]);
  const double reference_distance = (look_at - emitter).norm();
  view_.assign(std::size_t(width_) * height_, PixelView{});

#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u) {
      PixelView& p = view_[std::size_t(v) * width_ + u];
      const Eigen::Vector3d ray = world_from_camera_rotation * core::PixelRay(k, {double(u), double(v)});
      const SurfaceHit hit = scene.Intersect(camera_center, ray);
      if (!hit.hit) continue;
      p.hit = true;
      p.point_mm = hit.point_mm;
      p.albedo = hit.albedo.cast<float>();
      ShadeReflectance(scene, hit, -ray.normalized(), &p);
      // How the surface point moves per pixel along the row, on the tangent plane:
      // X(u) = C + t(u) r(u), t(u) = N.(X - C) / N.r(u).
      const double n_dot_r = hit.normal.dot(ray);
      const auto along = [&](double du, double dv) {  // the point's change per pixel toward (du, dv)
        const Eigen::Vector3d dr = world_from_camera_rotation * (core::PixelRay(k, {u + du / 2, v + dv / 2}) -
                                                                 core::PixelRay(k, {u - du / 2, v - dv / 2}));
        const double dt = -hit.t * hit.normal.dot(dr) / n_dot_r;
        Eigen::Vector3d dx = dt * ray + hit.t * dr;
        if (dx.norm() > 10.0) dx *= 10.0 / dx.norm();  // grazing: the line smears out anyway
        return Eigen::Vector3f(dx.cast<float>());
      };
      if (std::abs(n_dot_r) > 1e-9) {
        p.d_point_du = along(1, 0);
        // Only the filter glass's sub-pixel shift needs the change down the column.
        if (!truth_.filter_shift_px.isZero()) p.d_point_dv = along(0, 1);
      }
      // Laser light: the surface must face the emitter and see it unobstructed.
      const Eigen::Vector3d to_emitter = emitter - hit.point_mm;
      const double cos_incidence = hit.normal.dot(to_emitter.normalized());
      if (cos_incidence > 0 && !scene.Occluded(hit.point_mm, emitter))
        p.laser_gain = float(cos_incidence * reference_distance / to_emitter.norm());
    }
  }
  BucketPixelsBySteps();
  ambient_open_ = AmbientSites(Eigen::Vector2d::Zero());
  ambient_closed_ = truth_.filter_shift_px.isZero() ? ambient_open_ : AmbientSites(truth_.filter_shift_px);
  speckle_.clear();
  if (rig_.speckle) {
    std::vector<char> lit(view_.size());
    for (std::size_t i = 0; i < view_.size(); ++i) lit[i] = view_[i].hit && view_[i].laser_gain > 0;
    speckle_ = SpecklePattern(rig_, lit, 0x5EC1E000ull + views_prepared_);
  }
  ++views_prepared_;
}

void SimRenderer::ShadeReflectance(const RayScene& scene, const SurfaceHit& hit, const Eigen::Vector3d& to_camera,
                                   PixelView* p) const {
  p->ambient_rgb = p->albedo;
  p->laser_reflectance = p->albedo[0];
  if (hit.gloss.specular <= 0) return;  // matt: exactly the albedo, as before gloss existed
  const float diffuse_share = 1 - hit.gloss.specular;
  const Eigen::Vector3d lamp = RigLampPosition(truth_);
  const Eigen::Vector3d to_lamp = (lamp - hit.point_mm).normalized();
  const bool lamp_visible = hit.normal.dot(to_lamp) > 0 && !scene.Occluded(hit.point_mm, lamp);
  const double ambient_lobe = AmbientSpecular(hit.gloss, hit.normal, to_lamp, to_camera, lamp_visible);
  p->ambient_rgb = diffuse_share * p->albedo + Eigen::Vector3f::Constant(float(ambient_lobe));
  // The laser's lobe, per unit of its irradiance (laser_gain carries cos(incidence)): bright
  // where the normal bisects the directions to the emitter and to the camera.
  const Eigen::Vector3d to_emitter = (truth_.laser.rotating->axis_point_mm - hit.point_mm).normalized();
  const double laser_lobe = SpecularRelative(hit.gloss, hit.normal, to_emitter, to_camera);
  p->laser_reflectance = float(diffuse_share * p->albedo[0] + laser_lobe);
}

void SimRenderer::BucketPixelsBySteps() {
  const core::RotatingPlaneModel& model = *truth_.laser.rotating;
  const Eigen::Vector3d n0 = model.plane_at_zero.head<3>();
  const Eigen::Vector3d m0 = n0.cross(model.axis_dir);  // in plane 0, away from the axis
  const double step_rad = model.step_deg * M_PI / 180;
  const double reach_mm = 5 * rig_.laser.line_sigma_mm;
  const int first = rig_.stepper.first_step, count = rig_.stepper.step_count;
  // The true planes may lie off the ideal angle by the microstep error: widen the buckets.
  double error_steps = 0;
  for (double term_deg : model.microstep_terms_deg) error_steps += std::abs(term_deg) / model.step_deg;
  pixels_of_step_.assign(count, {});
  for (std::size_t i = 0; i < view_.size(); ++i) {
    const PixelView& p = view_[i];
    if (!p.hit || p.laser_gain <= 0) continue;
    // The plane of step k is at angle k * step about the axis; this point at angle beta:
    // its distance to plane k is r sin(beta - k step).
    const Eigen::Vector3d w = p.point_mm - model.axis_point_mm;
    const double beta = std::atan2(n0.dot(w), m0.dot(w));
    const double r = (w - w.dot(model.axis_dir) * model.axis_dir).norm();
    if (r < 1.0) continue;
    const double center_step = beta / step_rad;
    const double half_range = (reach_mm + p.d_point_du.norm()) / (r * step_rad) + 1 + error_steps;
    const int lo = std::max(first, int(std::floor(center_step - half_range)));
    const int hi = std::min(first + count - 1, int(std::ceil(center_step + half_range)));
    for (int step = lo; step <= hi; ++step) pixels_of_step_[step - first].push_back(std::int32_t(i));
  }
}

std::vector<float> SimRenderer::ExpectedSignal(const Lighting& lighting) const {
  const double ambient_t = lighting.filter_closed ? rig_.filter.ambient_transmission : 1.0;
  const double laser_t = lighting.filter_closed ? rig_.filter.laser_transmission : 1.0;
  std::vector<float> signal = lighting.filter_closed ? ambient_closed_ : ambient_open_;
  const float ambient_scale = float(ambient_t * lighting.exposure_scale);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < signal.size(); ++i) signal[i] *= ambient_scale;
  // The closed filter's glass shifts the image (sim_rig_config.h): pixel (u, v) then sees what
  // the open camera sees at (u, v) - shift; split into whole pixels and a remainder.
  const Eigen::Vector2d shift = lighting.filter_closed ? truth_.filter_shift_px : Eigen::Vector2d::Zero();
  const int whole_u = int(std::lround(shift.x())), whole_v = int(std::lround(shift.y()));
  const Eigen::Vector2d part = shift - Eigen::Vector2d(whole_u, whole_v);
  const int index = lighting.laser_step - rig_.stepper.first_step;
  if (!lighting.laser_on || index < 0 || index >= int(pixels_of_step_.size())) return signal;

  // The true plane of the step, microstep error included.
  const Eigen::Vector4d plane = *truth_.laser.PlaneAtStep(lighting.laser_step);
  const Eigen::Vector3d normal = plane.head<3>();
  const Eigen::Vector3f response(float(rig_.laser.sensor_response_rgb[0]), float(rig_.laser.sensor_response_rgb[1]),
                                 float(rig_.laser.sensor_response_rgb[2]));
  const double peak = rig_.laser.peak_dn * laser_t * lighting.exposure_scale;
  for (std::int32_t i : pixels_of_step_[index]) {
    const PixelView& p = view_[i];
    // Source pixel i lights pixel i + whole shift, whose centre sees the point `part` before i's.
    const int u = i % width_ + whole_u, v = i / width_ + whole_v;
    if (u < 0 || v < 0 || u >= width_ || v >= height_) continue;
    const double ds_du = normal.dot(p.d_point_du.cast<double>()), ds_dv = normal.dot(p.d_point_dv.cast<double>());
    const double s = normal.dot(p.point_mm) + plane[3] - part.x() * ds_du - part.y() * ds_dv;
    const double profile = PixelIntegratedProfile(s, ds_du, rig_.laser.line_sigma_mm);
    // A red laser: the surface returns its red reflectance; the sensor sites see it through
    // their color filters' response at the laser's wavelength.
    const int channel = Channel(u, v);
    const float site_response = channel >= 0 ? response[channel] : response[0];
    const float speckle = speckle_.empty() ? 1.f : speckle_[i];
    signal[std::size_t(v) * width_ + u] += float(peak * profile * p.laser_gain * p.laser_reflectance * site_response) * speckle;
  }
  return signal;
}

std::vector<float> SimRenderer::AmbientSites(const Eigen::Vector2d& shift_px) const {
  std::vector<float> sites(std::size_t(width_) * height_);
  const Eigen::Matrix3f camera_from_scene = CameraFromScene(rig_.camera).cast<float>();
  // Uniform diffuse light: a matt surface's radiance is its albedo times a constant, whatever
  // the normal; glossy ones add their lobe (ambient_rgb).
#pragma omp parallel for schedule(static)
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) {
      const Eigen::Vector3f rgb = camera_from_scene * AmbientRadiance(u - shift_px.x(), v - shift_px.y());
      sites[std::size_t(v) * width_ + u] = SiteValue(rgb, Channel(u, v));
    }
  return sites;
}

Eigen::Vector3f SimRenderer::AmbientRadiance(double u, double v) const {
  const Eigen::Vector3f background = Eigen::Vector3f::Constant(float(rig_.ambient_background));
  const auto at = [&](int uu, int vv) -> Eigen::Vector3f {
    uu = std::clamp(uu, 0, width_ - 1), vv = std::clamp(vv, 0, height_ - 1);
    const PixelView& p = view_[std::size_t(vv) * width_ + uu];
    return p.hit ? p.ambient_rgb : background;
  };
  const int u0 = int(std::floor(u)), v0 = int(std::floor(v));
  if (u0 == u && v0 == v) return at(u0, v0);
  // Between pixel centres (a shifted picture): bilinear.
  const float fu = float(u - u0), fv = float(v - v0);
  return (1 - fv) * ((1 - fu) * at(u0, v0) + fu * at(u0 + 1, v0)) + fv * ((1 - fu) * at(u0, v0 + 1) + fu * at(u0 + 1, v0 + 1));
}

std::vector<Eigen::Vector3d> PixelRayGrid(const core::CameraIntrinsics& camera, const Eigen::Vector2d& shift_px) {
  const int width = camera.width_px, height = camera.height_px;
  std::vector<Eigen::Vector3d> rays(std::size_t(width) * height);
#pragma omp parallel for schedule(static)
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) rays[std::size_t(v) * width + u] = core::PixelRay(camera, Eigen::Vector2d(u, v) - shift_px);
  return rays;
}

SensorNoise::SensorNoise(int table_bits, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::normal_distribution<float> normal(0.f, 1.f);
  table_.resize(std::size_t{1} << table_bits);
  for (float& n : table_) n = normal(generator);
}

core::Image8 SensorNoise::Expose(const std::vector<float>& signal, int width, int height,
                                 const SimCameraConfig& cam, std::uint64_t picture_index, std::uint64_t stride) const {
  const float electrons_per_dn = float(cam.full_well_e / 255.0);
  const float read_noise_e = float(cam.read_noise_e);
  const float black = float(cam.black_level_dn);
  const std::size_t mask = table_.size() - 1;
  core::Image8 image(width, height, 1);
#pragma omp parallel for schedule(static)
  for (int v = 0; v < height; ++v) {
    // A fresh, independent run of the noise table for every row of every picture.
    std::size_t n = Mix64(picture_index * stride + std::uint64_t(v)) & mask;
    std::uint8_t* out = image.row(v);
    const float* in = signal.data() + std::size_t(v) * width;
    for (int u = 0; u < width; ++u) {
      float electrons = std::max(0.f, in[u]) * electrons_per_dn;
      if (cam.noise) {
        electrons += std::sqrt(electrons) * table_[n] + read_noise_e * table_[(n + 1) & mask];
        n = (n + 2) & mask;
      }
      const float dn = black + electrons / electrons_per_dn;
      out[u] = static_cast<std::uint8_t>(std::clamp(std::nearbyint(dn), 0.f, 255.f));
    }
  }
  return image;
}

core::Image8 SimRenderer::Render(const Lighting& lighting, std::uint64_t picture_index) const {
  return sensor_.Expose(ExpectedSignal(lighting), width_, height_, rig_.camera, picture_index, 1000003ull);
}

bool SimRenderer::SurfacePoint(int u, int v, Eigen::Vector3d* point_mm) const {
  if (u < 0 || v < 0 || u >= width_ || v >= height_) return false;
  const PixelView& p = view_[std::size_t(v) * width_ + u];
  if (p.hit && point_mm) *point_mm = p.point_mm;
  return p.hit;
}

}  // namespace colorscan::hw::sim

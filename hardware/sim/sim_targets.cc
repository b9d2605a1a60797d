#include "hardware/sim/sim_targets.h"

#include <cmath>

#include "core/camera/camera_model.h"

namespace colorscan::hw::sim {
namespace {

constexpr float kBackAlbedo = 0.5f;    // the back of a plate, without pits
constexpr double kSubsample[4] = {-0.375, -0.125, 0.125, 0.375};  // 4 x 4 samples per laser pixel
constexpr int kEdgeSamples = 16;

// Where a ray (in target coordinates) meets plane A (y = 0) or B (x = 0) within the plate.
bool HitPlane(const core::TwoPlaneTarget& t, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, int plane,
              double* ray_t) {
  const int axis = plane == 0 ? 1 : 0;  // the coordinate that is zero on the plane
  if (std::abs(dir[axis]) < 1e-12) return false;
  const double s = -origin[axis] / dir[axis];
  if (s <= 0) return false;
  const Eigen::Vector3d x = origin + s * dir;
  const double across = plane == 0 ? x.x() : x.y();
  if (across < 0 || across > t.plane_width_mm || x.z() < 0 || x.z() > t.plane_height_mm) return false;
  *ray_t = s;
  return true;
}

}  // namespace

TargetRenderer::TargetRenderer(const SimRigConfig& rig, const core::Calibration& truth)
    : rig_(rig), truth_(truth), width_(rig.camera.width_px), height_(rig.camera.height_px),
      rays_in_camera_(PixelRayGrid(truth.camera)) {
  // Through the closed filter pixel (u, v) sees the ray of (u, v) - shift (sim_rig_config.h).
  if (!truth_.filter_shift_px.isZero()) shifted_rays_in_camera_ = PixelRayGrid(truth_.camera, truth_.filter_shift_px);
}

int TargetRenderer::Channel(int u, int v) const {
  if (!rig_.camera.bayer) return -1;
  if (v % 2 == 0) return u % 2 == 0 ? 0 : 1;
  return u % 2 == 0 ? 1 : 2;
}

float TargetRenderer::AlbedoAt(const Eigen::Vector3d& x, int plane) const {
  const core::TwoPlaneTarget& t = placement_.target;
  const double across = plane == 0 ? x.x() : x.y();
  const int column = std::clamp(int(std::lround((across - t.first_column_mm) / t.pitch_mm)), 0, t.columns - 1);
  const int row = std::clamp(int(std::lround((x.z() - t.first_row_mm) / t.pitch_mm)), 0, t.rows - 1);
  const double du = across - (t.first_column_mm + column * t.pitch_mm);
  const double dz = x.z() - (t.first_row_mm + row * t.pitch_mm);
  const double radius = t.pit_diameter_mm / 2;
  return float(du * du + dz * dz < radius * radius ? t.pit_reflectance : t.plate_reflectance);
}

void TargetRenderer::PrepareView(const TargetPlacement& placement) {
  placement_ = placement;
  CastView(rays_in_camera_, &view_);
  shifted_view_.clear();
  if (!shifted_rays_in_camera_.empty()) CastView(shifted_rays_in_camera_, &shifted_view_);
}

void TargetRenderer::CastView(const std::vector<Eigen::Vector3d>& rays_in_camera, std::vector<PixelView>* view) const {
  const core::TwoPlaneTarget& t = placement_.target;
  const Eigen::Isometry3d target_from_camera = placement_.world_from_target.inverse() * truth_.camera_from_world.inverse();
  const Eigen::Vector3d origin = target_from_camera.translation();
  const Eigen::Matrix3d rotation = target_from_camera.linear();
  const Eigen::Vector3d emitter = placement_.world_from_target.inverse() * truth_.laser.rotating->axis_point_mm;
  const Eigen::Vector3d look_at(rig_.camera.look_at_mm[0], rig_.camera.look_at_mm[1], rig_.camera.look_at_mm[2]);
  const double reference_distance = (look_at - truth_.laser.rotating->axis_point_mm).norm();
  view->assign(std::size_t(width_) * height_, PixelView{});

#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u) {
      PixelView& p = (*view)[std::size_t(v) * width_ + u];
      const Eigen::Vector3d dir = rotation * rays_in_camera[std::size_t(v) * width_ + u];
      double t_a = 1e300, t_b = 1e300;
      const bool on_a = HitPlane(t, origin, dir, 0, &t_a), on_b = HitPlane(t, origin, dir, 1, &t_b);
      if (!on_a && !on_b) continue;
      p.plane = t_a < t_b ? 0 : 1;
      const int axis = p.plane == 0 ? 1 : 0;
      p.point_in_target = origin + std::min(t_a, t_b) * dir;
      // The pixel's footprint on the (infinite) plane, from the rays of its neighbours.
      auto on_plane = [&](int uu, int vv) {
        const Eigen::Vector3d d = rotation * rays_in_camera[std::size_t(vv) * width_ + uu];
        return Eigen::Vector3d(origin - origin[axis] / d[axis] * d);
      };
      const int u0 = std::max(0, u - 1), u1 = std::min(width_ - 1, u + 1);
      const int v0 = std::max(0, v - 1), v1 = std::min(height_ - 1, v + 1);
      p.du = (on_plane(u1, v) - on_plane(u0, v)) / double(u1 - u0);
      p.dv = (on_plane(u, v1) - on_plane(u, v0)) / double(v1 - v0);
      const bool front = dir[axis] < 0;  // plane A faces +y, plane B faces +x
      if (!front) {
        p.base = kBackAlbedo;
        continue;
      }
      // Supersample only where a pit edge may cross the pixel.
      const double footprint = p.du.norm() + p.dv.norm();
      const float centre = AlbedoAt(p.point_in_target, p.plane);
      const float left = AlbedoAt(p.point_in_target - footprint * Eigen::Vector3d::UnitZ(), p.plane);
      const float right = AlbedoAt(p.point_in_target + footprint * Eigen::Vector3d::UnitZ(), p.plane);
      const Eigen::Vector3d across = p.plane == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      const float up = AlbedoAt(p.point_in_target - footprint * across, p.plane);
      const float down = AlbedoAt(p.point_in_target + footprint * across, p.plane);
      if (centre == left && centre == right && centre == up && centre == down) {
        p.base = centre;
      } else {
        // 16 x 16 samples on an edge: the edge's position is then exact to ~1/500 pixel.
        double sum = 0;
        for (int a = 0; a < kEdgeSamples; ++a)
          for (int b = 0; b < kEdgeSamples; ++b)
            sum += AlbedoAt(p.point_in_target + ((a + 0.5) / kEdgeSamples - 0.5) * p.du +
                                ((b + 0.5) / kEdgeSamples - 0.5) * p.dv,
                            p.plane);
        p.base = float(sum / (kEdgeSamples * kEdgeSamples));
      }
      const Eigen::Vector3d normal = p.plane == 0 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
      const Eigen::Vector3d to_emitter = emitter - p.point_in_target;
      const double cos_incidence = normal.dot(to_emitter.normalized());
      if (cos_incidence > 0) p.laser_gain = float(cos_incidence * reference_distance / to_emitter.norm());
    }
  }
}

std::vector<float> TargetRenderer::ExpectedSignal(const Lighting& lighting) const {
  const auto& cam = rig_.camera;
  const double ambient_t = lighting.filter_closed ? rig_.filter.ambient_transmission : 1.0;
  const double laser_t = lighting.filter_closed ? rig_.filter.laser_transmission : 1.0;
  std::vector<float> signal(std::size_t(width_) * height_);
  const Eigen::Vector3f white(float(cam.color_white_dn[0] - cam.black_level_dn),
                              float(cam.color_white_dn[1] - cam.black_level_dn),
                              float(cam.color_white_dn[2] - cam.black_level_dn));
  const auto site = [&](int u, int v) {
    const int c = Channel(u, v);
    return c >= 0 ? white[c] : 0.25f * white[0] + 0.5f * white[1] + 0.25f * white[2];
  };
  const bool laser = lighting.laser_on && truth_.laser.PlaneAtStep(lighting.laser_step).has_value();
  Eigen::Vector3d n = Eigen::Vector3d::UnitX();
  double d = 0;
  if (laser) {
    // The plane of this step in target coordinates: n_t = R^T n, d_t = n.p + d.
    const Eigen::Vector4d plane = *truth_.laser.PlaneAtStep(lighting.laser_step);
    const Eigen::Isometry3d& world_from_target = placement_.world_from_target;
    n = world_from_target.linear().transpose() * plane.head<3>();
    d = plane.head<3>().dot(world_from_target.translation()) + plane[3];
  }
  const double sigma = rig_.laser.line_sigma_mm;
  const double peak = rig_.laser.peak_dn * laser_t * lighting.exposure_scale;
  // The closed filter's glass shifts the picture: the view cast through the shifted rays.
  const std::vector<PixelView>& view = lighting.filter_closed && !shifted_view_.empty() ? shifted_view_ : view_;
#pragma omp parallel for schedule(static)
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) {
      const std::size_t i = std::size_t(v) * width_ + u;
      const PixelView& p = view[i];
      const float reflectance = p.plane < 0 ? float(rig_.ambient_background) : p.base;
      signal[i] = float(ambient_t * lighting.exposure_scale) * reflectance * site(u, v);
      if (!laser || p.laser_gain <= 0) continue;
      const double s = n.dot(p.point_in_target) + d;
      const double ds_du = n.dot(p.du), ds_dv = n.dot(p.dv);
      if (std::abs(s) > 5 * sigma + std::abs(ds_du) + std::abs(ds_dv)) continue;
      double sum = 0;
      for (double a : kSubsample)
        for (double b : kSubsample) {
          const double sa = s + a * ds_du + b * ds_dv;
          sum += std::exp(-0.5 * sa * sa / (sigma * sigma)) * AlbedoAt(p.point_in_target + a * p.du + b * p.dv, p.plane);
        }
      const int c = Channel(u, v);
      const double response = rig_.laser.sensor_response_rgb[c >= 0 ? c : 0];
      signal[i] += float(peak * p.laser_gain * response * sum / 16);
    }
  return signal;
}

core::Image8 TargetRenderer::Render(const Lighting& lighting, std::uint64_t picture_index) const {
  return sensor_.Expose(ExpectedSignal(lighting), width_, height_, rig_.camera, picture_index, 7777781ull);
}

Eigen::Vector2d TargetRenderer::TruePixel(const Eigen::Vector3d& x_in_target_mm) const {
  const Eigen::Vector3d x_in_camera = truth_.camera_from_world * (placement_.world_from_target * x_in_target_mm);
  return core::ProjectToPixel(truth_.camera, x_in_camera);
}

}  // namespace colorscan::hw::sim

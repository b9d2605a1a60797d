// The simulator must be far more exact than the scanner it simulates, or the simulator's
// errors would hide in every accuracy figure. These tests render analytic surfaces and compare
// what the simulator computes with the exact geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "core/camera/camera_model.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/ray_scene.h"
#include "hardware/sim/sim_renderer.h"

namespace colorscan::hw::sim {
namespace {

struct ExactRig {
  SimRigConfig rig;
  core::Calibration truth;
  Eigen::Isometry3d world_from_camera;

  ExactRig() {
    rig = DefaultSimRig();
    rig.camera.bayer = false;  // every pixel sees the laser
    rig.camera.noise = false;
    rig.filter_shift = false;  // the exact unshifted line; the glass's shift: test_sim_effects.cc
    rig.speckle = false;       // the exact line profile; speckle: test_speckle.cc
    truth = rig.TrueCalibration();
    world_from_camera = truth.camera_from_world.inverse();
  }
  Eigen::Vector3d Center() const { return world_from_camera.translation(); }
  Eigen::Vector3d Ray(double u, double v) const { return world_from_camera.linear() * core::PixelRay(truth.camera, {u, v}); }
  Eigen::Vector2d Project(const Eigen::Vector3d& x) const {
    return core::ProjectToPixel(truth.camera, truth.camera_from_world * x);
  }
};

// The plane z = height (a horizontal table) as a mesh of two triangles.
core::TriangleMesh Table(double height) {
  return MakeRectangle({-3000, -3000, float(height)}, {6000, 0, 0}, {0, 6000, 0}, 1, 1, {200, 200, 200});
}

TEST(SimGeometry, PlaneDepthIsExact) {
  const ExactRig r;
  RayScene scene;
  scene.AddMesh(Table(10.0));
  scene.Commit();
  SimRenderer renderer(r.rig, r.truth);
  renderer.PrepareView(scene);
  int checked = 0;
  for (int v = 0; v < r.rig.camera.height_px; v += 37)
    for (int u = 0; u < r.rig.camera.width_px; u += 41) {
      Eigen::Vector3d x;
      ASSERT_TRUE(renderer.SurfacePoint(u, v, &x)) << u << "," << v;
      const Eigen::Vector3d ray = r.Ray(u, v);
      const Eigen::Vector3d exact = r.Center() + (10.0 - r.Center().z()) / ray.z() * ray;
      EXPECT_LT((x - exact).norm(), 1e-8) << u << "," << v;
      // And the point is seen exactly at its pixel, through the forward lens model.
      EXPECT_LT((r.Project(x) - Eigen::Vector2d(u, v)).norm(), 1e-7);
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

TEST(SimGeometry, SphereDepthIsExactAndTheSilhouetteRight) {
  const ExactRig r;
  const Eigen::Vector3d c(45, 45, 50);
  const double radius = 40;
  RayScene scene;
  scene.AddSphere(c, radius, {200, 200, 200});
  scene.Commit();
  SimRenderer renderer(r.rig, r.truth);
  renderer.PrepareView(scene);
  int on_sphere = 0;
  for (int v = 0; v < r.rig.camera.height_px; v += 13)
    for (int u = 0; u < r.rig.camera.width_px; u += 17) {
      const Eigen::Vector3d ray = r.Ray(u, v).normalized();
      const Eigen::Vector3d to_center = c - r.Center();
      const double miss_distance = (to_center - to_center.dot(ray) * ray).norm();
      Eigen::Vector3d x;
      const bool hit = renderer.SurfacePoint(u, v, &x);
      if (miss_distance > radius + 1e-3) {
        EXPECT_FALSE(hit) << u << "," << v;
        continue;
      }
      if (miss_distance < radius - 1e-3) {
        ASSERT_TRUE(hit) << u << "," << v;
        // On the sphere, on the near side, and seen at its own pixel.
        EXPECT_NEAR((x - c).norm(), radius, 1e-9);
        EXPECT_LT((x - r.Center()).norm(), to_center.norm());
        EXPECT_LT((r.Project(x) - Eigen::Vector2d(u, v)).norm(), 1e-7);
        ++on_sphere;
      }
    }
  EXPECT_GT(on_sphere, 1000);
}

// Where, along row v, the laser plane of `step` meets the table, by bisection on the exact
// ray-plane geometry.
double ExactLineColumn(const ExactRig& r, double table_z, const Eigen::Vector4d& plane, int v) {
  auto side = [&](double u) {
    const Eigen::Vector3d ray = r.Ray(u, v);
    const Eigen::Vector3d x = r.Center() + (table_z - r.Center().z()) / ray.z() * ray;
    return plane.head<3>().dot(x) + plane[3];
  };
  double lo = 0, hi = r.rig.camera.width_px - 1.0;
  if (side(lo) * side(hi) > 0) return -1;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (side(mid) * side(lo) <= 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(SimGeometry, LaserLineCentreIsExactOnAPlane) {
  const ExactRig r;
  const double table_z = 10.0;
  RayScene scene;
  scene.AddMesh(Table(table_z));
  scene.Commit();
  SimRenderer renderer(r.rig, r.truth);
  renderer.PrepareView(scene);
  const int width = r.rig.camera.width_px;
  for (int step : {60, 195, 330}) {
    Lighting laser;
    laser.laser_on = true;
    laser.laser_step = step;
    laser.filter_closed = true;
    Lighting dark = laser;
    dark.laser_on = false;
    const std::vector<float> with = renderer.ExpectedSignal(laser), without = renderer.ExpectedSignal(dark);
    const Eigen::Vector4d plane = *r.truth.laser.PlaneAtStep(step);
    int rows = 0;
    for (int v = 20; v < r.rig.camera.height_px - 20; v += 20) {
      const double exact = ExactLineColumn(r, table_z, plane, v);
      if (exact < 20 || exact > width - 20) continue;
      // Centre of gravity of the laser light alone, over +-6 px (+-5 sigma): within 1/1000 px
      // of the exact line (the sampling bias of a pixel-integrated Gaussian of sigma ~1 px).
      double sum = 0, moment = 0;
      for (int u = int(exact) - 6; u <= int(exact) + 7; ++u) {
        const double w = with[std::size_t(v) * width + u] - without[std::size_t(v) * width + u];
        sum += w;
        moment += w * u;
      }
      ASSERT_GT(sum, 0) << "no laser light at step " << step << " row " << v;
      EXPECT_NEAR(moment / sum, exact, 0.001) << "step " << step << " row " << v;
      ++rows;
    }
    EXPECT_GT(rows, 12) << "step " << step;
  }
}

TEST(SimGeometry, LaserShadowFallsWhereTheEmitterIsHidden) {
  const ExactRig r;
  const double table_z = 0.0;
  const Eigen::Vector3d ball(45, 45, 30);
  const double ball_radius = 15;
  RayScene scene;
  scene.AddMesh(Table(table_z));
  scene.AddSphere(ball, ball_radius, {200, 200, 200});
  scene.Commit();
  SimRenderer renderer(r.rig, r.truth);
  renderer.PrepareView(scene);
  const Eigen::Vector3d emitter = r.truth.laser.rotating->axis_point_mm;
  const int width = r.rig.camera.width_px;
  int lit = 0, shadowed = 0;
  for (int step = 150; step <= 240; step += 15) {
    Lighting laser{true, step, true, 1.0};
    Lighting dark{false, step, true, 1.0};
    const std::vector<float> with = renderer.ExpectedSignal(laser), without = renderer.ExpectedSignal(dark);
    const Eigen::Vector4d plane = *r.truth.laser.PlaneAtStep(step);
    for (int v = 0; v < r.rig.camera.height_px; v += 4)
      for (int u = 0; u < width; ++u) {
        Eigen::Vector3d x;
        if (!renderer.SurfacePoint(u, v, &x) || std::abs(x.z() - table_z) > 1e-6) continue;
        if (std::abs(plane.head<3>().dot(x) + plane[3]) > 0.05) continue;  // on the line's centre
        // Does the segment from the table point to the emitter pass through the ball?
        const Eigen::Vector3d d = (emitter - x).normalized();
        const Eigen::Vector3d to_ball = ball - x;
        const double miss = (to_ball - to_ball.dot(d) * d).norm();
        if (std::abs(miss - ball_radius) < 0.05) continue;  // the shadow's edge: float precision decides
        const bool hidden = to_ball.dot(d) > 0 && miss < ball_radius;
        const float laser_light = with[std::size_t(v) * width + u] - without[std::size_t(v) * width + u];
        if (hidden) {
          EXPECT_EQ(laser_light, 0.f) << u << "," << v;
          ++shadowed;
        } else {
          EXPECT_GT(laser_light, 10.f) << u << "," << v;
          ++lit;
        }
      }
  }
  EXPECT_GT(shadowed, 20);
  EXPECT_GT(lit, 200);
}

}  // namespace
}  // namespace colorscan::hw::sim

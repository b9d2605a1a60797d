// Support removal on synthetic frames with known answers (issue 5, step 1): a body of
// revolution standing on the support, whose wall comes down to the support plane, and the same
// body turning with a turntable's platter about its own axis, where it is as static in the
// world as the platter is.
#include <gtest/gtest.h>

#include <iostream>

#include "core/common/errors.h"
#include "core/registration/cloud_geometry.h"
#include "core/registration/support_removal.h"
#include "hardware/sim/builtin_objects.h"
#include "tests/core/registration_fixtures.h"

namespace colorscan::core {
namespace {

using testing_support::Pose;
using testing_support::ViewOf;

const Eigen::Vector3f kViewDir = Eigen::Vector3f(1, 0.3, 0.6).normalized();

// A cylinder of radius 20 mm and height 40 mm standing on z = 0 about (x, y): MakePlinth's
// disc and wall, lifted so the disc is its top.
TriangleMesh Cylinder() {
  TriangleMesh c = hw::sim::MakePlinth(0, 0, 20, 40);
  for (auto& v : c.vertices_mm) v.z() += 40;
  return c;
}

struct LabelledFrame {
  PointCloud points;
  std::size_t object_points = 0;  // the first ones; the support's follow
};

// The cylinder's view at `pose` and the support's view (world) but for what the cylinder stands
// on (no camera sees under it), with normals by PCA over both (so the normals at the wall's foot
// blend with the support's as they do in a scan).
LabelledFrame FrameOf(const TriangleMesh& object, const Eigen::Isometry3d& pose, const PointCloud& support, unsigned seed) {
  LabelledFrame f;
  f.points = Transformed(ViewOf(object, (pose.linear().transpose() * kViewDir.cast<double>()).cast<float>(), 0.5f, 0.01f, seed), pose);
  f.object_points = f.points.size();
  const Eigen::Vector2f axis = pose.translation().head<2>().cast<float>();
  for (std::size_t i = 0; i < support.size(); ++i) {
    if ((support.positions_mm[i].head<2>() - axis).norm() < 20 && support.positions_mm[i].z() > -0.1f) continue;
    f.points.positions_mm.push_back(support.positions_mm[i]);
    f.points.colors.push_back(support.colors[i]);
  }
  EstimateNormals(&f.points, {16, Eigen::Vector3f(kViewDir * 500.0f)});
  return f;
}

struct Kept {
  std::size_t object = 0, object_band = 0, object_band_kept = 0, support = 0, support_total = 0;
};

// Counts what the removal kept of each frame: a kept point is found by walking the frame along
// with the kept points (the removal keeps their order).
Kept CountKept(const std::vector<LabelledFrame>& frames, const std::vector<PointCloud>& kept) {
  Kept k;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    std::size_t next = 0;
    for (std::size_t i = 0; i < frames[f].points.size(); ++i) {
      const Eigen::Vector3f& p = frames[f].points.positions_mm[i];
      const bool was_kept = next < kept[f].size() && kept[f].positions_mm[next] == p;
      next += was_kept;
      const bool object = i < frames[f].object_points, band = object && p.z() < 0.5f;
      k.object += object && was_kept, k.support += !object && was_kept, k.support_total += !object;
      k.object_band += band, k.object_band_kept += band && was_kept;
    }
  }
  return k;
}

std::vector<PointCloud> Points(const std::vector<LabelledFrame>& frames) {
  std::vector<PointCloud> out;
  for (const auto& f : frames) out.push_back(f.points);
  return out;
}

std::size_t ObjectPoints(const std::vector<LabelledFrame>& frames) {
  std::size_t n = 0;
  for (const auto& f : frames) n += f.object_points;
  return n;
}

TEST(SupportRemoval, KeepsTheFootOfAWallStandingOnTheSupport) {
  const PointCloud plinth = ViewOf(hw::sim::MakeRectangle({-80, -80, 0}, {160, 0, 0}, {0, 160, 0}, 40, 40, {90, 90, 90}),
                                   kViewDir, 0.5f, 0.01f, 9);
  std::vector<LabelledFrame> frames;
  for (int f = 0; f < 4; ++f)  // put back 45 mm away each time (where it stood before, all of it would look static)
    frames.push_back(FrameOf(Cylinder(), Pose(50.0 * f, {0, 0, 1}, {45.0 * (f % 2) - 20, 45.0 * (f / 2) - 20, 0}), plinth, f));
  std::vector<PointCloud> kept = Points(frames);
  const SupportModel model = RemoveSupport(&kept);
  ASSERT_TRUE(model.plane.has_value());
  const Kept k = CountKept(frames, kept);
  std::cout << "kept: object " << k.object << " of " << ObjectPoints(frames) << ", its band " << k.object_band_kept << " of "
            << k.object_band << ", support " << k.support << " of " << k.support_total << "\n";
  ASSERT_GT(k.object_band, 300u);  // the wall's points within the 0.5 mm margin of the plane
  EXPECT_GE(double(k.object_band_kept), 0.9 * double(k.object_band));
  EXPECT_GE(double(k.object), 0.99 * double(ObjectPoints(frames)));
  // At most a ring of the support next to the foot (measured: 284 of 395 000 points).
  EXPECT_LE(double(k.support), 0.002 * double(k.support_total));

  // The margin alone (no normal far enough from the plane's, nothing counted as under the
  // object) cuts the whole foot, as before.
  SupportRemovalOptions margin_only;
  margin_only.band_min_normal_angle_deg = 90;
  margin_only.under_object_mm = 0;
  std::vector<PointCloud> cut = Points(frames);
  RemoveSupport(&cut, margin_only);
  EXPECT_EQ(CountKept(frames, cut).object_band_kept, 0u);
}

TEST(SupportRemoval, OnATurntableABodyOfRevolutionAboutTheAxisIsKept) {
  // The platter (top at z = 0, its wall below) and the cylinder both centred on the axis z:
  // turned 22.5 degrees a frame, both cover the same place in the world in every frame.
  const TriangleMesh platter = hw::sim::MakePlinth(0, 0, 48, 30);
  std::vector<LabelledFrame> frames;
  std::vector<Eigen::Isometry3d> platter_from_frame;
  for (int f = 0; f < 6; ++f) {
    const Eigen::Isometry3d turn = Pose(22.5 * f, {0, 0, 1}, {0, 0, 0});
    const PointCloud platter_view = Transformed(ViewOf(platter, (turn.linear().transpose() * kViewDir.cast<double>()).cast<float>(), 0.5f, 0.01f, 20 + f), turn);
    frames.push_back(FrameOf(Cylinder(), turn, platter_view, f));
    platter_from_frame.push_back(turn.inverse());
  }
  std::vector<PointCloud> kept = Points(frames);
  const SupportModel model = RemoveSupport(&kept, {}, platter_from_frame);
  ASSERT_TRUE(model.plane.has_value());
  EXPECT_GT(std::abs((*model.plane)(2)), 0.999);
  const Kept k = CountKept(frames, kept);
  std::cout << "kept: object " << k.object << " of " << ObjectPoints(frames) << ", support " << k.support << " of " << k.support_total << "\n";
  EXPECT_GE(double(k.object), 0.97 * double(ObjectPoints(frames)));  // measured 0.972
  EXPECT_LE(double(k.support), 0.005 * double(k.support_total));

  // Without the platter's motion the body looks like more of the static support and goes.
  std::vector<PointCloud> unaware = Points(frames);
  RemoveSupport(&unaware);
  EXPECT_LT(double(CountKept(frames, unaware).object), 0.2 * double(ObjectPoints(frames)));
}

TEST(SupportRemoval, RefusesPlatterPosesThatDoNotMatchTheFrames) {
  std::vector<PointCloud> frames(3);
  EXPECT_THROW(RemoveSupport(&frames, {}, {Eigen::Isometry3d::Identity()}), InputError);
}

}  // namespace
}  // namespace colorscan::core

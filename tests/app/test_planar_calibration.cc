// Planar boards and Zhang's method: the target files, detection on the simulated rig against
// its ground truth, the closed form on exact projections, the figures of issue 3 on the default
// rig "sim" (24 chessboard views, noise seed 1), and agreement with OpenCV's calibrateCamera
// on the corners detected in OpenCV's own sample photographs (opencv-doc, a real camera).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/calibration/sim_planar_views.h"
#include "core/calibration/camera_refinement.h"
#include "core/calibration/picture_files.h"
#include "core/calibration/planar_detection.h"
#include "core/calibration/planar_target.h"
#include "core/calibration/zhang_calibration.h"
#include "core/camera/camera_model.h"
#include "core/common/errors.h"
#include "hardware/sim/sim_planar_target.h"
#include "hardware/sim/sim_rig_config.h"
#include "tests/app/noise_implied_rms.h"

namespace colorscan {
namespace {

constexpr const char* kSamplePhotographs = "/usr/share/doc/opencv-doc/examples/data";

std::string TargetJson(const std::string& body) {
  return R"({"format": "colorscan-target", "version": 1, )" + body + "}";
}

std::string ParseError(const std::string& body) {
  try {
    core::ParsePlanarTarget(TargetJson(body), "board.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PlanarTargetFile, BuiltInBoardsParseWithTheirPointCounts) {
  EXPECT_EQ(core::PlanarTargetByName("chessboard").Points().size(), 6u * 9u);
  EXPECT_EQ(core::PlanarTargetByName("charuco").Points().size(), 6u * 9u);
  EXPECT_EQ(core::PlanarTargetByName("circles").Points().size(), 11u * 4u);
  const auto circles = core::PlanarTargetByName("circles").Points();
  // OpenCV's asymmetric layout: row 1 shifted by one spacing, neighbours in a row 2 spacings apart.
  EXPECT_DOUBLE_EQ(circles[1].x(), 24.0);
  EXPECT_DOUBLE_EQ(circles[4].x(), 12.0);
  EXPECT_DOUBLE_EQ(circles[4].y(), 12.0);
}

TEST(PlanarTargetFile, ErrorsNameTheField) {
  EXPECT_NE(ParseError(R"("type": "chessboard", "rows": 7, "columns": 10)").find("square_mm"), std::string::npos);
  EXPECT_NE(ParseError(R"("type": "chessbord", "rows": 7, "columns": 10, "square_mm": 20)").find("type"),
            std::string::npos);
  EXPECT_NE(ParseError(R"("type": "charuco", "rows": 7, "columns": 10, "square_mm": 20, "marker_mm": 25,
                           "dictionary": "DICT_5X5_100")")
                .find("marker_mm"),
            std::string::npos);
  EXPECT_NE(ParseError(R"("type": "charuco", "rows": 7, "columns": 10, "square_mm": 20, "marker_mm": 15,
                           "dictionary": "DICT_9X9_1")")
                .find("dictionary"),
            std::string::npos);
  EXPECT_NE(ParseError(R"("type": "asymmetric-circles", "rows": 11, "columns": 4, "spacing_mm": 10,
                           "circle_diameter_mm": 20)")
                .find("circle_diameter_mm"),
            std::string::npos);
  EXPECT_THROW(core::PlanarTargetByName("no-such-board.json"), core::InputError);
}

struct Camera {
  core::CameraIntrinsics intrinsics;
  std::vector<Eigen::Isometry3d> poses;
};

// The default simulated rig's truth, and its camera's pixels of a board point.
struct SimRig {
  hw::sim::SimRigConfig config = hw::sim::DefaultSimRig();
  core::Calibration truth = config.TrueCalibration();
};

// Exact projections of the chessboard's corners under the rig's true camera.
std::vector<core::CalibrationView> ExactViews(const core::CameraIntrinsics& camera, const core::Calibration& truth,
                                              int count) {
  const core::PlanarTarget board = core::PlanarTargetByName("chessboard");
  std::vector<core::CalibrationView> views;
  for (const auto& world_from_target : app::SimPlanarPlacements(board, truth, count)) {
    core::CalibrationView view;
    view.name = "view " + std::to_string(views.size() + 1);
    for (const auto& x : board.Points()) {
      view.x_in_target_mm.push_back(x);
      view.pixels.push_back(core::ProjectToPixel(camera, truth.camera_from_world * (world_from_target * x)));
    }
    views.push_back(view);
  }
  return views;
}

TEST(ZhangMethod, HomographyMapsTheBoardExactly) {
  SimRig rig;
  core::CameraIntrinsics pinhole = rig.truth.camera;
  pinhole.distortion = {0, 0, 0, 0, 0};
  const auto views = ExactViews(pinhole, rig.truth, 3);
  const Eigen::Matrix3d h = core::EstimateHomography(views[1].x_in_target_mm, views[1].pixels);
  for (std::size_t i = 0; i < views[1].pixels.size(); ++i) {
    const Eigen::Vector2d mapped = (h * views[1].x_in_target_mm[i].head<2>().homogeneous()).hnormalized();
    EXPECT_LT((mapped - views[1].pixels[i]).norm(), 1e-6);
  }
}

TEST(ZhangMethod, ClosedFormRecoversAPinholeCameraExactly) {
  SimRig rig;
  core::CameraIntrinsics pinhole = rig.truth.camera;
  pinhole.distortion = {0, 0, 0, 0, 0};
  const auto views = ExactViews(pinhole, rig.truth, 5);
  std::vector<Eigen::Matrix3d> homographies;
  for (const auto& v : views) homographies.push_back(core::EstimateHomography(v.x_in_target_mm, v.pixels));
  const Eigen::Matrix3d k = core::IntrinsicsFromHomographies(homographies, pinhole.width_px, pinhole.height_px);
  EXPECT_NEAR(k(0, 0), pinhole.fx_px, 1e-4 * pinhole.fx_px);
  EXPECT_NEAR(k(1, 1), pinhole.fy_px, 1e-4 * pinhole.fy_px);
  EXPECT_NEAR(k(0, 2), pinhole.cx_px, 0.05);
  EXPECT_NEAR(k(1, 2), pinhole.cy_px, 0.05);
  const Eigen::Isometry3d pose = core::PoseFromHomography(k, homographies[2]);
  const Eigen::Isometry3d truth_pose =
      rig.truth.camera_from_world * app::SimPlanarPlacements(core::PlanarTargetByName("chessboard"), rig.truth, 5)[2];
  EXPECT_LT((pose.translation() - truth_pose.translation()).norm(), 0.05);
}

TEST(ZhangMethod, RefinementRecoversTheDistortedCameraFromExactCorners) {
  SimRig rig;
  core::CameraIntrinsics camera = rig.truth.camera;
  camera.distortion = {-0.12, 0.09, 0.0007, -0.0005, 0.0};  // stronger than the rig's, and tangential
  const auto views = ExactViews(camera, rig.truth, 8);
  core::CameraCalibrationOptions options;
  options.width_px = camera.width_px, options.height_px = camera.height_px;
  const core::CameraCalibrationResult r = core::CalibratePlanarCamera(views, options);
  EXPECT_LT(r.rms_px, 1e-4);
  EXPECT_GT(r.linear_rms_px, 0.1);  // the closed form knows no distortion; the refinement does
  EXPECT_NEAR(r.camera.fx_px, camera.fx_px, 1e-5 * camera.fx_px);
  EXPECT_NEAR(r.camera.cy_px, camera.cy_px, 1e-3);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.camera.distortion[std::size_t(i)], camera.distortion[std::size_t(i)], 1e-5);
}

// The other side of the k3 rule: a k3 the views do measure (exact corners, a k3 moving the
// picture's corners by ~0.6 px) is refined, not held at 0.
TEST(ZhangMethod, RefinementKeepsAK3TheViewsMeasure) {
  SimRig rig;
  core::CameraIntrinsics camera = rig.truth.camera;
  camera.distortion = {-0.12, 0.09, 0.0004, -0.0003, 2.0};
  const auto views = ExactViews(camera, rig.truth, 8);
  core::CameraCalibrationOptions options;
  options.width_px = camera.width_px, options.height_px = camera.height_px;
  const core::CameraCalibrationResult r = core::CalibratePlanarCamera(views, options);
  EXPECT_NEAR(r.camera.distortion[4], 2.0, 0.01);
  EXPECT_GT(r.intrinsics_std[8], 0.0);
}

TEST(ZhangMethod, OneViewIsRefusedWithTheReason) {
  SimRig rig;
  const auto views = ExactViews(rig.truth.camera, rig.truth, 2);
  core::CameraCalibrationOptions options;
  options.width_px = 1280, options.height_px = 1024;
  try {
    core::CalibratePlanarCamera({views[0]}, options);
    FAIL() << "one view accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2 views"), std::string::npos) << e.what();
  }
}

// The reported standard deviations of cx and cy from the exact projections of the chessboard's
// corners at `placements`, plus Gaussian noise of the simulated detection's size (seeded).
std::array<double, 2> PrincipalPointStd(const std::vector<Eigen::Isometry3d>& placements, const core::Calibration& truth) {
  const core::PlanarTarget board = core::PlanarTargetByName("chessboard");
  std::mt19937 random(1);
  std::normal_distribution<double> noise_px(0, 0.0175);
  std::vector<core::CalibrationView> views;
  for (const auto& world_from_target : placements) {
    core::CalibrationView view;
    view.name = "view " + std::to_string(views.size() + 1);
    for (const auto& x : board.Points()) {
      view.x_in_target_mm.push_back(x);
      view.pixels.push_back(core::ProjectToPixel(truth.camera, truth.camera_from_world * (world_from_target * x)) +
                            Eigen::Vector2d(noise_px(random), noise_px(random)));
    }
    views.push_back(view);
  }
  core::CameraCalibrationOptions options;
  options.width_px = truth.camera.width_px, options.height_px = truth.camera.height_px;
  const core::CameraCalibrationResult r = core::CalibratePlanarCamera(views, options);
  return {r.intrinsics_std[2], r.intrinsics_std[3]};
}

// What engineers are often told (tilt 30-45 degrees about both axes, the board near the
// picture's corners) against the plan's 50-60 degree tilts (SimPlanarPlacements), both 24 views:
// on this narrow field (+-12 degrees) the strong tilts fix the principal point better, and
// neither comes near the 0.17 px standard deviation that would meet 0.5 px reliably.
TEST(PlanarPlan, StrongTiltsFixThePrincipalPointBetterThanCornerViewsTiltedLess) {
  SimRig rig;
  const core::PlanarTarget board = core::PlanarTargetByName("chessboard");
  std::vector<app::PlanarPose> corners = {{0, 0, 0, 0, 0}};
  const double corner[4][2] = {{0.3, 0.3}, {-0.3, 0.3}, {-0.3, -0.3}, {0.3, -0.3}};
  for (int c = 0; c < 4; ++c)
    for (double axis_deg : {45.0, 135.0})
      for (double tilt_deg : {40.0, -40.0}) corners.push_back({axis_deg, tilt_deg, 15.0 * c, corner[c][0], corner[c][1]});
  for (double tilt_deg : {45.0, -45.0}) {  // and at the edges, 45 degrees about x or y
    corners.push_back({90, tilt_deg, 0, 0.34, 0}), corners.push_back({90, tilt_deg, 0, -0.34, 0});
    corners.push_back({0, tilt_deg, 0, 0, 0.32}), corners.push_back({0, tilt_deg, 0, 0, -0.32});
  }
  corners.resize(24);
  const auto strong = PrincipalPointStd(app::SimPlanarPlacements(board, rig.truth, 24), rig.truth);
  const auto in_corners = PrincipalPointStd(app::PlanarPlacements(board, rig.truth, corners), rig.truth);
  std::cout << "principal point std, strong tilts: cx " << strong[0] << " cy " << strong[1]
            << " px; 30-45 degrees in the corners: cx " << in_corners[0] << " cy " << in_corners[1] << " px\n";
  EXPECT_LT(strong[0], in_corners[0]);
  EXPECT_LT(strong[1], in_corners[1]);
  EXPECT_GT(std::min(strong[1], in_corners[1]), 0.17);
}

// The largest difference, in pixels of the true camera, between the estimated and the true
// lens distortion over a 33 x 33 grid covering the whole picture (the same ideal ray
// distorted by both models).
double DistortionDifferencePx(const core::CameraIntrinsics& estimate, const core::CameraIntrinsics& truth) {
  double worst = 0;
  for (int a = 0; a <= 32; ++a)
    for (int b = 0; b <= 32; ++b) {
      const Eigen::Vector2d pixel((truth.width_px - 1) * a / 32.0, (truth.height_px - 1) * b / 32.0);
      const Eigen::Vector2d ideal = core::PixelRay(truth, pixel).head<2>();
      const Eigen::Vector2d d = core::Distort(estimate, ideal) - core::Distort(truth, ideal);
      worst = std::max(worst, std::hypot(d.x() * truth.fx_px, d.y() * truth.fy_px));
    }
  return worst;
}

// Renders `count` views of `board` on the default rig and detects them; also the RMS of the
// detections against the true pixels (what the injected noise does to a corner).
struct SimViews {
  std::vector<core::CalibrationView> views;
  double detection_rms_px = 0;
};

SimViews RenderAndDetect(const SimRig& rig, const core::PlanarTarget& board, int count, std::uint64_t seed) {
  hw::sim::PlanarTargetRenderer renderer(rig.config, rig.truth);
  SimViews out;
  double sq = 0;
  std::size_t n = 0;
  for (const auto& placement : app::SimPlanarPlacements(board, rig.truth, count)) {
    const std::string name = "view " + std::to_string(out.views.size() + 1);
    renderer.PrepareView({board, placement});
    const core::PlanarDetection d =
        core::DetectPlanarTarget(renderer.Render(seed * 1000 + out.views.size()), renderer.format(), board, name);
    EXPECT_TRUE(d.accepted) << d.reason;
    if (!d.accepted) continue;
    // A chessboard's corners may come in either of its symmetric orders: each is compared
    // with the nearest true corner.
    for (std::size_t i = 0; i < d.pixels.size(); ++i, ++n) {
      double nearest = 1e300;
      for (const auto& x : board.Points()) nearest = std::min(nearest, (d.pixels[i] - renderer.TruePixel(x)).squaredNorm());
      sq += nearest;
    }
    out.views.push_back(core::ToCalibrationView(name, d));
  }
  out.detection_rms_px = std::sqrt(sq / double(std::max<std::size_t>(n, 1)));
  return out;
}

core::CameraCalibrationResult Calibrate(const SimRig& rig, const SimViews& sim) {
  core::CameraCalibrationOptions options;
  options.width_px = rig.truth.camera.width_px, options.height_px = rig.truth.camera.height_px;
  const core::CameraCalibrationResult r = core::CalibratePlanarCamera(sim.views, options);
  const core::CameraIntrinsics& t = rig.truth.camera;
  std::cout << "detection RMS " << sim.detection_rms_px << " px, calibration RMS " << r.rms_px << " px, coverage "
            << r.coverage << ", fx " << r.camera.fx_px << " +- " << r.intrinsics_std[0] << " (true " << t.fx_px << "), fy "
            << r.camera.fy_px << " +- " << r.intrinsics_std[1] << ", cx " << r.camera.cx_px << " +- " << r.intrinsics_std[2]
            << " (true " << t.cx_px << "), cy " << r.camera.cy_px << " +- " << r.intrinsics_std[3] << " (true " << t.cy_px
            << "), distortion off by up to " << DistortionDifferencePx(r.camera, t) << " px\n";
  return r;
}

// A least-squares fit leaves residuals of sigma * sqrt(1 - parameters / measurements).
void ExpectRmsAsTheNoiseImplies(const SimViews& sim, const core::CameraCalibrationResult& r) {
  std::size_t points = 0;
  for (const auto& v : sim.views) points += v.pixels.size();
  const double implied_px = colorscan::testing::NoiseImpliedRmsPx(sim.detection_rms_px, sim.views.size(), points);
  EXPECT_NEAR(r.rms_px, implied_px, 0.2 * implied_px) << "detection RMS " << sim.detection_rms_px;
}

// The reported standard deviations are honest: the true intrinsics lie within 3 of them.
void ExpectTruthWithinThreeSigma(const core::CameraIntrinsics& t, const core::CameraCalibrationResult& r) {
  const double estimate[4] = {r.camera.fx_px, r.camera.fy_px, r.camera.cx_px, r.camera.cy_px};
  const double truth[4] = {t.fx_px, t.fy_px, t.cx_px, t.cy_px};
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(estimate[i] - truth[i]), 3 * r.intrinsics_std[std::size_t(i)]) << i;
}

// Issue 3's floors on the default rig (24 chessboard views, noise seed 1): focal lengths within
// 0.05 %, distortion within 0.05 px of the truth over the whole picture, RMS within 20 % of
// what the corner noise implies. The principal point's floor (0.5 px) is not met on a planar
// board with this 16 mm lens: it comes with a standard deviation of ~0.4-0.5 px, and the truth
// must lie within 3 of them (docs/calibration.md gives the measured values).
TEST(PlanarOnSim, ChessboardMeetsTheFocalDistortionAndRmsFloors) {
  SimRig rig;
  const SimViews sim = RenderAndDetect(rig, core::PlanarTargetByName("chessboard"), 24, 1);
  ASSERT_EQ(sim.views.size(), 24u);
  EXPECT_LT(sim.detection_rms_px, 0.025);  // the smoothed corner refinement (planar_detection.cc)
  const core::CameraCalibrationResult r = Calibrate(rig, sim);
  const core::CameraIntrinsics& t = rig.truth.camera;
  EXPECT_LT(std::abs(r.camera.fx_px / t.fx_px - 1), 0.0005) << r.camera.fx_px << " vs " << t.fx_px;
  EXPECT_LT(std::abs(r.camera.fy_px / t.fy_px - 1), 0.0005) << r.camera.fy_px << " vs " << t.fy_px;
  EXPECT_LT(DistortionDifferencePx(r.camera, t), 0.05);
  ExpectRmsAsTheNoiseImplies(sim, r);
  ExpectTruthWithinThreeSigma(t, r);
  EXPECT_GT(r.coverage, 0.9);
  for (const auto& v : r.views) EXPECT_FALSE(v.flagged) << v.name;
}

// k3 trades with k1 and k2 in this narrow field: it is held at 0 (its standard deviation
// reported as 0) because the views do not measure it.
TEST(PlanarOnSim, ChessboardViewsOfANarrowFieldHoldK3AtZero) {
  SimRig rig;
  const SimViews sim = RenderAndDetect(rig, core::PlanarTargetByName("chessboard"), 8, 4);
  ASSERT_EQ(sim.views.size(), 8u);
  const core::CameraCalibrationResult r = Calibrate(rig, sim);
  EXPECT_EQ(r.camera.distortion[4], 0.0);
  EXPECT_EQ(r.intrinsics_std[8], 0.0);
  EXPECT_GT(r.intrinsics_std[5], 0.0);  // k2 is still refined
}

// ChArUco, 24 views, noise seed 2: its corners refined as the chessboard's once the markers are
// painted out (planar_detection.cc). Met: the focal lengths (0.043 %) and the RMS. Not met, and
// not asserted (docs/calibration.md): the principal point (1.5 px off) and the distortion
// (0.18 px); the two grazing views' corners keep a bias (0.06 and 0.14 px), so fx lies 4 of its
// reported standard deviations from the truth.
TEST(PlanarOnSim, CharucoMeetsTheFocalAndRmsFloors) {
  SimRig rig;
  const SimViews sim = RenderAndDetect(rig, core::PlanarTargetByName("charuco"), 24, 2);
  ASSERT_EQ(sim.views.size(), 24u);
  EXPECT_LT(sim.detection_rms_px, 0.05);  // 0.166 px with the markers left in (16 views)
  const core::CameraCalibrationResult r = Calibrate(rig, sim);
  const core::CameraIntrinsics& t = rig.truth.camera;
  EXPECT_LT(std::abs(r.camera.fx_px / t.fx_px - 1), 0.0005) << r.camera.fx_px << " vs " << t.fx_px;
  EXPECT_LT(std::abs(r.camera.fy_px / t.fy_px - 1), 0.0005) << r.camera.fy_px << " vs " << t.fy_px;
  ExpectRmsAsTheNoiseImplies(sim, r);
}

// The asymmetric circle grid, 24 views (tilted 0.6 times as much), noise seed 3.
TEST(PlanarOnSim, CircleGridCalibratesWithinItsReportedUncertainty) {
  SimRig rig;
  const SimViews sim = RenderAndDetect(rig, core::PlanarTargetByName("circles"), 24, 3);
  ASSERT_EQ(sim.views.size(), 24u);
  EXPECT_LT(sim.detection_rms_px, 0.3);  // every centre matched to its own true pixel
  const core::CameraCalibrationResult r = Calibrate(rig, sim);
  ExpectRmsAsTheNoiseImplies(sim, r);
  ExpectTruthWithinThreeSigma(rig.truth.camera, r);
}

TEST(PlanarOnSim, ABoardPartlyOutOfViewIsRefusedNamingTheView) {
  SimRig rig;
  const core::PlanarTarget board = core::PlanarTargetByName("chessboard");
  hw::sim::PlanarTargetRenderer renderer(rig.config, rig.truth);
  Eigen::Isometry3d placement = app::SimPlanarPlacements(board, rig.truth, 2)[0];
  // Slide the board sideways along its own x axis by 60 % of its width: part of it leaves the picture.
  placement = placement * Eigen::Translation3d(0.6 * board.Extent()[1], 0, 0);
  renderer.PrepareView({board, placement});
  const core::PlanarDetection d = core::DetectPlanarTarget(renderer.Render(7), renderer.format(), board, "view 7");
  EXPECT_FALSE(d.accepted);
  EXPECT_EQ(d.reason.rfind("view 7: ", 0), 0u) << d.reason;
  // A ChArUco board in the same place is still usable: its corners are known by their markers.
  const core::PlanarTarget charuco = core::PlanarTargetByName("charuco");
  renderer.PrepareView({charuco, placement});
  const core::PlanarDetection c = core::DetectPlanarTarget(renderer.Render(8), renderer.format(), charuco, "view 8");
  EXPECT_TRUE(c.accepted) << c.reason;
  EXPECT_LT(c.pixels.size(), charuco.Points().size());
  for (std::size_t i = 0; i < c.pixels.size(); ++i)
    EXPECT_LT((c.pixels[i] - renderer.TruePixel(c.x_in_target_mm[i])).norm(), 0.5) << "corner id " << c.ids[i];
}

// OpenCV's sample photographs left01..left09.jpg: one real camera, a 9 x 6 inner-corner board.
std::vector<core::CalibrationView> SamplePhotographViews(int* width, int* height) {
  const core::PlanarTarget board = core::PlanarTargetByName("chessboard");
  std::vector<core::CalibrationView> views;
  for (int i = 1; i <= 9; ++i) {
    const std::string file = std::string(kSamplePhotographs) + "/left0" + std::to_string(i) + ".jpg";
    const core::Image8 picture = core::ReadPictureRgb(file);
    *width = picture.width, *height = picture.height;
    const core::PlanarDetection d = core::DetectPlanarTarget(picture, core::PixelFormat::kRgb8, board, file);
    if (d.accepted) views.push_back(core::ToCalibrationView(file, d));
  }
  return views;
}

TEST(PlanarOnPhotographs, AgreesWithOpenCvsCalibrateCameraOnTheSameCorners) {
  int width = 0, height = 0;
  const auto views = SamplePhotographViews(&width, &height);
  ASSERT_GE(views.size(), 8u) << "OpenCV's sample photographs (package opencv-doc) in " << kSamplePhotographs;
  core::CameraCalibrationOptions options;
  options.width_px = width, options.height_px = height;
  const core::CameraCalibrationResult ours = core::CalibratePlanarCamera(views, options);

  std::vector<std::vector<cv::Point3f>> objects;
  std::vector<std::vector<cv::Point2f>> images;
  for (const auto& v : views) {
    objects.emplace_back(), images.emplace_back();
    for (std::size_t i = 0; i < v.pixels.size(); ++i) {
      objects.back().emplace_back(float(v.x_in_target_mm[i].x()), float(v.x_in_target_mm[i].y()), 0.f);
      images.back().emplace_back(float(v.pixels[i].x()), float(v.pixels[i].y()));
    }
  }
  cv::Mat k, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  // The same model: k3 held at 0 when ours found the photographs do not measure it.
  const int flags = ours.intrinsics_std[8] == 0 ? cv::CALIB_FIX_K3 : 0;
  const double cv_rms = cv::calibrateCamera(objects, images, cv::Size(width, height), k, dist, rvecs, tvecs, flags,
                                            cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 300, 1e-14));
  core::CameraIntrinsics theirs = ours.camera;
  theirs.fx_px = k.at<double>(0, 0), theirs.fy_px = k.at<double>(1, 1);
  theirs.cx_px = k.at<double>(0, 2), theirs.cy_px = k.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) theirs.distortion[std::size_t(i)] = dist.at<double>(i);
  std::cout << views.size() << " photographs: ours fx " << ours.camera.fx_px << " fy " << ours.camera.fy_px << " cx "
            << ours.camera.cx_px << " cy " << ours.camera.cy_px << " RMS " << ours.rms_px << "; calibrateCamera fx "
            << theirs.fx_px << " fy " << theirs.fy_px << " cx " << theirs.cx_px << " cy " << theirs.cy_px << " RMS " << cv_rms
            << "; distortion apart by up to " << DistortionDifferencePx(ours.camera, theirs) << " px"
            << (flags ? " (k3 held at 0 by both)" : " (k3 refined by both)") << "\n";
  EXPECT_NEAR(ours.rms_px, cv_rms, 1e-3 * cv_rms);
  EXPECT_NEAR(ours.camera.fx_px, theirs.fx_px, 1e-3 * theirs.fx_px);
  EXPECT_NEAR(ours.camera.fy_px, theirs.fy_px, 1e-3 * theirs.fy_px);
  EXPECT_NEAR(ours.camera.cx_px, theirs.cx_px, 0.5);
  EXPECT_NEAR(ours.camera.cy_px, theirs.cy_px, 0.5);
  EXPECT_LT(DistortionDifferencePx(ours.camera, theirs), 0.1);
  EXPECT_LT(ours.rms_px, 0.5);  // a real camera and board, well detected
}

}  // namespace
}  // namespace colorscan

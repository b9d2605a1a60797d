// One step beyond the stock fake camera: the simulated rig's own pictures are served through
// libaravis's fake-camera API as a real GigE Vision camera on loopback, and a whole scan runs
// through the real Aravis backend (software trigger, BayerRG8 1280x1024 over GVSP). Its points
// are checked against the simulator's ground truth like any simulated scan, and against a
// direct simulated scan of the same frame.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/io/ply.h"
#include "hardware/aravis/aravis_camera.h"
#include "hardware/aravis/fake_gv_camera.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/sanitizer_build.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct ScanOutcome {
  core::SurfaceAccuracy accuracy;
  std::size_t points = 0;
};

// Every 6th step: 65 laser pictures, enough surface for the figures and a quicker test.
constexpr int kStride = 6;

ScanOutcome ScanInto(hw::Rig& rig, const std::string& dir) {
  fs::remove_all(dir);
  PrepareOutputDirectory(dir, false);
  ScanOptions options;
  options.frames = 1;
  options.project_dir = dir;
  options.frame.step_stride = kStride;
  core::SilentProgress progress;
  ScanProject(rig, rig.simulation->true_calibration(), rig.name, "simulator truth", options, progress);
  const core::PointCloud frame = core::ReadPly(dir + "/frames/frame_000.ply");
  const GroundTruth truth = ReadGroundTruth(dir + "/ground_truth");
  ScanOutcome outcome{MeasureFrame(frame, truth, 0), frame.size()};
  fs::remove_all(dir);
  return outcome;
}

TEST(ScanThroughAravis, PointsLieOnTheTrueSurfaceAsCloselyAsADirectSimulatedScan) {
  const std::string base = (fs::temp_directory_path() / ("colorscan_aravis_scan_" + std::to_string(::getpid()))).string();
  // sim:ideal: the floors of test_scan_end_to_end are the scanner's own (no speckle).
  hw::Rig rig = hw::OpenRig(testing_support::SimRigSpec("sim:ideal"));
  const ScanOutcome direct = ScanInto(rig, base + "_direct");

  // The simulated world now answers GigE Vision triggers on 127.0.0.1.
  std::shared_ptr<hw::sim::SimWorld> world = rig.simulation;
  std::atomic<int> served{0};
  hw::aravis::FakeGvCameraOptions fake;
  fake.serial = "CSSIM01";
  fake.source = [world, &served](int width, int height, const std::string& format, double exposure_us) {
    ++served;
    if (width != world->rig().camera.width_px || height != world->rig().camera.height_px || format != "BayerRG8")
      return core::Image8();  // a wrong setting shows as a black picture and fails the test
    return world->TakePicture(exposure_us);
  };
  hw::aravis::FakeGvCamera camera_server(fake);
  hw::aravis::AravisCameraOptions camera;
  camera.device = "127.0.0.1";
  camera.pixel_format = "BayerRG8";
  camera.width_px = world->rig().camera.width_px;
  camera.height_px = world->rig().camera.height_px;
  camera.exposure_us = world->rig().camera.exposure_us;
  camera.gain = 0;
  camera.trigger = "software";
  rig.camera = std::make_unique<hw::aravis::AravisCamera>(camera);
  auto* aravis = static_cast<hw::aravis::AravisCamera*>(rig.camera.get());
  const ScanOutcome via_gige = ScanInto(rig, base + "_gige");
  RecordProperty("direct_surface_rms_mm", std::to_string(direct.accuracy.surface_rms_mm));
  RecordProperty("gige_surface_rms_mm", std::to_string(via_gige.accuracy.surface_rms_mm));

  const std::uint64_t pictures = 1 + (rig.sweep.step_count + kStride - 1) / kStride;  // color + laser
  const hw::aravis::CameraStats& stats = aravis->stats();
  EXPECT_EQ(stats.pictures, pictures);
  // A 1.3 MB picture is larger than the default socket buffer (net.core.rmem_max): on a busy
  // machine an occasional picture loses packets. The scan retried it; no picture went missing
  // without being reported (every gap in the frame ids is a reported failure).
  RecordProperty("incomplete_pictures_retried", std::to_string(stats.incomplete + stats.timeouts));
  EXPECT_LE(stats.incomplete + stats.timeouts, pictures / 10);
  EXPECT_LE(stats.frame_id_gaps, stats.incomplete + stats.timeouts);
  EXPECT_GE(std::uint64_t(served.load()), pictures);
  // The same floors as the direct scan (test_scan_end_to_end), and no worse than it beyond
  // the noise of two independent renderings.
  EXPECT_LE(via_gige.accuracy.surface_rms_mm, 0.05);
  EXPECT_LE(via_gige.accuracy.surface_p95_mm, 0.12);
  EXPECT_LE(via_gige.accuracy.color_rmse, 8.0);
  EXPECT_NEAR(via_gige.accuracy.surface_rms_mm, direct.accuracy.surface_rms_mm, 0.005);
  EXPECT_NEAR(double(via_gige.points), double(direct.points), 0.01 * double(direct.points));
  EXPECT_FALSE(rig.laser->IsOn());
}

// Pictures that lose packets on the way (the fake drops a fifth of them and never resends) are
// reported as retryable errors, promptly, and the camera keeps working.
TEST(ScanThroughAravis, PicturesWithDroppedPacketsAreReportedAsIncomplete) {
  hw::aravis::FakeGvCameraOptions fake;
  fake.serial = "CSDROP01";
  fake.lost_packet_ratio = 0.2;
  hw::aravis::FakeGvCamera camera_server(fake);
  hw::aravis::AravisCameraOptions options;
  options.device = "127.0.0.1";
  options.pixel_format = "Mono8";
  options.width_px = 512;
  options.height_px = 512;
  options.packet_size_bytes = 1500;  // about 175 packets per picture: every one loses some
  hw::aravis::AravisCamera camera(options);
  int incomplete = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 5; ++i) {
    try {
      camera.Grab(3000ms);
    } catch (const hw::CameraTimeoutError& e) {
      ++incomplete;
      EXPECT_FALSE(camera.ControlLost()) << e.what();
    }
  }
  EXPECT_EQ(incomplete, 5);
  EXPECT_EQ(camera.stats().pictures, 0u);
  EXPECT_GE(camera.stats().incomplete + camera.stats().timeouts, 5u);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 20s);
}

// A hardware trigger (here Line0, which nothing on loopback can fire) waits for the line; the
// trigger pulse (a GPIO output on a real rig) is sent once per picture, after stale pictures
// are dropped, and a picture that never comes is a timeout, not a hang.
TEST(ScanThroughAravis, AHardwareTriggerPulseIsSentForEachPicture) {
  hw::aravis::FakeGvCameraOptions fake;
  fake.serial = "CSTRIG01";
  hw::aravis::FakeGvCamera camera_server(fake);
  hw::aravis::AravisCameraOptions options;
  options.device = "127.0.0.1";
  options.pixel_format = "Mono8";
  options.width_px = 128;
  options.height_px = 128;
  options.trigger = "Line0";
  hw::aravis::AravisCamera camera(options);
  int pulses = 0;
  camera.SetTriggerPulse([&] { ++pulses; });
  for (int i = 0; i < 3; ++i) EXPECT_THROW(camera.Grab(200ms), hw::CameraTimeoutError);
  EXPECT_EQ(pulses, 3);
  EXPECT_EQ(camera.stats().timeouts, 3u);
}

}  // namespace
}  // namespace colorscan::app

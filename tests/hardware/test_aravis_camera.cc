// The Aravis backend against a real GigE Vision peer: libaravis's fake camera served on
// loopback by colorscan-fake-camera in a child process. Opening by address, GenICam features
// (with the fake's older ExposureTimeAbs/GainRaw behind Aravis's fallbacks), 100 streamed
// frames checked against the pattern the fake sends, software and hardware trigger, color
// formats, and the camera killed mid-stream: reported within 10 s, no hang.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>

#include "core/common/errors.h"
#include "hardware/aravis/aravis_camera.h"
#include "hardware/aravis/aravis_discovery.h"
#include "tests/hardware/fake_camera_process.h"
#include "tests/sanitizer_build.h"

namespace colorscan::hw::aravis {
namespace {

using namespace std::chrono_literals;

// A picture is due well within 2 s on loopback; longer under a sanitizer (tests/sanitizer_build.h).
constexpr std::chrono::milliseconds kGrabTimeout = 2000ms * testing_support::kSanitizerSlowdown;
using Clock = std::chrono::steady_clock;

const char* const kSerial = "CSTEST01";

class AravisCameraTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fake_ = new testing::FakeCameraProcess(COLORSCAN_FAKE_CAMERA, kSerial); }
  static void TearDownTestSuite() {
    const pid_t pid = fake_->pid();
    delete fake_;
    // Nothing is left behind: the child was reaped.
    if (pid > 0) {
      EXPECT_NE(::kill(pid, 0), 0);
    }
  }
  static AravisCameraOptions Mono(int width, int height) {
    AravisCameraOptions o;
    o.device = "127.0.0.1";
    o.pixel_format = "Mono8";
    o.width_px = width;
    o.height_px = height;
    o.exposure_us = 10000;
    o.gain = 0;
    return o;
  }
  static testing::FakeCameraProcess* fake_;
};

testing::FakeCameraProcess* AravisCameraTest::fake_ = nullptr;

TEST_F(AravisCameraTest, DiscoveryListsTheCamera) {
  bool found = false;
  for (const CameraInfo& c : ListCameras())
    if (c.serial == kSerial) {
      found = true;
      EXPECT_EQ(c.address, "127.0.0.1");
      EXPECT_EQ(c.vendor, "Aravis");
      EXPECT_EQ(c.protocol, "GigEVision");
    }
  EXPECT_TRUE(found);
}

TEST_F(AravisCameraTest, OpensByAddressAndSetsFeatures) {
  AravisCameraOptions o = Mono(640, 480);
  o.offset_x_px = 16;
  o.offset_y_px = 8;
  o.exposure_us = 20000;
  o.gain = 2;
  AravisCamera camera(o);
  EXPECT_EQ(camera.WidthPx(), 640);
  EXPECT_EQ(camera.HeightPx(), 480);
  EXPECT_DOUBLE_EQ(camera.ExposureUs(), 20000);  // ExposureTimeAbs on this camera
  EXPECT_DOUBLE_EQ(camera.Gain(), 2);            // GainRaw on this camera
  EXPECT_GT(camera.PacketSizeBytes(), 0);        // negotiated
  camera.SetExposureUs(5000);
  EXPECT_DOUBLE_EQ(camera.ExposureUs(), 5000);
  EXPECT_THROW(camera.SetExposureUs(0), core::InputError);
  const Picture p = camera.Grab(kGrabTimeout);
  EXPECT_EQ(p.image.width, 640);
  EXPECT_EQ(p.image.height, 480);
}

TEST_F(AravisCameraTest, RefusesAValueTheCameraDoesNotAllow) {
  AravisCameraOptions o = Mono(4000, 480);  // the fake's sensor is 2048 wide
  try {
    AravisCamera camera(o);
    FAIL() << "accepted a width beyond the sensor";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("region"), std::string::npos) << e.what();
  }
}

// Aravis's fake sends a diagonal ramp: pixel (x, y) of frame f is (x + y + f) mod 255, scaled
// by 1 + gain + log10(exposure_us / 10000), which is 1 at gain 0 and 10 ms.
// 256 x 256 pictures fit the default socket buffer (net.core.rmem_max, 208 KB), so a busy test
// machine does not lose packets the fake never resends.
TEST_F(AravisCameraTest, Streams100FramesWithoutGapsInTheKnownPattern) {
  AravisCameraOptions o = Mono(256, 256);
  o.trigger = "free-run";
  o.frame_rate_hz = 50.0 / testing_support::kSanitizerSlowdown;
  AravisCamera camera(o);
  std::uint64_t last_id = 0;
  int last_phase = -1;
  int wrong_pixels = 0;
  for (int i = 0; i < 100; ++i) {
    const Picture p = camera.Grab(kGrabTimeout);
    ASSERT_EQ(p.image.width, 256);
    ASSERT_EQ(p.image.height, 256);
    ASSERT_EQ(p.image.channels, 1);
    ASSERT_EQ(p.format, core::PixelFormat::kMono8);
    if (i > 0) {
      EXPECT_EQ(p.frame_id, last_id + 1) << "frame " << i;
    }
    last_id = p.frame_id;
    const int phase = p.image.at(0, 0);
    if (last_phase >= 0) {
      EXPECT_EQ(phase, (last_phase + 1) % 255) << "frame " << i;
    }
    last_phase = phase;
    for (int y = 0; y < 256; y += 3)
      for (int x = 0; x < 256; x += 2) wrong_pixels += p.image.at(x, y) != (x + y + phase) % 255;
    EXPECT_GT(p.timestamp_ns, 0u);
  }
  EXPECT_EQ(wrong_pixels, 0);
  EXPECT_EQ(camera.stats().frame_id_gaps, 0u);
  EXPECT_EQ(camera.stats().incomplete, 0u);
  EXPECT_EQ(camera.stats().pictures, 100u);
}

TEST_F(AravisCameraTest, SoftwareTriggerDeliversOnePicturePerTrigger) {
  AravisCamera camera(Mono(256, 256));
  std::uint64_t last_id = 0;
  for (int i = 0; i < 20; ++i) {
    const Picture p = camera.Grab(kGrabTimeout);
    if (i > 0) {
      EXPECT_EQ(p.frame_id, last_id + 1);
    }
    last_id = p.frame_id;
  }
  EXPECT_EQ(camera.stats().pictures, 20u);
}

TEST_F(AravisCameraTest, AHardwareTriggerThatNeverComesIsATimeout) {
  AravisCameraOptions o = Mono(256, 256);
  o.trigger = "Line0";
  AravisCamera camera(o);
  const auto start = Clock::now();
  EXPECT_THROW(camera.Grab(300ms), CameraTimeoutError);
  EXPECT_LT(Clock::now() - start, 2s);
  EXPECT_EQ(camera.stats().timeouts, 1u);
}

TEST_F(AravisCameraTest, ColorFormatsAreDemosaicedToRgb) {
  AravisCameraOptions o = Mono(320, 240);
  o.pixel_format = "BayerGR8";
  {
    AravisCamera camera(o);
    const Picture p = camera.Grab(kGrabTimeout);
    EXPECT_EQ(p.format, core::PixelFormat::kRgb8);
    EXPECT_EQ(p.image.channels, 3);
  }
  o.pixel_format = "BayerRG8";  // kept as a mosaic for the pipeline unless asked
  {
    AravisCamera camera(o);
    EXPECT_EQ(camera.Grab(kGrabTimeout).format, core::PixelFormat::kBayerRG8);
  }
  o.demosaic_all = true;
  {
    AravisCamera camera(o);
    EXPECT_EQ(camera.Grab(kGrabTimeout).format, core::PixelFormat::kRgb8);
  }
}

// Last: it kills the camera.
TEST_F(AravisCameraTest, ZKillingTheCameraMidStreamIsReportedWithinTenSecondsAndItCanBeReopened) {
  AravisCameraOptions o = Mono(256, 256);
  o.trigger = "free-run";
  o.frame_rate_hz = 50.0 / testing_support::kSanitizerSlowdown;
  auto camera = std::make_unique<AravisCamera>(o);
  for (int i = 0; i < 5; ++i) camera->Grab(kGrabTimeout);
  const auto killed = Clock::now();
  fake_->Kill();
  std::chrono::steady_clock::duration first_error{}, lost_after{};
  bool errored = false, lost = false;
  while (Clock::now() - killed < 12s && !lost) {
    try {
      camera->Grab(500ms);
    } catch (const CameraLostError&) {
      lost = true;
      lost_after = Clock::now() - killed;
    } catch (const CameraTimeoutError&) {
      // a picture that never came: reported, the scan may retry
    }
    if (!errored && Clock::now() - killed > 0s) {
      errored = camera->stats().timeouts > 0 || lost;
      if (errored) first_error = Clock::now() - killed;
    }
  }
  EXPECT_TRUE(errored);
  EXPECT_LT(first_error, 10s);
  EXPECT_TRUE(lost) << "control-lost was not reported within 12 s";
  EXPECT_LT(lost_after, 10s);
  RecordProperty("first_error_ms", std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(first_error).count()));
  RecordProperty("control_lost_ms", std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(lost_after).count()));
  const auto closing = Clock::now();
  camera.reset();
  EXPECT_LT(Clock::now() - closing, 15s);
  fake_->Stop();
  // The camera comes back (restarted): opening it again works, as a scan's reconnect does.
  delete fake_;
  fake_ = new testing::FakeCameraProcess(COLORSCAN_FAKE_CAMERA, kSerial);
  AravisCamera again(Mono(256, 256));
  const Picture p = again.Grab(kGrabTimeout);
  EXPECT_EQ(p.image.width, 256);
}

}  // namespace
}  // namespace colorscan::hw::aravis

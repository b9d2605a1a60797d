// Laser safety (docs ARCHITECTURE.md): the laser is on only while a laser picture is being
// taken, on every path out of a scan: normal end, a camera timeout (retried), a lost camera,
// a stepper fault, cancel, pause, a stalled controlling thread (the watchdog) and an interlock
// that opens. And the alignment mode's confirmation and timeout. Runs the scan sequence on
// the simulated rig with observing wrappers around its devices.
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <thread>

#include "app/scan/scan_session.h"
#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/safety/alignment_mode.h"
#include "hardware/sim/sim_world.h"
#include "wait_until_off.h"

namespace colorscan::hw {
namespace {

using namespace std::chrono_literals;

using testing_support::WaitUntilOff;

// The stalls below happen in the first laser picture (grab 1; grab 0 is the color picture, laser
// off): the scan kicks the watchdog, turns the laser on and grabs, so the stall is the only time
// the laser is on without a kick. In a later picture, an earlier one's rendering with the laser
// on (over 1 s under ThreadSanitizer on a loaded machine) could trip the watchdog first; the
// frame then fails before the stall, which never happens.
constexpr int kFirstLaserPicture = 1;

// What the camera saw at each grab: the laser and the filter at that moment.
struct GrabRecord {
  bool laser_on;
  bool filter_closed;
};

// A camera that forwards to the simulated one, records the device state at each grab and
// can fail or stall on chosen grabs.
class ObservedCamera final : public Camera {
 public:
  ObservedCamera(Camera& inner, Laser& laser, Filter& filter) : inner_(inner), laser_(laser), filter_(filter) {}
  std::string Id() const override { return inner_.Id(); }
  int WidthPx() const override { return inner_.WidthPx(); }
  int HeightPx() const override { return inner_.HeightPx(); }
  double ExposureUs() const override { return inner_.ExposureUs(); }
  void SetExposureUs(double us) override { inner_.SetExposureUs(us); }
  Picture Grab(std::chrono::milliseconds timeout) override {
    const int index = grabs_++;
    records.push_back({laser_.IsOn(), filter_.CurrentPosition() == Filter::Position::kClosed});
    if (fault) fault(index);
    return inner_.Grab(timeout);
  }
  std::function<void(int grab_index)> fault;  // may throw or sleep
  std::vector<GrabRecord> records;

 private:
  Camera& inner_;
  Laser& laser_;
  Filter& filter_;
  int grabs_ = 0;
};

class ObservedStepper final : public Stepper {
 public:
  ObservedStepper(Stepper& inner, Laser& laser) : inner_(inner), laser_(laser) {}
  void MoveTo(int step) override {
    laser_on_while_moving += laser_.IsOn();
    if (fault_at_move >= 0 && moves_++ == fault_at_move) throw core::RuntimeError("stepper: driver fault (test)");
    inner_.MoveTo(step);
  }
  int CurrentStep() const override { return inner_.CurrentStep(); }
  int laser_on_while_moving = 0;
  int fault_at_move = -1;

 private:
  Stepper& inner_;
  Laser& laser_;
  int moves_ = 0;
};

// Non-owning forwarders, so each test builds its own rig around one simulated world.
class LaserRef final : public Laser {
 public:
  explicit LaserRef(Laser& l) : l_(l) {}
  void SetOn(bool on) override {
    turned_on += on;
    l_.SetOn(on);
  }
  bool IsOn() const override { return l_.IsOn(); }
  std::atomic<int> turned_on{0};  // SetOn(true) calls: a trip must be the last time it rises

 private:
  Laser& l_;
};
class FilterRef final : public Filter {
 public:
  explicit FilterRef(Filter& f) : f_(f) {}
  void MoveTo(Position p) override { f_.MoveTo(p); }
  Position CurrentPosition() const override { return f_.CurrentPosition(); }

 private:
  Filter& f_;
};

class CancelAfter final : public core::Progress {
 public:
  explicit CancelAfter(std::size_t steps) : steps_(steps) {}
  void Report(const std::string& stage, std::size_t done, std::size_t) override {
    if (stage == "laser sweep" && done >= steps_) RequestCancel();
  }

 private:
  std::size_t steps_;
};

class LaserSafety : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim_ = new Rig(OpenRig("sim"));
    sim_->positioner->PlaceForFrame(0);
  }
  static void TearDownTestSuite() { delete sim_; }

  void SetUp() override {
    sim_->laser->SetOn(false);
    rig_.name = "observed-sim";
    auto laser = std::make_unique<LaserRef>(*sim_->laser);
    laser_ = laser.get();
    rig_.laser = std::move(laser);
    rig_.filter = std::make_unique<FilterRef>(*sim_->filter);
    auto camera = std::make_unique<ObservedCamera>(*sim_->camera, *sim_->laser, *sim_->filter);
    camera_ = camera.get();
    rig_.camera = std::move(camera);
    auto stepper = std::make_unique<ObservedStepper>(*sim_->laser_stepper, *sim_->laser);
    stepper_ = stepper.get();
    rig_.laser_stepper = std::move(stepper);
    rig_.sweep = sim_->sweep;
    options_.step_stride = 39;  // 10 laser pictures: the paths, not the points, are under test
    options_.grab_timeout = 1000ms;
  }

  core::OrganizedFrame Scan(core::Progress& progress, bool* cancelled) {
    return app::ScanFrame(rig_, sim_->simulation->true_calibration(), options_, progress, cancelled);
  }
  // The message of the core::RuntimeError that ends the frame, or "(completed)".
  std::string ScanFailure() {
    core::SilentProgress progress;
    bool cancelled = false;
    try {
      Scan(progress, &cancelled);
    } catch (const core::RuntimeError& e) {
      return e.what();
    }
    return "(completed)";
  }
  int LaserPictures() const {
    int n = 0;
    for (const auto& r : camera_->records) n += r.filter_closed;
    return n;
  }

  static Rig* sim_;
  Rig rig_;
  LaserRef* laser_ = nullptr;
  ObservedCamera* camera_ = nullptr;
  ObservedStepper* stepper_ = nullptr;
  app::FrameScanOptions options_;
};

Rig* LaserSafety::sim_ = nullptr;

TEST_F(LaserSafety, TheLaserIsOnOnlyForLaserPictures) {
  core::SilentProgress progress;
  bool cancelled = true;
  const core::OrganizedFrame frame = Scan(progress, &cancelled);
  EXPECT_FALSE(cancelled);
  ASSERT_EQ(camera_->records.size(), 11u);  // one color picture, ten laser pictures
  EXPECT_FALSE(camera_->records[0].laser_on);
  EXPECT_FALSE(camera_->records[0].filter_closed);
  for (std::size_t i = 1; i < camera_->records.size(); ++i) {
    EXPECT_TRUE(camera_->records[i].laser_on) << i;
    EXPECT_TRUE(camera_->records[i].filter_closed) << i;
  }
  EXPECT_EQ(stepper_->laser_on_while_moving, 0);
  EXPECT_FALSE(rig_.laser->IsOn());
  EXPECT_GT(frame.ToPointCloud().size(), 1000u);
}

TEST_F(LaserSafety, DarkPicturesAreTakenWithTheLaserOffAndTheFilterClosed) {
  options_.dark_pictures = true;
  core::SilentProgress progress;
  bool cancelled = true;
  const core::OrganizedFrame frame = Scan(progress, &cancelled);
  ASSERT_EQ(camera_->records.size(), 21u);  // color, then laser and dark per step
  for (std::size_t i = 1; i < camera_->records.size(); ++i) {
    EXPECT_TRUE(camera_->records[i].filter_closed) << i;
    EXPECT_EQ(camera_->records[i].laser_on, i % 2 == 1) << i;
  }
  EXPECT_FALSE(rig_.laser->IsOn());
  EXPECT_GT(frame.ToPointCloud().size(), 1000u);  // the laser line survives the subtraction
}

TEST_F(LaserSafety, ACameraTimeoutIsRetriedAndTheFrameCompletes) {
  camera_->fault = [](int grab) {
    if (grab == 3) throw CameraTimeoutError("camera: no picture within 1000 ms (test)");
  };
  core::SilentProgress progress;
  bool cancelled = true;
  Scan(progress, &cancelled);
  EXPECT_FALSE(cancelled);
  EXPECT_EQ(camera_->records.size(), 12u);  // the failed grab was taken again
  EXPECT_EQ(LaserPictures(), 11);
  EXPECT_FALSE(rig_.laser->IsOn());
}

TEST_F(LaserSafety, PersistentTimeoutsFailTheFrameWithTheLaserOff) {
  camera_->fault = [](int grab) {
    if (grab >= 3) throw CameraTimeoutError("camera: no picture within 1000 ms (test)");
  };
  core::SilentProgress progress;
  bool cancelled = false;
  EXPECT_THROW(Scan(progress, &cancelled), CameraTimeoutError);
  EXPECT_EQ(camera_->records.size(), 3u + 1u + std::size_t(options_.grab_retries));
  EXPECT_FALSE(rig_.laser->IsOn());
}

// Without a way to reopen the camera (rig.reopen_camera empty) the frame fails at once.
TEST_F(LaserSafety, ALostCameraIsNotRetriedAndTheLaserIsOff) {
  camera_->fault = [](int grab) {
    if (grab == 4) throw CameraLostError("camera: control of the camera was lost (test)");
  };
  core::SilentProgress progress;
  bool cancelled = false;
  EXPECT_THROW(Scan(progress, &cancelled), CameraLostError);
  EXPECT_EQ(camera_->records.size(), 5u);
  EXPECT_TRUE(camera_->records.back().laser_on);  // it failed during a laser picture...
  EXPECT_FALSE(rig_.laser->IsOn());               // ...and the laser went off on the way out
}

TEST_F(LaserSafety, ALostCameraIsReopenedWithTheLaserOffAndTheFrameCompletes) {
  camera_->fault = [](int grab) {
    if (grab == 4) throw CameraLostError("camera: control of the camera was lost (test)");
  };
  camera_ = nullptr;  // the lost camera is destroyed when it is reopened
  int reopened = 0;
  bool laser_on_at_reopen = true;
  ObservedCamera* fresh = nullptr;
  rig_.reopen_camera = [&]() -> std::unique_ptr<Camera> {
    ++reopened;
    laser_on_at_reopen = sim_->laser->IsOn();
    auto camera = std::make_unique<ObservedCamera>(*sim_->camera, *sim_->laser, *sim_->filter);
    fresh = camera.get();
    return camera;
  };
  core::SilentProgress progress;
  bool cancelled = true;
  const core::OrganizedFrame frame = Scan(progress, &cancelled);
  EXPECT_FALSE(cancelled);
  EXPECT_EQ(reopened, 1);
  EXPECT_FALSE(laser_on_at_reopen);
  ASSERT_NE(fresh, nullptr);
  // Grab 4 was the 4th laser picture: it and the six after it came from the reopened camera.
  ASSERT_EQ(fresh->records.size(), 7u);
  for (const auto& r : fresh->records) EXPECT_TRUE(r.laser_on && r.filter_closed);
  EXPECT_FALSE(rig_.laser->IsOn());
  EXPECT_GT(frame.ToPointCloud().size(), 1000u);
}

TEST_F(LaserSafety, AStepperFaultLeavesTheLaserOff) {
  stepper_->fault_at_move = 5;
  core::SilentProgress progress;
  bool cancelled = false;
  EXPECT_THROW(Scan(progress, &cancelled), core::RuntimeError);
  EXPECT_FALSE(rig_.laser->IsOn());
  EXPECT_EQ(stepper_->laser_on_while_moving, 0);
}

TEST_F(LaserSafety, CancelStopsBetweenStepsWithTheLaserOff) {
  CancelAfter progress(3);
  bool cancelled = false;
  Scan(progress, &cancelled);
  EXPECT_TRUE(cancelled);
  EXPECT_EQ(LaserPictures(), 3);
  EXPECT_FALSE(rig_.laser->IsOn());
}

TEST_F(LaserSafety, PauseHoldsBetweenStepsWithTheLaserOffThenResumes) {
  options_.pause_requested = std::make_shared<std::atomic<bool>>(false);
  std::atomic<int> laser_on_samples{0}, samples{0};
  std::thread resumer;
  options_.on_step = [&](const core::OrganizedFrame&, int) {
    if (resumer.joinable()) return;
    options_.pause_requested->store(true);
    resumer = std::thread([&] {
      for (int i = 0; i < 20; ++i) {  // 200 ms paused, sampling the laser
        laser_on_samples += rig_.laser->IsOn();
        ++samples;
        std::this_thread::sleep_for(10ms);
      }
      options_.pause_requested->store(false);
    });
  };
  core::SilentProgress progress;
  bool cancelled = true;
  Scan(progress, &cancelled);
  resumer.join();
  EXPECT_FALSE(cancelled);
  EXPECT_EQ(LaserPictures(), 10);
  EXPECT_EQ(samples.load(), 20);
  EXPECT_EQ(laser_on_samples.load(), 0);
}

TEST_F(LaserSafety, TheWatchdogTurnsTheLaserOffWhenTheControllingThreadStalls) {
  rig_.watchdog_timeout = 1000ms;
  bool stalled = false;
  bool laser_on_at_end_of_stall = true;
  camera_->fault = [&](int grab) {
    if (grab != kFirstLaserPicture) return;
    stalled = true;
    // A hang inside the camera driver with the laser on: the watchdog, not this thread,
    // must turn it off.
    laser_on_at_end_of_stall = !WaitUntilOff(*rig_.laser);
  };
  const std::string failure = ScanFailure();
  EXPECT_NE(failure.find("stalled for more than 1000 ms"), std::string::npos) << failure;
  ASSERT_TRUE(stalled);
  EXPECT_FALSE(laser_on_at_end_of_stall);  // off while the thread was still stuck
  EXPECT_FALSE(rig_.laser->IsOn());
}

// The timeout a sanitizer run lengthens (sim:watchdog_ms=N, or safety.watchdog_ms in the rig
// file) is the one the scan's watchdog keeps: with the laser on and the thread stuck, the laser
// goes off no sooner than that long after the last kick, and the message names it. Waits for the
// event; only its lower bound is a time.
TEST_F(LaserSafety, TheWatchdogTripsNoSoonerThanTheTimeoutTheSimulatedRigWasOpenedWith) {
  constexpr auto kTimeout = 1500ms;
  rig_.watchdog_timeout = OpenRig("sim:ideal:watchdog_ms=1500").watchdog_timeout;
  ASSERT_EQ(rig_.watchdog_timeout, kTimeout);
  std::chrono::steady_clock::duration off_after{};
  bool laser_off_in_stall = false;
  camera_->fault = [&](int grab) {
    if (grab != kFirstLaserPicture) return;
    // The scan kicked the watchdog just before this grab, with the laser already on.
    ASSERT_TRUE(rig_.laser->IsOn());
    const auto start = std::chrono::steady_clock::now();
    laser_off_in_stall = WaitUntilOff(*rig_.laser, 30s);
    off_after = std::chrono::steady_clock::now() - start;
  };
  const std::string failure = ScanFailure();
  EXPECT_NE(failure.find("stalled for more than 1500 ms"), std::string::npos) << failure;
  EXPECT_TRUE(laser_off_in_stall);
  EXPECT_GE(off_after, kTimeout - 20ms);  // the kick came a little before `start`
  EXPECT_FALSE(rig_.laser->IsOn());
}

TEST_F(LaserSafety, AnInterlockThatOpensDuringAPictureTurnsTheLaserOff) {
  // The interlock, not the stall, must be what trips: it is checked every timeout / 4 (1 s), and
  // first, so only a thread descheduled for 3 s right after its kick could see the stall first.
  rig_.watchdog_timeout = 4000ms;
  std::atomic<bool> closed{true};
  rig_.interlock_closed = [&] { return closed.load(); };
  bool opened = false;
  bool laser_on_after_opening = true;
  camera_->fault = [&](int grab) {
    if (grab != kFirstLaserPicture) return;
    opened = true;
    closed = false;  // the lid is lifted during a laser picture
    laser_on_after_opening = !WaitUntilOff(*rig_.laser);
  };
  const std::string failure = ScanFailure();
  EXPECT_NE(failure.find("the interlock opened while the laser was on"), std::string::npos) << failure;
  ASSERT_TRUE(opened);
  EXPECT_FALSE(laser_on_after_opening);
  EXPECT_FALSE(rig_.laser->IsOn());
}

// The watchdog trips (the interlock opens) and then the camera is lost in the same laser
// picture: reopening the camera must not turn the laser on again for the retried picture.
TEST_F(LaserSafety, ACameraLostAfterTheWatchdogTrippedIsReopenedButTheLaserStaysOff) {
  rig_.watchdog_timeout = 4000ms;  // the interlock trips it, as in the test above
  std::atomic<bool> closed{true};
  rig_.interlock_closed = [&] { return closed.load(); };
  int turned_on_at_trip = -1;
  camera_->fault = [&](int grab) {
    if (grab != kFirstLaserPicture) return;
    closed = false;
    if (WaitUntilOff(*rig_.laser)) turned_on_at_trip = laser_->turned_on;
    throw CameraLostError("camera: control of the camera was lost (test)");
  };
  camera_ = nullptr;  // the lost camera is destroyed when it is reopened
  int reopened = 0;
  rig_.reopen_camera = [&]() -> std::unique_ptr<Camera> {
    ++reopened;
    return std::make_unique<ObservedCamera>(*sim_->camera, *sim_->laser, *sim_->filter);
  };
  const std::string failure = ScanFailure();
  EXPECT_NE(failure.find("the interlock opened while the laser was on"), std::string::npos) << failure;
  ASSERT_GT(turned_on_at_trip, 0) << "the watchdog did not turn the laser off";
  EXPECT_EQ(reopened, 1);
  EXPECT_EQ(laser_->turned_on.load(), turned_on_at_trip);  // never switched on after the trip
  EXPECT_FALSE(rig_.laser->IsOn());
}

TEST_F(LaserSafety, AScanNeedsEveryDevice) {
  rig_.filter.reset();
  core::SilentProgress progress;
  bool cancelled = false;
  EXPECT_THROW(Scan(progress, &cancelled), core::InputError);
  EXPECT_TRUE(camera_->records.empty());
}

class PlainLaser final : public Laser {
 public:
  void SetOn(bool on) override { on_ = on; }
  bool IsOn() const override { return on_; }

 private:
  std::atomic<bool> on_{false};
};

TEST(AlignmentMode, RefusesWithoutConfirmationAndLeavesTheLaserOff) {
  PlainLaser laser;
  core::SilentProgress progress;
  EXPECT_THROW(RunAlignmentMode(laser, {false, 100ms}, progress), core::InputError);
  EXPECT_FALSE(laser.IsOn());
}

TEST(AlignmentMode, EndsByItselfAfterItsTimeoutWithTheLaserOff) {
  PlainLaser laser;
  class Watch final : public core::Progress {
   public:
    explicit Watch(const Laser& l) : l_(l) {}
    void Report(const std::string& stage, std::size_t, std::size_t) override {
      on_reports += l_.IsOn() && stage == "ALIGNMENT: LASER ON";
    }
    int on_reports = 0;

   private:
    const Laser& l_;
  } progress(laser);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunAlignmentMode(laser, {true, 150ms}, progress), AlignmentEnd::kTimeout);
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_GE(took, 150ms);
  EXPECT_LT(took, 10s);  // by itself: nothing else ends it (a loose bound for loaded machines)
  EXPECT_GT(progress.on_reports, 0);  // it showed that the laser was on
  EXPECT_FALSE(laser.IsOn());
}

TEST(AlignmentMode, CancelEndsItEarlyWithTheLaserOff) {
  PlainLaser laser;
  CancelAfter never(1000000);
  std::thread canceller([&] {
    std::this_thread::sleep_for(50ms);
    never.RequestCancel();
  });
  EXPECT_EQ(RunAlignmentMode(laser, {true, 10s}, never), AlignmentEnd::kCancelled);
  canceller.join();
  EXPECT_FALSE(laser.IsOn());
}

}  // namespace
}  // namespace colorscan::hw

#pragma once
// The simulated rig's devices: thin adapters from the device interfaces to SimWorld's state,
// each asking the rig's FaultInjector (sim_faults.h) first, so injected faults reach the scan
// exactly as a real device's would.

#include <memory>
#include <string>

#include "hardware/devices.h"
#include "hardware/sim/sim_faults.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {

class SimCamera final : public Camera {
 public:
  SimCamera(std::shared_ptr<SimWorld> world, std::shared_ptr<FaultInjector> faults);
  std::string Id() const override { return "sim:" + world_->rig().name; }
  int WidthPx() const override { return world_->rig().camera.width_px; }
  int HeightPx() const override { return world_->rig().camera.height_px; }
  double ExposureUs() const override { return exposure_us_; }
  void SetExposureUs(double exposure_us) override;
  Picture Grab(std::chrono::milliseconds timeout) override;

 private:
  std::shared_ptr<SimWorld> world_;
  std::shared_ptr<FaultInjector> faults_;
  double exposure_us_;
  std::uint64_t next_frame_id_ = 0;
};

class SimLaser final : public Laser {
 public:
  // `log_path` non-empty: every switch is appended to that file ("on" / "off" lines).
  SimLaser(std::shared_ptr<SimWorld> world, std::shared_ptr<FaultInjector> faults, std::string log_path);
  void SetOn(bool on) override;
  bool IsOn() const override { return world_->laser_on(); }

 private:
  std::shared_ptr<SimWorld> world_;
  std::shared_ptr<FaultInjector> faults_;
  std::string log_path_;
};

class SimFilter final : public Filter {
 public:
  SimFilter(std::shared_ptr<SimWorld> world, std::shared_ptr<FaultInjector> faults)
      : world_(std::move(world)), faults_(std::move(faults)) {}
  void MoveTo(Position position) override {
    faults_->BeforeFilterMove(position);
    world_->SetFilterClosed(position == Position::kClosed);
  }
  Position CurrentPosition() const override { return world_->filter_closed() ? Position::kClosed : Position::kOpen; }

 private:
  std::shared_ptr<SimWorld> world_;
  std::shared_ptr<FaultInjector> faults_;
};

// The world holds the step the motor reached; the stepper reports the step it was told (as a
// real open-loop driver does), so missed steps show only when it is homed (CheckHome).
class SimStepper final : public Stepper {
 public:
  SimStepper(std::shared_ptr<SimWorld> world, std::shared_ptr<FaultInjector> faults)
      : world_(std::move(world)), faults_(std::move(faults)), commanded_(world_->laser_step()) {}
  void MoveTo(int step) override {
    world_->SetLaserStep(faults_->StepReached(step));
    commanded_ = step;
  }
  int CurrentStep() const override { return commanded_; }
  void CheckHome() { faults_->CheckHome(commanded_); }

 private:
  std::shared_ptr<SimWorld> world_;
  std::shared_ptr<FaultInjector> faults_;
  int commanded_;
};

class SimPositioner final : public ObjectPositioner {
 public:
  explicit SimPositioner(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
  void PlaceForFrame(int frame_index) override {
    if (world_->rig().turntable) TurnTo(frame_index * world_->rig().turntable->steps_per_frame);
    world_->PlaceObjectForFrame(frame_index);
  }
  std::optional<int> TurntableStep() const override {
    if (!world_->rig().turntable) return std::nullopt;
    return world_->turntable_step();
  }
  int TurntableStepsPerFrame() const override {
    return world_->rig().turntable ? world_->rig().turntable->steps_per_frame : 0;
  }
  bool TurnTo(int step) override {
    if (!world_->rig().turntable) return false;
    world_->SetTurntableStep(step);
    return true;
  }

 private:
  std::shared_ptr<SimWorld> world_;
};

}  // namespace colorscan::hw::sim

#pragma once
// The simulated rig's devices: thin adapters from the device interfaces to SimWorld's state.

#include <memory>

#include "hardware/devices.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {

class SimCamera final : public Camera {
 public:
  explicit SimCamera(std::shared_ptr<SimWorld> world);
  std::string Id() const override { return "sim:" + world_->rig().name; }
  int WidthPx() const override { return world_->rig().camera.width_px; }
  int HeightPx() const override { return world_->rig().camera.height_px; }
  double ExposureUs() const override { return exposure_us_; }
  void SetExposureUs(double exposure_us) override;
  Picture Grab(std::chrono::milliseconds timeout) override;

 private:
  std::shared_ptr<SimWorld> world_;
  double exposure_us_;
  std::uint64_t next_frame_id_ = 0;
};

class SimLaser final : public Laser {
 public:
  explicit SimLaser(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
  void SetOn(bool on) override { world_->SetLaserOn(on); }
  bool IsOn() const override { return world_->laser_on(); }

 private:
  std::shared_ptr<SimWorld> world_;
};

class SimFilter final : public Filter {
 public:
  explicit SimFilter(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
  void MoveTo(Position position) override { world_->SetFilterClosed(position == Position::kClosed); }
  Position CurrentPosition() const override { return world_->filter_closed() ? Position::kClosed : Position::kOpen; }

 private:
  std::shared_ptr<SimWorld> world_;
};

class SimStepper final : public Stepper {
 public:
  explicit SimStepper(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
  void MoveTo(int step) override { world_->SetLaserStep(step); }
  int CurrentStep() const override { return world_->laser_step(); }

 private:
  std::shared_ptr<SimWorld> world_;
};

class SimPositioner final : public ObjectPositioner {
 public:
  explicit SimPositioner(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
  void PlaceForFrame(int frame_index) override { world_->PlaceObjectForFrame(frame_index); }

 private:
  std::shared_ptr<SimWorld> world_;
};

}  // namespace colorscan::hw::sim

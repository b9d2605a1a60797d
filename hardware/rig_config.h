#pragma once
// A rig file whose devices are real (resources/rigs/*.json, docs/hardware.md): a backend per
// device ("aravis" for the camera, "gpio" for laser, stepper, filter and turntable) and its
// settings. Simulated rigs ("sim" backends) are parsed by sim/sim_rig_config.h.

#include <memory>
#include <optional>
#include <string>

#include "hardware/aravis/aravis_camera.h"
#include "hardware/gpio/gpio_lines.h"
#include "hardware/gpio/gpio_stepper.h"
#include "core/evaluation/artifact.h"
#include "hardware/rig.h"

namespace colorscan::hw {

struct FilterConfig {
  enum class Mode { kActuator, kStepper } mode = Mode::kActuator;
  gpio::LineSpec line;  // actuator: active = closed
  gpio::LineSpec sensor;  // actuator, optional: an input, active = the filter is closed
  int settle_ms = 300;
  gpio::GpioStepperOptions stepper;  // stepper mode
  int open_step = 0, closed_step = 0;
};

struct TurntableConfig {
  gpio::GpioStepperOptions stepper;
  int steps_per_frame = 0;  // how far the object turns between frames, in (micro)steps
};

struct HardwareRigConfig {
  std::string name;
  std::optional<aravis::AravisCameraOptions> camera;
  gpio::LineSpec camera_trigger_line;  // optional: a GPIO output that fires a hardware trigger
  int camera_trigger_pulse_us = 100;
  std::chrono::milliseconds grab_timeout{2000};
  std::optional<gpio::LineSpec> laser_enable;
  gpio::LineSpec laser_interlock;
  std::optional<gpio::GpioStepperOptions> stepper;
  SweepPlan sweep;
  std::optional<FilterConfig> filter;
  std::optional<TurntableConfig> turntable;  // absent: the operator turns the object
  std::chrono::milliseconds watchdog_timeout{3000};  // default: grab_timeout + 1 s; must exceed it
  core::ArtifactMpe check_limits;  // "check_limits": the datasheet's acceptance limits of the check
};

// True when the rig JSON names a backend other than "sim" for some device.
bool NamesRealDevices(const std::string& json_text, const std::string& source_name);

// Throws core::InputError naming the file and the bad field.
HardwareRigConfig ParseHardwareRig(const std::string& json_text, const std::string& source_name);

// Opens every configured device: the camera through Aravis, the lines through `lines`
// (libgpiod on a real rig). `wait_for_operator` is called before each frame when there is no
// turntable. A missing chip or line is a core::InputError naming it.
Rig BuildHardwareRig(const HardwareRigConfig& config, gpio::LineProvider& lines, std::shared_ptr<gpio::Clock> clock,
                     std::function<void(int frame_index)> wait_for_operator);

}  // namespace colorscan::hw

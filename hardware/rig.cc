#include "hardware/rig.h"

#include <filesystem>
#include <iostream>
#include <string>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/log/session_log.h"
#include "hardware/gpio/libgpiod_lines.h"
#include "hardware/logging_devices.h"
#include "hardware/rig_config.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/sim_devices.h"
#include "hardware/sim/sim_faults.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw {
namespace {

Rig MakeSimRig(sim::SimRigConfig config, const RigOptions& options, const sim::SimRigSpec& spec = {}) {
  core::TriangleMesh object =
      options.object_path.empty() ? sim::MakeBuiltinObject(config.object) : sim::LoadObjectMesh(options.object_path);
  auto world = std::make_shared<sim::SimWorld>(std::move(config), std::move(object), options.seed);
  if (options.object_path.empty()) world->SetObjectGloss(sim::BuiltinObjectGloss(world->rig().object, world->object()));
  auto faults = std::make_shared<sim::FaultInjector>(world, spec.faults);
  Rig rig;
  rig.name = world->rig().name;
  rig.camera = std::make_unique<sim::SimCamera>(world, faults);
  rig.laser = std::make_unique<sim::SimLaser>(world, faults, spec.laser_log);
  rig.filter = std::make_unique<sim::SimFilter>(world, faults);
  auto stepper = std::make_unique<sim::SimStepper>(world, faults);
  rig.check_stepper_home = [stepper = stepper.get()] { stepper->CheckHome(); };
  rig.laser_stepper = std::move(stepper);
  rig.positioner = std::make_unique<sim::SimPositioner>(world);
  rig.sweep = {world->rig().stepper.first_step, world->rig().stepper.step_count};
  rig.watchdog_timeout = std::chrono::milliseconds(spec.watchdog_ms.value_or(world->rig().watchdog_ms));
  // A simulated camera that vanished answers again unless a fault keeps it away.
  rig.reopen_camera = [world, faults]() -> std::unique_ptr<Camera> {
    faults->BeforeReopenCamera();
    return std::make_unique<sim::SimCamera>(world, faults);
  };
  rig.check_limits = world->rig().check_limits;
  rig.simulation = world;
  return rig;
}

// Without a turntable the operator turns the object between frames.
void AskOperator(int frame_index) {
  if (frame_index == 0) return;  // the object is already in place for the first frame
  std::cerr << "\nPlace the object for frame " << frame_index + 1 << ", then press Enter: " << std::flush;
  std::string line;
  std::getline(std::cin, line);
}

Rig MakeCameraRig(const std::string& device) {
  aravis::AravisCameraOptions options;
  options.device = device;
  Rig rig;
  rig.name = "aravis:" + device;
  rig.camera = std::make_unique<aravis::AravisCamera>(options);
  rig.reopen_camera = [options] { return std::make_unique<aravis::AravisCamera>(options); };
  return rig;
}

Rig OpenRigDevices(const std::string& rig_spec, const RigOptions& options) {
  if (rig_spec == "sim" || rig_spec.rfind("sim:", 0) == 0) {
    const sim::SimRigSpec spec = sim::ParseSimRigSpec(rig_spec);
    return MakeSimRig(sim::SimRigByName(spec.base), options, spec);
  }
  if (rig_spec.rfind("aravis:", 0) == 0) {
    if (rig_spec.size() == 7) throw core::InputError("--rig aravis:: expected aravis:ID_OR_ADDRESS");
    return MakeCameraRig(rig_spec.substr(7));
  }
  if (std::filesystem::path(rig_spec).extension() != ".json")
    throw core::InputError("--rig " + rig_spec + ": expected sim, sim:ideal, aravis:ID or a rig file ending in .json");
  const std::string text = core::ReadWholeFile(rig_spec);
  if (NamesRealDevices(text, rig_spec)) {
    const HardwareRigConfig config = ParseHardwareRig(text, rig_spec);
    return BuildHardwareRig(config, *gpio::MakeLibgpiodProvider(), gpio::SystemClock(), AskOperator);
  }
  return MakeSimRig(sim::ParseSimRig(text, rig_spec), options);
}

}  // namespace

Rig OpenRig(const std::string& rig_spec, const RigOptions& options) {
  core::log::Info("opening rig " + rig_spec);
  try {
    Rig rig = OpenRigDevices(rig_spec, options);
    LogRigActions(rig);
    return rig;
  } catch (const std::exception& e) {
    core::log::Error("rig " + rig_spec + " not opened: " + e.what());
    throw;
  }
}

std::string PersistentRigSpec(const std::string& rig_spec) {
  if (rig_spec == "sim" || rig_spec.rfind("sim:", 0) == 0) return sim::ParseSimRigSpec(rig_spec).base;
  return rig_spec;
}

}  // namespace colorscan::hw

#include "hardware/rig.h"

#include <filesystem>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/sim_devices.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw {
namespace {

Rig MakeSimRig(sim::SimRigConfig config, const RigOptions& options) {
  core::TriangleMesh object =
      options.object_path.empty() ? sim::MakeFigurine() : sim::LoadObjectMesh(options.object_path);
  auto world = std::make_shared<sim::SimWorld>(std::move(config), std::move(object), options.seed);
  Rig rig;
  rig.name = world->rig().name;
  rig.camera = std::make_unique<sim::SimCamera>(world);
  rig.laser = std::make_unique<sim::SimLaser>(world);
  rig.filter = std::make_unique<sim::SimFilter>(world);
  rig.laser_stepper = std::make_unique<sim::SimStepper>(world);
  rig.positioner = std::make_unique<sim::SimPositioner>(world);
  rig.sweep = {world->rig().stepper.first_step, world->rig().stepper.step_count};
  rig.simulation = world;
  return rig;
}

}  // namespace

Rig OpenRig(const std::string& rig_spec, const RigOptions& options) {
  if (rig_spec == "sim" || rig_spec.rfind("sim:", 0) == 0) return MakeSimRig(sim::SimRigByName(rig_spec), options);
  if (rig_spec.rfind("aravis:", 0) == 0)
    throw core::InputError("--rig " + rig_spec + ": the Aravis camera backend is not part of this build yet");
  if (std::filesystem::path(rig_spec).extension() != ".json")
    throw core::InputError("--rig " + rig_spec + ": expected sim, sim:ideal, aravis:ID or a rig file ending in .json");
  const std::string text = core::ReadWholeFile(rig_spec);
  return MakeSimRig(sim::ParseSimRig(text, rig_spec), options);
}

}  // namespace colorscan::hw

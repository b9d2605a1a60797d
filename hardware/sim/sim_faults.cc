#include "hardware/sim/sim_faults.h"

#include <cstring>
#include <map>
#include <regex>

#include "core/common/errors.h"
#include "hardware/sim/sim_rig_config.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {
namespace {

const std::map<std::string, FaultKind>& KindsByName() {
  static const std::map<std::string, FaultKind> kinds = {
      {"frame_timeout", FaultKind::kFrameTimeout}, {"incomplete", FaultKind::kIncomplete},
      {"camera_lost", FaultKind::kCameraLost},     {"missed_steps", FaultKind::kMissedSteps},
      {"filter_stuck", FaultKind::kFilterStuck},   {"gpio_error", FaultKind::kGpioError},
      {"pipeline_error", FaultKind::kPipelineError}};
  return kinds;
}

std::string KnownKinds() {
  std::string names;
  for (const auto& [name, kind] : KindsByName()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

SimFault ParseFault(const std::string& item, const std::string& spec) {
  static const std::regex pattern(R"(([a-z_]+)@(\d{1,6})(?:/(\d{1,6}))?(?:x(\d{1,6}))?)");
  std::smatch m;
  if (!std::regex_match(item, m, pattern))
    throw core::InputError("--rig " + spec + ": fault '" + item + "': expected KIND@FRAME[/STEP][xCOUNT]");
  const auto kind = KindsByName().find(m[1].str());
  if (kind == KindsByName().end())
    throw core::InputError("--rig " + spec + ": fault '" + item + "': unknown kind '" + m[1].str() +
                           "' (expected one of " + KnownKinds() + ")");
  SimFault fault;
  fault.kind = kind->second;
  fault.frame = std::stoi(m[2].str());
  fault.step = m[3].matched ? std::stoi(m[3].str()) : -1;
  fault.count = m[4].matched ? std::stoi(m[4].str()) : 1;
  if (fault.count < 1) throw core::InputError("--rig " + spec + ": fault '" + item + "': COUNT must be at least 1");
  return fault;
}

std::vector<SimFault> ParseFaultList(const std::string& list, const std::string& spec) {
  std::vector<SimFault> faults;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    faults.push_back(ParseFault(list.substr(start, comma - start), spec));
    start = comma + 1;
  }
  return faults;
}

int ParseWatchdogMs(const std::string& value, const std::string& spec) {
  static const std::regex digits(R"(\d{1,6})");
  const int ms = std::regex_match(value, digits) ? std::stoi(value) : -1;
  if (ms < 100 || ms > 600000)
    throw core::InputError("--rig " + spec + ": watchdog_ms='" + value +
                           "': expected whole milliseconds from 100 to 600000");
  return ms;
}

bool IsLaserPicture(const SimWorld& world) { return world.filter_closed(); }

}  // namespace

SimRigSpec ParseSimRigSpec(const std::string& spec) {
  SimRigSpec parsed;
  std::string rest;
  for (const char* base : {"sim:ideal", "sim"}) {
    if (spec.rfind(base, 0) == 0 && (spec.size() == std::strlen(base) || spec[std::strlen(base)] == ':')) {
      parsed.base = base;
      rest = spec.substr(std::min(spec.size(), std::strlen(base) + 1));
      break;
    }
  }
  if (parsed.base.empty() || (rest.empty() && spec.size() != parsed.base.size()))
    throw core::InputError("unknown simulated rig '" + spec + "' (expected sim, sim:ideal or a rig JSON file)");
  while (!rest.empty()) {
    if (rest.rfind("laser_log=", 0) == 0) {  // last: a path may hold ':'
      parsed.laser_log = rest.substr(10);
      if (parsed.laser_log.empty()) throw core::InputError("--rig " + spec + ": laser_log= needs a file path");
      break;
    }
    const std::size_t colon = std::min(rest.find(':'), rest.size());
    const std::string option = rest.substr(0, colon);
    if (IsBuiltinObject(option)) {
      parsed.base += ":" + option;  // another built-in object: part of the rig, kept on resume
    } else if (option == "turntable") {
      parsed.base += ":turntable";  // the simulated turntable (sim_turntable.h): part of the rig
    } else if (option.rfind("faults=", 0) == 0) {
      for (const SimFault& f : ParseFaultList(option.substr(7), spec)) parsed.faults.push_back(f);
    } else if (option.rfind("watchdog_ms=", 0) == 0) {
      parsed.watchdog_ms = ParseWatchdogMs(option.substr(12), spec);
    } else {
      throw core::InputError("--rig " + spec + ": unknown option '" + option +
                             "' (expected a built-in object (pebble, dark-vase), faults=KIND@FRAME[/STEP][xCOUNT],... "
                             "watchdog_ms=N or laser_log=PATH)");
    }
    rest = rest.substr(std::min(rest.size(), colon + 1));
  }
  return parsed;
}

FaultInjector::FaultInjector(std::shared_ptr<SimWorld> world, std::vector<SimFault> faults)
    : world_(std::move(world)), faults_(std::move(faults)) {}

SimFault* FaultInjector::Due(FaultKind kind) {
  for (SimFault& f : faults_) {
    if (f.kind != kind || f.count <= 0 || f.frame != world_->current_frame()) continue;
    // With a step: only during the sweep (filter closed), from that step on.
    if (f.step >= 0 && !(IsLaserPicture(*world_) && world_->laser_step() >= f.step)) continue;
    return &f;
  }
  return nullptr;
}

void FaultInjector::BeforeGrab(const std::string& camera_id) {
  const std::lock_guard lock(mutex_);
  const std::string where = " (injected fault, frame " + std::to_string(world_->current_frame()) + ", step " +
                            std::to_string(world_->laser_step()) + ")";
  if (SimFault* f = Due(FaultKind::kFrameTimeout)) {
    --f->count;
    throw CameraTimeoutError("camera " + camera_id + ": no picture within the timeout" + where);
  }
  if (SimFault* f = Due(FaultKind::kIncomplete)) {
    --f->count;
    throw CameraTimeoutError("camera " + camera_id + ": the picture arrived incomplete (packets lost)" + where);
  }
  if (SimFault* f = Due(FaultKind::kCameraLost)) {
    reopen_failures_left_ = f->count - 1;
    f->count = 0;
    throw CameraLostError("camera " + camera_id + ": control of the camera was lost" + where);
  }
}

bool FaultInjector::WrongSizePicture() {
  const std::lock_guard lock(mutex_);
  SimFault* f = Due(FaultKind::kPipelineError);
  if (!f) return false;
  --f->count;
  return true;
}

void FaultInjector::BeforeReopenCamera() {
  const std::lock_guard lock(mutex_);
  if (reopen_failures_left_ <= 0) return;
  --reopen_failures_left_;
  throw CameraLostError("camera sim: not found when reopening it (injected fault: still gone)");
}

int FaultInjector::StepReached(int step) {
  const std::lock_guard lock(mutex_);
  for (SimFault& f : faults_) {
    if (f.kind != FaultKind::kMissedSteps || f.count <= 0 || f.frame != world_->current_frame() || step < f.step)
      continue;
    steps_lost_ += f.count;
    f.count = 0;
  }
  return step - steps_lost_;
}

void FaultInjector::CheckHome(int commanded_step) {
  const std::lock_guard lock(mutex_);
  if (steps_lost_ == 0) return;
  const int lost = steps_lost_;
  steps_lost_ = 0;  // homed again: the count starts over from the switch
  throw core::RuntimeError("stepper: missed " + std::to_string(lost) + " step(s): homing after the sweep found it at " +
                           std::to_string(commanded_step - lost) + " where it was told " +
                           std::to_string(commanded_step) + " (injected fault); it is homed again");
}

void FaultInjector::BeforeFilterMove(Filter::Position position) {
  const std::lock_guard lock(mutex_);
  if (position != Filter::Position::kClosed) return;
  for (SimFault& f : faults_) {
    if (f.kind != FaultKind::kFilterStuck || f.count <= 0 || f.frame != world_->current_frame()) continue;
    --f.count;
    throw core::RuntimeError("filter: did not reach the closed position within its settle time (injected fault, frame " +
                             std::to_string(f.frame) + ")");
  }
}

void FaultInjector::BeforeLaserSwitch(bool on) {
  if (!on) return;  // switching off always works: the line is driven to its safe level
  const std::lock_guard lock(mutex_);
  if (SimFault* f = Due(FaultKind::kGpioError)) {
    --f->count;
    throw core::RuntimeError("laser.enable: setting the GPIO line failed: Input/output error (injected fault)");
  }
}

}  // namespace colorscan::hw::sim

#include "hardware/rig_config.h"

#include "core/common/errors.h"
#include "core/evaluation/check_limits_json.h"
#include "core/io/json_fields.h"

namespace colorscan::hw {
namespace {

using core::Json;
using core::JsonFields;

using core::CheckKnownKeys;
using core::IntegerOr;
using core::NumberOr;

std::string Backend(const JsonFields& f, const Json& s, const std::string& path) {
  if (!s.is_object()) f.Fail(path, "an object");
  return s.contains("backend") ? f.String(s["backend"], path + ".backend") : "sim";
}

void RequireBackend(const JsonFields& f, const Json& s, const std::string& path, const std::string& expected) {
  const std::string backend = Backend(f, s, path);
  if (backend != expected)
    f.Fail(path + ".backend", "\"" + expected + "\" in a rig of real devices (got \"" + backend +
                                  "\"; simulated and real devices cannot be mixed)");
}

gpio::LineSpec ReadLine(const JsonFields& f, const Json& s, const std::string& path) {
  CheckKnownKeys(f, s, path, {"chip", "line", "active_low"});
  gpio::LineSpec line;
  line.chip = f.String(f.Get(s, "chip", path), path + ".chip");
  if (line.chip.empty()) f.Fail(path + ".chip", "a GPIO chip name such as \"gpiochip0\"");
  line.offset = f.Integer(f.Get(s, "line", path), path + ".line", 0, 1023);
  if (s.contains("active_low")) line.active_low = f.Bool(s["active_low"], path + ".active_low");
  line.role = path;
  return line;
}

aravis::AravisCameraOptions ReadCamera(const JsonFields& f, const std::string& source, const Json& s,
                                       std::chrono::milliseconds& grab_timeout) {
  CheckKnownKeys(f, s, "camera",
                 {"backend", "address", "pixel_format", "width_px", "height_px", "offset_x_px", "offset_y_px",
                  "exposure_us", "gain", "trigger", "frame_rate_hz", "packet_size_bytes", "buffer_count",
                  "grab_timeout_ms", "trigger_line", "trigger_pulse_us", "comment"});
  aravis::AravisCameraOptions c;
  c.device = f.String(f.Get(s, "address", "camera"), "camera.address");
  if (s.contains("pixel_format")) c.pixel_format = f.String(s["pixel_format"], "camera.pixel_format");
  c.width_px = IntegerOr(f, s, "camera", "width_px", 0, 0, 16384);
  c.height_px = IntegerOr(f, s, "camera", "height_px", 0, 0, 16384);
  c.offset_x_px = IntegerOr(f, s, "camera", "offset_x_px", 0, 0, 16384);
  c.offset_y_px = IntegerOr(f, s, "camera", "offset_y_px", 0, 0, 16384);
  c.exposure_us = NumberOr(f, s, "camera", "exposure_us", 0, 0, 1e7);
  c.gain = NumberOr(f, s, "camera", "gain", -1, -1, 1000);
  if (s.contains("trigger")) c.trigger = f.String(s["trigger"], "camera.trigger");
  c.frame_rate_hz = NumberOr(f, s, "camera", "frame_rate_hz", 0, 0, 10000);
  c.packet_size_bytes = IntegerOr(f, s, "camera", "packet_size_bytes", 0, 0, 65535);
  c.buffer_count = IntegerOr(f, s, "camera", "buffer_count", 8, 2, 256);
  grab_timeout = std::chrono::milliseconds(IntegerOr(f, s, "camera", "grab_timeout_ms", 2000, 50, 600000));
  try {
    c.Validate("camera");
  } catch (const core::InputError& e) {
    throw core::InputError(source + ": " + e.what());
  }
  return c;
}

gpio::GpioStepperOptions ReadStepper(const JsonFields& f, const std::string& source, const Json& s,
                                     const std::string& path) {
  CheckKnownKeys(f, s, path,
                 {"backend", "step", "dir", "enable", "home", "microstep_lines", "microstep_code", "start_rate_hz",
                  "max_rate_hz", "accel_hz_per_s", "pulse_us", "dir_setup_us", "settle_ms", "min_step", "max_step",
                  "dir_positive_active", "home_toward", "home_max_steps", "home_backoff_steps", "home_check_tolerance_steps",
                  "disable_when_idle",
                  "first_step", "step_count", "steps_per_frame", "comment"});
  gpio::GpioStepperOptions o;
  o.name = path;
  o.step = ReadLine(f, f.Get(s, "step", path), path + ".step");
  o.dir = ReadLine(f, f.Get(s, "dir", path), path + ".dir");
  if (s.contains("enable")) o.enable = ReadLine(f, s["enable"], path + ".enable");
  if (s.contains("home")) o.home = ReadLine(f, s["home"], path + ".home");
  if (s.contains("microstep_lines")) {
    const Json& lines = s["microstep_lines"];
    if (!lines.is_array() || lines.size() > 4) f.Fail(path + ".microstep_lines", "an array of up to 4 lines");
    for (std::size_t i = 0; i < lines.size(); ++i)
      o.microstep_lines.push_back(ReadLine(f, lines[i], path + ".microstep_lines[" + std::to_string(i) + "]"));
  }
  o.microstep_code = IntegerOr(f, s, path, "microstep_code", 0, 0, 15);
  o.ramp.start_rate_hz = NumberOr(f, s, path, "start_rate_hz", o.ramp.start_rate_hz, 1, 1e6);
  o.ramp.max_rate_hz = NumberOr(f, s, path, "max_rate_hz", o.ramp.max_rate_hz, 1, 1e6);
  o.ramp.accel_hz_per_s = NumberOr(f, s, path, "accel_hz_per_s", o.ramp.accel_hz_per_s, 1, 1e9);
  o.pulse_us = IntegerOr(f, s, path, "pulse_us", o.pulse_us, 1, 10000);
  o.dir_setup_us = IntegerOr(f, s, path, "dir_setup_us", o.dir_setup_us, 0, 100000);
  o.settle_ms = IntegerOr(f, s, path, "settle_ms", o.settle_ms, 0, 10000);
  o.min_step = IntegerOr(f, s, path, "min_step", o.min_step, -10000000, 10000000);
  o.max_step = IntegerOr(f, s, path, "max_step", o.max_step, -10000000, 10000000);
  if (s.contains("dir_positive_active"))
    o.dir_positive_active = f.Bool(s["dir_positive_active"], path + ".dir_positive_active");
  if (s.contains("home_toward")) {
    const std::string toward = f.String(s["home_toward"], path + ".home_toward");
    if (toward != "min" && toward != "max") f.Fail(path + ".home_toward", "\"min\" or \"max\"");
    o.home_toward_min = toward == "min";
  }
  o.home_max_steps = IntegerOr(f, s, path, "home_max_steps", o.home_max_steps, 1, 10000000);
  o.home_backoff_steps = IntegerOr(f, s, path, "home_backoff_steps", o.home_backoff_steps, 0, 100000);
  o.home_check_tolerance_steps =
      IntegerOr(f, s, path, "home_check_tolerance_steps", o.home_check_tolerance_steps, 0, 100000);
  if (s.contains("disable_when_idle")) o.disable_when_idle = f.Bool(s["disable_when_idle"], path + ".disable_when_idle");
  try {
    o.Validate();
  } catch (const core::InputError& e) {
    throw core::InputError(source + ": " + e.what());
  }
  return o;
}

FilterConfig ReadFilter(const JsonFields& f, const std::string& source, const Json& s) {
  CheckKnownKeys(f, s, "filter", {"backend", "mode", "line", "sensor", "settle_ms", "stepper", "open_step", "closed_step",
                                   "comment"});
  FilterConfig c;
  const std::string mode = f.String(f.Get(s, "mode", "filter"), "filter.mode");
  if (mode == "actuator") {
    c.mode = FilterConfig::Mode::kActuator;
    c.line = ReadLine(f, f.Get(s, "line", "filter"), "filter.line");
    c.settle_ms = IntegerOr(f, s, "filter", "settle_ms", c.settle_ms, 0, 10000);
    if (s.contains("sensor")) c.sensor = ReadLine(f, s["sensor"], "filter.sensor");
  } else if (mode == "stepper") {
    c.mode = FilterConfig::Mode::kStepper;
    c.stepper = ReadStepper(f, source, f.Get(s, "stepper", "filter"), "filter.stepper");
    c.open_step = f.Integer(f.Get(s, "open_step", "filter"), "filter.open_step", -10000000, 10000000);
    c.closed_step = f.Integer(f.Get(s, "closed_step", "filter"), "filter.closed_step", -10000000, 10000000);
    if (c.open_step == c.closed_step) f.Fail("filter.closed_step", "a position other than filter.open_step");
  } else {
    f.Fail("filter.mode", "\"actuator\" (one line and a settle time) or \"stepper\" (named positions)");
  }
  return c;
}

}  // namespace

bool NamesRealDevices(const std::string& json_text, const std::string& source_name) {
  const JsonFields f(source_name);
  const Json root = f.Parse(json_text);
  if (!root.is_object()) f.Fail("(top level)", "an object");
  for (const char* device : {"camera", "laser", "stepper", "filter", "turntable"}) {
    if (root.contains(device) && root[device].is_object() && root[device].contains("backend") &&
        root[device]["backend"] != "sim")
      return true;
  }
  return false;
}

HardwareRigConfig ParseHardwareRig(const std::string& text, const std::string& source) {
  const JsonFields f(source);
  const Json root = f.Parse(text);
  CheckKnownKeys(f, root, "(top level)",
                 {"format", "version", "name", "comment", "camera", "laser", "stepper", "filter", "turntable", "safety",
                  "check_limits"});
  if (f.String(f.Get(root, "format", ""), "format") != "colorscan-rig") f.Fail("format", "\"colorscan-rig\"");
  if (f.Integer(f.Get(root, "version", ""), "version", 0, 1000) != 1) f.Fail("version", "1");
  HardwareRigConfig rig;
  rig.name = root.contains("name") ? f.String(root["name"], "name") : source;
  if (root.contains("camera")) {
    RequireBackend(f, root["camera"], "camera", "aravis");
    const Json& s = root["camera"];
    rig.camera = ReadCamera(f, source, s, rig.grab_timeout);
    if (s.contains("trigger_line")) {
      if (rig.camera->trigger == "software" || rig.camera->trigger == "free-run")
        f.Fail("camera.trigger", "a hardware trigger source such as \"Line0\" when camera.trigger_line is given");
      rig.camera_trigger_line = ReadLine(f, s["trigger_line"], "camera.trigger_line");
      rig.camera_trigger_pulse_us = IntegerOr(f, s, "camera", "trigger_pulse_us", 100, 1, 100000);
    }
  }
  if (root.contains("laser")) {
    const Json& s = root["laser"];
    RequireBackend(f, s, "laser", "gpio");
    CheckKnownKeys(f, s, "laser", {"backend", "enable", "interlock", "wavelength_nm", "comment"});
    rig.laser_enable = ReadLine(f, f.Get(s, "enable", "laser"), "laser.enable");
    if (s.contains("interlock")) rig.laser_interlock = ReadLine(f, s["interlock"], "laser.interlock");
  }
  if (root.contains("stepper")) {
    const Json& s = root["stepper"];
    RequireBackend(f, s, "stepper", "gpio");
    rig.stepper = ReadStepper(f, source, s, "stepper");
    rig.sweep.first_step = IntegerOr(f, s, "stepper", "first_step", 0, -10000000, 10000000);
    rig.sweep.step_count = f.Integer(f.Get(s, "step_count", "stepper"), "stepper.step_count", 1, 100000);
    const int last = rig.sweep.first_step + rig.sweep.step_count - 1;
    if (rig.sweep.first_step < rig.stepper->min_step || last > rig.stepper->max_step)
      f.Fail("stepper.step_count", "a sweep (first_step to first_step + step_count - 1 = " + std::to_string(last) +
                                       ") inside the soft travel limit min_step..max_step");
  }
  if (root.contains("filter")) {
    RequireBackend(f, root["filter"], "filter", "gpio");
    rig.filter = ReadFilter(f, source, root["filter"]);
  }
  if (root.contains("turntable")) {
    const Json& s = root["turntable"];
    RequireBackend(f, s, "turntable", "gpio");
    TurntableConfig t;
    t.stepper = ReadStepper(f, source, s, "turntable");
    t.steps_per_frame = f.Integer(f.Get(s, "steps_per_frame", "turntable"), "turntable.steps_per_frame", 1, 10000000);
    rig.turntable = t;
  }
  // The watchdog must outlast the longest legitimate wait with the laser on, one grab.
  rig.watchdog_timeout = rig.grab_timeout + std::chrono::milliseconds(1000);
  if (root.contains("safety")) {
    const Json& s = root["safety"];
    CheckKnownKeys(f, s, "safety", {"watchdog_ms", "comment"});
    if (s.contains("watchdog_ms")) {
      rig.watchdog_timeout = std::chrono::milliseconds(f.Integer(s["watchdog_ms"], "safety.watchdog_ms", 100, 600000));
      if (rig.watchdog_timeout <= rig.grab_timeout)
        f.Fail("safety.watchdog_ms", "longer than camera.grab_timeout_ms (" + std::to_string(rig.grab_timeout.count()) +
                                         "), or a slow picture would trip the watchdog");
    }
  }
  if (root.contains("check_limits")) rig.check_limits = core::ParseCheckLimits(f, root["check_limits"], "check_limits");
  const bool scans = rig.laser_enable || rig.stepper || rig.filter;
  if (scans && !(rig.laser_enable && rig.stepper && rig.filter && rig.camera))
    f.Fail(rig.laser_enable ? (rig.stepper ? (rig.filter ? "camera" : "filter") : "stepper") : "laser",
           "present: a scanning rig needs a camera, laser, stepper and filter (a camera alone is fine for capture)");
  return rig;
}

}  // namespace colorscan::hw

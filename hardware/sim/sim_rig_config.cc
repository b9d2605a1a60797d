#include "hardware/sim/sim_rig_config.h"

#include <set>

#include <Eigen/Geometry>

#include "core/common/errors.h"
#include "core/evaluation/check_limits_json.h"
#include "core/io/json_fields.h"
#include "hardware/sim/sim_color_response.h"

namespace colorscan::hw::sim {
namespace {

using core::Json;
using core::JsonFields;

// resources/rigs/sim-default.json, compiled in so the binaries run from anywhere.
const char* const kDefaultRigJson =
#include "sim_default_rig.inc"
    ;

using core::CheckKnownKeys;

template <std::size_t N>
void ReadArray(const JsonFields& f, const Json& section, const std::string& path, const char* key,
               std::array<double, N>& out, double min, double max) {
  if (!section.contains(key)) return;
  const std::string field = path + "." + key;
  const auto values = f.Numbers(section[key], field, N);
  for (std::size_t i = 0; i < N; ++i) {
    if (values[i] < min || values[i] > max)
      f.Fail(field + "[" + std::to_string(i) + "]", "from " + Json(min).dump() + " to " + Json(max).dump());
    out[i] = values[i];
  }
}

void ReadNumber(const JsonFields& f, const Json& section, const std::string& path, const char* key,
                double& out, double min, double max) {
  out = core::NumberOr(f, section, path, key, out, min, max);
}

void ReadInteger(const JsonFields& f, const Json& section, const std::string& path, const char* key,
                 int& out, int min, int max) {
  out = core::IntegerOr(f, section, path, key, out, min, max);
}

void CheckBackend(const JsonFields& f, const Json& section, const std::string& path) {
  if (!section.contains("backend")) return;
  const std::string backend = f.String(section["backend"], path + ".backend");
  if (backend != "sim")
    f.Fail(path + ".backend", "\"sim\" in a simulated rig (got \"" + backend +
                                  "\"; a rig of real devices names aravis or gpio for every device, docs/hardware.md)");
}

void ReadColorCrosstalk(const JsonFields& f, const Json& s, SimCameraConfig& c) {
  if (!s.contains("color_crosstalk")) return;
  const Eigen::Matrix3d m = f.Matrix<3, 3>(s["color_crosstalk"], "camera.color_crosstalk");
  if ((m.array() < -0.5).any() || (m.array() > 1.5).any())
    f.Fail("camera.color_crosstalk", "3 rows of 3 numbers from -0.5 to 1.5");
  if (std::abs(m.determinant()) < 0.05) f.Fail("camera.color_crosstalk", "an invertible matrix (the channels must differ)");
  for (int r = 0; r < 3; ++r)
    if (m.row(r).sum() <= 0.1) f.Fail("camera.color_crosstalk", "rows whose sum is positive (each channel sees white)");
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.color_crosstalk[3 * r + k] = m(r, k);
}

void ParseCamera(const JsonFields& f, const Json& s, SimCameraConfig& c) {
  CheckKnownKeys(f, s, "camera",
                 {"backend", "width_px", "height_px", "pixel_um", "focal_mm", "f_number", "principal_offset_px",
                  "distortion", "look_at_mm", "distance_mm", "azimuth_deg", "elevation_deg", "pixel_format",
                  "black_level_dn", "full_well_e", "read_noise_e", "noise", "color_white_dn", "exposure_us",
                  "illuminant_rgb", "color_crosstalk"});
  CheckBackend(f, s, "camera");
  ReadInteger(f, s, "camera", "width_px", c.width_px, 16, 8192);
  ReadInteger(f, s, "camera", "height_px", c.height_px, 16, 8192);
  if (c.width_px % 2 || c.height_px % 2) f.Fail("camera.width_px", "even sizes (a Bayer mosaic has 2x2 cells)");
  ReadNumber(f, s, "camera", "pixel_um", c.pixel_um, 0.5, 50);
  ReadNumber(f, s, "camera", "focal_mm", c.focal_mm, 1, 500);
  ReadNumber(f, s, "camera", "f_number", c.f_number, 0.7, 64);
  ReadArray(f, s, "camera", "principal_offset_px", c.principal_offset_px, -500, 500);
  ReadArray(f, s, "camera", "distortion", c.distortion, -2, 2);
  ReadArray(f, s, "camera", "look_at_mm", c.look_at_mm, -1e4, 1e4);
  ReadNumber(f, s, "camera", "distance_mm", c.distance_mm, 50, 1e4);
  ReadNumber(f, s, "camera", "azimuth_deg", c.azimuth_deg, -360, 360);
  ReadNumber(f, s, "camera", "elevation_deg", c.elevation_deg, -89, 89);
  if (s.contains("pixel_format")) {
    const std::string format = f.String(s["pixel_format"], "camera.pixel_format");
    if (format != "BayerRG8" && format != "Mono8") f.Fail("camera.pixel_format", "\"BayerRG8\" or \"Mono8\"");
    c.bayer = format == "BayerRG8";
  }
  ReadNumber(f, s, "camera", "black_level_dn", c.black_level_dn, 0, 64);
  ReadNumber(f, s, "camera", "full_well_e", c.full_well_e, 100, 1e7);
  ReadNumber(f, s, "camera", "read_noise_e", c.read_noise_e, 0, 1000);
  if (s.contains("noise")) c.noise = f.Bool(s["noise"], "camera.noise");
  ReadArray(f, s, "camera", "color_white_dn", c.color_white_dn, 16, 255);
  for (double w : c.color_white_dn)
    if (w <= c.black_level_dn + 8) f.Fail("camera.color_white_dn", "well above camera.black_level_dn");
  ReadNumber(f, s, "camera", "exposure_us", c.exposure_us, 1, 1e7);
  ReadArray(f, s, "camera", "illuminant_rgb", c.illuminant_rgb, 0.05, 1);
  ReadColorCrosstalk(f, s, c);
}

void ParseLaser(const JsonFields& f, const Json& s, SimLaserConfig& l) {
  CheckKnownKeys(f, s, "laser", {"backend", "wavelength_nm", "offset_right_mm", "line_sigma_mm", "peak_dn",
                                 "sensor_response_rgb"});
  CheckBackend(f, s, "laser");
  ReadNumber(f, s, "laser", "wavelength_nm", l.wavelength_nm, 380, 1100);
  ReadNumber(f, s, "laser", "offset_right_mm", l.offset_right_mm, -2000, 2000);
  if (std::abs(l.offset_right_mm) < 10) f.Fail("laser.offset_right_mm", "at least 10 mm away from the camera");
  ReadNumber(f, s, "laser", "line_sigma_mm", l.line_sigma_mm, 0.01, 10);
  ReadNumber(f, s, "laser", "peak_dn", l.peak_dn, 1, 10000);
  ReadArray(f, s, "laser", "sensor_response_rgb", l.sensor_response_rgb, 0, 1);
}

void ParseMicrostepError(const JsonFields& f, const Json& s, SimMicrostepErrorConfig& e) {
  const std::string path = "stepper.microstep_error";
  CheckKnownKeys(f, s, path, {"full_step_pct", "full_step_phase_deg", "electrical_pct", "electrical_phase_deg"});
  ReadArray(f, s, path, "full_step_pct", e.full_step_pct, 0, 20);
  ReadArray(f, s, path, "full_step_phase_deg", e.full_step_phase_deg, -360, 360);
  ReadArray(f, s, path, "electrical_pct", e.electrical_pct, 0, 20);
  ReadArray(f, s, path, "electrical_phase_deg", e.electrical_phase_deg, -360, 360);
}

void ParseStepper(const JsonFields& f, const Json& s, SimStepperConfig& st) {
  CheckKnownKeys(f, s, "stepper", {"backend", "full_steps_per_rev", "microsteps", "gear_ratio", "first_step",
                                   "step_count", "microstep_error"});
  if (s.contains("microstep_error")) ParseMicrostepError(f, s["microstep_error"], st.microstep_error);
  CheckBackend(f, s, "stepper");
  ReadInteger(f, s, "stepper", "full_steps_per_rev", st.full_steps_per_rev, 4, 10000);
  ReadInteger(f, s, "stepper", "microsteps", st.microsteps, 1, 256);
  ReadNumber(f, s, "stepper", "gear_ratio", st.gear_ratio, 0.01, 1000);
  ReadInteger(f, s, "stepper", "first_step", st.first_step, -1000000, 1000000);
  ReadInteger(f, s, "stepper", "step_count", st.step_count, 1, 100000);
}

void ParseFilter(const JsonFields& f, const Json& s, SimFilterConfig& fi) {
  CheckKnownKeys(f, s, "filter", {"backend", "laser_transmission", "ambient_transmission", "glass_thickness_mm",
                                  "glass_tilt_deg", "glass_index", "glass_shift_direction_deg"});
  CheckBackend(f, s, "filter");
  ReadNumber(f, s, "filter", "glass_thickness_mm", fi.glass_thickness_mm, 0, 10);
  ReadNumber(f, s, "filter", "glass_tilt_deg", fi.glass_tilt_deg, -20, 20);
  ReadNumber(f, s, "filter", "glass_index", fi.glass_index, 1, 2.5);
  ReadNumber(f, s, "filter", "glass_shift_direction_deg", fi.glass_shift_direction_deg, -360, 360);
  ReadNumber(f, s, "filter", "laser_transmission", fi.laser_transmission, 0, 1);
  ReadNumber(f, s, "filter", "ambient_transmission", fi.ambient_transmission, 0, 1);
}

// The same field, name and range as a real rig file's (rig_config.cc).
void ParseSafety(const JsonFields& f, const Json& s, SimRigConfig& rig) {
  CheckKnownKeys(f, s, "safety", {"watchdog_ms", "comment"});
  ReadInteger(f, s, "safety", "watchdog_ms", rig.watchdog_ms, 100, 600000);
}

SimRigConfig Parse(const std::string& text, const std::string& source, SimRigConfig rig) {
  const JsonFields f(source);
  const Json root = f.Parse(text);
  CheckKnownKeys(f, root, "(top level)",
                 {"format", "version", "name", "comment", "camera", "laser", "stepper", "filter", "scene", "effects",
                  "safety", "turntable",
                  "check_limits"});
  if (f.String(f.Get(root, "format", ""), "format") != "colorscan-rig") f.Fail("format", "\"colorscan-rig\"");
  if (f.Integer(f.Get(root, "version", ""), "version", 0, 1000) != 1) f.Fail("version", "1");
  if (root.contains("name")) rig.name = f.String(root["name"], "name");
  if (root.contains("camera")) ParseCamera(f, root["camera"], rig.camera);
  if (root.contains("laser")) ParseLaser(f, root["laser"], rig.laser);
  if (root.contains("stepper")) ParseStepper(f, root["stepper"], rig.stepper);
  if (root.contains("filter")) ParseFilter(f, root["filter"], rig.filter);
  if (root.contains("turntable")) {
    CheckBackend(f, root["turntable"], "turntable");
    rig.turntable = ParseSimTurntable(f, root["turntable"]);
  }
  if (root.contains("scene")) {
    const Json& s = root["scene"];
    CheckKnownKeys(f, s, "scene", {"ambient_background", "support", "object"});
    ReadNumber(f, s, "scene", "ambient_background", rig.ambient_background, 0, 1);
    if (s.contains("support")) {
      const std::string support = f.String(s["support"], "scene.support");
      if (support != "plinth" && support != "none") f.Fail("scene.support", "\"plinth\" or \"none\"");
      rig.support = support == "plinth";
    }
    if (s.contains("object")) {
      rig.object = f.String(s["object"], "scene.object");
      if (!IsBuiltinObject(rig.object)) f.Fail("scene.object", "\"figurine\", \"pebble\", \"dark-vase\", \"sphere-bar\" or \"flat-plate\"");
    }
  }
  if (root.contains("effects")) {
    const Json& e = root["effects"];
    CheckKnownKeys(f, e, "effects", {"speckle", "microstep_error", "filter_shift"});
    if (e.contains("speckle")) rig.speckle = f.Bool(e["speckle"], "effects.speckle");
    if (e.contains("microstep_error")) rig.microstep_error = f.Bool(e["microstep_error"], "effects.microstep_error");
    if (e.contains("filter_shift")) rig.filter_shift = f.Bool(e["filter_shift"], "effects.filter_shift");
  }
  if (root.contains("safety")) ParseSafety(f, root["safety"], rig);
  if (root.contains("check_limits")) {
    // Like every field of a simulated rig file: a limit not stated keeps the default rig's.
    const core::ArtifactMpe stated = core::ParseCheckLimits(f, root["check_limits"], "check_limits");
    using M = core::ArtifactMpe;
    for (auto limit : {&M::probing_form_mm, &M::probing_size_mm, &M::sphere_spacing_mm, &M::flatness_mm})
      if (stated.*limit) rig.check_limits.*limit = stated.*limit;
  }
  return rig;
}

Eigen::Vector3d ToVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// The rig's microstep error as the rotating model's terms (calibration.h): amplitude A and
// phase p of A sin(x + p) = A sin(p) cos(x) + A cos(p) sin(x), in degrees at the laser.
void SetMicrostepTerms(const SimStepperConfig& stepper, core::RotatingPlaneModel* model) {
  const double full_step_deg = stepper.StepDeg() * stepper.microsteps;
  const auto& e = stepper.microstep_error;
  // Periods 4m, 2m (electrical cycle, 1st and 2nd harmonic), m, m/2 (full step).
  const double amplitude_pct[4] = {e.electrical_pct[0], e.electrical_pct[1], e.full_step_pct[0], e.full_step_pct[1]};
  const double phase_deg[4] = {e.electrical_phase_deg[0], e.electrical_phase_deg[1], e.full_step_phase_deg[0],
                               e.full_step_phase_deg[1]};
  model->microsteps_per_full_step = stepper.microsteps;
  for (int h = 0; h < 4; ++h) {
    const double amplitude_deg = amplitude_pct[h] / 100 * full_step_deg, phase = phase_deg[h] * M_PI / 180;
    model->microstep_terms_deg[2 * h] = amplitude_deg * std::sin(phase);
    model->microstep_terms_deg[2 * h + 1] = amplitude_deg * std::cos(phase);
  }
}

}  // namespace

std::array<double, 2> SimFilterConfig::ImageShiftPx(double pixel_um) const {
  const double a = glass_tilt_deg * M_PI / 180, n = glass_index;
  const double shift_mm =
      glass_thickness_mm * std::sin(a) * (1 - std::cos(a) / std::sqrt(n * n - std::sin(a) * std::sin(a)));
  const double shift_px = shift_mm / (pixel_um * 1e-3), direction = glass_shift_direction_deg * M_PI / 180;
  return {shift_px * std::cos(direction), shift_px * std::sin(direction)};
}

core::Calibration SimRigConfig::TrueCalibration() const {
  core::Calibration cal;
  // Camera: pinhole with the configured lens, pixel centres at integer coordinates.
  auto& k = cal.camera;
  k.width_px = camera.width_px;
  k.height_px = camera.height_px;
  k.fx_px = k.fy_px = camera.focal_mm / (camera.pixel_um * 1e-3);
  k.cx_px = (camera.width_px - 1) / 2.0 + camera.principal_offset_px[0];
  k.cy_px = (camera.height_px - 1) / 2.0 + camera.principal_offset_px[1];
  k.distortion = camera.distortion;

  // Camera pose: at distance_mm from look_at, seen from (azimuth, elevation), z up in the world.
  const double az = camera.azimuth_deg * M_PI / 180, el = camera.elevation_deg * M_PI / 180;
  const Eigen::Vector3d target = ToVector(camera.look_at_mm);
  const Eigen::Vector3d toward_camera(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  const Eigen::Vector3d center = target + camera.distance_mm * toward_camera;
  const Eigen::Vector3d z_axis = -toward_camera;
  const Eigen::Vector3d x_axis = z_axis.cross(Eigen::Vector3d::UnitZ()).normalized();  // right
  const Eigen::Vector3d y_axis = z_axis.cross(x_axis);                                 // down
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  world_from_camera.linear() << x_axis, y_axis, z_axis;
  world_from_camera.translation() = center;
  cal.camera_from_world = world_from_camera.inverse();

  // Laser: beside the camera, turning about the camera's up direction; the middle step of the
  // sweep aims at look_at. Every plane holds the axis (the paper's Fig. 3).
  const Eigen::Vector3d emitter = center + laser.offset_right_mm * x_axis;
  const Eigen::Vector3d axis = -y_axis;
  Eigen::Vector3d to_target = target - emitter;
  to_target = (to_target - to_target.dot(axis) * axis).normalized();
  const double step_rad = stepper.StepDeg() * M_PI / 180;
  const int middle_step = stepper.first_step + stepper.step_count / 2;
  const Eigen::Vector3d along_at_zero = Eigen::AngleAxisd(-middle_step * step_rad, axis) * to_target;
  const Eigen::Vector3d normal_at_zero = axis.cross(along_at_zero).normalized();
  core::RotatingPlaneModel model;
  model.axis_point_mm = emitter;
  model.axis_dir = axis;
  model.plane_at_zero << normal_at_zero, -normal_at_zero.dot(emitter);
  model.step_deg = stepper.StepDeg();
  model.first_step = stepper.first_step;
  // With effects.microstep_error the true planes turn by the ideal angle plus the error.
  if (microstep_error && stepper.microsteps >= 2) SetMicrostepTerms(stepper, &model);
  cal.laser.rotating = model;
  cal.laser.first_step = stepper.first_step;
  for (int i = 0; i < stepper.step_count; ++i) cal.laser.planes.push_back(model.PlaneAtStep(stepper.first_step + i));

  if (filter_shift) {
    const auto shift = filter.ImageShiftPx(camera.pixel_um);
    cal.filter_shift_px = {shift[0], shift[1]};
  }
  cal.color.black_dn = camera.black_level_dn;
  cal.color.white_dn = ToVector(camera.color_white_dn);
  cal.color.ccm = TrueColorMatrix(camera);
  return cal;
}

SimRigConfig DefaultSimRig() { return Parse(kDefaultRigJson, "resources/rigs/sim-default.json", SimRigConfig{}); }

const char* DefaultSimRigJson() { return kDefaultRigJson; }

SimRigConfig SimRigByName(const std::string& name) {
  SimRigConfig rig = DefaultSimRig();
  // ":turntable" anywhere after "sim": the same rig with its object on the simulated turntable.
  if (const std::size_t at = name.find(":turntable");
      at != std::string::npos && (at + 10 == name.size() || name[at + 10] == ':')) {
    rig = SimRigByName(name.substr(0, at) + name.substr(at + 10));
    rig.turntable = DefaultSimTurntable();
    rig.name += "-turntable";
    return rig;
  }
  if (name == "sim") return rig;
  if (name == "sim:ideal") {
    rig.name = "sim-ideal";
    rig.speckle = rig.microstep_error = rig.filter_shift = false;
    // Without speckle the check's ranges are the rig's systematic errors alone (measured PF
    // 0.247 mm, F 0.024 mm; docs/calibration.md): the limits chosen for them.
    rig.check_limits = {0.30, 0.05, 0.10, 0.10};
    return rig;
  }
  // "sim:OBJECT" and "sim:ideal:OBJECT": the same rig scanning another built-in object.
  const std::size_t last = name.rfind(':');
  if (last != std::string::npos && last > 0 && IsBuiltinObject(name.substr(last + 1)) &&
      (name.substr(0, last) == "sim" || name.substr(0, last) == "sim:ideal")) {
    rig = SimRigByName(name.substr(0, last));
    rig.object = name.substr(last + 1);
    return rig;
  }
  throw core::InputError("unknown simulated rig '" + name +
                         "' (expected sim, sim:ideal, either followed by :pebble, :dark-vase, :sphere-bar or :flat-plate, or a rig JSON file)");
}

SimRigConfig ParseSimRig(const std::string& json_text, const std::string& source_name) {
  return Parse(json_text, source_name, DefaultSimRig());
}

}  // namespace colorscan::hw::sim

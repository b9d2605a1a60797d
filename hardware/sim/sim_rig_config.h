#pragma once
// The settings of a simulated rig (resources/rigs/sim-default.json documents every field),
// and the exact geometry that follows from them: the true calibration of the simulator.

#include <array>
#include <optional>
#include <string>

#include "core/calibration/calibration.h"
#include "core/evaluation/artifact.h"
#include "hardware/sim/sim_turntable.h"

namespace colorscan::hw::sim {

struct SimCameraConfig {
  int width_px = 1280, height_px = 1024;
  double pixel_um = 5.3;
  double focal_mm = 16.0;
  double f_number = 4.0;
  std::array<double, 2> principal_offset_px{0, 0};  // from the image centre
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  // k1, k2, p1, p2, k3
  std::array<double, 3> look_at_mm{0, 0, 0};
  double distance_mm = 420;
  double azimuth_deg = 45, elevation_deg = 25;  // of the camera, seen from look_at
  bool bayer = true;                  // BayerRG8, else Mono8
  double black_level_dn = 4;
  double full_well_e = 10000;         // electrons at 255 DN
  double read_noise_e = 6;
  bool noise = true;                  // shot and read noise (tests of the geometry turn it off)
  std::array<double, 3> color_white_dn{222, 226, 218};  // a white surface in the color picture
  // The scene's light per channel (relative) and the sensor's spectral crosstalk (camera
  // channel from scene R, G, B; row-major): a color picture's value above black is
  // diag(k) C diag(L) albedo, k scaled so a white surface still gives color_white_dn
  // (sim_color_response.h). The identity and white light are an ideal camera.
  std::array<double, 3> illuminant_rgb{1, 1, 1};
  std::array<double, 9> color_crosstalk{1, 0, 0, 0, 1, 0, 0, 0, 1};
  double exposure_us = 8000;
};

struct SimLaserConfig {
  double wavelength_nm = 650;     // of the laser (the speckle's scale follows it)
  double offset_right_mm = 200;   // laser beside the camera, along the camera's x axis
  double line_sigma_mm = 0.15;    // Gaussian profile across the light plane
  double peak_dn = 210;           // a white surface facing the laser, at the line centre
  std::array<double, 3> sensor_response_rgb{1.0, 0.08, 0.03};  // camera channels at 650 nm
};

// The driver's repeating microstep angle error (effects.microstep_error), in percent of a
// full step: the 1st and 2nd harmonic of the full step and of the electrical cycle (4 full
// steps), each amplitude * sin(2 pi h k / period + phase), k the microstep count from a full
// step. Real drivers show a few percent (the coil currents' sine/cosine table against the
// motor's detent torque).
struct SimMicrostepErrorConfig {
  std::array<double, 2> full_step_pct{2.0, 0.8};
  std::array<double, 2> full_step_phase_deg{20, 75};
  std::array<double, 2> electrical_pct{1.0, 0.4};
  std::array<double, 2> electrical_phase_deg{140, 260};
};

struct SimStepperConfig {
  SimMicrostepErrorConfig microstep_error;
  int full_steps_per_rev = 200;
  int microsteps = 16;
  double gear_ratio = 2.0;
  int first_step = 0;
  int step_count = 390;
  double StepDeg() const { return 360.0 / (full_steps_per_rev * microsteps * gear_ratio); }
};

struct SimFilterConfig {
  double laser_transmission = 0.92;
  double ambient_transmission = 0.01;
  // The filter's glass plate (effects.filter_shift), just in front of the sensor: tilted by
  // glass_tilt_deg about an axis in the sensor plane, it shifts the whole image sideways by
  // t sin(a) (1 - cos(a) / sqrt(n^2 - sin^2(a))) (a plane-parallel plate), toward the image
  // direction glass_shift_direction_deg (from +u toward +v).
  double glass_thickness_mm = 1.0;
  double glass_tilt_deg = 2.0;
  double glass_index = 1.52;
  double glass_shift_direction_deg = 30;
  // The shift of the laser pictures (filter closed) against the open ones, in pixels.
  std::array<double, 2> ImageShiftPx(double pixel_um) const;
};

struct SimRigConfig {
  std::string name = "sim-default";
  SimCameraConfig camera;
  SimLaserConfig laser;
  SimStepperConfig stepper;
  SimFilterConfig filter;
  double ambient_background = 0.02;  // reflectance of what lies behind the scene
  bool support = true;               // the plinth the object rests on
  std::string object = "figurine";   // the built-in object scanned (builtin_objects.h), unless a mesh is given
  bool speckle = false, microstep_error = false, filter_shift = false;  // effects (ARCHITECTURE.md)
  // safety.watchdog_ms: how long the scan's thread may go without kicking the laser watchdog
  // while the laser is on (hw::Rig::watchdog_timeout). The default is the safety default; a
  // run under a sanitizer, whose laser pictures render 5-15x slower, lengthens it in its rig
  // file or with --rig sim:watchdog_ms=N (sim_faults.h).
  int watchdog_ms = 2000;
  // The object (and the support, now the platter) on a turntable instead of turned by hand.
  std::optional<SimTurntableConfig> turntable;
  // check_limits: the acceptance limits of the calibration check (hw::Rig::check_limits);
  // sim-default.json states them from the rig's noise, sim:ideal has its own (SimRigByName).
  core::ArtifactMpe check_limits;

  // The exact calibration of this rig (camera, every laser plane of the sweep, color response).
  core::Calibration TrueCalibration() const;
};

// The default rig (resources/rigs/sim-default.json, compiled in).
SimRigConfig DefaultSimRig();
// The text of resources/rigs/sim-default.json as compiled in (for the support bundle).
const char* DefaultSimRigJson();
// "sim" or "sim:ideal" (the default without speckle, microstep errors and filter shift), each
// optionally followed by ":pebble" or ":dark-vase" (another built-in object); ":turntable"
// after "sim" or "sim:ideal" puts the object on the simulated turntable (sim_turntable.h).
SimRigConfig SimRigByName(const std::string& name);
// Parses a rig JSON whose devices are all "sim". Throws core::InputError naming the field.
// Whether `name` is one of the built-in objects' names (figurine, pebble, dark-vase).
bool IsBuiltinObject(const std::string& name);
SimRigConfig ParseSimRig(const std::string& json_text, const std::string& source_name);

}  // namespace colorscan::hw::sim

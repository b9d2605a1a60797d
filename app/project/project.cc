#include "app/project/project.h"

#include <cstdio>
#include <filesystem>
#include <functional>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/json_fields.h"
#include "core/laserline/laser_exposure.h"
#include "core/laserline/laser_line.h"

namespace colorscan::app {

namespace fs = std::filesystem;
using core::Json;

void PrepareOutputDirectory(const std::string& path, bool force) {
  std::error_code error;
  if (fs::exists(path, error)) {
    if (!fs::is_directory(path, error)) throw core::InputError("--out " + path + ": exists and is not a folder");
    if (!fs::is_empty(path, error) && !force)
      throw core::InputError("--out " + path + ": the folder exists and is not empty (give --force to write into it)");
  }
  fs::create_directories(path, error);
  if (error) throw core::InputError("--out " + path + ": cannot create the folder: " + error.message());
}

std::string FrameFileName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frames/frame_%03d.ply", index);
  return name;
}

std::string RawFileName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "raw/frame_%03d.raw", index);
  return name;
}

namespace {

// Version 1 (the spine) had no scan plan: the frames it lists are all it planned, with every
// step, seed 1 and the built-in object (the only settings the spine's scan wrote projects with
// a plan-less manifest for).
void MigrateV1ToV2(Json& root) {
  const std::size_t frames = root.contains("frames") && root["frames"].is_array() ? root["frames"].size() : 0;
  root["scan"] = {{"frames", frames}, {"step_stride", 1}, {"seed", 1}, {"object", ""}, {"keep_raw", false}};
  root["version"] = 2;
}

// Version 2 did not record how the laser pictures were taken and read: the defaults of
// `scan` (a project scanned with other options cannot be told apart; the frames on disk keep
// what they were made with).
void MigrateV2ToV3(Json& root) {
  if (root.contains("scan") && root["scan"].is_object()) {
    root["scan"]["line_method"] = "gaussian";
    root["scan"]["laser_exposure"] = "fixed";
    root["scan"]["laser_exposure_factors"] = {1, 4};
  }
  root["version"] = 3;
}

// Brings a manifest of any older version up to kVersion, one step at a time.
void MigrateManifest(Json& root, int version) {
  if (version < 2) MigrateV1ToV2(root);
  if (version < 3) MigrateV2ToV3(root);
}

// A name the scan's option takes, or the field named as wrong.
std::string NameOf(const core::JsonFields& f, const Json& plan, const std::string& key,
                   const std::function<void(const std::string&)>& check, const std::string& expected) {
  const std::string name = f.String(f.Get(plan, key, "scan"), "scan." + key);
  try {
    check(name);
  } catch (const core::InputError&) {
    f.Fail("scan." + key, expected);
  }
  return name;
}

std::vector<double> ReadExposureFactors(const core::JsonFields& f, const Json& plan) {
  const char* const kFactors = "1 to 8 factors, each above 0 and at most 1000";
  const Json& list = f.Get(plan, "laser_exposure_factors", "scan");
  if (!list.is_array() || list.empty() || list.size() > 8) f.Fail("scan.laser_exposure_factors", kFactors);
  core::LaserExposurePlan exposure;  // its rules are the scan's (--laser-exposure-factors)
  exposure.multi_factors.clear();
  for (std::size_t i = 0; i < list.size(); ++i)
    exposure.multi_factors.push_back(f.Number(list[i], "scan.laser_exposure_factors[" + std::to_string(i) + "]"));
  if (const std::string problem = exposure.Validate(); !problem.empty()) f.Fail("scan.laser_exposure_factors", kFactors);
  return exposure.multi_factors;
}

ScanPlan ReadPlan(const core::JsonFields& f, const Json& plan) {
  ScanPlan p;
  p.frames = f.Integer(f.Get(plan, "frames", "scan"), "scan.frames", 0, 100000);
  p.step_stride = f.Integer(f.Get(plan, "step_stride", "scan"), "scan.step_stride", 1, 64);
  p.seed = unsigned(f.NumberIn(f.Get(plan, "seed", "scan"), "scan.seed", 0, 4294967295.0));
  p.object = f.String(f.Get(plan, "object", "scan"), "scan.object");
  p.keep_raw = f.Bool(f.Get(plan, "keep_raw", "scan"), "scan.keep_raw");
  p.line_method = NameOf(f, plan, "line_method", [](const std::string& n) { core::LineMethodFromName(n); },
                         "gaussian, cog or steger");
  p.laser_exposure = NameOf(f, plan, "laser_exposure", [](const std::string& n) { core::ExposureModeFromName(n); },
                            "fixed, auto or multi");
  p.laser_exposure_factors = ReadExposureFactors(f, plan);
  if (plan.contains("paint_correction")) p.paint_correction = f.Bool(plan.at("paint_correction"), "scan.paint_correction");
  return p;
}

}  // namespace

void WriteManifest(const std::string& project_dir, const ProjectManifest& manifest) {
  Json frames = Json::array();
  for (const FrameRecord& f : manifest.frames) {
    frames.push_back({{"index", f.index},
                      {"file", f.file},
                      {"points", f.points},
                      {"first_step", f.first_step},
                      {"step_count", f.step_count},
                      {"color_exposure_us", f.color_exposure_us},
                      {"laser_exposure_us", f.laser_exposure_us},
                      {"scan_seconds", f.scan_seconds}});
    if (!f.raw_file.empty()) frames.back()["raw"] = f.raw_file;
    if (f.turntable_step) frames.back()["turntable_step"] = *f.turntable_step;
  }
  const ScanPlan& p = manifest.plan;
  Json plan = {{"frames", p.frames}, {"step_stride", p.step_stride}, {"seed", p.seed}, {"object", p.object},
                     {"keep_raw", p.keep_raw}, {"line_method", p.line_method},
                     {"laser_exposure", p.laser_exposure}, {"laser_exposure_factors", p.laser_exposure_factors}};
  if (p.paint_correction) plan["paint_correction"] = true;
  const Json root = {{"format", "colorscan-project"},
                     {"version", ProjectManifest::kVersion},
                     {"rig", manifest.rig},
                     {"calibration", manifest.calibration_file},
                     {"calibration_source", manifest.calibration_source},
                     {"units", "mm"},
                     {"scan", plan},
                     {"frames", frames}};
  core::WriteFileAtomically(project_dir + "/project.json", root.dump(2) + "\n");
}

ProjectManifest ReadManifest(const std::string& project_dir) {
  const std::string path = project_dir + "/project.json";
  const core::JsonFields f(path);
  Json root = f.Parse(core::ReadWholeFile(path));
  if (!root.is_object()) f.Fail("(top level)", "a JSON object");
  if (f.String(f.Get(root, "format", ""), "format") != "colorscan-project") f.Fail("format", "\"colorscan-project\"");
  const int version = f.Integer(f.Get(root, "version", ""), "version", 0, 1000000);
  if (version > ProjectManifest::kVersion)
    f.Fail("version", "at most " + std::to_string(ProjectManifest::kVersion) + " (the project was written by a newer colorscan)");
  if (version < 1) f.Fail("version", "1 or more");
  MigrateManifest(root, version);
  ProjectManifest m;
  m.read_from_version = version;
  m.plan = ReadPlan(f, f.Get(root, "scan", ""));
  m.rig = f.String(f.Get(root, "rig", ""), "rig");
  m.calibration_file = f.String(f.Get(root, "calibration", ""), "calibration");
  if (root.contains("calibration_source")) m.calibration_source = f.String(root["calibration_source"], "calibration_source");
  const Json& frames = f.Get(root, "frames", "");
  if (!frames.is_array()) f.Fail("frames", "an array");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string at = "frames[" + std::to_string(i) + "]";
    const Json& fr = frames[i];
    FrameRecord r;
    r.file = f.String(f.Get(fr, "file", at), at + ".file");
    r.index = fr.contains("index") ? f.Integer(fr["index"], at + ".index", 0, 1000000) : int(i);
    if (fr.contains("points")) r.points = std::size_t(f.NumberIn(fr["points"], at + ".points", 0, 1e12));
    if (fr.contains("first_step")) r.first_step = f.Integer(fr["first_step"], at + ".first_step", -1000000, 1000000);
    if (fr.contains("step_count")) r.step_count = f.Integer(fr["step_count"], at + ".step_count", 0, 1000000);
    if (fr.contains("color_exposure_us")) r.color_exposure_us = f.Number(fr["color_exposure_us"], at + ".color_exposure_us");
    if (fr.contains("laser_exposure_us")) r.laser_exposure_us = f.Number(fr["laser_exposure_us"], at + ".laser_exposure_us");
    if (fr.contains("scan_seconds")) r.scan_seconds = f.Number(fr["scan_seconds"], at + ".scan_seconds");
    if (fr.contains("raw")) r.raw_file = f.String(fr["raw"], at + ".raw");
    if (fr.contains("turntable_step"))
      r.turntable_step = f.Integer(fr["turntable_step"], at + ".turntable_step", -2000000000, 2000000000);
    m.frames.push_back(r);
  }
  return m;
}

}  // namespace colorscan::app

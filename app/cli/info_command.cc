#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/project/project.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/mesh_file.h"
#include "core/io/model_file.h"
#include "core/io/ply.h"

namespace colorscan::app::cli {
namespace {

namespace fs = std::filesystem;

void PrintCloud(const std::string& path, const core::PointCloud& cloud) {
  std::cout << path << "\n  points: " << cloud.size() << "\n  faces: " << cloud.faces.size() << "\n  attributes: xyz";
  if (cloud.has_colors()) std::cout << " rgb";
  if (cloud.has_normals()) std::cout << " normals";
  if (cloud.has_curvature()) std::cout << " curvature";
  if (cloud.has_quality()) std::cout << " quality";
  if (cloud.has_organized_index()) std::cout << " step,row";
  std::cout << "\n";
  if (cloud.empty()) return;
  Eigen::Vector3f low = cloud.positions_mm.front(), high = low;
  for (const auto& p : cloud.positions_mm) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  std::cout << "  bounds (mm): [" << low.transpose() << "] .. [" << high.transpose() << "]\n"
            << "  size (mm): " << (high - low).transpose() << "\n";
}

void PrintCalibration(const std::string& path, const core::Calibration& c) {
  std::cout << path << "\n  camera: " << c.camera.width_px << "x" << c.camera.height_px << " px, fx " << c.camera.fx_px
            << " fy " << c.camera.fy_px << " cx " << c.camera.cx_px << " cy " << c.camera.cy_px << ", RMS "
            << c.camera_rms_px << " px\n  laser: " << c.laser.planes.size() << " per-step planes from step "
            << c.laser.first_step << (c.laser.rotating ? ", rotating-plane model" : "") << ", RMS " << c.laser.rms_mm
            << " mm\n";
}

void PrintProject(const std::string& dir) {
  const ProjectManifest m = ReadManifest(dir);
  std::size_t points = 0;
  for (const auto& f : m.frames) points += f.points;
  std::cout << dir << "\n  project, rig " << m.rig << ", calibration " << m.calibration_file << " ("
            << m.calibration_source << ")\n  frames: " << m.frames.size() << ", points: " << points << "\n";
  for (const auto& f : m.frames)
    std::cout << "    " << f.file << ": " << f.points << " points, " << f.step_count << " steps, " << f.scan_seconds
              << " s" << (f.raw_file.empty() ? "" : ", raw pictures kept") << "\n";
  std::cout << "  format version " << m.read_from_version
            << (m.read_from_version < ProjectManifest::kVersion ? " (migrated on reading)" : "") << ", planned frames "
            << m.plan.frames << ", stride " << m.plan.step_stride << "\n";
}

int RunInfo(const std::string& path) {
  std::error_code error;
  if (!fs::exists(path, error)) throw core::InputError(path + ": no such file or folder");
  if (fs::is_directory(path, error)) {
    if (!fs::exists(path + "/project.json")) throw core::InputError(path + ": a folder without project.json");
    PrintProject(path);
    return 0;
  }
  const std::string ext = fs::path(path).extension().string();
  if (const auto format = core::ModelFormatForPath(path)) {  // .ply .obj .stl .xyz .csv .pcd
    PrintCloud(path, core::ReadModel(path));
    std::cout << "  format: " << core::ModelFormatName(*format) << ", units: mm\n";
  } else if (fs::path(path).filename() == "project.json") {
    PrintProject(fs::path(path).parent_path().string());
  } else if (ext == ".json") {
    PrintCalibration(path, core::ReadCalibration(path));
  } else {
    throw core::InputError(path + ": unknown file type '" + ext + "' (expected .ply, .obj, .stl, .xyz, .csv, .pcd, a calibration .json or a project)");
  }
  return 0;
}

}  // namespace

void AddInfoCommand(CLI::App& app, Runner& run) {
  auto path = std::make_shared<std::string>();
  CLI::App* info = app.add_subcommand("info", "Describe a model file (PLY, OBJ, STL, XYZ, CSV, PCD), a calibration file or a project");
  info->add_option("FILE", *path, "the file or project folder")->required();
  info->callback([path, &run] { run = [path] { return RunInfo(*path); }; });
}

}  // namespace colorscan::app::cli

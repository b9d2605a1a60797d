#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "app/merge/merge_job.h"
#include "core/common/errors.h"
#include "core/log/session_log.h"

namespace colorscan::app::cli {
namespace {

struct MergeArguments {
  MergeOptions options;
  bool quiet = false;
};

int RunMergeCommand(const MergeArguments& a) {
  // Check the input before anything is written.
  const std::string& project = a.options.project_dir;
  if (!std::filesystem::is_directory(project)) throw core::InputError("PROJECT " + project + ": no such folder");
  if (!std::filesystem::exists(project + "/project.json"))
    throw core::InputError("PROJECT " + project + ": no project.json (not a colorscan project)");
  for (const std::string& out : {a.options.model_path, a.options.mesh_path})
    if (!out.empty() && std::filesystem::is_directory(out)) throw core::InputError(out + ": is a folder, expected a .ply file");
  core::log::AddProjectLog(project);
  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);
  const MergeResult r = RunMerge(a.options, progress);
  if (r.cancelled) {
    std::cerr << "colorscan-cli: interrupted: nothing written\n";
    return 130;
  }
  int registered = 0;
  double worst_rms = 0;
  for (std::size_t f = 0; f < r.frame_files.size(); ++f)
    if (r.registration.registered[f]) ++registered, worst_rms = std::max(worst_rms, r.registration.rms_mm[f]);
  std::cout << "merged " << registered << " of " << r.frame_files.size() << " frame(s) (worst frame RMS " << worst_rms
            << " mm, " << r.registration.graph.edges_kept << " pair(s) in the pose graph, "
            << r.registration.graph.edges_dropped << " dropped); model " << r.model_points << " points -> "
            << r.model_path << "; poses -> " << r.registration_path << "\n";
  const auto& g = r.registration;
  std::cout << "seconds: support " << g.seconds_support << ", features " << g.seconds_features << ", pairs "
            << g.seconds_pairs << ", pose graph " << g.seconds_graph << ", fusion " << r.seconds_fuse << ", mesh "
            << r.seconds_mesh << "\n";
  if (!r.mesh_path.empty())
    std::cout << "mesh " << r.mesh_faces << " triangles (" << r.mesh_report.holes_filled << " hole(s) filled, "
              << r.mesh_report.holes_left << " left open) -> " << r.mesh_path << "\n";
  if (!r.registration.message.empty()) std::cerr << "colorscan-cli: " << r.registration.message << "\n";
  if (!r.registration.turntable_warning.empty()) std::cerr << "colorscan-cli: " << r.registration.turntable_warning << "\n";
  return 0;
}

}  // namespace

void AddMergeCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<MergeArguments>();
  CLI::App* merge = app.add_subcommand("merge", "Register a project's frames and fuse them into one colored model");
  merge->add_option("PROJECT", args->options.project_dir, "the project folder (project.json, frames/)")->required();
  merge->add_option("--out", args->options.model_path, "the model to write (default PROJECT/model.ply)");
  merge->add_option("--mesh", args->options.mesh_path, "also write a colored triangle mesh (volumetric integration)");
  merge->add_option("--mesh-voxel", args->options.mesh.voxel_mm, "the mesh's voxel edge, mm")
      ->check(CLI::Range(0.1, 10.0))->capture_default_str();
  // Checked as a signed number: CLI11 would read -5 into the unsigned count as a huge one.
  merge->add_option("--target-faces", args->options.mesh_cleanup.target_faces, "decimate the mesh to at most this many triangles (0: keep all)")
      ->check(CLI::Range(0LL, 1000000000LL));
  merge->add_option("--max-hole-edges", args->options.mesh_cleanup.max_hole_edges, "fill mesh holes of at most this many boundary edges")
      ->check(CLI::Range(0, 100000))->capture_default_str();
  merge->add_flag("--watertight", args->options.mesh_cleanup.watertight, "close every hole of the mesh (for printing)");
  merge->add_option("--color-weight", args->options.registration.icp.color_weight,
                    "weight of the photometric term in ICP, 0..1 (0: geometry only)")
      ->check(CLI::Range(0.0, 0.99))->capture_default_str();
  merge->add_option("--chromaticity-weight", args->options.registration.icp.chromaticity_weight,
                    "weight of the shading-free chromaticity term on ICP's finest level, mm^2 per unit squared (0: off)")
      ->check(CLI::Range(0.0, 1e6))->capture_default_str();
  merge->add_option("--min-overlap", args->options.registration.min_overlap,
                    "share of a frame that must overlap another for the pair to count, 0..1")
      ->check(CLI::Range(0.01, 1.0))->capture_default_str();
  merge->add_option("--min-color-agreement", args->options.registration.min_edge_color_agreement,
                    "share of a pair's overlapping points whose colors must agree for it to be an edge, 0..1")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  merge->add_flag("--allow-unregistered", args->options.allow_unregistered,
                  "leave out frames that do not register instead of failing (exit 1)");
  merge->add_flag("--quiet", args->quiet, "no progress bar");
  merge->callback([args, &run] { run = [args] { return RunMergeCommand(*args); }; });
}

}  // namespace colorscan::app::cli

// `colorscan-cli export IN --out OUT [--format F] [--up z|y] [--no-recenter]` (docs CLI.md):
// any model colorscan reads, written in any format it writes, re-centred with the chosen up
// axis (core/geometry/model_frame.h).
#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "core/common/errors.h"
#include "core/geometry/model_frame.h"
#include "core/io/model_file.h"

namespace colorscan::app::cli {
namespace {

namespace fs = std::filesystem;

struct ExportArguments {
  std::string in, out, format, up = "z";
  bool no_recenter = false;
  bool force = false;
};

core::ModelFormat ChooseFormat(const ExportArguments& a) {
  if (!a.format.empty()) {
    const auto f = core::ModelFormatNamed(a.format);
    if (!f || !core::CanWrite(*f))
      throw core::InputError("--format " + a.format + ": expected ply, ply-ascii, obj, stl, stl-ascii, xyz or csv");
    return *f;
  }
  const auto f = core::ModelFormatForPath(a.out);
  if (!f || !core::CanWrite(*f))
    throw core::InputError("--out " + a.out + ": cannot tell the format from the extension; give --format");
  return *f;
}

int RunExport(const ExportArguments& a) {
  const core::ModelFormat format = ChooseFormat(a);
  if (a.up != "z" && a.up != "y") throw core::InputError("--up " + a.up + ": expected z or y");
  std::error_code error;
  if (fs::exists(a.out, error) && !a.force)
    throw core::InputError("--out " + a.out + ": the file exists (give --force to replace it)");
  if (fs::equivalent(a.in, a.out, error)) throw core::InputError("--out " + a.out + ": is the input file");
  core::PointCloud model = core::ReadModel(a.in);
  if (format == core::ModelFormat::kStl || format == core::ModelFormat::kStlAscii)
    if (!model.has_faces()) throw core::InputError(a.in + ": a point cloud without faces; STL holds triangles only");
  core::ToModelFrame(model, {.recenter = !a.no_recenter, .up = a.up == "y" ? core::UpAxis::kY : core::UpAxis::kZ});
  core::WriteModel(a.out, model, format);
  std::cout << "exported " << model.size() << " points, " << model.faces.size() << " faces to " << a.out << " ("
            << core::ModelFormatName(format) << ", mm, +" << a.up << " up" << (a.no_recenter ? "" : ", re-centred")
            << ")\n";
  return 0;
}

}  // namespace

void AddExportCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<ExportArguments>();
  CLI::App* cmd = app.add_subcommand("export", "Write a model (PLY, OBJ, STL, XYZ, CSV, PCD) in another format");
  cmd->add_option("IN", args->in, "the model to read (.ply, .obj, .stl, .xyz, .csv, .pcd)")->required();
  cmd->add_option("--out", args->out, "the file to write")->required();
  cmd->add_option("--format", args->format, "ply, ply-ascii, obj, stl, stl-ascii, xyz, csv (default: by --out's extension)");
  cmd->add_option("--up", args->up, "the axis that points up in the file: z (as scanned) or y")->capture_default_str();
  cmd->add_flag("--no-recenter", args->no_recenter, "keep the scan's coordinates (default: centred, resting on the ground)");
  cmd->add_flag("--force", args->force, "replace an existing --out file");
  cmd->callback([args, &run] { run = [args] { return RunExport(*args); }; });
}

}  // namespace colorscan::app::cli

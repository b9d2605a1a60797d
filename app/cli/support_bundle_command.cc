// `colorscan-cli support-bundle PROJECT [--out FILE]` (docs/reliability.md): packs the
// project's session logs, manifest, calibration, rig file and the versions into one .tar.gz.
#include <iostream>

#include "app/cli/commands.h"
#include "app/support/support_bundle.h"

namespace colorscan::app::cli {
namespace {

struct SupportBundleArguments {
  std::string project, out;
  bool force = false;
};

int RunSupportBundle(const SupportBundleArguments& a) {
  const std::string out = a.out.empty() ? DefaultSupportBundleName(a.project) : a.out;
  const SupportBundleResult r = WriteSupportBundle(a.project, out, a.force);
  for (const std::string& m : r.missing) std::cerr << "colorscan-cli: not in the bundle: " << m << "\n";
  std::cout << "support bundle " << r.path << ": " << r.entries.size() << " file(s)\n";
  for (const std::string& e : r.entries) std::cout << "  " << e << "\n";
  return 0;
}

}  // namespace

void AddSupportBundleCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<SupportBundleArguments>();
  CLI::App* cmd = app.add_subcommand(
      "support-bundle",
      "Pack a project's session logs, project.json, calibration, registration, rig file and the versions of "
      "colorscan, its libraries and the OS into one .tar.gz for a service engineer (list it with tar tzf)");
  cmd->add_option("PROJECT", args->project, "the project folder")->required();
  cmd->add_option("--out", args->out, "the .tar.gz to write (default colorscan-support-NAME-TIME.tar.gz here)");
  cmd->add_flag("--force", args->force, "replace an existing --out file");
  cmd->callback([args, &run] { run = [args] { return RunSupportBundle(*args); }; });
}

}  // namespace colorscan::app::cli

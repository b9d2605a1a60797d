// colorscan [FILE.ply]: the workstation. Opens the main window, showing FILE if given.
//
// The arguments (and FILE) are checked before QApplication exists, so that --help and a bad
// file work without a display and fail with a message and exit status 2 (docs/errors.md:
// bad usage or bad input), as the command-line tools do.

#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include <QApplication>
#include <QFile>
#include <QFileInfo>

#include "core/common/errors.h"
#include "core/io/ply.h"
#include "ui/main_window.h"
#include "ui/viewport/vtk_viewport.h"

namespace {

using colorscan::core::InputError;

constexpr int kExitFailure = 1;  // the work could not be done
constexpr int kExitUsage = 2;    // bad usage or an unreadable input file

constexpr const char* kUsage = R"(Usage: colorscan [FILE.ply]

The colorscan workstation: shows colored point clouds and meshes in a 3D view.

Arguments:
  FILE.ply     a PLY file (binary or ASCII) to open at start
  -h, --help   print this help and exit
  --version    print the version and exit

In the 3D view: left drag rotates, Shift + left drag or middle drag pans,
the wheel or right drag zooms, r fits the camera to the cloud.

Exit status: 0 when the window was closed, 2 on bad usage or an unreadable FILE.
)";

struct Options {
  std::optional<std::string> file;
  bool help = false;
  bool version = false;
};

// Throws InputError on an unknown option or more than one file.
Options ParseArguments(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      options.help = true;
    } else if (arg == "--version") {
      options.version = true;
    } else if (arg.starts_with('-')) {
      throw InputError("unknown option '" + arg + "'");
    } else if (options.file) {
      throw InputError("only one FILE can be opened, got '" + *options.file + "' and '" + arg +
                       "'");
    } else {
      options.file = arg;
    }
  }
  return options;
}

int RunWindow(int argc, char** argv, const Options& options,
              const std::optional<colorscan::core::PointCloud>& cloud) {
  colorscan::ui::VtkViewport::SetDefaultSurfaceFormat();  // before QApplication
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("colorscan"));
  QApplication::setApplicationVersion(QStringLiteral(COLORSCAN_VERSION));

  colorscan::ui::MainWindow window;
  if (cloud) {
    window.ShowCloud(*cloud, QFileInfo(QFile::decodeName(options.file->c_str())).fileName());
  }
  window.show();
  return QApplication::exec();
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = ParseArguments(argc, argv);
  } catch (const InputError& error) {
    std::cerr << "colorscan: " << error.what() << "\n" << kUsage;
    return kExitUsage;
  }
  if (options.help) {
    std::cout << kUsage;
    return 0;
  }
  if (options.version) {
    std::cout << "colorscan " << COLORSCAN_VERSION << "\n";
    return 0;
  }
  try {
    std::optional<colorscan::core::PointCloud> cloud;
    if (options.file) cloud = colorscan::core::ReadPly(*options.file);
    return RunWindow(argc, argv, options, cloud);
  } catch (const InputError& error) {
    std::cerr << "colorscan: " << error.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << "colorscan: " << error.what() << "\n";
    return kExitFailure;
  }
}

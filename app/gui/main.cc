// colorscan [FILE.ply|FILE.obj|FILE.stl|PROJECT] [--rig RIG]: the workstation. Opens the main
// window on a rig (the simulated one unless told otherwise), showing FILE if given.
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
#include "core/log/session_log.h"
#include <QSettings>

#include "ui/io/model_loader.h"
#include "ui/main_window.h"
#include "ui/viewport/vtk_viewport.h"

namespace {

using colorscan::core::InputError;

constexpr int kExitFailure = 1;  // the work could not be done
constexpr int kExitUsage = 2;    // bad usage or an unreadable input file

constexpr const char* kUsage = R"(Usage: colorscan [FILE.ply|FILE.obj|FILE.stl|PROJECT] [--rig RIG]

The colorscan workstation: scans on a rig, shows colored point clouds and meshes in a 3D view.

Arguments:
  FILE         a PLY (binary or ASCII), OBJ or STL file, or a project folder, to open at start
  --rig RIG    the rig: sim (the default), sim:ideal, or a rig JSON file; the last one used
               is remembered
  -h, --help   print this help and exit
  --version    print the version and exit

In the 3D view: left drag rotates, Shift + left drag or middle drag pans,
the wheel or right drag zooms, r fits the camera to the cloud; with Measure (M) on,
a click picks a point and a second click measures the distance.

Exit status: 0 when the window was closed, 2 on bad usage or an unreadable FILE.
)";

struct Options {
  std::optional<std::string> file;
  std::optional<std::string> rig;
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
    } else if (arg == "--rig") {
      if (i + 1 >= argc) throw InputError("--rig needs a value (sim, sim:ideal or a rig JSON file)");
      options.rig = argv[++i];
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

// Qt's warnings and errors also go to the session log (docs/reliability.md); they still reach
// stderr as with Qt's own handler.
void LogQtMessage(QtMsgType type, const QMessageLogContext&, const QString& message) {
  const std::string text = "Qt: " + message.toStdString();
  if (type == QtWarningMsg)
    colorscan::core::log::Warn(text);
  else if (type == QtCriticalMsg || type == QtFatalMsg)
    colorscan::core::log::Error(text);
  else
    colorscan::core::log::Debug(text);
  std::cerr << message.toLocal8Bit().constData() << "\n";
}

// The GUI session's log in the standard log folder; without one the window still opens.
void StartGuiSessionLog() {
  try {
    colorscan::core::log::StartSessionLog("colorscan", colorscan::core::log::DefaultLogDir());
    colorscan::core::log::Info("colorscan " COLORSCAN_VERSION " started");
    qInstallMessageHandler(LogQtMessage);
  } catch (const std::exception& error) {
    std::cerr << "colorscan: warning: no session log: " << error.what() << "\n";
  }
}

int RunWindow(int argc, char** argv, const Options& options,
              const std::optional<colorscan::ui::LoadedModel>& model) {
  colorscan::ui::VtkViewport::SetDefaultSurfaceFormat();  // before QApplication
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("colorscan"));
  QApplication::setApplicationName(QStringLiteral("colorscan"));
  QApplication::setApplicationVersion(QStringLiteral(COLORSCAN_VERSION));

  // The rig: --rig, else the one used last time, else the simulated rig.
  QSettings settings;
  colorscan::ui::MainWindowOptions window_options;
  window_options.rig_spec = options.rig ? QString::fromStdString(*options.rig)
                                        : settings.value(QStringLiteral("rig/spec"), QStringLiteral("sim")).toString();
  settings.setValue(QStringLiteral("rig/spec"), window_options.rig_spec);

  colorscan::ui::MainWindow window(window_options);
  if (model) {
    window.ShowModel(*model);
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
  StartGuiSessionLog();
  try {
    std::optional<colorscan::ui::LoadedModel> model;
    if (options.file) model = colorscan::ui::LoadModel(*options.file);
    return RunWindow(argc, argv, options, model);
  } catch (const InputError& error) {
    std::cerr << "colorscan: " << error.what() << "\n";
    colorscan::core::log::Error(error.what());
    return kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << "colorscan: " << error.what() << "\n";
    colorscan::core::log::Error(error.what());
    return kExitFailure;
  }
}

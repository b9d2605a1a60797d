// colorscan [FILE.ply|FILE.obj|FILE.stl|PROJECT] [--rig RIG]: the workstation. Opens the main
// window on a rig (the simulated one unless told otherwise), showing FILE if given.
//
// The arguments (and FILE) are checked before QApplication exists, so that --help and a bad
// file work without a display and fail with a message and exit status 2 (docs/errors.md:
// bad usage or bad input), as the command-line tools do.

#include <cstring>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QSettings>

#include "app/gui/quit_on_signal.h"
#include "core/common/errors.h"
#include "core/log/session_log.h"
#include "hardware/rig.h"
#include "ui/rig/rig_controller.h"

#include "ui/io/model_loader.h"
#include "ui/main_window.h"
#include "ui/viewport/vtk_viewport.h"

namespace {

using colorscan::core::InputError;

constexpr int kExitFailure = 1;  // the work could not be done
constexpr int kExitUsage = 2;    // bad usage or an unreadable input file
constexpr int kExitSignal = 130; // stopped by SIGTERM or SIGINT, as colorscan-cli
constexpr int kMaxAlignSeconds = 600;

constexpr const char* kUsage = R"(Usage: colorscan [FILE.ply|FILE.obj|FILE.stl|PROJECT] [--rig RIG] [--align SECONDS --confirm-laser]

The colorscan workstation: scans on a rig, shows colored point clouds and meshes in a 3D view.

Arguments:
  FILE         a PLY (binary or ASCII), OBJ or STL file, or a project folder, to open at start
  --rig RIG    the rig: sim (the default), sim:ideal, or a rig JSON file; the last one used
               is remembered
  --align SECONDS  start in the service alignment mode: the laser on for SECONDS (1..600),
               then off by itself; needs --confirm-laser (eye protection, beam path clear)
  -h, --help   print this help and exit
  --version    print the version and exit

In the 3D view: left drag rotates, Shift + left drag or middle drag pans,
the wheel or right drag zooms, r fits the camera to the cloud; with Measure (M) on,
a click picks a point and a second click measures the distance.

SIGTERM and SIGINT stop a scan or the alignment mode, turn the laser off, close the rig and quit.

Exit status: 0 when the window was closed, 2 on bad usage or an unreadable FILE,
130 when stopped by SIGTERM or SIGINT.
)";

struct Options {
  std::optional<std::string> file;
  std::optional<std::string> rig;
  std::optional<int> align_seconds;
  bool confirm_laser = false;
  bool help = false;
  bool version = false;
};

int ParseAlignSeconds(const std::string& text) {
  std::size_t used = 0;
  int seconds = 0;
  try {
    seconds = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || seconds < 1 || seconds > kMaxAlignSeconds)
    throw InputError("--align " + text + ": expected a whole number of seconds from 1 to 600");
  return seconds;
}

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
    } else if (arg == "--align") {
      if (i + 1 >= argc) throw InputError("--align needs a value (seconds, 1 to 600)");
      options.align_seconds = ParseAlignSeconds(argv[++i]);
    } else if (arg == "--confirm-laser") {
      options.confirm_laser = true;
    } else if (arg.starts_with('-')) {
      throw InputError("unknown option '" + arg + "'");
    } else if (options.file) {
      throw InputError("only one FILE can be opened, got '" + *options.file + "' and '" + arg +
                       "'");
    } else {
      options.file = arg;
    }
  }
  if (options.align_seconds && !options.confirm_laser)
    throw InputError("--align turns the laser on: it needs --confirm-laser (eye protection, beam path clear)");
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
  // Remembered without one-off options (injected faults, a laser log).
  settings.setValue(QStringLiteral("rig/spec"), QString::fromStdString(colorscan::hw::PersistentRigSpec(
                                                    window_options.rig_spec.toStdString())));

  int stopped_by = 0;
  int status = 0;
  {
    colorscan::ui::MainWindow window(window_options);
    if (model) {
      window.ShowModel(*model);
    }
    window.show();
    if (options.align_seconds) {  // queued after the rig's opening, in the rig's thread
      QMetaObject::invokeMethod(window.controller(),
                                [c = window.controller(), s = *options.align_seconds] { c->StartAlignment(s); },
                                Qt::QueuedConnection);
    }
    colorscan::gui::QuitOnSignal quit_on_signal([&](int signal_number) {
      stopped_by = signal_number;
      window.close();
      QApplication::exit(kExitSignal);
    });
    status = QApplication::exec();
  }  // the window ends here: the rig thread stops, the laser goes off, the rig is closed
  if (stopped_by != 0) {
    std::cerr << "colorscan: stopped by SIG" << sigabbrev_np(stopped_by) << ": the rig is closed, the laser is off\n";
    return kExitSignal;
  }
  return status;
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

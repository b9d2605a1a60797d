#pragma once
// The subcommands of colorscan-cli (docs CLI.md). Each returns the process exit code
// (0 done, 1 runtime failure, 2 bad usage or input, 130 interrupted).

#include <CLI/CLI.hpp>

namespace colorscan::app::cli {

// Registers a subcommand on the app; `run` is set to the function that runs it once parsed.
using Runner = std::function<int()>;
void AddScanCommand(CLI::App& app, Runner& run);
void AddInfoCommand(CLI::App& app, Runner& run);
void AddDemoCommand(CLI::App& app, Runner& run);
void AddExportCommand(CLI::App& app, Runner& run);
void AddReprocessCommand(CLI::App& app, Runner& run);
void AddDevicesCommand(CLI::App& app, Runner& run);
void AddCaptureCommand(CLI::App& app, Runner& run);
void AddRigCommand(CLI::App& app, Runner& run);  // rig check
void AddCalibrateCommand(CLI::App& app, Runner& run);
void AddCalibrateColorCommand(CLI::App& calibrate, Runner& run);  // calibrate color, on `calibrate`
void AddOpenCvYamlCommands(CLI::App& calibrate, Runner& run);  // calibrate export-opencv|import-opencv
void AddCalibrateTurntableCommand(CLI::App& calibrate, Runner& run);  // calibrate turntable, on `calibrate`
void AddMergeCommand(CLI::App& app, Runner& run);
void AddSupportBundleCommand(CLI::App& app, Runner& run);
void AddCheckCommand(CLI::App& app, Runner& run);  // the calibration check (artifacts)

// Throws InputError when `out` cannot be a calibration file to write: its folder missing, or a folder.
void CheckOut(const std::string& out);

}  // namespace colorscan::app::cli

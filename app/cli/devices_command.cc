#include <iostream>

#include "app/cli/commands.h"
#include "hardware/aravis/aravis_discovery.h"
#include "hardware/gpio/libgpiod_lines.h"

namespace colorscan::app::cli {
namespace {

int RunDevices() {
  const auto cameras = hw::aravis::ListCameras();
  std::cout << "cameras (Aravis): " << cameras.size() << "\n";
  for (const auto& c : cameras)
    std::cout << "  " << c.id << "  vendor " << c.vendor << "  model " << c.model << "  serial " << c.serial
              << "  address " << c.address << "  (" << c.protocol << ")\n";
  const auto chips = hw::gpio::ListGpioChips();
  std::cout << "GPIO chips: " << chips.size() << "\n";
  for (const auto& chip : chips)
    std::cout << "  " << chip.name << "  [" << chip.label << "]  " << chip.lines << " lines\n";
  if (!cameras.empty())
    std::cout << "open a camera by its address: --rig aravis:ADDRESS, or \"address\" in a rig file\n";
  return 0;
}

}  // namespace

void AddDevicesCommand(CLI::App& app, Runner& run) {
  CLI::App* devices = app.add_subcommand("devices", "List the cameras Aravis finds and the GPIO chips");
  devices->callback([&run] { run = [] { return RunDevices(); }; });
}

}  // namespace colorscan::app::cli

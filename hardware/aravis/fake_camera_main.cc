// colorscan-fake-camera: a GigE Vision camera on 127.0.0.1 served by libaravis's fake-camera
// API (Aravis's diagonal ramp), for trying `colorscan-cli devices`, `capture` and `rig check`
// without hardware, and for the tests. Runs until SIGINT or SIGTERM.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

#include "hardware/aravis/fake_gv_camera.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void OnSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  colorscan::hw::aravis::FakeGvCameraOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--serial" && i + 1 < argc) {
      options.serial = argv[++i];
    } else if (arg == "--address" && i + 1 < argc) {
      options.address = argv[++i];
    } else {
      std::fprintf(stderr, "usage: colorscan-fake-camera [--serial SERIAL] [--address 127.0.0.1]\n");
      return arg == "--help" ? 0 : 2;
    }
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    colorscan::hw::aravis::FakeGvCamera camera(options);
    std::printf("serving GigE Vision camera Aravis-Fake-%s on %s\n", options.serial.c_str(), options.address.c_str());
    std::fflush(stdout);
    while (!g_stop) ::usleep(20000);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "colorscan-fake-camera: %s\n", e.what());
    return 1;
  }
  return 0;
}

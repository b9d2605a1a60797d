#pragma once
// The cameras Aravis can see (GigE Vision on every interface, USB3 Vision).

#include <string>
#include <vector>

namespace colorscan::hw::aravis {

struct CameraInfo {
  std::string id;        // Aravis's device id (open by this, or better by address)
  std::string vendor, model, serial;
  std::string address;   // IP address (GigE Vision) or USB bus path
  std::string protocol;  // "GigEVision", "USB3Vision", ...
};

// Takes about a second: GigE Vision discovery waits for answers to a broadcast.
std::vector<CameraInfo> ListCameras();

}  // namespace colorscan::hw::aravis

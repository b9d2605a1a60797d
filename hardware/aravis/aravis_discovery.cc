#include "hardware/aravis/aravis_discovery.h"

#include <arv.h>

namespace colorscan::hw::aravis {
namespace {
std::string Text(const char* s) { return s ? s : ""; }
}  // namespace

std::vector<CameraInfo> ListCameras() {
  arv_update_device_list();
  std::vector<CameraInfo> cameras;
  for (unsigned i = 0; i < arv_get_n_devices(); ++i) {
    CameraInfo info;
    info.id = Text(arv_get_device_id(i));
    info.vendor = Text(arv_get_device_vendor(i));
    info.model = Text(arv_get_device_model(i));
    info.serial = Text(arv_get_device_serial_nbr(i));
    info.address = Text(arv_get_device_address(i));
    info.protocol = Text(arv_get_device_protocol(i));
    cameras.push_back(std::move(info));
  }
  return cameras;
}

}  // namespace colorscan::hw::aravis

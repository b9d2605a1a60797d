#include "hardware/library_versions.h"

#include <arv.h>
#include <embree3/rtcore_config.h>
#include <gpiod.h>

namespace colorscan::hw {

core::VersionList HardwareLibraryVersions() {
  // The libraries loaded at run time where they say so (Aravis, libgpiod), else the headers'.
  return {{"Aravis", std::to_string(arv_get_major_version()) + "." + std::to_string(arv_get_minor_version()) + "." +
                         std::to_string(arv_get_micro_version())},
          {"libgpiod", gpiod_version_string()},
          {"Embree", RTC_VERSION_STRING}};
}

}  // namespace colorscan::hw

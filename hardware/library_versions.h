#pragma once
// The device libraries' versions (Aravis, libgpiod, Embree), for the support bundle.

#include "core/log/library_versions.h"

namespace colorscan::hw {

core::VersionList HardwareLibraryVersions();

}  // namespace colorscan::hw

#pragma once
// What the rig did, in the session log (core/log/session_log.h): each device of a rig is
// wrapped by one that logs its actions (laser on and off, filter moves, steps, pictures, every
// device error) and forwards them unchanged. OpenRig() does this for every rig it opens.

#include "hardware/rig.h"

namespace colorscan::hw {

// Wraps the rig's devices (those present) and its reopen_camera; logs "rig NAME opened".
void LogRigActions(Rig& rig);

}  // namespace colorscan::hw

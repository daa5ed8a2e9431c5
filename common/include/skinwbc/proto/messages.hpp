// Every packet of the skinwbc CAN protocol. These headers are the one definition: the codec, the
// DDS IDL (tools/protogen) and docs/protocol.md are generated from them.
#pragma once

#include "skinwbc/proto/message_constants.hpp"    // protocol version, sizes, enums
#include "skinwbc/proto/messages_periodic.hpp"    // classes 5, 1, 0, 3, 4: SYNC, motors, torques, F/T, skin
#include "skinwbc/proto/messages_management.hpp"  // class 2: sensor-board management
#include "skinwbc/proto/messages_bootloader.hpp"  // class 7: flashing over CAN

// The configuration bound to its robot: what the URDF and the skin files say, so that a config
// does not repeat them (issue [icub] 4).
//   ft_sensors[].sensor  the URDF's <sensor> (by its name or its joint's: model::Model::ft_sensor)
//                        gives the frame (the cut)
//   skin[].layout        skinGui's .ini gives the boards: its cardid, in the patch's order (a slot s
//                        is read by board cardid[s / 192]); each must be a skin board on the bus
// Then every frame the configuration names must be the model's, and each F/T sensor's must carry
// a transmitted wrench. Errors are rt::ConfigError naming the file and the entry.
#pragma once
#include "skinwbc/model/model.hpp"
#include "skinwbc/rt/config.hpp"

namespace skinwbc::runtime {

void bind_to_model(rt::ControllerConfig& c, const model::Model& m);
// True once every F/T sensor has its frame and every skin patch its boards.
bool bound(const rt::ControllerConfig& c);

}  // namespace skinwbc::runtime

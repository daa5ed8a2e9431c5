// Chapter 6 scenarios with MuJoCo as the plant (direct mode): the floating 23-DoF humanoid's twin
// standing on a ground plane (a box geom under each sole), FloatingTsid at 1 kHz. MuJoCo's soft
// contacts are not the thesis's spring-dampers, and its dynamics are not ours: an independent
// check of the controller beside the runs on our simulator (floating_experiments.hpp).
#pragma once
#include <string>

#include "skinwbc/control/floating_experiments.hpp"

namespace skinwbc::sim {

// Test 3 (§6.4.4) on MuJoCo: the right hand pushes push_N on a frictionless wall at its right
// while the COM shifts 3 cm towards it and back. Metrics as run_wall_push's.
control::FloatingResult run_wall_push_mujoco(const model::Model& m, const std::string& twin_path, const control::FloatingOptions& o = {});

}  // namespace skinwbc::sim

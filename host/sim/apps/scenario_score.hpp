// skinwbc-scenario's scoring of a hil run from the simulator's truth CSV.
#pragma once
#include <string>
#include <vector>

namespace skinwbc::scenario_app {

// score-forearm-force: each KEY=TRUTH_CSV@CYCLE scored as direct mode scores (4.4)/(4.10);
// push_axis the skin's outward normal at the touch, in the forearm's frame (3 numbers).
int score_forearm_force(const std::vector<std::string>& scores, bool parallel, bool fixed_direction, const std::string& out,
                        const std::vector<double>& push_axis = {1, 0, 0});
// score-wall-push, score-switch-support or score-balance (its swing along `axis`, swing_m; 0 the
// thesis's): TRUTH_CSV@CYCLE, the cycle the controller's script started.
int score_floating(const std::string& name, const std::string& truth, const std::string& out, char axis = 'y', double swing_m = 0);

}  // namespace skinwbc::scenario_app

#include "skinwbc/sim/scenario_run.hpp"

#include <algorithm>
#include <cstdio>

#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/experiment_registry.hpp"

namespace skinwbc::sim {

static DirectResult run_direct_runs(const Scenario& s, const DirectOptions& o) {
  for (const auto& k : o.only)
    if (std::none_of(s.runs.begin(), s.runs.end(), [&](const ScenarioRun& r) { return r.name == k; })) {
      std::string known;
      for (const auto& r : s.runs) known += (known.empty() ? "" : ", ") + r.name;
      throw ScenarioError(s.path + ": no run '" + k + "' (it has " + known + ")");
    }
  model::UrdfOptions uo;
  uo.floating_base = s.floating;
  const model::Model m = model::model_from_urdf_file(o.robots_dir + "/" + s.robot, uo);
  const double duration = o.duration_s >= 0 ? o.duration_s : s.duration_s;
  DirectResult out;
  for (const auto& run : s.runs) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), run.name) == o.only.end()) continue;
    std::fprintf(stderr, "running %s %s on %s ...\n", s.name.c_str(), run.name.c_str(),
                 s.plant == "mujoco" ? "MuJoCo"
                 : s.plant == "rig"  ? "the poking rig"
                                     : "our simulator");
    const ExperimentRunner runner = find_runner(s.experiment, s.plant);
    if (!runner) throw ScenarioError(s.path + ": " + s.experiment + " does not run on " + s.plant);
    RunOutput r = runner(s, run, RunContext{m, o.robots_dir, duration});
    out.metrics[run.name] = std::move(r.metrics);
    if (!r.trace.empty()) out.traces[run.name] = std::move(r.trace);
  }
  if (!s.thesis.empty()) out.thesis = "thesis: " + s.thesis;
  return out;
}

DirectResult run_direct(const Scenario& s, const DirectOptions& o) {
  try {
    return run_direct_runs(s, o);
  } catch (const std::exception& e) {  // every error names the scenario file
    if (std::string(e.what()).rfind(s.path, 0) == 0) throw;
    throw ScenarioError(s.path + ": " + e.what());
  }
}

}  // namespace skinwbc::sim

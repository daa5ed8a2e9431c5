// Scenario files (host/sim/scenarios/*.yaml): every shipped file loads; bad files are refused with
// the file, line and key; the metrics' bounds fail when a result breaks them; the hil bench command
// carries the file's processes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "skinwbc/sim/experiment_registry.hpp"
#include "skinwbc/sim/scenario_file.hpp"

using namespace skinwbc::sim;

namespace {
std::string write_file(const std::string& name, const std::string& text) {
  const std::string p = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}
const char* kMinimal = R"(name: t
experiment: squat
plant: ours
robot: humanoid23.urdf
floating: true
runs:
  - {name: squat}
metrics:
  - {key: squat.com_z_rmse_mm, thesis: 0.34, max: 0.68}
)";
std::string error_of(const std::string& text) {
  try {
    load_scenario(write_file("skinwbc-scenario-test.yaml", text));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScenarioFile, EveryShippedScenarioLoadsWithItsRunsAndBounds) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(SKINWBC_SCENARIOS_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const Scenario s = load_scenario(e.path().string());
    EXPECT_EQ(s.name, e.path().stem().string()) << e.path();
    EXPECT_FALSE(s.runs.empty()) << e.path();
    EXPECT_FALSE(s.metrics.empty()) << e.path();
  }
  // forearm-force, wall-push, table-5-3, balance, squat, switch-support (ours and MuJoCo), calibrate-skin; iCub's balance,
  // squat, wall-push and calibrate-skin
  EXPECT_EQ(files, 15);
  const Scenario ff = load_scenario(SKINWBC_SCENARIOS_DIR "/forearm-force.yaml");
  EXPECT_EQ(ff.results, "forearm-force");
  EXPECT_DOUBLE_EQ(ff.reference("parallel_force_N", 0), 3);
  ASSERT_EQ(ff.hil_runs.size(), 4u);
  EXPECT_EQ(ff.hil_run("parallel").boards.size(), 2u);
  EXPECT_EQ(ff.hil_run("skin").boards[1].triangles, 0x007Fu);
  ASSERT_FALSE(ff.hil_metrics.empty());
  for (const auto& m : ff.hil_metrics) EXPECT_NO_THROW(ff.hil_run(m.key.substr(0, m.key.find('.')))) << m.key;
  EXPECT_THROW(scenario_value(ff.path, "hil.runs"), ScenarioError) << "not a single value";
}

TEST(ScenarioFile, BadFilesAreRefusedWithFileLineAndKey) {
  EXPECT_EQ(error_of(kMinimal), "");
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kMinimal;
    const auto p = t.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return t.replace(p, from.size(), to);
  };
  EXPECT_NE(error_of(with("experiment: squat", "experiment: sqat")).find("experiment: 'sqat' is not one of"), std::string::npos);
  EXPECT_NE(error_of(with("plant: ours", "plant: mujoco")).find("squat runs on ours, not mujoco"), std::string::npos);
  EXPECT_NE(error_of(with("floating: true", "floating: true\nduration: 3")).find(":6: duration: unknown key"), std::string::npos);
  EXPECT_NE(error_of(with("{name: squat}", "{name: squat, qp: maybe}")).find("runs[0].qp: 'maybe' is not one of false, true"), std::string::npos);
  EXPECT_NE(error_of(with("squat.com_z_rmse_mm", "sqaut.com_z_rmse_mm")).find("no run named sqaut"), std::string::npos);
  EXPECT_NE(error_of(with("squat.com_z_rmse_mm", "com_z_rmse_mm")).find("expected RUN.METRIC"), std::string::npos);
  EXPECT_NE(error_of(with(", max: 0.68", "")).find("asserts nothing"), std::string::npos);
  EXPECT_NE(error_of(with("max: 0.68", "max: lots")).find("expected a number, got 'lots'"), std::string::npos);
  EXPECT_NE(error_of(with("runs:\n  - {name: squat}", "runs: []")).find("runs: expected a list of runs"), std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "hil:\n  runs:\n    - {name: a}\n").find("hil.runs[0].script: missing"), std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "hil:\n  runs:\n    - {name: a, script: x.sh, boards: [{kind: skin, address: 2, triangles: 0x1FFFF}]}\n")
                .find("is not a mask of 1..16 modules"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "hil:\n  runs:\n    - {name: a, script: x.sh, controller: nowhere.yaml}\n").find("no such file"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "hil:\n  motors: {addresses: [6, 16]}\n  runs:\n    - {name: a, script: x.sh}\n")
                .find("hil.motors.addresses[1]: a CAN board address is 1..15"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "hil:\n  runs:\n    - {name: a, script: x.sh, boards: [{kind: ft, address: 2.5}]}\n")
                .find("hil.runs[0].boards[0].address: a CAN board address is 1..15"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "hil:\n  motors: {watchdog_ms: 0}\n  runs:\n    - {name: a, script: x.sh}\n").find("must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of("name: [1, 2\n").find("skinwbc-scenario-test.yaml:"), std::string::npos);  // yaml-cpp's own, with the line
  try {
    load_scenario("/nonexistent/x.yaml");
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos);
  }
}

TEST(ScenarioFile, MetricsFailWhenAResultBreaksTheirBound) {
  const Scenario s = load_scenario(write_file("skinwbc-scenario-metrics.yaml", R"(name: t
experiment: forearm-force
robot: humanoid23.urdf
runs:
  - {name: skin, law: parallel, skin: true}
  - {name: no_skin, law: parallel, skin: false}
metrics:
  - {key: skin.force_error_N, thesis: 1.1, max: 0.2}
  - {key: skin.position_error_cm, min: 0.1, max: 2}
  - {key: skin.force_error_N, below: no_skin.force_error_N, label: the skin's value}
)"));
  ScenarioMetrics r;
  r["skin"] = {{"force_error_N", 0.1}, {"position_error_cm", 0.5}};
  r["no_skin"] = {{"force_error_N", 1.4}};
  auto failed = [&] {
    std::vector<std::string> f;
    for (const auto& c : check_metrics(s, r))
      if (!c.ok) f.push_back(c.spec->key + (c.spec->below.empty() ? "" : "<"));
    return f;
  };
  EXPECT_TRUE(failed().empty());
  r["skin"]["force_error_N"] = 2.3;  // above its max, and above no_skin's: two failures
  EXPECT_EQ(failed(), (std::vector<std::string>{"skin.force_error_N", "skin.force_error_N<"}));
  r["skin"]["force_error_N"] = 0.1, r["skin"]["position_error_cm"] = 0.05;  // below its min
  EXPECT_EQ(failed(), (std::vector<std::string>{"skin.position_error_cm"}));
  r["skin"]["position_error_cm"] = std::nan("");
  EXPECT_EQ(failed().size(), 1u);  // NaN is never within a bound
  r["skin"].erase("force_error_N");
  EXPECT_THROW(check_metrics(s, r), ScenarioError);  // a metric the runs did not produce
  EXPECT_EQ(metrics_json({{"a", {{"x", 1.5}}}, {"b", {{"y", 2}}}}), "{\"a\": {\"x\": 1.5}, \"b\": {\"y\": 2}}\n");
}

TEST(ScenarioFile, TheHilBenchCommandCarriesTheFilesProcesses) {
  const Scenario s = load_scenario(SKINWBC_SCENARIOS_DIR "/forearm-force.yaml");
  const auto cmd = hil_bench_command(s, s.hil_run("no_skin"), "/B", "/H", "/R");
  const std::vector<std::string> want = {
      "/H/skinwbc-bench",
      "--timeout",
      "300",
      "--start",
      "motor=/B/host/apps/motor_sim/skinwbc-motor-sim --addresses 6,7,8,9,10,11,12,13 --watchdog-ms 500 --plant mujoco "
      "--urdf /R/humanoid23.urdf --truth $SKINWBC_BENCH_LOGS/truth.csv --sensors /skinwbc-sensors --skin-board 2 --ft-board 5 --scene forearm-rope",
      "--start",
      "ft=/B/boards/posix/skinwbc-ft-board --address 5 --serial 200 --sensors /skinwbc-sensors --lock-step",
      "--start",
      "skin=/B/boards/posix/skinwbc-skin-board --address 2 --serial 100 --triangles 0x007F --sensors /skinwbc-sensors --lock-step",
      "--start",
      "controller=/B/host/apps/controller/skinwbc-controller " +
          std::filesystem::path(SKINWBC_SCENARIOS_DIR "/controllers/controller-forearm-force-no-skin.yaml").lexically_normal().string(),
      "--",
      "/H/scenario-forearm-force.sh",
      "no_skin",
      "3",
      "feedforward"};
  EXPECT_EQ(cmd, want);
  // iCub's real patch: its file to the simulator, its slots over both skin boards in the run's order.
  const Scenario i = load_scenario(SKINWBC_SCENARIOS_DIR "/icub-forearm-force.yaml");
  const auto icub = hil_bench_command(i, i.hil_run("skin"), "/B", "/H", "/R");
  ASSERT_GT(icub.size(), 12u);
  EXPECT_NE(icub[4].find("--urdf /R/icub/iCubGazeboV2_7.urdf"), std::string::npos) << icub[4];
  EXPECT_NE(icub[4].find("--skin-board 13,12 --ft-board 14 --skin-taxels " + i.skin_taxels + " --scene forearm-rope"), std::string::npos) << icub[4];
  EXPECT_NE(icub[8].find("skin=/B/boards/posix/skinwbc-skin-board --address 13 --serial 100 --triangles 0xFFFF"), std::string::npos);
  EXPECT_NE(icub[10].find("skin2=/B/boards/posix/skinwbc-skin-board --address 12 --serial 101 --triangles 0xFFFF"), std::string::npos);
  EXPECT_NE(i.skin_taxels.find("right_forearm_V2.txt"), std::string::npos);
  const Scenario w = load_scenario(SKINWBC_SCENARIOS_DIR "/wall-push.yaml");
  const auto lossy = hil_bench_command(w, w.hil_run("lossy"), "/B", "/H", "/R");
  EXPECT_NE(lossy[4].find("--drop 0.05"), std::string::npos);
  EXPECT_EQ(lossy[4].find("--sensors"), std::string::npos);  // no sensor boards on this bench
  EXPECT_NE(lossy[6].find("controller-wall-push.yaml --sync-timeout-ms 60"), std::string::npos);
  EXPECT_THROW(w.hil_run("nominal2"), ScenarioError);
  // hil.motors: another robot's motor boards and watchdog, in place of the humanoid's 8 at 6..13.
  const Scenario m = load_scenario(
      write_file("skinwbc-scenario-motors.yaml",
                 std::string(kMinimal) + "hil:\n  motors: {addresses: [3, 4], watchdog_ms: 50}\n  runs:\n    - {name: a, script: x.sh}\n"));
  EXPECT_EQ(m.hil_motor_addresses, (std::vector<int>{3, 4}));
  Scenario w2 = w;
  w2.hil_motor_addresses = m.hil_motor_addresses, w2.hil_motor_watchdog_ms = m.hil_motor_watchdog_ms;
  const std::string motor = hil_bench_command(w2, w2.hil_run("nominal"), "/B", "/H", "/R")[4];
  EXPECT_TRUE(motor.starts_with("motor=/B/host/apps/motor_sim/skinwbc-motor-sim --addresses 3,4 --watchdog-ms 50 --plant mujoco ")) << motor;
  const Scenario b = load_scenario(SKINWBC_SCENARIOS_DIR "/balance.yaml");
  EXPECT_TRUE(b.hil_runs.empty());
}

// The registry (docs/architecture.md, "A scenario", step 2): every experiment runs on one plant at
// least; each (experiment, plant) the loader accepts has a runner, and every runner is for one
// the loader accepts; none is found for a plant an experiment lacks.
TEST(ExperimentRegistry, EachPlantOfAnExperimentHasItsRunner) {
  ASSERT_FALSE(experiments().empty());
  std::size_t pairs = 0;
  for (const auto& e : experiments()) {
    EXPECT_FALSE(e.plants.empty()) << e.name;
    EXPECT_EQ(find_experiment(e.name), &e);
    for (const auto& p : e.plants) {
      EXPECT_TRUE(p == "mujoco" || p == "ours" || p == "rig") << e.name << " on " << p;
      EXPECT_NE(find_runner(e.name, p), nullptr) << e.name << " on " << p;
      ++pairs;
    }
  }
  for (const auto& [name, plant] : runner_keys()) {
    const Experiment* e = find_experiment(name);
    ASSERT_NE(e, nullptr) << "a runner for an unknown experiment " << name;
    EXPECT_TRUE(e->plants.count(plant)) << name << " has a runner on " << plant << " that no file can ask for";
  }
  EXPECT_EQ(runner_keys().size(), pairs);
  EXPECT_EQ(find_runner("squat", "mujoco"), nullptr);
  EXPECT_EQ(find_runner("sqat", "ours"), nullptr);
  EXPECT_EQ(find_experiment("sqat"), nullptr);
}

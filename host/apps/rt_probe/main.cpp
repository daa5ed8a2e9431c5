// skinwbc-rt-probe: the real-time loop's timing on this machine, free-running: a periodic thread
// (SCHED_FIFO and mlockall when permitted) whose cycle is one TSID step on Table 5.3's tasks;
// prints the wake-up latency and compute-time statistics (min, median, p99, max), overruns and
// missed cycles.
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"
#include <cstdio>

#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/rt/periodic.hpp"

using namespace skinwbc;

int main(int argc, char** argv) {
  CLI::App app{"Measure the real-time loop's wake-up latency and compute time (one TSID step a cycle)."};
  double seconds = 10, rate = 1000;
  rt::RtOptions o;
  std::string urdf = cli::data_dir("robots") + "/humanoid23.urdf";
  app.add_option("--seconds", seconds, "how long to run")->capture_default_str()->check(CLI::Range(0.1, 3600.0));
  app.add_option("--rate", rate, "loop rate (Hz)")->capture_default_str()->check(CLI::Range(1.0, 20000.0));
  app.add_option("--priority", o.priority, "SCHED_FIFO priority (0: none)")->capture_default_str()->check(CLI::Range(0, 99));
  app.add_option("--cpu", o.cpu, "pin to this CPU (-1: no)")->capture_default_str();
  app.add_option("--urdf", urdf)->capture_default_str()->check(CLI::ExistingFile);
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  try {
    const model::Model m = model::model_from_urdf_file(urdf);
    model::Data d(m);
    const sim::ArmsForward arms = sim::stance_for(urdf).arms_forward;  // Table 5.3's frames (ROBOT.stance.yaml)
    const model::VectorX q = sim::table53_posture(m, arms), v = model::VectorX::Constant(m.nv, 0.05);
    control::ForceTask F("F", m, m.frame_id(arms.wall), control::ForceTask::Kind::rigid);
    control::FrameTask T2("T2", m, m.frame_id(arms.circle)), T1("T1", m, m.frame_id(arms.head), {true, false, false, false, false, false});
    control::PostureTask P(m);
    control::TaskSet tasks;
    tasks.add(F, 3);
    tasks.add(T2, 2);
    tasks.add(T1, 1);
    tasks.set_posture(P);
    control::Tsid tsid;
    o.period_ns = static_cast<std::int64_t>(1e9 / rate);
    for (const auto& w : rt::configure_current_thread(o)) std::fprintf(stderr, "warning: %s\n", w.c_str());
    rt::LoopStats s;
    rt::PeriodicClock clock(o.period_ns);
    const auto cycles = static_cast<std::uint64_t>(seconds * rate);
    double sink = 0;
    std::fprintf(stderr, "running %llu cycles at %.0f Hz ...\n", static_cast<unsigned long long>(cycles), rate);
    for (std::uint64_t k = 0; k < cycles; ++k) {
      const std::int64_t woke = clock.wait(s);
      sink += tsid.solve(m, d, control::RobotState{q, v}, tasks)[0];
      clock.done(s, woke);
    }
    auto row = [](const char* name, const rt::Histogram& h) {
      std::printf("%-10s min %8.1f  median %8.1f  p99 %8.1f  max %8.1f us\n", name, h.min_ns() / 1e3, h.quantile_us(0.5), h.quantile_us(0.99),
                  h.max_ns() / 1e3);
    };
    row("wake-up", s.wakeup);
    row("compute", s.compute);
    std::printf("cycles %llu, overruns %llu, missed %llu%s\n", static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(s.overruns),
                static_cast<unsigned long long>(s.missed), sink == 12345 ? "!" : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-rt-probe: %s\n", e.what());
    return 1;
  }
  return 0;
}

// The loop's "read" stage: every received frame decoded into the robot's latest sensor state, in
// physical units, with the time it came (for the staleness checks) and loss counts. Joint states
// come from the motor boards in address order, 3 joints a board, in the model's joint order; F/T
// samples are paired (FtAssembler) and scaled by their full scale; skin taxels land in each patch's
// activation vector (board by board in the configured order, 16 triangles x 12 taxels each).
// In lock step (on_sync), every sensor sample is filed under the SYNC it names (proto::SyncCycle).
// Nothing allocates after construction.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "skinwbc/proto/assemble.hpp"
#include "skinwbc/proto/can_frame.hpp"
#include "skinwbc/proto/sync_cycle.hpp"
#include "skinwbc/rt/config.hpp"
#include "skinwbc/rt/periodic.hpp"

namespace skinwbc::rt {

class SensorHub {
 public:
  explicit SensorHub(const ControllerConfig& c);

  // One frame received on bus `bus` (index into the config's buses) at t_ns.
  void on_frame(int bus, const proto::CanFrame& f, std::int64_t t_ns);
  // Lock step: SYNC `cycle` went out (or came in); the sensors' samples name the SYNC they answer.
  void on_sync(std::uint32_t cycle) { newest_ = cycle, lock_step_ = true; }

  struct Ft {
    Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();  // [f; m], N and N m, sensor frame
    std::int64_t t_ns = kNever;                                                // the last sample's time
    std::uint32_t samples = 0, lost = 0;
    bool saturated = false;
    std::uint32_t cycle = 0;  // lock step: the SYNC the last sample answers
    proto::SyncCycle sync{proto::kFtSyncBits};
  };
  struct Motor {
    std::int64_t t_ns = kNever;  // last joint-position frame
    bool fault = false;
    std::uint32_t frames = 0, lost = 0;  // lost: SYNC cycles skipped between position frames
    // The cycle of the last complete set (position, velocity and torque frames of one SYNC cycle).
    std::uint8_t complete_cycle = 0;
    bool complete = false;  // a complete set has arrived
  };
  // Every motor board's set for SYNC cycle `cycle` has arrived (the lock step's read is done).
  bool motors_complete(std::uint8_t cycle) const;
  // Lock step: every sensor due to answer the newest SYNC has (a skin board: its whole sample).
  // Due: the next sample, at the spacing in cycles of its last two; one that missed its turn is
  // not waited for until it answers again. With motors_complete, the read stage of a
  // deterministic lock step.
  bool sensors_answered() const;
  struct Skin {
    std::vector<std::uint8_t> taxels;          // the patch's activations
    std::vector<std::int64_t> board_t_ns;      // per configured board: last complete triangle
    std::vector<proto::SyncCycle> board_sync;  // per configured board, lock step: its samples' SYNCs
  };
  // The HIL tests' oracle: every sensor counts the cycles it files samples under in this window.
  void set_sync_digest(const proto::SyncDigest& window);
  // Lock step: samples that came after the next SYNC, and due ones that never came, of every sensor.
  std::uint64_t late_samples() const;
  std::uint64_t missed_samples() const;
  const std::vector<Ft>& ft() const { return ft_; }
  const std::vector<Motor>& motors() const { return motor_; }
  const std::vector<Skin>& skin() const { return skin_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  const Eigen::VectorXd& tau() const { return tau_; }  // measured joint torques
  int joints() const { return static_cast<int>(q_.size()); }
  // Motor board i drives joints 3i .. 3i + 2 (those below joints()).
  std::uint8_t motor_address(int i) const { return motor_addr_[static_cast<std::size_t>(i)]; }
  int motor_bus(int i) const { return motor_bus_[static_cast<std::size_t>(i)]; }
  std::uint64_t frames() const { return frames_; }
  std::uint64_t ignored() const { return ignored_; }  // not ours, or not decodable

 private:
  struct Route {  // what a (bus, source address) is
    enum Kind : std::uint8_t { none, ft, skin, motor } kind = none;
    int index = 0, slot = 0;  // sensor / patch / motor index; board slot within the patch
  };
  Route& route(int bus, std::uint8_t addr) { return routes_[static_cast<std::size_t>(bus * 16 + (addr & 15))]; }

  std::vector<Route> routes_;
  std::vector<Ft> ft_;
  std::vector<std::array<double, 6>> ft_scale_;
  std::vector<proto::FtAssembler> ft_asm_;
  std::vector<Motor> motor_;
  std::vector<std::uint8_t> motor_addr_, motor_last_cycle_;
  std::vector<std::array<std::uint8_t, 3>> motor_set_cycle_;  // per motor: the cycle of its last p, v, t frame
  std::vector<int> motor_bus_;
  std::vector<Skin> skin_;
  std::vector<proto::SkinAssembler> skin_asm_;  // per (patch, board slot), flattened
  std::vector<int> skin_asm_base_;
  struct SkinSample {  // per (patch, board slot), flattened: the sample whose triangles are coming
    std::uint8_t seq = 0;
    std::uint32_t cycle = 0;
    bool open = false;  // until its last triangle
  };
  std::vector<SkinSample> skin_sample_;
  std::uint32_t newest_ = 0;
  bool lock_step_ = false;
  Eigen::VectorXd q_, v_, tau_;
  std::uint64_t frames_ = 0, ignored_ = 0;
};

}  // namespace skinwbc::rt

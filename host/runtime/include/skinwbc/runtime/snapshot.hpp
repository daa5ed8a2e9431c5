// What the real-time loop hands to the DDS side each cycle, through a triple buffer (rt::Latest):
// fixed-size, so writing it never allocates. The DDS thread publishes the latest one at its rate.
#pragma once
#include <array>
#include <cstdint>

#include "skinwbc/control/floating_tsid.hpp"
#include "skinwbc/rt/safety.hpp"

namespace skinwbc::runtime {

struct Snapshot {
  static constexpr int kJoints = 64, kFt = 8, kSkinBoards = 16, kTaxelsPerBoard = 192, kContacts = 16, kContactTaxels = 64, kTasks = 16;
  std::int64_t t_ns = 0;  // CLOCK_MONOTONIC
  std::uint64_t cycles = 0, overruns = 0, missed = 0, limited = 0, non_finite = 0;
  control::FloatingTsid::QpFallbacks qp_fallbacks;  // the equality law in place of the QP, by reason
  std::uint8_t timing = 0;                          // 0 periodic, 1 lock step (SYNC master), 2 lock step (following)
  rt::LoopState state = rt::LoopState::safe;
  std::uint32_t stale_mask = 0, seq = 0;
  std::array<double, 4> wakeup_us{}, read_us{}, compute_us{};  // min, median, p99, max

  int joints = 0;
  std::array<double, kJoints> q{}, v{}, tau_measured{}, tau_command{};

  struct Ft {
    std::array<double, 6> wrench{};  // [f; m], sensor frame
    std::uint32_t samples = 0, lost = 0;
    bool saturated = false;
    std::int64_t t_ns = 0;
    std::uint32_t sync_cycle = 0;  // lock step: the SYNC the sample answers
  };
  int ft_count = 0;
  std::array<Ft, kFt> ft{};

  struct SkinBoard {
    std::uint8_t bus = 0, address = 0;
    std::int64_t t_ns = 0;
    std::uint32_t sync_cycle = 0;  // lock step: the SYNC its last sample answers
    std::array<std::uint8_t, kTaxelsPerBoard> taxels{};
  };
  int skin_count = 0;
  std::array<SkinBoard, kSkinBoards> skin{};

  struct Contact {
    int frame = -1;
    std::array<double, 3> cop{}, normal{};  // link frame
    std::array<double, 6> wrench{};         // [f; m] at the CoP, world orientation
    double pressure = 0;
    std::uint8_t type = 1;
    bool has_wrench = false;
    int ntaxels = 0;
    std::array<std::uint16_t, kContactTaxels> taxels{};
  };
  int contact_count = 0;
  std::array<Contact, kContacts> contacts{};

  struct Task {
    bool enabled = true;
    double error = 0;
  };
  int task_count = 0;
  std::array<Task, kTasks> tasks{};
};

}  // namespace skinwbc::runtime

// Safety inside the loop: stale inputs put the controller in safe mode within the cycle that sees
// them, and it recovers by itself when the data returns; torques pass a NaN/Inf guard, a
// magnitude limit and a rate limit. No allocation after set-up.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>

namespace skinwbc::rt {

enum class LoopState : std::uint8_t { normal, safe };

class StaleSupervisor {
 public:
  static constexpr int kMaxSources = 32;
  // A source (an F/T sensor, a board, the joint states) and how long it may stay silent.
  int add_source(std::int64_t timeout_ns) {
    if (n_ == kMaxSources) return -1;
    timeout_[static_cast<std::size_t>(n_)] = timeout_ns;
    last_[static_cast<std::size_t>(n_)] = kNever;
    return n_++;
  }
  void seen(int source, std::int64_t t_ns) {
    if (source >= 0 && source < n_) last_[static_cast<std::size_t>(source)] = t_ns;
  }
  // Evaluated every cycle: safe while any source is stale (never seen counts as stale).
  LoopState update(std::int64_t now_ns) {
    stale_ = 0;
    for (int i = 0; i < n_; ++i)
      if (last_[static_cast<std::size_t>(i)] == kNever || now_ns - last_[static_cast<std::size_t>(i)] > timeout_[static_cast<std::size_t>(i)])
        stale_ |= 1u << i;
    const LoopState s = stale_ ? LoopState::safe : LoopState::normal;
    if (s == LoopState::safe && state_ == LoopState::normal) ++entered_safe_;
    state_ = s;
    return s;
  }
  std::uint32_t stale_mask() const { return stale_; }
  LoopState state() const { return state_; }
  std::uint32_t times_entered_safe() const { return entered_safe_; }

 private:
  static constexpr std::int64_t kNever = INT64_MIN;
  std::array<std::int64_t, kMaxSources> timeout_{}, last_{};
  int n_ = 0;
  std::uint32_t stale_ = 0, entered_safe_ = 0;
  LoopState state_ = LoopState::safe;  // until every source has spoken
};

struct TorqueLimits {
  double torque = 30;  // |τ_i| <= torque (N m)
  double rate = 3000;  // |τ_i - τ_i,prev| <= rate x dt (N m/s)
};

struct LimitReport {
  bool non_finite = false;  // τ had a NaN or Inf: replaced by `fallback`
  int clamped = 0, rate_limited = 0;
};

// In place: a non-finite τ is replaced by fallback (the safe-mode torques); then each joint is
// limited in magnitude and in its change from prev over dt.
template <class V, class W, class X>
LimitReport limit_torques(V& tau, const W& prev, const X& fallback, double dt, const TorqueLimits& l) {
  LimitReport r;
  if (!tau.allFinite()) {
    r.non_finite = true;
    tau = fallback;
    if (!tau.allFinite()) tau.setZero();
  }
  const double step = l.rate * dt;
  for (Eigen::Index i = 0; i < tau.size(); ++i) {
    double t = tau[i];
    if (std::abs(t) > l.torque) t = std::copysign(l.torque, t), ++r.clamped;
    const double lo = prev[i] - step, hi = prev[i] + step;
    if (t < lo || t > hi) t = t < lo ? lo : hi, ++r.rate_limited;
    tau[i] = t;
  }
  return r;
}

}  // namespace skinwbc::rt

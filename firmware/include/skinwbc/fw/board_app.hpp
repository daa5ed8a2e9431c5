// What a board app is to the loop (fw::run_loop) and to each platform's one board main
// (boards/posix/board_main.hpp, boards/stm32l4/board_main.hpp): its configuration (kept in NV),
// its front-end readings, its frames out, its address, and the management every board shares.
#pragma once
#include <concepts>
#include <cstdint>

#include "skinwbc/fw/mgmt.hpp"
#include "skinwbc/proto/can_frame.hpp"

namespace skinwbc::fw {

template <class A>
concept BoardApp = requires(A& a, const A& ca, const typename A::Readings& r, typename A::Out& out, const proto::CanFrame& f, std::uint32_t t) {
  typename A::Config;
  typename A::Readings;
  typename A::Out;
  { A::default_config() } -> std::same_as<typename A::Config>;  // without NV
  { ca.config() } -> std::same_as<const typename A::Config&>;
  { ca.address() } -> std::same_as<std::uint8_t>;
  { a.common() } -> std::same_as<BoardCommon&>;
  { a.sample_due(t) } -> std::same_as<bool>;        // at app time t, free-running
  { a.sample_due(t, true) } -> std::same_as<bool>;  // lock step: on the SYNC grid
  a.answer_sync(t);                                 // the next sample answers SYNC t
  a.process(r, out);                                // one sample of the front-end
  a.on_frame(f, out);                               // a host frame: management
  a.tick(t, std::uint8_t{}, out);                   // once a step: heartbeat, bus errors
};

}  // namespace skinwbc::fw

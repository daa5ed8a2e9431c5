// docs/architecture.md's checklist "A message", walked with a message the protocol does not have:
// step 1 its table (the layout check refuses overlapping fields), step 2 the registry (the
// identity check refuses a clash), step 3 its golden vector, and its LSB, from which the host's
// unit conversions come (proto::lsb_of).
#include <gtest/gtest.h>

#include <cstdint>
#include <tuple>

#include "skinwbc/proto/codec.hpp"

using namespace skinwbc::proto;

namespace {

#define PROBE_INFO(Name, Op) \
  static constexpr MessageInfo info { Name, MsgClass::board_mgmt, 0, Op, 8, 0, 4, false, Direction::to_host, "on request", "checklist probe" }

// Class 2, opcode 0x3E: free in the management class.
struct ProbeReading {
  std::int16_t value = 0;
  std::uint8_t flags = 0;
  PROBE_INFO("ProbeReading", 0x3E);
  static constexpr auto schema() {
    return std::tuple{field(&ProbeReading::value, "value", 8, 16, INT16_MIN, INT16_MAX, "per count", 1e-3, "N"),
                      field(&ProbeReading::flags, "flags", 24, 8, 0, 255, "")};
  }
};
// Its flags over the value's high byte.
struct ProbeOverlap {
  std::int16_t value = 0;
  std::uint8_t flags = 0;
  PROBE_INFO("ProbeOverlap", 0x3E);
  static constexpr auto schema() {
    return std::tuple{field(&ProbeOverlap::value, "value", 8, 16, INT16_MIN, INT16_MAX, ""), field(&ProbeOverlap::flags, "flags", 16, 8, 0, 255, "")};
  }
};
// On Ping's opcode.
struct ProbeOnPing {
  std::int16_t value = 0;
  PROBE_INFO("ProbeOnPing", 0x01);
  static constexpr auto schema() { return std::tuple{field(&ProbeOnPing::value, "value", 8, 16, INT16_MIN, INT16_MAX, "")}; }
};
#undef PROBE_INFO

template <class M, class... Ts>
constexpr bool unique_in(TypeList<Ts...>) {
  return detail::all_unique(TypeList<Ts..., M>{});
}

}  // namespace

TEST(Checklists, AMessage) {
  // 1. The table: fields inside the payload and disjoint.
  static_assert(detail::layout_ok<ProbeReading>());
  static_assert(!detail::layout_ok<ProbeOverlap>());
  // 2. In AllMessages: no identifier and discriminator shared with another message.
  static_assert(unique_in<ProbeReading>(AllMessages{}));
  static_assert(!unique_in<ProbeOnPing>(AllMessages{}));
  // The LSB the host converts with.
  static_assert(lsb_of<ProbeReading>("value") == 1e-3 && lsb_of<ProbeReading>("flags") == 0.0);
  // 3. A golden vector, written by hand: class 2 from board 5 to the host, opcode, value LE, flags.
  ProbeReading m;
  m.value = -2, m.flags = 0xA5;
  const auto f = encode(m, 5, kHostAddress);
  ASSERT_TRUE(f.has_value()) << to_string(f.error());
  EXPECT_EQ(f->id, 0x250u);
  ASSERT_EQ(f->len, 4);
  const std::uint8_t bytes[] = {0x3E, 0xFE, 0xFF, 0xA5};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(f->data[i], bytes[i]) << "byte " << i;
  const auto d = decode<ProbeReading>(*f);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->msg.value, -2);
  EXPECT_EQ(d->msg.flags, 0xA5);
  EXPECT_EQ(d->src, 5);
  // Not in the registry, the dispatcher does not know it (step 2 is what makes it known).
  EXPECT_NE(dispatch(*f, [](const auto&) {}), Error::none);
}

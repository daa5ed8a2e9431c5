// Property tests: random valid messages round-trip exactly; random frames never decode to a
// message that re-encodes differently (decoding is canonical).
#include <gtest/gtest.h>

#include "random_message.hpp"

using namespace skinwbc::proto;
using skinwbc::proto::testing::random_addresses;
using skinwbc::proto::testing::random_message;

namespace {
template <class M>
void roundtrip(std::mt19937_64& rng, int n) {
  SCOPED_TRACE(M::info.name);
  for (int i = 0; i < n; ++i) {
    const M m = random_message<M>(rng);
    const auto [src, dst] = random_addresses<M>(rng);
    const auto f = encode(m, src, dst);
    ASSERT_TRUE(f.has_value()) << to_string(f.error());
    const auto d = decode<M>(*f);
    ASSERT_TRUE(d.has_value()) << to_string(d.error());
    ASSERT_TRUE(fields_equal(d->msg, m));
    ASSERT_EQ(d->src, src);
    if (is_polling(M::info.cls)) {
      ASSERT_EQ(d->dst, dst);
    }
    // identify() names exactly this message
    const MessageInfo* info = identify(*f);
    ASSERT_NE(info, nullptr);
    ASSERT_STREQ(info->name, M::info.name);
  }
}
template <class... Ts>
void roundtrip_all(std::mt19937_64& rng, int n, TypeList<Ts...>) {
  (roundtrip<Ts>(rng, n), ...);
}
}  // namespace

TEST(Property, RandomMessagesRoundTrip) {
  std::mt19937_64 rng(20261213);
  roundtrip_all(rng, 2000, AllMessages{});
}

TEST(Property, RandomFramesDecodeCanonically) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> byte(0, 255), id(0, 0x7FF), len(0, 8), coin(0, 3);
  int decoded = 0;
  for (int i = 0; i < 200000; ++i) {
    CanFrame f;
    f.id = static_cast<std::uint32_t>(id(rng));
    const bool fd = coin(rng) == 0;
    f.flags = fd ? kFlagFd : 0;
    f.len = fd ? fd_round_up(static_cast<std::uint8_t>(byte(rng) % 65)) : static_cast<std::uint8_t>(len(rng));
    // Mostly-zero payloads hit real messages more often.
    for (std::size_t b = 0; b < f.len; ++b) f.data[b] = coin(rng) ? 0 : static_cast<std::uint8_t>(byte(rng));
    dispatch(f, [&](const auto& d) {
      using D = std::remove_cvref_t<decltype(d)>;
      using M = decltype(D::msg);
      const auto g = encode<M>(d.msg, d.src, d.dst);
      ASSERT_TRUE(g.has_value());
      ASSERT_EQ(g->id, f.id);
      ASSERT_EQ(g->len, f.len);
      ASSERT_EQ(g->flags, f.flags);
      for (std::size_t b = 0; b < f.len; ++b) ASSERT_EQ(g->data[b], f.data[b]);
      ++decoded;
    });
  }
  EXPECT_GT(decoded, 1000);  // the generator does reach real messages
}

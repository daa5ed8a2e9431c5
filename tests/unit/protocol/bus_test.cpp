// Frame bit lengths: a frame worked out by hand, and golden values from an independent model
// (a separate Python implementation of CRC-15 and bit stuffing, run once; its output is below).
#include <gtest/gtest.h>

#include <vector>

#include "skinwbc/proto/bus.hpp"

using namespace skinwbc::proto;

TEST(FrameBits, AllZeroFrameByHand) {
  // SOF..CRC is 34 zeros (the CRC of zeros is zero): a stuff bit after every five -> 6 stuff bits.
  CanFrame f;
  f.id = 0;
  f.len = 0;
  EXPECT_EQ(classic_frame_bits(f), 34u + 6u + 13u);
}

TEST(FrameBits, GoldenFrames) {
  struct Case {
    std::uint32_t id;
    std::vector<std::uint8_t> data;
    std::uint32_t bits;
  };
  const Case cases[] = {
      {0x000, {}, 53},
      {0x7FF, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}, 126},
      {0x555, {0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55}, 112},
      {0x35A, {0x00, 0x40, 0x00, 0xC0, 0x01, 0x00, 0x2A, 0x02}, 122},
      {0x423, {0x05, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07}, 120},
      {0x500, {0x78, 0x56, 0x34, 0x12}, 82},
      {0x20F, {0x01}, 59},
      {0x123, {0xAA, 0x0F, 0xF0, 0x00, 0xFF, 0x3C, 0xC3, 0x81}, 117},
  };
  for (const auto& c : cases) {
    CanFrame f;
    f.id = c.id;
    f.len = static_cast<std::uint8_t>(c.data.size());
    for (std::size_t i = 0; i < c.data.size(); ++i) f.data[i] = c.data[i];
    EXPECT_EQ(classic_frame_bits(f), c.bits) << std::hex << c.id;
    EXPECT_EQ(frame_bits(f), c.bits);
  }
}

TEST(FrameBits, StuffingBoundsHoldForAnyPayload) {
  // 8-byte classic frame: 98 stuffable bits + 13, stuff bits at most floor((98 - 1) / 4).
  CanFrame f;
  f.len = 8;
  for (std::uint32_t seed = 0; seed < 5000; ++seed) {
    f.id = (seed * 2654435761u) & 0x7FF;
    for (std::size_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>((seed * 40503u) >> (i * 3));
    const auto b = classic_frame_bits(f);
    ASSERT_GE(b, 111u);
    ASSERT_LE(b, 111u + 24u);
  }
}

TEST(FrameBits, FdUpperBoundGrowsWithLength) {
  CanFrame f;
  f.flags = kFlagFd;
  f.len = 64;
  const auto b64 = frame_bits(f);
  f.len = 8;
  EXPECT_LT(frame_bits(f), b64);
  EXPECT_GT(b64, 64u * 8u);
}

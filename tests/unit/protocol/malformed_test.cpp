// Every class of malformed input is rejected with its own error.
#include <gtest/gtest.h>

#include "skinwbc/proto/codec.hpp"

using namespace skinwbc::proto;

namespace {
CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes, std::uint8_t flags = 0) {
  CanFrame f;
  f.id = id;
  f.flags = flags;
  f.len = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (auto b : bytes) f.data[i++] = b;
  return f;
}
Error rejected(const CanFrame& f) {
  return dispatch(f, [](const auto&) { ADD_FAILURE() << "malformed frame was accepted"; });
}
// A valid JointPosition from board 3, to mutate.
CanFrame good() { return frame(0x130, {0x07, 0xE8, 0x03, 0xFE, 0xFF, 0xFF, 0x7F, 0x0D}); }
}  // namespace

TEST(Malformed, ValidBaselineDecodes) {
  int n = 0;
  EXPECT_EQ(dispatch(good(), [&](const auto&) { ++n; }), Error::none);
  EXPECT_EQ(n, 1);
}

TEST(Malformed, ExtendedIdentifier) {
  auto f = good();
  f.flags = kFlagEff;
  EXPECT_EQ(rejected(f), Error::extended_id);
  f.flags = 0;
  f.id = 0x1130;  // beyond 11 bits
  EXPECT_EQ(rejected(f), Error::extended_id);
}

TEST(Malformed, RemoteAndErrorFrames) {
  auto f = good();
  f.flags = kFlagRtr;
  EXPECT_EQ(rejected(f), Error::remote_frame);
  f.flags = kFlagErr;
  EXPECT_EQ(rejected(f), Error::error_frame);
}

TEST(Malformed, ReservedClass) { EXPECT_EQ(rejected(frame(0x630, {1, 2})), Error::reserved_class); }

TEST(Malformed, UnknownMessage) {
  EXPECT_EQ(rejected(frame(0x13F, {0, 0, 0, 0, 0, 0, 0, 0})), Error::unknown_message);  // motor type 0xF
  EXPECT_EQ(rejected(frame(0x205, {0x7E})), Error::unknown_message);                    // unknown opcode
  EXPECT_EQ(rejected(frame(0x205, {})), Error::unknown_message);                        // no opcode byte
  EXPECT_EQ(rejected(frame(0x701, {0x3F})), Error::unknown_message);                    // unknown bootloader opcode
  EXPECT_EQ(rejected(frame(0x701, {0x01})), Error::bad_length);                         // BootEnter without its unlock word
  EXPECT_EQ(rejected(frame(0x501, {0, 0, 0, 0})), Error::unknown_message);              // sync type 1
}

TEST(Malformed, BadLength) {
  auto f = good();
  f.len = 7;
  EXPECT_EQ(rejected(f), Error::bad_length);
  f.len = 9;  // classic frames carry at most 8
  EXPECT_EQ(rejected(f), Error::bad_length);
  f.flags = kFlagFd;
  f.len = 13;  // not an FD length
  EXPECT_EQ(rejected(f), Error::bad_length);
}

TEST(Malformed, ReservedBits) {
  auto f = good();
  f.data[7] |= 0x80;  // bits 60-63 of JointPosition are reserved
  EXPECT_EQ(rejected(f), Error::reserved_bits);
  auto s = frame(0x410, {0x81, 0xC8, 0x80});  // SkinTriangleAverage byte 2 bit 7
  EXPECT_EQ(rejected(s), Error::reserved_bits);
}

TEST(Malformed, OutOfRange) {
  EXPECT_EQ(rejected(frame(0x20F, {0x03, 0x00, 1, 2, 3, 4})), Error::out_of_range);        // SetAddress to 0
  EXPECT_EQ(rejected(frame(0x20F, {0x03, 0x0F, 1, 2, 3, 4})), Error::out_of_range);        // SetAddress to 15
  EXPECT_EQ(rejected(frame(0x220, {0x81, 0x00, 1, 0, 0, 0, 0})), Error::out_of_range);     // board type 0
  EXPECT_EQ(rejected(frame(0x205, {0x10, 0x06, 0x00, 0x00, 0x00})), Error::out_of_range);  // matrix row 6
  EXPECT_EQ(rejected(frame(0x204, {0x04, 0x01, 0x10, 0x00})), Error::out_of_range);        // period 16 us
  CanFrame fd;
  fd.id = 0x474;
  fd.flags = kFlagFd;
  fd.len = 64;
  fd.data[0] = 0xC0;
  fd.data[1] = 0;  // count 0
  EXPECT_EQ(rejected(fd), Error::out_of_range);
  fd.data[1] = 1;
  fd.data[20] = 1;  // data in the unused second slot
  EXPECT_EQ(rejected(fd), Error::out_of_range);
}

TEST(Malformed, BadAddress) {
  EXPECT_EQ(rejected(frame(0x100, {0, 0, 0, 0, 0, 0, 0, 0})), Error::bad_address);  // motor frame from host
  EXPECT_EQ(rejected(frame(0x1F0, {0, 0, 0, 0, 0, 0, 0, 0})), Error::bad_address);  // from broadcast
  EXPECT_EQ(rejected(frame(0x235, {0x01})), Error::bad_address);                    // Ping from a board
  EXPECT_EQ(rejected(frame(0x200, {0x01})), Error::bad_address);                    // Ping to the host
  EXPECT_EQ(rejected(frame(0x203, {0xB0, 0x30})), Error::bad_address);              // Ack from the host
  EXPECT_EQ(rejected(frame(0x510, {0, 0, 0, 0})), Error::bad_address);              // Sync from a board
}

TEST(Malformed, FdMismatch) {
  EXPECT_EQ(rejected(frame(0x500, {0, 0, 0, 0}, kFlagFd)), Error::fd_mismatch);
  auto f = frame(0x474, {0xC0, 1, 0, 0, 0, 0, 0, 0});  // FD-only message in a classic frame
  EXPECT_EQ(rejected(f), Error::fd_mismatch);
}

TEST(Malformed, WrongMessage) {
  const auto d = decode<Sync>(good());
  ASSERT_FALSE(d.has_value());
  EXPECT_EQ(d.error(), Error::wrong_message);
}

TEST(Malformed, EncodeRefusesBadInput) {
  EXPECT_EQ(encode(SetAddress{0, 1}, kHostAddress, 15).error(), Error::out_of_range);
  EXPECT_EQ(encode(Ping{}, 3, 15).error(), Error::bad_address);
  EXPECT_EQ(encode(PingReply{}, 3, kHostAddress).error(), Error::out_of_range);   // board type unknown
  EXPECT_EQ(encode(PingReply{BoardType::ft}, 3, 5).error(), Error::bad_address);  // replies go to the host
  SkinTrianglesFd fd;
  fd.count = 1;
  fd.tri[3].triangle = 2;
  EXPECT_EQ(encode(fd, 2).error(), Error::out_of_range);
}

TEST(Malformed, ErrorNamesAreDistinct) {
  std::set<std::string> names;
  for (int e = 0; e <= static_cast<int>(Error::wrong_message); ++e) names.insert(to_string(static_cast<Error>(e)));
  EXPECT_EQ(names.size(), static_cast<std::size_t>(Error::wrong_message) + 1);
}

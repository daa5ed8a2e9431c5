// Golden frames: every message, bytes written out by hand, checked in both directions.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "skinwbc/proto/codec.hpp"

using namespace skinwbc::proto;

namespace {
std::set<std::string>& covered() {
  static std::set<std::string> s;
  return s;
}

template <class M>
void golden(const M& m, std::uint8_t src, std::uint8_t dst, std::uint32_t id, std::vector<std::uint8_t> bytes, bool fd = false) {
  SCOPED_TRACE(M::info.name);
  covered().insert(M::info.name);
  if (fd) bytes.resize(64, 0);
  // encode -> bytes
  const auto f = encode(m, src, dst);
  ASSERT_TRUE(f.has_value()) << to_string(f.error());
  EXPECT_EQ(f->id, id);
  EXPECT_EQ(f->len, bytes.size());
  EXPECT_EQ(f->flags, fd ? kFlagFd : 0);
  for (std::size_t i = 0; i < bytes.size(); ++i) EXPECT_EQ(f->data[i], bytes[i]) << "byte " << i;
  // bytes -> decode
  CanFrame g;
  g.id = id;
  g.len = static_cast<std::uint8_t>(bytes.size());
  g.flags = fd ? kFlagFd : 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) g.data[i] = bytes[i];
  const auto d = decode<M>(g);
  ASSERT_TRUE(d.has_value()) << to_string(d.error());
  EXPECT_TRUE(fields_equal(d->msg, m));
  EXPECT_EQ(d->src, src);
  // and through the dispatcher, which must pick this message
  int hits = 0;
  const Error e = dispatch(g, [&](const auto& any) {
    using D = std::remove_cvref_t<decltype(any)>;
    if constexpr (std::is_same_v<D, Decoded<M>>) {
      EXPECT_TRUE(fields_equal(any.msg, m));
      ++hits;
    } else {
      ADD_FAILURE() << "dispatched as the wrong message";
    }
  });
  EXPECT_EQ(e, Error::none);
  EXPECT_EQ(hits, 1);
}

constexpr std::uint8_t H = kHostAddress;
}  // namespace

void motor_and_sync() {
  golden(Sync{0x12345678}, H, 15, 0x500, {0x78, 0x56, 0x34, 0x12});
  JointPosition p;
  p.cycle = 7, p.value = {1000, -2, 0x7FFF}, p.valid_mask = 5, p.fault = true;
  golden(p, 3, 15, 0x130, {0x07, 0xE8, 0x03, 0xFE, 0xFF, 0xFF, 0x7F, 0x0D});
  JointVelocity v;
  v.cycle = 255, v.value = {-32768, 1, 2}, v.valid_mask = 7;
  golden(v, 4, 15, 0x141, {0xFF, 0x00, 0x80, 0x01, 0x00, 0x02, 0x00, 0x07});
  JointTorque t;
  t.cycle = 0, t.value = {100, 200, -300}, t.valid_mask = 1;
  golden(t, 14, 15, 0x1E2, {0x00, 0x64, 0x00, 0xC8, 0x00, 0xD4, 0xFE, 0x01});
  golden(TorqueCommand{9, {-1, 0, 1234}}, H, 2, 0x002, {0x01, 0x09, 0xFF, 0xFF, 0x00, 0x00, 0xD2, 0x04});
}

void force_torque() {
  FtForce f;
  f.value = {16384, -16384, 1}, f.seq = 42, f.saturated = 2;
  golden(f, 5, 15, 0x35A, {0x00, 0x40, 0x00, 0xC0, 0x01, 0x00, 0x2A, 0x02});
  FtTorque t;
  t.value = {-1, 0, 32767}, t.seq = 43, t.saturated = 7;
  golden(t, 5, 15, 0x35B, {0xFF, 0xFF, 0x00, 0x00, 0xFF, 0x7F, 0x2B, 0x07});
  // Lock step: the sample answering SYNC 0x00012345 carries its low byte, 0x45.
  FtForce l;
  l.value = {1, 2, 3}, l.seq = 0x00012345 & 0xFF;
  golden(l, 5, 15, 0x35A, {0x01, 0x00, 0x02, 0x00, 0x03, 0x00, 0x45, 0x00});
  FtRawLo lo;
  lo.value = {100, -100, 0}, lo.seq = 1;
  golden(lo, 6, 15, 0x36C, {0x64, 0x00, 0x9C, 0xFF, 0x00, 0x00, 0x01, 0x00});
  FtRawHi hi;
  hi.value = {1, 2, 3}, hi.seq = 2, hi.saturated = 4;
  golden(hi, 6, 15, 0x36D, {0x01, 0x00, 0x02, 0x00, 0x03, 0x00, 0x02, 0x04});
}

void skin() {
  golden(SkinTaxelsLo{3, 5, {1, 2, 3, 4, 5, 6, 7}}, 2, 15, 0x423, {0x05, 1, 2, 3, 4, 5, 6, 7});
  golden(SkinTaxelsHi{15, 63, {8, 9, 10, 11, 255}, 0xABC, 2}, 2, 15, 0x42F, {0x7F, 0x08, 0x09, 0x0A, 0x0B, 0xFF, 0xBC, 0x2A});
  // The sample's last triangle (bit 62), answering SYNC 0x1234 in lock step (seq 0x34 & 63 = 0x34).
  golden(SkinTaxelsHi{9, 0x1234 & 63, {1, 2, 3, 4, 5}, 0, 0, true}, 2, 15, 0x429, {0x74, 1, 2, 3, 4, 5, 0x00, 0x40});
  golden(SkinTriangleAverage{0, 1, 200, true, 1}, 1, 15, 0x410, {0x81, 0xC8, 0x03});
  golden(SkinTriangleAverage{2, 5, 7, false, 0, true}, 1, 15, 0x412, {0x85, 0x07, 0x08});

  SkinTrianglesFd fd;
  fd.first = 4, fd.seq = 10, fd.count = 2;
  fd.tri[0].triangle = 4, fd.tri[0].errors = 1, fd.tri[0].out_of_range = 0x001;
  for (std::uint8_t i = 0; i < 12; ++i) fd.tri[0].taxel[i] = static_cast<std::uint8_t>(10 + i);
  fd.tri[1].triangle = 5, fd.tri[1].out_of_range = 0xFFF;
  fd.tri[1].taxel.fill(0xFF);
  fd.last = true;
  golden(fd, 7, 15, 0x474,
         {0xCA, 0x0A,
          // record 0: bytes 2..16
          0x14, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 0x01, 0x00,
          // record 1: bytes 17..31
          0x05, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x0F},
         true);
}

void board_management() {
  golden(Ping{}, H, 15, 0x20F, {0x01});
  golden(PingReply{BoardType::skin, 1, 2, 3, 4, BoardState::bootloader}, 2, H, 0x220, {0x81, 0x01, 0x01, 0x02, 0x03, 0x04, 0x01});
  golden(GetSerial{}, H, 3, 0x203, {0x02});
  golden(SerialReply{0xDEADBEEF, 2}, 3, H, 0x230, {0x82, 0xEF, 0xBE, 0xAD, 0xDE, 0x02});
  golden(SetAddress{9, 0x01020304}, H, 15, 0x20F, {0x03, 0x09, 0x04, 0x03, 0x02, 0x01});
  golden(AddressReply{9}, 9, H, 0x290, {0x83, 0x09});
  golden(SetTxMode{{TxMode::both, 1000}}, H, 4, 0x204, {0x04, 0x03, 0xE8, 0x03});
  golden(GetTxMode{}, H, 4, 0x204, {0x05});
  golden(TxModeReply{{TxMode::taxels_or_calibrated, 20000}}, 4, H, 0x240, {0x84, 0x01, 0x20, 0x4E});
  golden(FtSetMatrix{{5, 0, -32768}}, H, 5, 0x205, {0x10, 0x05, 0x00, 0x00, 0x80});
  golden(FtGetMatrix{1, 2}, H, 5, 0x205, {0x11, 0x01, 0x02});
  golden(FtMatrixReply{{1, 2, 12345}}, 5, H, 0x250, {0x90, 0x01, 0x02, 0x39, 0x30});
  golden(FtSetFullScale{{2, 15000}}, H, 5, 0x205, {0x12, 0x02, 0x98, 0x3A});
  golden(FtGetFullScale{3}, H, 5, 0x205, {0x13, 0x03});
  golden(FtFullScaleReply{{3, 500}}, 5, H, 0x250, {0x92, 0x03, 0xF4, 0x01});
  golden(FtSetTare{{4, -1000}}, H, 5, 0x205, {0x14, 0x04, 0x18, 0xFC});
  golden(FtGetTare{4}, H, 5, 0x205, {0x15, 0x04});
  golden(FtTareReply{{4, 7}}, 5, H, 0x250, {0x94, 0x04, 0x07, 0x00});
  golden(FtTareNow{}, H, 5, 0x205, {0x16});
  golden(SkinSetBoard{{0x00FF, 20, 20}}, H, 2, 0x202, {0x20, 0xFF, 0x00, 0x14, 0x14});
  golden(SkinGetBoard{}, H, 2, 0x202, {0x21});
  golden(SkinBoardReply{{0x8001, 50, 2}}, 2, H, 0x220, {0xA0, 0x01, 0x80, 0x32, 0x02});
  golden(SkinSetTriangle{{7, 3, 5, 0x0102}}, H, 2, 0x202, {0x22, 0x07, 0x03, 0x05, 0x02, 0x01});
  golden(SkinGetTriangle{7}, H, 2, 0x202, {0x23, 0x07});
  golden(SkinTriangleReply{{7, 3, 5, 0x0102}}, 2, H, 0x220, {0xA2, 0x07, 0x03, 0x05, 0x02, 0x01});
  golden(SaveConfig{}, H, 2, 0x202, {0x30});
  golden(Ack{0x30}, 2, H, 0x220, {0xB0, 0x30});
  golden(Heartbeat{BoardState::safe, 65536, 3}, 2, H, 0x220, {0xB1, 0x02, 0x00, 0x00, 0x01, 0x00, 0x03});
  golden(ErrorReply{0x10, BoardError::not_supported}, 2, H, 0x220, {0xFF, 0x10, 0x03});
}

void bootloader() {
  golden(BootEnter{kBootUnlock}, H, 4, 0x704, {0x01, 0xA5, 0xF1, 0x07, 0xB0});
  golden(BootGetState{}, H, 4, 0x704, {0x02});
  golden(BootState{BoardState::bootloader, BootPhase::receiving, 1, 3, 2, 5, 7}, 4, H, 0x740, {0x82, 0x01, 0x01, 0x01, 0x03, 0x02, 0x05, 0x07});
  golden(BootBegin{0x012345, 0xDEADBEEF}, H, 4, 0x704, {0x03, 0x45, 0x23, 0x01, 0xEF, 0xBE, 0xAD, 0xDE});
  golden(BootData{5, {1, 2, 3, 4, 5, 6, 7}}, H, 4, 0x704, {0x45, 1, 2, 3, 4, 5, 6, 7});
  golden(BootQuery{}, H, 4, 0x704, {0x04});
  golden(BootAck{0x000100, 32}, 4, H, 0x740, {0x84, 0x00, 0x01, 0x00, 0x20});
  golden(BootEnd{}, H, 4, 0x704, {0x05});
  golden(BootVerified{0x12345678, 1}, 4, H, 0x740, {0x85, 0x78, 0x56, 0x34, 0x12, 0x01});
  golden(BootCommit{}, H, 4, 0x704, {0x06});
  golden(BootRollback{}, H, 4, 0x704, {0x07});
  golden(BootReboot{}, H, 4, 0x704, {0x08});
  golden(BootError{3, BootResult::too_large, 0x00020000}, 4, H, 0x740, {0xFF, 0x03, 0x02, 0x00, 0x00, 0x02, 0x00});
}

TEST(Golden, PeriodicMotorAndSync) { motor_and_sync(); }
TEST(Golden, Bootloader) { bootloader(); }
TEST(Golden, ForceTorque) { force_torque(); }
TEST(Golden, Skin) { skin(); }
TEST(Golden, BoardManagement) { board_management(); }

template <class... Ts>
std::set<std::string> names(TypeList<Ts...>) {
  return {Ts::info.name...};
}

TEST(Golden, EveryMessageHasAGoldenFrame) {
  covered().clear();
  motor_and_sync();
  force_torque();
  skin();
  board_management();
  bootloader();
  EXPECT_EQ(covered(), names(AllMessages{}));
  EXPECT_EQ(covered().size(), AllMessages::size);
}

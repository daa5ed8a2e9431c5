// Bootloader core and host flash session, joined in memory: upgrade, rollback, bad images, power
// cuts at random points, a lossy bus.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "bootloader/bootloader.hpp"
#include "skinwbc/io/flash_session.hpp"

using namespace skinwbc;
using namespace skinwbc::fw;

namespace {
constexpr FlashLayout kLayout{{0, 8192}, 8192, {16384, 16384 + 256}, 256};

struct RamFlash {
  std::vector<std::uint8_t> mem = std::vector<std::uint8_t>(16384 + 512, 0xFF);
  long writes_left = -1;  // >= 0: a power cut after this many program/erase calls
  bool dead() { return writes_left == 0; }
  bool read(std::uint32_t off, std::uint8_t* b, std::uint32_t n) const {
    if (off + n > mem.size()) return false;
    std::memcpy(b, mem.data() + off, n);
    return true;
  }
  bool erase(std::uint32_t off, std::uint32_t n) {
    if (dead() || off + n > mem.size()) return false;
    if (writes_left > 0) --writes_left;
    std::memset(mem.data() + off, 0xFF, n);
    return true;
  }
  bool program(std::uint32_t off, const std::uint8_t* b, std::uint32_t n) {
    if (dead() || off + n > mem.size()) return false;
    if (writes_left > 0) --writes_left;
    std::memcpy(mem.data() + off, b, n);
    return true;
  }
};

std::vector<std::uint8_t> make_image(std::uint8_t major, std::size_t payload, proto::BoardType t = proto::BoardType::skin, std::uint8_t hw = 0xFF) {
  std::vector<std::uint8_t> p(payload);
  for (std::size_t i = 0; i < payload; ++i) p[i] = static_cast<std::uint8_t>(i * 7 + major);
  proto::ImageHeader h;
  h.board_type = static_cast<std::uint8_t>(t);
  h.hw_compat = hw;
  h.major = major;
  h.payload_size = static_cast<std::uint32_t>(payload);
  h.payload_crc = crc32(p.data(), p.size());
  h.header_crc = h.compute_crc();
  std::vector<std::uint8_t> img(sizeof h + payload);
  std::memcpy(img.data(), &h, sizeof h);
  std::memcpy(img.data() + sizeof h, p.data(), payload);
  return img;
}

// Runs a session against a bootloader. drop_rate of the frames each way are lost; with `messy`,
// the board's replies also arrive late (up to 3 polls) and some twice, as stale acks do on a busy bus.
io::FlashSession::Step flash(Bootloader<RamFlash>& bl, const std::vector<std::uint8_t>& img, double drop_rate = 0, std::uint32_t seed = 1,
                             std::uint64_t* frames = nullptr, bool messy = false, std::string* error = nullptr) {
  io::FlashSession s(bl.address(), img, false);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  Bootloader<RamFlash>::Out out;
  std::vector<std::pair<std::uint64_t, proto::CanFrame>> late;  // (deliver at t, frame)
  for (std::uint64_t t = 0; t < 400000 && !s.finished(); t += 5) {
    for (auto it = late.begin(); it != late.end();)
      if (it->first <= t) s.receive(it->second), it = late.erase(it);
      else ++it;
    for (const auto& f : s.poll(t)) {
      if (U(rng) < drop_rate) continue;
      bl.on_frame(f, out);
      proto::CanFrame r;
      while (out.pop(r)) {
        if (U(rng) < drop_rate) continue;
        if (!messy) {
          s.receive(r);
          continue;
        }
        late.push_back({t + 5 * std::uniform_int_distribution<std::uint64_t>(0, 3)(rng), r});
        if (U(rng) < 0.2) late.push_back({t + 5 * std::uniform_int_distribution<std::uint64_t>(1, 60)(rng), r});  // a stale copy
      }
    }
  }
  if (frames) *frames = s.data_frames();
  if (error) *error = s.error();
  if (s.step() == io::FlashSession::Step::failed) std::printf("  session: %s\n", s.error().c_str());
  return s.step();
}
}  // namespace

TEST(Bootloader, UpgradeThenRollback) {
  RamFlash f;
  Bootloader<RamFlash> bl(f, kLayout, proto::BoardType::skin, 1, 4);
  EXPECT_EQ(bl.boot_slot(), -1);  // blank: stay in the bootloader
  ASSERT_EQ(flash(bl, make_image(1, 3000)), io::FlashSession::Step::done);
  EXPECT_EQ(bl.boot_slot(), 0);
  ASSERT_EQ(flash(bl, make_image(2, 5000)), io::FlashSession::Step::done);  // into the other slot
  EXPECT_EQ(bl.boot_slot(), 1);
  EXPECT_EQ(bl.state().version_major, 2);
  EXPECT_EQ(bl.state().valid_slots, 3);
  // A new bootloader over the same flash (a reboot) sees the same.
  Bootloader<RamFlash> again(f, kLayout, proto::BoardType::skin, 1, 4);
  EXPECT_EQ(again.boot_slot(), 1);
  Bootloader<RamFlash>::Out out;
  again.on_frame(*proto::encode(proto::BootRollback{}, proto::kHostAddress, 4), out);
  EXPECT_EQ(again.boot_slot(), 0);
  EXPECT_EQ(again.state().version_major, 1);
}

TEST(Bootloader, BadImagesAreRejectedAndTheOldOneStays) {
  RamFlash f;
  Bootloader<RamFlash> bl(f, kLayout, proto::BoardType::skin, 1, 4);
  ASSERT_EQ(flash(bl, make_image(1, 2000)), io::FlashSession::Step::done);
  auto flipped = make_image(2, 2000);
  flipped[100] ^= 1;  // one bit of the payload: the header's payload CRC no longer matches
  EXPECT_EQ(flash(bl, flipped), io::FlashSession::Step::failed);
  EXPECT_EQ(flash(bl, make_image(2, 2000, proto::BoardType::ft)), io::FlashSession::Step::failed);  // wrong board
  // Oversize: refused at BootBegin before anything is erased, the host told the slot's size (8192).
  const auto before = f.mem;
  std::string error;
  EXPECT_EQ(flash(bl, make_image(2, 9000), 0, 1, nullptr, false, &error), io::FlashSession::Step::failed);
  EXPECT_EQ(error, "board 4: image too large for the slot: the image is " + std::to_string(sizeof(proto::ImageHeader) + 9000) +
                       " bytes, the slot holds 8192");
  EXPECT_TRUE(f.mem == before);
  EXPECT_EQ(flash(bl, make_image(2, 2000, proto::BoardType::skin, 0x01)), io::FlashSession::Step::failed);  // hw rev 0 only
  auto truncated_header = make_image(2, 2000);
  truncated_header.resize(40);  // not even a header
  EXPECT_EQ(flash(bl, truncated_header), io::FlashSession::Step::failed);
  EXPECT_EQ(bl.boot_slot(), 0);
  EXPECT_EQ(bl.state().version_major, 1);
}

TEST(Bootloader, PowerCutsNeverBrick) {
  std::mt19937 rng(20);
  for (int cut = 0; cut < 20; ++cut) {
    RamFlash f;
    {
      Bootloader<RamFlash> bl(f, kLayout, proto::BoardType::skin, 1, 4);
      ASSERT_EQ(flash(bl, make_image(1, 3000)), io::FlashSession::Step::done);
      ASSERT_EQ(flash(bl, make_image(2, 3000)), io::FlashSession::Step::done);
    }
    // Flash version 3 and cut the power after a random number of flash writes (data, verify,
    // commit's metadata write included).
    f.writes_left = std::uniform_int_distribution<long>(0, 52)(rng);  // a transfer is ~52 flash writes
    {
      Bootloader<RamFlash> bl(f, kLayout, proto::BoardType::skin, 1, 4);
      flash(bl, make_image(3, 3000));
    }
    f.writes_left = -1;  // power back
    Bootloader<RamFlash> after(f, kLayout, proto::BoardType::skin, 1, 4);
    const int slot = after.boot_slot();
    ASSERT_GE(slot, 0) << "bricked at cut " << cut;
    const int v = after.state().version_major;
    EXPECT_TRUE(v == 2 || v == 3) << "boots version " << v;
    ASSERT_EQ(flash(after, make_image(4, 3000)), io::FlashSession::Step::done) << "re-flash after cut " << cut;
    EXPECT_EQ(after.state().version_major, 4);
  }
}

// The newest metadata record (naming slot 1, version 2) torn as a power cut leaves it: erased, then
// only its first half programmed. The older record (slot 0, version 1) is valid and boots.
TEST(Bootloader, TornMetadataWriteKeepsTheOldRecord) {
  RamFlash f;
  Bootloader<RamFlash> bl(f, kLayout, proto::BoardType::skin, 1, 4);
  ASSERT_EQ(flash(bl, make_image(1, 1000)), io::FlashSession::Step::done);
  ASSERT_EQ(flash(bl, make_image(2, 1000)), io::FlashSession::Step::done);
  ASSERT_EQ(bl.boot_slot(), 1);
  BootMeta rec[2];
  for (int i = 0; i < 2; ++i) std::memcpy(&rec[i], f.mem.data() + kLayout.meta_offset[i], sizeof(BootMeta));
  ASSERT_TRUE(rec[0].valid() && rec[1].valid());
  const int newest = rec[1].seq > rec[0].seq ? 1 : 0;
  ASSERT_EQ(rec[newest].active, 1);
  ASSERT_EQ(rec[1 - newest].active, 0);
  std::uint8_t* torn = f.mem.data() + kLayout.meta_offset[newest];
  std::memset(torn + sizeof(BootMeta) / 2, 0xFF, sizeof(BootMeta) / 2);  // the second half never programmed
  Bootloader<RamFlash> after(f, kLayout, proto::BoardType::skin, 1, 4);
  EXPECT_EQ(after.boot_slot(), 0) << "the older record's slot";
  EXPECT_EQ(after.state().active_slot, 0);
  EXPECT_EQ(after.state().version_major, 1) << "and its version";
  EXPECT_EQ(after.state().valid_slots, 3) << "both images are intact";
}

TEST(Bootloader, StaleAndDuplicatedAcksNeverCorruptTheImage) {
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    RamFlash f;
    Bootloader<RamFlash> bl(f, kLayout, proto::BoardType::skin, 1, 4);
    ASSERT_EQ(flash(bl, make_image(1, 7000), 0.02, seed, nullptr, true), io::FlashSession::Step::done) << "seed " << seed;
    EXPECT_EQ(bl.boot_slot(), 0);
  }
}

TEST(Bootloader, LossyBusStillCompletes) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    RamFlash f;
    Bootloader<RamFlash> bl(f, kLayout, proto::BoardType::skin, 1, 4);
    std::uint64_t frames = 0;
    ASSERT_EQ(flash(bl, make_image(1, 7000), 0.05, seed, &frames), io::FlashSession::Step::done) << "seed " << seed;
    EXPECT_EQ(bl.boot_slot(), 0);
    EXPECT_GT(frames, 7064u / 7);  // resent frames show up
  }
}

#include "flash_throughput.hpp"

// The goal: >= 30 KiB/s-equivalent at 1 Mbit/s, from frame bit lengths; canLoader's scheme
// computed the same way for comparison (docs/benchmarks.md has the figures from `make bench`).
TEST(FlashThroughput, WindowedProtocolBeatsThirtyKiBPerSecondAndCanLoader) {
  const auto img = flashbench::random_image(16 * 1024 - 64);
  bool ok = false;
  const auto ours = flashbench::ours(img, 0, 1, nullptr, &ok);
  ASSERT_TRUE(ok);
  const auto cl = flashbench::canloader(img);
  // 7 bytes a frame, a query and an ack per 32 frames: 1024 / 7 x 34 / 32 = 155.4 frames per KiB.
  EXPECT_NEAR(ours.frames_per_kib(), 1024.0 / 7 * 34 / 32, 1.0);
  EXPECT_GE(ours.kib_per_s(), 30.0);
  // canLoader: 3 data frames and an ack per 16 bytes (256 frames per KiB), 5 ms a line.
  EXPECT_NEAR(cl.frames_per_kib(), 256.0, 0.5);
  EXPECT_LT(cl.kib_per_s(), 3.2);  // the 5 ms gaps alone cap it at 16 B / 5 ms = 3.125 KiB/s
  EXPECT_GT(ours.kib_per_s(), 10 * cl.kib_per_s());
}

TEST(FlashThroughput, FivePercentLossStillCompletesWithBoundedOverhead) {
  const auto img = flashbench::random_image(16 * 1024 - 64);
  bool ok = false;
  int timeouts = 0;
  const auto lossy = flashbench::ours(img, 0.05, 3, &timeouts, &ok);
  ASSERT_TRUE(ok);
  // Go-back-N at 5 % loss: about half a window resent per window, a timeout when a query or its ack is lost.
  EXPECT_LT(lossy.frames_per_kib(), 3 * 155.4);
  EXPECT_LT(timeouts, 2 * 0.1 * 16 * 1024 / 224.0 + 5);
}

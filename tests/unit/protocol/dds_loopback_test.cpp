// Publishes one sample of every topic from a child process and receives it in the parent, through
// Cyclone DDS on loopback only (docs/dds/loopback.xml).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "skinwbc/io/dds.hpp"
#include "skinwbc/proto/topics.hpp"

using namespace skinwbc;
namespace dds = skinwbc::io::dds;

namespace {
constexpr dds_domainid_t kDomain = 42;
constexpr std::size_t idl_name_len = skinwbc::proto::idl::kNameBound + 1;

template <class T>
void stamp(T& s, int tag) {
  s.header.stamp.sec = tag;
  s.header.stamp.nanosec = 1000u + static_cast<unsigned>(tag);
  dds::set_string(s.header.frame_id, "world");
}

// One filled sample per topic, and a check that a received one equals it.
msg::SkinSample skin() {
  static msg::SkinTriangle tri[2] = {};
  tri[0].triangle = 3;
  tri[0].taxels[11] = 250;
  tri[1].triangle = 4;
  tri[1].out_of_range = 0x801;
  msg::SkinSample s{};
  stamp(s, 1);
  s.bus = 1;
  s.board = 2;
  s.triangles._length = s.triangles._maximum = 2;
  s.triangles._buffer = tri;
  return s;
}
bool check(const msg::SkinSample& s) {
  return s.header.stamp.sec == 1 && s.board == 2 && s.triangles._length == 2 && s.triangles._buffer[0].taxels[11] == 250 &&
         s.triangles._buffer[1].out_of_range == 0x801;
}
msg::FtWrench ft() {
  msg::FtWrench s{};
  stamp(s, 2);
  s.wrench.force = {1.5, -2.5, 3.25};
  s.wrench.torque = {0.1, 0.2, 0.3};
  dds::set_string(s.sensor, "r_upper_arm_ft");
  s.raw_q15[5] = -32768;
  s.seq = 77;
  return s;
}
bool check(const msg::FtWrench& s) {
  return s.header.stamp.sec == 2 && s.wrench.force.z == 3.25 && std::strcmp(s.sensor, "r_upper_arm_ft") == 0 && s.raw_q15[5] == -32768 &&
         s.seq == 77 && std::strcmp(s.header.frame_id, "world") == 0;
}
msg::JointState joints() {
  static char names[2][idl_name_len] = {"r_shoulder_pitch", "r_elbow"};
  static double pos[2] = {0.5, -1.25};
  msg::JointState s{};
  stamp(s, 3);
  s.name._length = s.name._maximum = 2;
  s.name._buffer = names;
  s.position._length = s.position._maximum = 2;
  s.position._buffer = pos;
  return s;
}
bool check(const msg::JointState& s) {
  return s.header.stamp.sec == 3 && s.name._length == 2 && std::strcmp(s.name._buffer[1], "r_elbow") == 0 && s.position._length == 2 &&
         s.position._buffer[1] == -1.25 && s.velocity._length == 0;
}
msg::TorqueCommand torques() {
  static double eff[3] = {1, 2, 3};
  msg::TorqueCommand s{};
  stamp(s, 4);
  s.seq = 9;
  s.effort._length = s.effort._maximum = 3;
  s.effort._buffer = eff;
  return s;
}
bool check(const msg::TorqueCommand& s) { return s.header.stamp.sec == 4 && s.seq == 9 && s.effort._length == 3 && s.effort._buffer[2] == 3; }
msg::ContactList contacts() {
  static unsigned short ids[3] = {10, 11, 23};
  static msg::Contact c[1] = {};
  dds::set_string(c[0].link, "r_forearm");
  c[0].cop = {0.01, 0.02, 0.03};
  c[0].wrench.force.y = -4;
  c[0].taxel_ids._length = c[0].taxel_ids._maximum = 3;
  c[0].taxel_ids._buffer = ids;
  msg::ContactList s{};
  stamp(s, 5);
  s.contacts._length = s.contacts._maximum = 1;
  s.contacts._buffer = c;
  return s;
}
bool check(const msg::ContactList& s) {
  return s.header.stamp.sec == 5 && s.contacts._length == 1 && std::strcmp(s.contacts._buffer[0].link, "r_forearm") == 0 &&
         s.contacts._buffer[0].wrench.force.y == -4 && s.contacts._buffer[0].taxel_ids._buffer[2] == 23;
}
msg::ControllerStatus status() {
  msg::ControllerStatus s{};
  stamp(s, 6);
  s.mode = 2;
  s.cycles = 1ull << 40;
  s.compute_us[3] = 12.5;
  dds::set_string(s.message, "safe: F/T stale");
  return s;
}
bool check(const msg::ControllerStatus& s) {
  return s.header.stamp.sec == 6 && s.mode == 2 && s.cycles == (1ull << 40) && s.compute_us[3] == 12.5 &&
         std::strcmp(s.message, "safe: F/T stale") == 0;
}
msg::TaskReference reference() {
  static double x[3] = {0.3, 0.0, 0.9};
  msg::TaskReference s{};
  stamp(s, 7);
  dds::set_string(s.task, "right_hand");
  s.position._length = s.position._maximum = 3;
  s.position._buffer = x;
  s.weight = 1.0;
  return s;
}
bool check(const msg::TaskReference& s) {
  return s.header.stamp.sec == 7 && std::strcmp(s.task, "right_hand") == 0 && s.position._length == 3 && s.position._buffer[2] == 0.9 &&
         s.weight == 1.0;
}

template <class T, class Make>
bool publish(const dds::Participant& p, Make make) {
  dds::Writer<T> w(p, dds::Qos::reliable());
  for (int i = 0; i < 500 && w.matched() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (w.matched() == 0) return false;
  const T s = make();
  return w.write(s) && w.wait_for_acks(DDS_SECS(5));
}

void use_loopback_config() {
  const std::string uri = std::string("file://") + SKINWBC_SOURCE_DIR + "/docs/dds/loopback.xml";
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
}
}  // namespace

TEST(DdsLoopback, EveryTopicCrossesProcesses) {
  use_loopback_config();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Publisher process.
    bool ok = true;
    {
      dds::Participant p(kDomain);
      ok = publish<msg::SkinSample>(p, skin) && ok;
      ok = publish<msg::FtWrench>(p, ft) && ok;
      ok = publish<msg::JointState>(p, joints) && ok;
      ok = publish<msg::TorqueCommand>(p, torques) && ok;
      ok = publish<msg::ContactList>(p, contacts) && ok;
      ok = publish<msg::ControllerStatus>(p, status) && ok;
      ok = publish<msg::TaskReference>(p, reference) && ok;
    }
    _exit(ok ? 0 : 3);
  }
  dds::Participant p(kDomain);
  dds::Reader<msg::SkinSample> r1(p, dds::Qos::reliable());
  dds::Reader<msg::FtWrench> r2(p, dds::Qos::reliable());
  dds::Reader<msg::JointState> r3(p, dds::Qos::reliable());
  dds::Reader<msg::TorqueCommand> r4(p, dds::Qos::reliable());
  dds::Reader<msg::ContactList> r5(p, dds::Qos::reliable());
  dds::Reader<msg::ControllerStatus> r6(p, dds::Qos::reliable());
  dds::Reader<msg::TaskReference> r7(p, dds::Qos::reliable());
  int got[7] = {}, good[7] = {};
  auto take = [&](auto& r, int i) {
    r.take_each([&](const auto& s) {
      ++got[i];
      good[i] += check(s) ? 1 : 0;
    });
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  auto all = [&] {
    for (int g : got)
      if (!g) return false;
    return true;
  };
  while (!all() && std::chrono::steady_clock::now() < deadline) {
    take(r1, 0), take(r2, 1), take(r3, 2), take(r4, 3), take(r5, 4), take(r6, 5), take(r7, 6);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  int status_code = 0;
  waitpid(child, &status_code, 0);
  EXPECT_TRUE(WIFEXITED(status_code) && WEXITSTATUS(status_code) == 0) << "publisher failed";
  const char* names[7] = {"SkinSample", "FtWrench", "JointState", "TorqueCommand", "ContactList", "ControllerStatus", "TaskReference"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(got[i], 1) << names[i];
    EXPECT_EQ(good[i], 1) << names[i] << " arrived altered";
  }
}

// The shipped network configuration is one Cyclone DDS accepts (a domain made from it, and a
// participant on it); the loopback one is used by the test above.
TEST(DdsConfigs, TheNetworkConfigIsValid) {
  std::ifstream in(std::string(SKINWBC_SOURCE_DIR) + "/docs/dds/network.xml");
  ASSERT_TRUE(in);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const dds_entity_t domain = dds_create_domain(kDomain + 1, xml.c_str());
  ASSERT_GT(domain, 0) << dds_strretcode(domain);
  const dds_entity_t p = dds_create_participant(kDomain + 1, nullptr, nullptr);
  EXPECT_GT(p, 0) << dds_strretcode(p);
  dds_delete(domain);
  // A broken one is refused, so the check above can fail.
  const dds_entity_t bad = dds_create_domain(kDomain + 2, "<CycloneDDS><Domain><General><NoSuchElement/></General></Domain></CycloneDDS>");
  EXPECT_LT(bad, 0);
}

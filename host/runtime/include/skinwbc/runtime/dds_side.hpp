// The controller's DDS side, on its own (non real-time) thread: publishes the loop's latest
// Snapshot on every topic, and takes the task references, validated before they can reach the loop.
//
// QoS (docs/runtime.md): the streams (skin, F/T, joint states, torques, contacts) are best-effort,
// keep-last 1: a late subscriber wants the newest sample, never a backlog. The controller status
// (which carries the rejections) and the references are reliable, keep-last 16.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "skinwbc/runtime/snapshot.hpp"
#include "skinwbc/io/dds.hpp"
#include "skinwbc/model/model.hpp"
#include "skinwbc/rt/config.hpp"

namespace skinwbc::runtime {

class DdsSide {
 public:
  DdsSide(const rt::ControllerConfig& c, const model::Model& m);

  // Publishes one snapshot on every stream, and the status.
  void publish(const Snapshot& s);

  // Takes the references that arrived; each valid one goes to accept(const rt::TaskReference&),
  // which returns false when the loop's queue is full (counted as rejected). Returns how many arrived.
  template <class Accept>
  int take_references(Accept&& accept) {
    return refs_.take_each([&](const msg::TaskReference& r) {
      rt::ReferenceMessage m;
      m.task = std::string_view(r.task);
      m.action = r.action;
      m.position = {r.position._buffer, r.position._length};
      m.velocity = {r.velocity._buffer, r.velocity._length};
      m.acceleration = {r.acceleration._buffer, r.acceleration._length};
      m.kp = {r.kp._buffer, r.kp._length};
      m.kd = {r.kd._buffer, r.kd._length};
      rt::ReferenceBatch b;
      if (auto e = rt::references_from_message(cfg_, m, b)) return reject("reference for '" + std::string(m.task) + "' rejected: " + *e);
      for (int i = 0; i < b.count; ++i)
        if (!accept(b.items[static_cast<std::size_t>(i)])) return reject("reference for '" + std::string(m.task) + "' dropped: loop queue full");
      ++accepted_;
      message_ = "reference for '" + std::string(m.task) + "' accepted";
    });
  }

  std::uint32_t rejected() const { return rejected_; }
  std::uint32_t accepted() const { return accepted_; }
  const std::string& message() const { return message_; }

 private:
  void reject(const std::string& why) {
    ++rejected_;
    message_ = why;
  }
  static void stamp(msg::Header& h, std::int64_t t_ns, const char* frame = "");

  const rt::ControllerConfig& cfg_;
  const model::Model& m_;
  io::dds::Participant p_;
  io::dds::Writer<msg::SkinSample> skin_;
  io::dds::Writer<msg::FtWrench> ft_;
  io::dds::Writer<msg::JointState> joints_;
  io::dds::Writer<msg::TorqueCommand> torques_;
  io::dds::Writer<msg::ContactList> contacts_;
  io::dds::Writer<msg::ControllerStatus> status_;
  io::dds::Reader<msg::TaskReference> refs_;
  std::vector<std::array<char, 33>> joint_names_;  // zero-filled: always terminated
  std::vector<std::string> frame_names_;
  std::uint32_t rejected_ = 0, accepted_ = 0;
  std::string message_;
  // Sample buffers, reused.
  std::vector<double> pos_, vel_, eff_, cmd_;
  std::vector<msg::SkinTriangle> triangles_;
  std::vector<msg::Contact> contact_buf_;
  std::vector<msg::TaskStatus> task_buf_;
};

}  // namespace skinwbc::runtime

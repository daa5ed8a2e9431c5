#include "skinwbc/runtime/dds_side.hpp"

#include <cstring>

#include "skinwbc/proto/messages.hpp"

namespace skinwbc::runtime {

namespace dds = io::dds;

DdsSide::DdsSide(const rt::ControllerConfig& c, const model::Model& m)
    : cfg_(c),
      m_(m),
      p_(static_cast<dds_domainid_t>(c.dds.domain)),
      skin_(p_, dds::Qos::best_effort()),
      ft_(p_, dds::Qos::best_effort()),
      joints_(p_, dds::Qos::best_effort()),
      torques_(p_, dds::Qos::best_effort()),
      contacts_(p_, dds::Qos::best_effort()),
      status_(p_, dds::Qos::reliable(16)),
      refs_(p_, dds::Qos::reliable(16)) {
  const int base = m.floating() ? 6 : 0;  // the snapshot holds the joints only
  joint_names_.resize(static_cast<std::size_t>(m.nv - base));
  for (int j = 1; j <= m.nbodies(); ++j) {
    const auto& jt = m.joints[static_cast<std::size_t>(j)];
    if (jt.nv == 1) std::strncpy(joint_names_[static_cast<std::size_t>(jt.idx_v - base)].data(), jt.name.c_str(), 32);
  }
  for (const auto& f : m.frames) frame_names_.push_back(f.name);
  pos_.resize(joint_names_.size()), vel_.resize(joint_names_.size()), eff_.resize(joint_names_.size()), cmd_.resize(joint_names_.size());
  triangles_.resize(16);
  contact_buf_.resize(Snapshot::kContacts);
  task_buf_.resize(Snapshot::kTasks);
}

void DdsSide::stamp(msg::Header& h, std::int64_t t_ns, const char* frame) {
  h.stamp.sec = static_cast<std::int32_t>(t_ns / 1'000'000'000);
  h.stamp.nanosec = static_cast<std::uint32_t>(t_ns % 1'000'000'000);
  dds::set_string(h.frame_id, frame);
}

void DdsSide::publish(const Snapshot& s) {
  const auto n = static_cast<std::uint32_t>(std::min<int>(s.joints, static_cast<int>(joint_names_.size())));
  {
    msg::JointState js{};
    stamp(js.header, s.t_ns);
    js.name = {n, n, reinterpret_cast<char(*)[33]>(joint_names_.data()), false};
    for (std::uint32_t i = 0; i < n; ++i) pos_[i] = s.q[i], vel_[i] = s.v[i], eff_[i] = s.tau_measured[i];
    js.position = {n, n, pos_.data(), false};
    js.velocity = {n, n, vel_.data(), false};
    js.effort = {n, n, eff_.data(), false};
    joints_.write(js);
  }
  {
    msg::TorqueCommand tc{};
    stamp(tc.header, s.t_ns);
    tc.seq = s.seq;
    tc.name = {n, n, reinterpret_cast<char(*)[33]>(joint_names_.data()), false};
    for (std::uint32_t i = 0; i < n; ++i) cmd_[i] = s.tau_command[i];
    tc.effort = {n, n, cmd_.data(), false};
    torques_.write(tc);
  }
  for (int i = 0; i < s.ft_count; ++i) {
    const auto& f = s.ft[static_cast<std::size_t>(i)];
    const auto& fc = cfg_.ft_sensors[static_cast<std::size_t>(i)];
    msg::FtWrench w{};
    stamp(w.header, f.t_ns, fc.frame.c_str());
    w.wrench.force = {f.wrench[0], f.wrench[1], f.wrench[2]};
    w.wrench.torque = {f.wrench[3], f.wrench[4], f.wrench[5]};
    dds::set_string(w.sensor, fc.name.c_str());
    w.board = fc.address;
    for (int k = 0; k < 6; ++k)
      w.raw_q15[k] = static_cast<std::int16_t>(std::clamp(
          std::lround(f.wrench[static_cast<std::size_t>(k)] / fc.full_scale[static_cast<std::size_t>(k)] / proto::lsb_of<proto::FtForce>("value")),
          -32768L, 32767L));
    w.saturated = f.saturated ? 0x3F : 0;
    w.seq = f.samples;
    w.lost = f.lost;
    w.sync_cycle = f.sync_cycle;
    ft_.write(w);
  }
  for (int b = 0; b < s.skin_count; ++b) {
    const auto& sb = s.skin[static_cast<std::size_t>(b)];
    msg::SkinSample out{};
    stamp(out.header, sb.t_ns);
    out.bus = sb.bus, out.board = sb.address;
    for (std::size_t t = 0; t < 16; ++t) {
      triangles_[t] = msg::SkinTriangle{};
      triangles_[t].triangle = static_cast<std::uint8_t>(t);
      std::memcpy(triangles_[t].taxels, sb.taxels.data() + 12 * t, 12);
    }
    out.triangles = {16, 16, triangles_.data(), false};
    out.sync_cycle = sb.sync_cycle;
    skin_.write(out);
  }
  {
    msg::ContactList cl{};
    stamp(cl.header, s.t_ns, "world");
    const auto nc = static_cast<std::uint32_t>(s.contact_count);
    for (std::uint32_t k = 0; k < nc; ++k) {
      const auto& c = s.contacts[k];
      auto& o = contact_buf_[k];
      o = msg::Contact{};
      dds::set_string(o.link, c.frame >= 0 ? frame_names_[static_cast<std::size_t>(c.frame)].c_str() : "");
      o.cop = {c.cop[0], c.cop[1], c.cop[2]};
      o.normal = {c.normal[0], c.normal[1], c.normal[2]};
      if (c.has_wrench) o.wrench = {{c.wrench[0], c.wrench[1], c.wrench[2]}, {c.wrench[3], c.wrench[4], c.wrench[5]}};
      o.pressure = c.pressure;
      o.type = c.type;
      o.taxel_ids = {static_cast<std::uint32_t>(c.ntaxels), static_cast<std::uint32_t>(c.ntaxels), const_cast<std::uint16_t*>(c.taxels.data()),
                     false};
    }
    cl.contacts = {nc, nc, contact_buf_.data(), false};
    contacts_.write(cl);
  }
  {
    msg::ControllerStatus st{};
    stamp(st.header, s.t_ns);
    st.mode = s.state == rt::LoopState::normal ? 1 : 2;
    st.cycles = s.cycles, st.overruns = static_cast<std::uint32_t>(s.overruns), st.missed_cycles = static_cast<std::uint32_t>(s.missed);
    for (int k = 0; k < 4; ++k) {
      st.wake_latency_us[k] = s.wakeup_us[static_cast<std::size_t>(k)];
      st.compute_us[k] = s.compute_us[static_cast<std::size_t>(k)];
      st.read_us[k] = s.read_us[static_cast<std::size_t>(k)];
    }
    st.rejected_references = rejected_, st.accepted_references = accepted_;
    dds::set_string(st.message, message_.c_str());
    st.stale_mask = s.stale_mask;
    st.limited = s.limited;
    st.qp_fallbacks_infeasible = s.qp_fallbacks.infeasible, st.qp_fallbacks_too_large = s.qp_fallbacks.too_large;
    st.timing = s.timing;
    const auto nt = static_cast<std::uint32_t>(s.task_count);
    for (std::uint32_t k = 0; k < nt; ++k) {
      task_buf_[k] = msg::TaskStatus{};
      dds::set_string(task_buf_[k].name, cfg_.tasks[k].name.c_str());
      task_buf_[k].enabled = s.tasks[k].enabled;
      task_buf_[k].error = s.tasks[k].error;
    }
    st.tasks = {nt, nt, task_buf_.data(), false};
    status_.write(st);
  }
}

}  // namespace skinwbc::runtime

// The loop's "estimate" stage: taxels -> contacts on each skin patch (SkinContactDetector), and the
// contacts' wrenches from the F/T sensor whose sub-chain holds them (ch. 3): w_ext from the
// sensor and RNEA (FtCompensator, (3.1)-(3.2)), then A x = w_ext (ContactWrenchEstimator). The
// F/T offset is tared over kTareCycles cycles with valid joint states and no skin contact, once the robot
// has been still (every |v| below kStillRadS) for kSettleCycles of normal control, or has waited
// kSettleMaxCycles. Nothing allocates after construction.
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include "skinwbc/estimation/contact_wrench.hpp"
#include "skinwbc/estimation/ft_compensation.hpp"
#include "skinwbc/estimation/skin_contacts.hpp"
#include "skinwbc/rt/config.hpp"
#include "skinwbc/rt/sensor_hub.hpp"

namespace skinwbc::runtime {

struct EstimatedContact {
  estimation::SkinContact skin;                    // link frame
  model::Vector6 wrench = model::Vector6::Zero();  // [f; m] on the robot at the CoP, world orientation
  estimation::ContactType type = estimation::ContactType::force;
  bool has_wrench = false;  // an F/T sensor measures it
};

class Estimator {
 public:
  static constexpr int kTareCycles = 100;
  // Before the tare the motors take the arm and it settles: a tare in that transient biased the
  // offset by about 1 N (over vcan, docs/results.md). So the tare waits for kSettleCycles still
  // cycles in a row, at most kSettleMaxCycles (a robot that never stills is tared anyway).
  static constexpr int kSettleCycles = 50, kSettleMaxCycles = 250;
  static constexpr double kStillRadS = 0.02;

  Estimator(const rt::ControllerConfig& c, const model::Model& m, const rt::SensorHub& hub) : m_(m), d_(m) {
    for (std::size_t i = 0; i < c.skin.size(); ++i) {
      const auto& sc = c.skin[i];
      estimation::SkinPatch patch;
      patch.name = sc.name, patch.frame = sc.frame;
      patch.taxels = estimation::read_taxel_file(sc.taxels);
      if (patch.taxels.size() > hub.skin()[i].taxels.size())
        throw rt::ConfigError(c.path + ": skin '" + sc.name + "': " + std::to_string(patch.taxels.size()) + " taxels in " + sc.taxels +
                              ", its boards carry " + std::to_string(hub.skin()[i].taxels.size()));
      const int frame = m.frame_id(sc.frame);
      detectors_.emplace_back(patch, frame, static_cast<std::uint8_t>(sc.threshold), sc.cluster_radius);
      ntaxels_.push_back(patch.taxels.size());
    }
    if (c.ft_sensors.size() > ext_.size()) throw rt::ConfigError(c.path + ": ft_sensors: at most 8");
    for (const auto& f : c.ft_sensors) {
      comp_.emplace_back(m, m.frame_id(f.frame));
      tare_.push_back(0), settle_.push_back(0), waited_.push_back(0);
    }
    zero_ = model::VectorX::Zero(m.nv);
  }

  // One cycle on the hub's latest data at joint state (q, v); joints_valid: every motor board has
  // reported (else the skin still gives contacts, but no F/T wrench is tared or estimated).
  void step(const rt::SensorHub& hub, const model::VectorX& q, const model::VectorX& v, bool joints_valid = true) {
    skin_.count = 0;
    for (std::size_t i = 0; i < detectors_.size(); ++i)
      detectors_[i].detect(std::span<const std::uint8_t>(hub.skin()[i].taxels.data(), ntaxels_[i]), skin_);
    count_ = skin_.count;
    for (int k = 0; k < count_; ++k) {
      contacts_[static_cast<std::size_t>(k)] = EstimatedContact{};
      contacts_[static_cast<std::size_t>(k)].skin = skin_.items[static_cast<std::size_t>(k)];
    }
    if (comp_.empty() || !joints_valid) return;
    model::forward_kinematics(m_, d_, q);
    for (std::size_t s = 0; s < comp_.size(); ++s) {
      const auto& ft = hub.ft()[s];
      if (ft.samples == 0) continue;
      const model::Vector6 model_w = comp_[s].model_wrench(d_, q, v, zero_);  // runs rnea, keeps the placements
      if (settle_[s] < kSettleCycles && waited_[s] < kSettleMaxCycles) {
        ++waited_[s];
        settle_[s] = v.cwiseAbs().maxCoeff() < kStillRadS ? settle_[s] + 1 : 0;
        continue;
      }
      if (tare_[s] < kTareCycles) {
        if (count_ == 0) {
          comp_[s].add_tare_sample(ft.wrench, model_w);
          if (++tare_[s] == kTareCycles) comp_[s].finish_tare();
        }
        continue;
      }
      const model::Vector6 w_ext = comp_[s].external(ft.wrench, model_w);
      ext_[s] = w_ext;
      // This sensor's contacts: those on its sub-chain, in its frame.
      const int sf = comp_[s].sensor_frame();
      const model::SE3 Xs = model::frame_placement(m_, d_, sf);
      ext_force_world_[s] = Xs.R * w_ext.head<3>();
      int n = 0;
      for (int k = 0; k < count_ && n < estimation::ContactWrenchEstimator::kMaxContacts; ++k) {
        const auto& c = contacts_[static_cast<std::size_t>(k)].skin;
        if (!beyond(sf, c.frame)) continue;
        const model::SE3 Xc = Xs.inverse() * model::frame_placement(m_, d_, c.frame);
        points_[static_cast<std::size_t>(n)].p = Xc.act(c.cop);
        points_[static_cast<std::size_t>(n)].inward = -(Xc.R * c.normal);
        which_[static_cast<std::size_t>(n)] = k;
        ++n;
      }
      if (n == 0) continue;
      estimation::pick_contact_types(std::span(points_.data(), static_cast<std::size_t>(n)));
      if (!est_.estimate(w_ext, std::span<const estimation::ContactPoint>(points_.data(), static_cast<std::size_t>(n)),
                         std::span(wrenches_.data(), static_cast<std::size_t>(n))))
        continue;
      for (int j = 0; j < n; ++j) {
        auto& out = contacts_[static_cast<std::size_t>(which_[static_cast<std::size_t>(j)])];
        out.wrench.head<3>() = Xs.R * wrenches_[static_cast<std::size_t>(j)].force;
        out.wrench.tail<3>() = Xs.R * wrenches_[static_cast<std::size_t>(j)].moment;
        out.type = points_[static_cast<std::size_t>(j)].type;
        out.has_wrench = true;
      }
    }
  }

  std::span<const EstimatedContact> contacts() const { return {contacts_.data(), static_cast<std::size_t>(count_)}; }
  bool tared(std::size_t sensor) const { return tare_[sensor] >= kTareCycles; }
  const model::Vector6& external_wrench(std::size_t sensor) const { return ext_[sensor]; }
  // The external force on the sensor's sub-chain, world axes (whatever the contact point).
  const model::Vector3& external_force_world(std::size_t sensor) const { return ext_force_world_[sensor]; }

 private:
  // Frame f's body lies beyond the cut of sensor frame s (or on the cut body itself): in the
  // subtree of a body hanging from the cut (iCub's forearm is two bodies past its arm's F/T cut).
  bool beyond(int s, int f) const {
    const auto& sensor = m_.frames[static_cast<std::size_t>(s)];
    const int b = m_.frames[static_cast<std::size_t>(f)].body;
    if (b == sensor.body) return true;
    for (int d : sensor.distal_bodies)
      if (b >= d && b < m_.subtree_end[static_cast<std::size_t>(d)]) return true;
    return false;
  }

  const model::Model& m_;
  model::Data d_;
  model::VectorX zero_;
  std::vector<estimation::SkinContactDetector> detectors_;
  std::vector<std::size_t> ntaxels_;
  std::vector<estimation::FtCompensator> comp_;
  std::vector<int> tare_, settle_, waited_;
  std::array<model::Vector6, 8> ext_{};
  std::array<model::Vector3, 8> ext_force_world_{};
  estimation::ContactList skin_;
  std::array<EstimatedContact, estimation::kMaxContacts> contacts_{};
  int count_ = 0;
  estimation::ContactWrenchEstimator est_;
  std::array<estimation::ContactPoint, estimation::ContactWrenchEstimator::kMaxContacts> points_{};
  std::array<estimation::ContactWrench, estimation::ContactWrenchEstimator::kMaxContacts> wrenches_{};
  std::array<int, estimation::ContactWrenchEstimator::kMaxContacts> which_{};
};

}  // namespace skinwbc::runtime

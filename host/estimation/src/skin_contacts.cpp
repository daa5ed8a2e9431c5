#include "skinwbc/estimation/skin_contacts.hpp"

#include <algorithm>

namespace skinwbc::estimation {

SkinContactDetector::SkinContactDetector(const SkinPatch& patch, int frame, std::vector<std::uint8_t> thresholds, double radius)
    : taxels_(patch.taxels), frame_(frame), threshold_(std::move(thresholds)) {
  if (threshold_.size() != taxels_.size()) throw EstimationError("one threshold per taxel expected");
  present_.resize(taxels_.size());
  for (std::size_t i = 0; i < taxels_.size(); ++i) present_[i] = taxels_[i].n.norm() > 0.5;  // iCub's all-zero slots: no taxel
  nbr_start_.push_back(0);
  for (std::size_t i = 0; i < taxels_.size(); ++i) {
    for (std::size_t j = 0; j < taxels_.size() && present_[i]; ++j)
      if (i != j && present_[j] && (taxels_[i].p - taxels_[j].p).norm() <= radius) nbr_.push_back(static_cast<int>(j));
    nbr_start_.push_back(static_cast<int>(nbr_.size()));
  }
  stack_.resize(taxels_.size());
  label_.resize(taxels_.size());
}

void SkinContactDetector::detect(std::span<const std::uint8_t> act, ContactList& out) {
  const int n = static_cast<int>(std::min(act.size(), taxels_.size()));
  std::fill(label_.begin(), label_.end(), 0);
  for (int seed = 0; seed < n; ++seed) {
    if (label_[static_cast<std::size_t>(seed)] || !present_[static_cast<std::size_t>(seed)] ||
        act[static_cast<std::size_t>(seed)] < threshold_[static_cast<std::size_t>(seed)])
      continue;
    // Flood the cluster from this taxel.
    SkinContact c;
    c.frame = frame_;
    Vector3 p = Vector3::Zero(), nn = Vector3::Zero();
    int top = 0;
    stack_[static_cast<std::size_t>(top++)] = seed;
    label_[static_cast<std::size_t>(seed)] = 1;
    while (top > 0) {
      const int i = stack_[static_cast<std::size_t>(--top)];
      const double a = act[static_cast<std::size_t>(i)];
      p += a * taxels_[static_cast<std::size_t>(i)].p;
      nn += a * taxels_[static_cast<std::size_t>(i)].n;
      c.activation += a;
      if (c.ntaxels < kMaxContactTaxels) c.taxels[static_cast<std::size_t>(c.ntaxels)] = static_cast<std::uint16_t>(i);
      ++c.ntaxels;
      for (int k = nbr_start_[static_cast<std::size_t>(i)]; k < nbr_start_[static_cast<std::size_t>(i) + 1]; ++k) {
        const int j = nbr_[static_cast<std::size_t>(k)];
        if (j < n && !label_[static_cast<std::size_t>(j)] && act[static_cast<std::size_t>(j)] >= threshold_[static_cast<std::size_t>(j)]) {
          label_[static_cast<std::size_t>(j)] = 1;
          stack_[static_cast<std::size_t>(top++)] = j;
        }
      }
    }
    c.cop = p / c.activation;
    c.normal = nn.norm() > 0 ? Vector3(nn.normalized()) : Vector3::UnitZ();
    c.pressure = c.activation / c.ntaxels;
    if (out.count < kMaxContacts) {
      out.items[static_cast<std::size_t>(out.count++)] = c;
    } else {  // full: keep the larger contacts
      auto smallest = std::min_element(out.items.begin(), out.items.end(),
                                       [](const SkinContact& a, const SkinContact& b) { return a.activation < b.activation; });
      if (smallest->activation < c.activation) *smallest = c;
    }
  }
}

}  // namespace skinwbc::estimation

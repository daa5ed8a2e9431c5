// Taxels -> contacts (the role of iCub's skinManager): a per-taxel threshold, clustering of the
// active taxels (neighbours within a radius, 12 mm on iCub), and per contact its centre of
// pressure, mean normal, pressure, taxel list and link. Real time: detect() allocates nothing.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "skinwbc/estimation/skin_geometry.hpp"
#include "skinwbc/proto/limits.hpp"

namespace skinwbc::estimation {

inline constexpr int kMaxContacts = proto::kSkinContacts;
inline constexpr int kMaxContactTaxels = 64;

struct SkinContact {
  int frame = -1;                     // model frame of the patch (its link)
  Vector3 cop = Vector3::Zero();      // centre of pressure: activation-weighted mean position
  Vector3 normal = Vector3::UnitZ();  // activation-weighted mean normal, unit, outward
  double pressure = 0;                // mean activation of its taxels (counts)
  double activation = 0;              // summed activation
  int ntaxels = 0;                    // all of them; the first kMaxContactTaxels are listed
  std::array<std::uint16_t, kMaxContactTaxels> taxels{};
};

struct ContactList {
  int count = 0;
  std::array<SkinContact, kMaxContacts> items;
  std::span<const SkinContact> view() const { return {items.data(), static_cast<std::size_t>(count)}; }
};

class SkinContactDetector {
 public:
  // threshold: per taxel (counts), or one value for all. Neighbour lists are built here.
  SkinContactDetector(const SkinPatch& patch, int frame, std::vector<std::uint8_t> thresholds, double radius = 0.012);
  SkinContactDetector(const SkinPatch& patch, int frame, std::uint8_t threshold = 10, double radius = 0.012)
      : SkinContactDetector(patch, frame, std::vector<std::uint8_t>(patch.taxels.size(), threshold), radius) {}

  // Appends this patch's contacts to `out` (up to kMaxContacts in all; when there are more, the
  // largest by summed activation are kept). `activations` has one compensated output per taxel
  // slot; a slot with no taxel (no normal: iCub's all-zero lines, its thermal pads) never is one.
  void detect(std::span<const std::uint8_t> activations, ContactList& out);

 private:
  std::vector<Taxel> taxels_;
  int frame_;
  std::vector<std::uint8_t> threshold_;
  std::vector<std::uint8_t> present_;  // per slot: a taxel is there
  std::vector<int> nbr_start_, nbr_;   // CSR neighbour lists
  std::vector<int> stack_, label_;
};

}  // namespace skinwbc::estimation

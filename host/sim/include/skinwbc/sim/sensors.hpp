// The physics the posix boards sample, from the plant's truth ([scenarios] §1):
//   SkinModel: raw capacitance counts per taxel = rest + per-taxel offset + slow drift + the
//     pressure of the contacts on the patch (a Gaussian kernel per contact) + noise;
//   FtModel:   raw strain-gauge counts = 32768 + C⁻¹ (w / full_scale · 32768) + offset + noise, w the
//     true wrench low-passed at 20 Hz (§4.3.1), C the board's calibration (Q15 as a real matrix);
//   SensorWriter: the shared-memory channel (common/.../sim/sensor_shm.hpp) the boards read.
#pragma once
#include <random>
#include <string>
#include <vector>

#include "skinwbc/estimation/skin_geometry.hpp"
#include "skinwbc/sim/mujoco_plant.hpp"
#include "skinwbc/sim/sensor_shm.hpp"

namespace skinwbc::sim {

struct SkinModelOptions {
  double rest = 20000;         // counts (the posix boards' resting value)
  double offset_spread = 200;  // counts: per-taxel offsets, uniform ±
  double drift_per_s = 2;      // counts/s, per taxel, up to ±
  double counts_per_N = 160;   // raw counts at a contact's centre per newton (4 raw counts = 1 output count)
  double sigma = 0.005;        // m: the pressure kernel
  double noise = 4;            // counts, uniform ±
  unsigned seed = 1;
};

class SkinModel {
 public:
  SkinModel(const estimation::SkinPatch& patch, SkinModelOptions o = {});
  // Contacts in the patch frame (position, normal force); t in s. Fills raw[i] for every taxel.
  void sample(const std::vector<std::pair<Vector3, double>>& contacts, double t, std::vector<std::uint16_t>& raw);
  std::size_t taxels() const { return patch_.taxels.size(); }

 private:
  estimation::SkinPatch patch_;
  SkinModelOptions o_;
  std::vector<double> offset_, drift_;
  std::mt19937 rng_;
};

struct FtModelOptions {
  Eigen::Matrix<double, 6, 6> calibration = Eigen::Matrix<double, 6, 6>::Identity() * (32767.0 / 32768.0);  // the board's Q15 matrix / 32768
  std::array<double, 6> full_scale = {100, 100, 100, 100, 100, 100};                                        // N, N m
  double offset_spread = 50, noise = 2;                                                                     // counts
  double torque_noise = -1;  // counts on the torque channels; < 0: `noise`
  unsigned seed = 2;
};

class FtModel {
 public:
  explicit FtModel(FtModelOptions o = {});
  std::array<std::uint16_t, 6> sample(const Vector6& wrench);
  const std::array<double, 6>& offsets() const { return offset_; }

 private:
  FtModelOptions o_;
  Eigen::Matrix<double, 6, 6> inverse_;
  std::array<double, 6> offset_{};
  std::mt19937 rng_;
};

// Creates (or reuses) the named shared-memory channel; removed again on destruction.
class SensorWriter {
 public:
  explicit SensorWriter(const std::string& name = simshm::kDefaultName);
  ~SensorWriter();
  SensorWriter(const SensorWriter&) = delete;
  SensorWriter& operator=(const SensorWriter&) = delete;
  void write(int address, const simshm::Reading& r);
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  simshm::Layout* map_ = nullptr;
};

}  // namespace skinwbc::sim

#include "skinwbc/sim/sensors.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <Eigen/LU>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <new>
#include <stdexcept>

namespace skinwbc::sim {

namespace {
std::uint16_t clamp16(double x) { return static_cast<std::uint16_t>(std::clamp(std::lround(x), 0L, 65535L)); }
}  // namespace

SkinModel::SkinModel(const estimation::SkinPatch& patch, SkinModelOptions o) : patch_(patch), o_(o), rng_(o.seed) {
  std::uniform_real_distribution<double> U(-1, 1);
  for (std::size_t i = 0; i < patch_.taxels.size(); ++i) offset_.push_back(o_.offset_spread * U(rng_)), drift_.push_back(o_.drift_per_s * U(rng_));
}

void SkinModel::sample(const std::vector<std::pair<Vector3, double>>& contacts, double t, std::vector<std::uint16_t>& raw) {
  std::uniform_real_distribution<double> U(-1, 1);
  raw.resize(patch_.taxels.size());
  const double k = 1 / (2 * o_.sigma * o_.sigma);
  for (std::size_t i = 0; i < patch_.taxels.size(); ++i) {
    double x = o_.rest + offset_[i] + drift_[i] * t + o_.noise * U(rng_);
    for (const auto& [p, fn] : contacts) x += o_.counts_per_N * fn * std::exp(-k * (patch_.taxels[i].p - p).squaredNorm());
    raw[i] = clamp16(x);
  }
}

FtModel::FtModel(FtModelOptions o) : o_(o), rng_(o.seed) {
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(o_.calibration);
  if (!lu.isInvertible()) throw std::invalid_argument("FtModel: the calibration matrix is singular");
  inverse_ = lu.inverse();
  std::uniform_real_distribution<double> U(-1, 1);
  for (auto& off : offset_) off = o_.offset_spread * U(rng_);
}

std::array<std::uint16_t, 6> FtModel::sample(const Vector6& w) {
  Vector6 y;
  for (int k = 0; k < 6; ++k) y[k] = w[k] / o_.full_scale[static_cast<std::size_t>(k)] * 32768.0;
  const Vector6 x = inverse_ * y;  // the strains the board's calibration maps to y
  std::uniform_real_distribution<double> U(-1, 1);
  std::array<std::uint16_t, 6> raw{};
  for (int k = 0; k < 6; ++k) {
    const double n = k >= 3 && o_.torque_noise >= 0 ? o_.torque_noise : o_.noise;
    raw[static_cast<std::size_t>(k)] = clamp16(32768 + x[k] + offset_[static_cast<std::size_t>(k)] + n * U(rng_));
  }
  return raw;
}

SensorWriter::SensorWriter(const std::string& name) : name_(name) {
  const int fd = shm_open(name.c_str(), O_CREAT | O_RDWR, 0644);
  if (fd < 0) throw std::runtime_error("sensor channel " + name + ": " + std::strerror(errno));
  if (ftruncate(fd, sizeof(simshm::Layout)) != 0) {
    close(fd);
    throw std::runtime_error("sensor channel " + name + ": ftruncate: " + std::strerror(errno));
  }
  void* p = mmap(nullptr, sizeof(simshm::Layout), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (p == MAP_FAILED) throw std::runtime_error("sensor channel " + name + ": mmap: " + std::strerror(errno));
  map_ = new (p) simshm::Layout();  // fresh: every slot unwritten
}

SensorWriter::~SensorWriter() {
  if (map_) munmap(map_, sizeof(simshm::Layout));
  shm_unlink(name_.c_str());
}

void SensorWriter::write(int address, const simshm::Reading& r) {
  if (address < 0 || address >= simshm::kSlots) throw std::invalid_argument("SensorWriter: address out of range");
  simshm::write(map_->slot[static_cast<std::size_t>(address)][r.cycle & 1u], r);
}

}  // namespace skinwbc::sim

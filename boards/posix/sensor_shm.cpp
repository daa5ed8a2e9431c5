#include "sensor_shm.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace skinwbc::posix {

namespace {
// One attempt: the mapping, or nullptr with the reason.
const simshm::Layout* try_map(const std::string& name, std::string& why, bool& retry) {
  retry = false;
  const int fd = shm_open(name.c_str(), O_RDONLY, 0);
  if (fd < 0) {
    retry = errno == ENOENT;
    why = std::string(std::strerror(errno)) + " (is the simulator running?)";
    return nullptr;
  }
  struct stat st {};
  if (fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(sizeof(simshm::Layout))) {
    close(fd);
    retry = true;  // being created
    why = "too small to be one";
    return nullptr;
  }
  void* p = mmap(nullptr, sizeof(simshm::Layout), PROT_READ, MAP_SHARED, fd, 0);
  close(fd);
  if (p == MAP_FAILED) {
    why = std::string("mmap: ") + std::strerror(errno);
    return nullptr;
  }
  const auto* map = static_cast<const simshm::Layout*>(p);
  if (map->magic != simshm::kMagic || map->version != simshm::kVersion || map->size != sizeof(simshm::Layout)) {
    retry = map->magic == 0;  // not initialised yet (read before the unmapping)
    munmap(p, sizeof(simshm::Layout));
    why = "not a skinwbc sensor channel of version " + std::to_string(simshm::kVersion);
    return nullptr;
  }
  return map;
}
}  // namespace

ShmSensors::ShmSensors(const std::string& name, double wait_s) {
  std::string why;
  bool retry = false;
  map_ = try_map(name, why, retry);
  for (int k = 0; !map_ && retry && k < static_cast<int>(wait_s * 10); ++k) {  // the simulator may still be starting
    if (k == 0) std::fprintf(stderr, "waiting for the sensor channel %s ...\n", name.c_str());
    usleep(100000);
    map_ = try_map(name, why, retry);
  }
  if (!map_) throw std::runtime_error("sensor channel " + name + ": " + why);
}

ShmSensors::~ShmSensors() {
  if (map_) munmap(const_cast<simshm::Layout*>(map_), sizeof(simshm::Layout));
}

bool ShmSensors::read(int address, simshm::Reading& out) const {
  if (address < 0 || address >= simshm::kSlots) return false;
  return simshm::read_latest(map_->slot[static_cast<std::size_t>(address)], out);
}

void ShmSensors::wait_for_reading(int address, double wait_s) const {
  simshm::Reading r;
  for (int k = 0; !read(address, r); ++k) {  // the channel exists before the simulator's first write
    if (k >= static_cast<int>(wait_s * 100))
      throw std::runtime_error("sensor channel: no reading for address " + std::to_string(address) + " after " + std::to_string(wait_s) +
                               " s (does the simulator write this board's physics?)");
    if (k == 0) std::fprintf(stderr, "waiting for the simulator's first reading for address %d ...\n", address);
    usleep(10000);
  }
}

bool ShmSensors::read_for_sync(int address, std::uint32_t sync_cycle, simshm::Reading& out) const {
  if (address < 0 || address >= simshm::kSlots) return false;
  return simshm::read_cycle(map_->slot[static_cast<std::size_t>(address)], sync_cycle - 1u, out) || read(address, out);
}

}  // namespace skinwbc::posix

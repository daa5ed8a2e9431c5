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

ShmSensors::ShmSensors(const std::string& name, double wait_s) {
  int fd = shm_open(name.c_str(), O_RDONLY, 0);
  for (int k = 0; fd < 0 && errno == ENOENT && k < static_cast<int>(wait_s * 10); ++k) {  // the simulator may still be starting
    if (k == 0) std::fprintf(stderr, "waiting for the sensor channel %s ...\n", name.c_str());
    usleep(100000);
    fd = shm_open(name.c_str(), O_RDONLY, 0);
  }
  if (fd < 0) throw std::runtime_error("sensor channel " + name + ": " + std::strerror(errno) + " (is the simulator running?)");
  struct stat st {};
  if (fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(sizeof(simshm::Layout))) {
    close(fd);
    throw std::runtime_error("sensor channel " + name + ": too small to be one");
  }
  void* p = mmap(nullptr, sizeof(simshm::Layout), PROT_READ, MAP_SHARED, fd, 0);
  close(fd);
  if (p == MAP_FAILED) throw std::runtime_error("sensor channel " + name + ": mmap: " + std::strerror(errno));
  map_ = static_cast<const simshm::Layout*>(p);
  if (map_->magic != simshm::kMagic || map_->version != simshm::kVersion || map_->size != sizeof(simshm::Layout)) {
    munmap(const_cast<simshm::Layout*>(map_), sizeof(simshm::Layout));
    throw std::runtime_error("sensor channel " + name + ": not a skinwbc sensor channel of version " + std::to_string(simshm::kVersion));
  }
}

ShmSensors::~ShmSensors() {
  if (map_) munmap(const_cast<simshm::Layout*>(map_), sizeof(simshm::Layout));
}

bool ShmSensors::read(int address, simshm::Reading& out) const {
  if (address < 0 || address >= simshm::kSlots) return false;
  return simshm::read(map_->slot[static_cast<std::size_t>(address)], out);
}

}  // namespace skinwbc::posix

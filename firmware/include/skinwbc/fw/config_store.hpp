// A config struct in NV storage: [magic | version | size | payload | CRC-32]. A block that fails
// any check is ignored and the defaults are used.
#pragma once
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "skinwbc/common/crc32.hpp"

namespace skinwbc::fw {

inline constexpr std::uint32_t kConfigMagic = 0x534B4346u;  // "SKCF"

template <class Config>
struct ConfigBlock {
  static_assert(std::is_trivially_copyable_v<Config>);
  std::uint32_t magic = kConfigMagic;
  std::uint16_t version = Config::kVersion;
  std::uint16_t size = sizeof(Config);
  Config payload{};
  std::uint32_t crc = 0;

  std::uint32_t compute_crc() const { return crc32(reinterpret_cast<const std::uint8_t*>(this), offsetof(ConfigBlock, crc)); }
};

template <class Config, class Nv>
bool load_config(Nv& nv, Config& out) {
  ConfigBlock<Config> b;
  if (nv.capacity() < sizeof b || !nv.read(reinterpret_cast<std::uint8_t*>(&b), sizeof b)) return false;
  if (b.magic != kConfigMagic || b.version != Config::kVersion || b.size != sizeof(Config) || b.crc != b.compute_crc()) return false;
  if (!b.payload.valid()) return false;
  out = b.payload;
  return true;
}

template <class Config, class Nv>
bool save_config(Nv& nv, const Config& c) {
  ConfigBlock<Config> b;
  std::memset(static_cast<void*>(&b), 0, sizeof b);  // padding too: the CRC covers every byte
  b.magic = kConfigMagic;
  b.version = Config::kVersion;
  b.size = sizeof(Config);
  b.payload = c;
  b.crc = b.compute_crc();
  return nv.capacity() >= sizeof b && nv.write(reinterpret_cast<const std::uint8_t*>(&b), sizeof b);
}

}  // namespace skinwbc::fw

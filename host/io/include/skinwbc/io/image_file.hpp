// Reading firmware images for flashing: .bin (a skinwbc image), .hex (Intel HEX of one), or any
// other file (an ELF, say) wrapped into an image with the given header fields.
#pragma once
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "skinwbc/proto/image.hpp"

namespace skinwbc::io {

inline std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  return {std::istreambuf_iterator<char>(f), {}};
}

// Intel HEX (record types 00, 01, 04) into bytes from the lowest address.
inline std::vector<std::uint8_t> parse_intel_hex(const std::string& text, const std::string& origin) {
  std::vector<std::uint8_t> out;
  std::uint32_t base = 0, lowest = UINT32_MAX;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  struct Rec { std::uint32_t addr; std::vector<std::uint8_t> data; };
  std::vector<Rec> recs;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto bad = [&](const char* why) { return std::runtime_error(origin + ":" + std::to_string(n) + ": " + why); };
    if (line[0] != ':' || line.size() < 11 || (line.size() - 1) % 2) throw bad("not an Intel HEX record");
    std::vector<std::uint8_t> b;
    for (std::size_t i = 1; i < line.size(); i += 2) {
      const std::string h = line.substr(i, 2);
      if (h.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) throw bad("bad hex digit");
      b.push_back(static_cast<std::uint8_t>(std::stoul(h, nullptr, 16)));
    }
    std::uint8_t sum = 0;
    for (auto v : b) sum = static_cast<std::uint8_t>(sum + v);
    if (sum != 0) throw bad("checksum");
    const std::size_t len = b[0];
    if (b.size() != len + 5) throw bad("length");
    const std::uint32_t addr = static_cast<std::uint32_t>(b[1] << 8 | b[2]);
    const std::uint8_t type = b[3];
    if (type == 0) {
      recs.push_back({base + addr, std::vector<std::uint8_t>(b.begin() + 4, b.begin() + 4 + static_cast<long>(len))});
      lowest = std::min(lowest, base + addr);
    } else if (type == 1) {
      break;
    } else if (type == 4) {
      if (len != 2) throw bad("bad type 04 record");
      base = static_cast<std::uint32_t>(b[4] << 8 | b[5]) << 16;
    } else if (type != 5 && type != 3) {
      throw bad("unsupported record type");
    }
  }
  if (recs.empty()) throw std::runtime_error(origin + ": no data records");
  for (const auto& r : recs) {
    const std::size_t at = r.addr - lowest;
    if (out.size() < at + r.data.size()) out.resize(at + r.data.size(), 0xFF);
    std::memcpy(out.data() + at, r.data.data(), r.data.size());
  }
  return out;
}

inline std::vector<std::uint8_t> wrap_image(const std::vector<std::uint8_t>& payload, proto::BoardType type, std::uint8_t major,
                                            std::uint8_t minor, std::uint8_t patch, std::uint8_t hw_compat, std::uint8_t flags,
                                            const std::string& build_id) {
  proto::ImageHeader h;
  h.board_type = static_cast<std::uint8_t>(type);
  h.hw_compat = hw_compat;
  h.major = major, h.minor = minor, h.patch = patch, h.flags = flags;
  h.payload_size = static_cast<std::uint32_t>(payload.size());
  h.payload_crc = crc32(payload.data(), payload.size());
  std::memcpy(h.build_id, build_id.data(), std::min<std::size_t>(build_id.size(), sizeof h.build_id));
  h.header_crc = h.compute_crc();
  std::vector<std::uint8_t> img(sizeof h + payload.size());
  std::memcpy(img.data(), &h, sizeof h);
  if (!payload.empty()) std::memcpy(img.data() + sizeof h, payload.data(), payload.size());
  return img;
}

// Checks an image: returns "" when valid, else why not.
inline std::string check_image(const std::vector<std::uint8_t>& img, proto::ImageHeader* out = nullptr) {
  if (img.size() < sizeof(proto::ImageHeader)) return "shorter than an image header";
  proto::ImageHeader h;
  std::memcpy(&h, img.data(), sizeof h);
  if (h.magic != proto::kImageMagic) return "no skinwbc image header (wrap it with skinwbc-image)";
  if (!h.self_consistent()) return "image header CRC mismatch";
  if (h.payload_size + sizeof h != img.size()) return "truncated: header says " + std::to_string(h.payload_size) + " payload bytes";
  if (crc32(img.data() + sizeof h, h.payload_size) != h.payload_crc) return "payload CRC mismatch";
  if (out) *out = h;
  return "";
}

}  // namespace skinwbc::io

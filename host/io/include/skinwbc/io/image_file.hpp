// Reading firmware images for flashing: .bin (a skinwbc image), .hex (Intel HEX of one), or any
// other file (an ELF, say) wrapped into an image with the given header fields.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <type_traits>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "skinwbc/proto/image.hpp"

namespace skinwbc::io {

// A whole file, at most max_bytes (an image, or the HEX text of one, is far smaller).
inline std::vector<std::uint8_t> read_file(const std::string& path, std::size_t max_bytes = 64u << 20) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw std::runtime_error(path + ": cannot open");
  const auto size = f.tellg();
  if (size < 0) throw std::runtime_error(path + ": cannot tell its size");
  if (static_cast<std::uint64_t>(size) > max_bytes)
    throw std::runtime_error(path + ": " + std::to_string(static_cast<std::uint64_t>(size)) + " bytes, more than any image (" +
                             std::to_string(max_bytes) + ")");
  f.seekg(0);
  return {std::istreambuf_iterator<char>(f), {}};
}

// The largest image a HEX file may describe: above any board's slot, far below a harmful allocation.
inline constexpr std::size_t kMaxHexImageBytes = 16u << 20;

// Intel HEX (record types 00, 01, 04; 03 and 05 ignored) into bytes from the lowest address.
// Throws naming the file and line: a bad record, records that overlap or span more than
// kMaxHexImageBytes (checked before anything is allocated), no end-of-file record, data after it.
inline std::vector<std::uint8_t> parse_intel_hex(const std::string& text, const std::string& origin) {
  std::vector<std::uint8_t> out;
  std::uint32_t base = 0, lowest = UINT32_MAX;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  struct Rec {
    std::uint32_t addr;
    std::vector<std::uint8_t> data;
  };
  std::vector<Rec> recs;
  bool ended = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto bad = [&](const std::string& why) { return std::runtime_error(origin + ":" + std::to_string(n) + ": " + why); };
    if (ended) throw bad("a record after the end-of-file record");
    if (line[0] != ':' || line.size() < 11 || (line.size() - 1) % 2) throw bad("not an Intel HEX record");
    std::vector<std::uint8_t> b;
    for (std::size_t i = 1; i < line.size(); i += 2) {
      const std::string h = line.substr(i, 2);
      if (h.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) throw bad("bad hex digit");
      b.push_back(static_cast<std::uint8_t>(std::stoul(h, nullptr, 16)));
    }
    std::uint8_t sum = 0;
    for (auto v : b) sum = static_cast<std::uint8_t>(sum + v);
    if (sum != 0) throw bad("checksum mismatch");
    const std::size_t len = b[0];
    if (b.size() != len + 5)
      throw bad("the record's length byte says " + std::to_string(len) + " data bytes, it has " + std::to_string(b.size() - 5));
    const std::uint32_t addr = static_cast<std::uint32_t>(b[1] << 8 | b[2]);
    const std::uint8_t type = b[3];
    if (type == 0) {
      recs.push_back({base + addr, std::vector<std::uint8_t>(b.begin() + 4, b.begin() + 4 + static_cast<long>(len))});
      lowest = std::min(lowest, base + addr);
    } else if (type == 1) {
      ended = true;
    } else if (type == 4) {
      if (len != 2) throw bad("bad type 04 record");
      base = static_cast<std::uint32_t>(b[4] << 8 | b[5]) << 16;
    } else if (type != 5 && type != 3) {
      throw bad("unsupported record type");
    }
  }
  if (recs.empty()) throw std::runtime_error(origin + ": no data records");
  if (!ended) throw std::runtime_error(origin + ": no end-of-file record: truncated?");
  std::uint64_t highest = 0;
  for (const auto& r : recs) highest = std::max<std::uint64_t>(highest, std::uint64_t{r.addr} + r.data.size());
  if (highest - lowest > kMaxHexImageBytes)
    throw std::runtime_error(origin + ": records span " + std::to_string(highest - lowest) + " bytes (more than " +
                             std::to_string(kMaxHexImageBytes) + "): not one board image");
  std::sort(recs.begin(), recs.end(), [](const Rec& a, const Rec& b) { return a.addr < b.addr; });
  for (std::size_t i = 1; i < recs.size(); ++i)
    if (std::uint64_t{recs[i - 1].addr} + recs[i - 1].data.size() > recs[i].addr)
      throw std::runtime_error(origin + ": records overlap at address 0x" + [](std::uint32_t a) {
        char b[16];
        std::snprintf(b, sizeof b, "%08X", a);
        return std::string(b);
      }(recs[i].addr));
  for (const auto& r : recs) {
    const std::size_t at = r.addr - lowest;
    if (out.size() < at + r.data.size()) out.resize(at + r.data.size(), 0xFF);
    std::memcpy(out.data() + at, r.data.data(), r.data.size());
  }
  return out;
}

inline std::vector<std::uint8_t> wrap_image(const std::vector<std::uint8_t>& payload, proto::BoardType type, std::uint8_t major, std::uint8_t minor,
                                            std::uint8_t patch, std::uint8_t hw_compat, std::uint8_t flags, const std::string& build_id,
                                            const std::string& origin = "the payload") {
  if (payload.size() >= sizeof(proto::kImageMagic)) {
    std::remove_const_t<decltype(proto::kImageMagic)> inner;
    std::memcpy(&inner, payload.data(), sizeof inner);
    if (inner == proto::kImageMagic) throw std::runtime_error(origin + ": already a skinwbc image: flash it as it is, not wrapped again");
  }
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
  if (h.header_version != 1) return "image header version " + std::to_string(h.header_version) + " (this tool reads version 1)";
  if (!h.self_consistent()) return "image header CRC mismatch";
  if (h.payload_size + sizeof h > img.size())
    return "truncated: the header says " + std::to_string(h.payload_size) + " payload bytes, the file has " + std::to_string(img.size() - sizeof h);
  if (h.payload_size + sizeof h < img.size())
    return std::to_string(img.size() - sizeof h - h.payload_size) + " bytes after the image's end (the header says " +
           std::to_string(h.payload_size) + " payload bytes)";
  if (crc32(img.data() + sizeof h, h.payload_size) != h.payload_crc) return "payload CRC mismatch";
  if (h.payload_size >= sizeof(proto::kImageMagic)) {
    std::remove_const_t<decltype(proto::kImageMagic)> inner;
    std::memcpy(&inner, img.data() + sizeof h, sizeof inner);
    if (inner == proto::kImageMagic) return "an image wrapped in an image (its payload starts with an image header)";
  }
  if (out) *out = h;
  return "";
}

}  // namespace skinwbc::io

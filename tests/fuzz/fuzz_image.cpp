// libFuzzer: firmware images and their Intel HEX (skinwbc-flash, skinwbc-image): the first byte
// picks HEX text or an image's bytes. Any input must end in a checked image or an error naming why;
// never a crash, a hang, another exception or a huge allocation.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "skinwbc/io/image_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 1 << 16) return 0;
  std::vector<std::uint8_t> bytes(data + 1, data + size);
  try {
    if (data[0] & 1) {
      bytes = skinwbc::io::parse_intel_hex(std::string(bytes.begin(), bytes.end()), "fuzz.hex");
      if (bytes.size() > skinwbc::io::kMaxHexImageBytes) std::abort();
    }
    skinwbc::proto::ImageHeader h;
    if (skinwbc::io::check_image(bytes, &h).empty() && h.payload_size + sizeof h != bytes.size()) std::abort();
  } catch (const std::runtime_error&) {}
  return 0;
}

// skinwbc-image: wraps a firmware payload (an MCU .bin, or a posix board executable) into a skinwbc
// image with a header, or prints the header of an image.
#include "skinwbc/cli.hpp"

#include <cstdio>
#include <fstream>

#include "skinwbc/io/image_file.hpp"

using namespace skinwbc;

int main(int argc, char** argv) {
  CLI::App app{"Wraps a firmware payload into a skinwbc image (header: board type, hardware, version, CRCs), or shows one."};
  std::string in, out, type = "skin", version = "1.0.0", build_id;
  int hw = 0xFF;
  bool posix = false, info = false;
  app.add_option("input", in, "payload (or image with --info: a .bin, or a .hex of one)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", out, "image to write");
  app.add_option("--type", type, "skin or ft")->check(CLI::IsMember({"skin", "ft"}));
  app.add_option("--version", version, "MAJOR.MINOR.PATCH")->capture_default_str();
  app.add_option("--hw-compat", hw, "bit mask of hardware revisions (255: any)")->check(CLI::Range(1, 255));
  app.add_option("--build-id", build_id, "up to 16 characters (e.g. a git hash)");
  app.add_flag("--posix", posix, "the payload is a posix board executable");
  app.add_flag("--info", info, "print the header of an image and check it");
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  try {
    if (info) {
      auto img = io::read_file(in);
      if (in.size() > 4 && in.substr(in.size() - 4) == ".hex") img = io::parse_intel_hex(std::string(img.begin(), img.end()), in);
      proto::ImageHeader h;
      const std::string why = io::check_image(img, &h);
      if (!why.empty()) {
        std::fprintf(stderr, "skinwbc-image: %s: %s\n", in.c_str(), why.c_str());
        return 1;
      }
      std::printf("%s: %s board image, version %d.%d.%d, %u payload bytes, payload CRC %08X, hw mask 0x%02X%s\n", in.c_str(),
                  h.board_type == 1   ? "skin"
                  : h.board_type == 2 ? "ft"
                                      : "unknown",
                  h.major, h.minor, h.patch, h.payload_size, h.payload_crc, h.hw_compat, (h.flags & proto::kImageFlagPosix) ? ", posix" : "");
      return 0;
    }
    if (out.empty()) throw std::runtime_error("give -o OUTPUT (or --info)");
    unsigned ma = 0, mi = 0, pa = 0;
    if (std::sscanf(version.c_str(), "%u.%u.%u", &ma, &mi, &pa) != 3 || ma > 255 || mi > 255 || pa > 255)
      throw std::runtime_error("--version must be MAJOR.MINOR.PATCH, each 0-255");
    const auto img = io::wrap_image(io::read_file(in), type == "ft" ? proto::BoardType::ft : proto::BoardType::skin, static_cast<std::uint8_t>(ma),
                                    static_cast<std::uint8_t>(mi), static_cast<std::uint8_t>(pa), static_cast<std::uint8_t>(hw),
                                    posix ? proto::kImageFlagPosix : 0, build_id, in);
    std::ofstream f(out, std::ios::binary);
    f.write(reinterpret_cast<const char*>(img.data()), static_cast<std::streamsize>(img.size()));
    if (!f) throw std::runtime_error(out + ": cannot write");
    std::printf("%s: %s %s, %zu bytes\n", out.c_str(), type.c_str(), version.c_str(), img.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-image: %s\n", e.what());
    return 1;
  }
}

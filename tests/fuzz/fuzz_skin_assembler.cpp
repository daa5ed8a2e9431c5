// A stream of frames into the skin assembler: completed triangles must equal their two halves.
#include <cstdlib>

#include "frame_from_bytes.hpp"
#include "skinwbc/proto/assemble.hpp"

using namespace skinwbc::proto;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  SkinAssembler a;
  SkinTaxelsLo last_lo[16]{};
  for (std::size_t off = 0; off + 11 <= size; off += 11) {
    CanFrame f;
    frame_from_bytes(data + off, 11, f);
    SkinTriangleSample out;
    dispatch(f, [&](const auto& d) {
      using M = decltype(std::remove_cvref_t<decltype(d)>::msg);
      if constexpr (std::is_same_v<M, SkinTaxelsLo>) {
        last_lo[d.msg.triangle] = d.msg;
        if (a.push(d.msg, out) && out.taxel[0] != d.msg.taxel[0]) std::abort();
      } else if constexpr (std::is_same_v<M, SkinTaxelsHi>) {
        if (a.push(d.msg, out) && (out.taxel[7] != d.msg.taxel[0] || out.seq != d.msg.seq || out.taxel[0] != last_lo[d.msg.triangle].taxel[0]))
          std::abort();
      }
    });
  }
  return 0;
}

// A stream of frames into the F/T assembler: pairs share seq, loss counting never goes backwards.
#include <cstdlib>

#include "frame_from_bytes.hpp"
#include "skinwbc/proto/assemble.hpp"

using namespace skinwbc::proto;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FtAssembler a;
  std::uint32_t lost = 0;
  for (std::size_t off = 0; off + 11 <= size; off += 11) {
    CanFrame f;
    frame_from_bytes(data + off, 11, f);
    FtSample out;
    dispatch(f, [&](const auto& d) {
      using M = decltype(std::remove_cvref_t<decltype(d)>::msg);
      if constexpr (std::is_same_v<M, FtForce> || std::is_same_v<M, FtTorque>) {
        if (a.push(d.msg, out) && out.seq != d.msg.seq) std::abort();
      }
    });
    if (a.lost() < lost) std::abort();
    lost = a.lost();
  }
  return 0;
}

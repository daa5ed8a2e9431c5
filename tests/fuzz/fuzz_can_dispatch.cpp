// Every decoder, through the dispatcher: no UB, and an accepted frame re-encodes to itself.
#include <cstdlib>

#include "frame_from_bytes.hpp"
#include "skinwbc/proto/codec.hpp"

using namespace skinwbc::proto;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CanFrame f;
  if (!frame_from_bytes(data, size, f)) return 0;
  dispatch(f, [&](const auto& d) {
    using M = decltype(std::remove_cvref_t<decltype(d)>::msg);
    const auto g = encode<M>(d.msg, d.src, d.dst);
    if (!g || g->id != f.id || g->len != f.len) std::abort();
    for (std::size_t i = 0; i < f.len; ++i)
      if (g->data[i] != f.data[i]) std::abort();
  });
  (void)identify(f);
  return 0;
}

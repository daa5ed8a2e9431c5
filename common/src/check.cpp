// Instantiates the codec for every message so that all of common/ compiles (freestanding, strict
// warnings) for the target of this build.
#include "skinwbc/proto/assemble.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/proto/topics.hpp"

namespace {
template <class... Ts>
int roundtrip_all(skinwbc::proto::TypeList<Ts...>) {
  using namespace skinwbc::proto;
  int ok = 0;
  ((ok +=
    [] {
      const Ts m{};
      const auto f = encode(m, Ts::info.dir == Direction::to_board ? kHostAddress : std::uint8_t{1},
                            Ts::info.dir == Direction::to_board ? kBroadcastAddress : kHostAddress);
      return f ? static_cast<int>(decode<Ts>(*f).has_value()) : 0;
    }()),
   ...);
  return ok;
}
}  // namespace

int skinwbc_common_check();
int skinwbc_common_check() { return roundtrip_all(skinwbc::proto::AllMessages{}); }

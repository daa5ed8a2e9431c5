// libFuzzer: the skin's text formats, by the first byte: a poke dataset, a taxel file (ours or
// iCub's) or a mesh. Any input must end in a result or an EstimationError; never a crash, a hang,
// another exception, or a result that breaks the format's promises.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "skinwbc/estimation/poke_dataset.hpp"

using namespace skinwbc::estimation;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 1 << 16) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    switch (data[0] % 3) {
      case 0: {
        const PokeDataset d = read_dataset(in, "fuzz");
        if (d.ntaxels < 1 || d.ntaxels > kMaxTaxels) std::abort();
        int last = -1;
        for (const auto& e : d.events) {
          if (e.dataset < 0 || e.dataset > last + 1 || e.q.size() != d.joints.size() || !e.wrench.allFinite()) std::abort();
          last = std::max(last, e.dataset);
          for (const auto& [id, v] : e.taxels)
            if (id >= d.ntaxels) std::abort();
        }
        break;
      }
      case 1: {
        for (const Taxel& t : parse_taxels(in, "fuzz"))
          if (!t.p.allFinite() || !(t.n.isZero(0) || std::abs(t.n.norm() - 1) < 1e-9)) std::abort();
        break;
      }
      default:
        for (const MeshTriangle& t : parse_mesh(in, "fuzz"))
          if (!((t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]).norm() > 0)) std::abort();
    }
  } catch (const EstimationError&) {}
  return 0;
}

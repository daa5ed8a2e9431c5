// libFuzzer: URDF text through our loader (urdfdom, then our checks). Any input must end in a
// model whose every body is physical, or a ModelError; never a crash, a hang or another exception.
#include <Eigen/Eigenvalues>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::model;

// Bookworm's urdfdom (3.0) leaks a few hundred bytes inside urdf::parseURDF on some inputs it
// refuses; our tools parse a URDF once a process. Leak detection would report urdfdom, not us.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  try {
    const Model m = model_from_urdf_string(std::string(reinterpret_cast<const char*>(data), size));
    for (int b = 1; b <= m.nbodies(); ++b) {
      const auto& in = m.inertias[static_cast<std::size_t>(b)];
      if (!(in.mass > 0) || Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(in.I).eigenvalues().minCoeff() < -1e-9 * (1 + in.I.norm())) std::abort();
    }
  } catch (const ModelError&) {}
  return 0;
}

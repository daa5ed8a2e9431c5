#include "stimulus.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace skinwbc::posix {

Stimulus Stimulus::from_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open stimulus file");
  std::stringstream s;
  s << f.rdbuf();
  return from_string(s.str(), path);
}

Stimulus Stimulus::from_string(const std::string& text, const std::string& origin) {
  Stimulus st;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    std::istringstream ls(line);
    std::string kind;
    if (!(ls >> kind)) continue;
    auto bad = [&](const std::string& why) { return std::runtime_error(origin + ":" + std::to_string(n) + ": " + why); };
    if (kind == "skin") {
      Press p{};
      std::string taxel;
      if (!(ls >> p.t0 >> p.t1 >> p.triangle >> taxel >> p.delta)) throw bad("expected: skin T0 T1 TRIANGLE TAXEL|all DELTA");
      if (p.t1 <= p.t0) throw bad("T1 must be after T0");
      if (p.triangle < 0 || p.triangle > 15) throw bad("triangle must be 0..15");
      if (taxel == "all") p.taxel = -1;
      else {
        try {
          p.taxel = std::stoi(taxel);
        } catch (...) {
          throw bad("taxel must be 0..11 or 'all'");
        }
        if (p.taxel < 0 || p.taxel > 11) throw bad("taxel must be 0..11 or 'all'");
      }
      if (p.delta < -20000 || p.delta > 45000) throw bad("delta out of the CDC range");
      st.presses_.push_back(p);
    } else if (kind == "ft") {
      Ramp r{};
      if (!(ls >> r.t0 >> r.t1)) throw bad("expected: ft T0 T1 D0 .. D5");
      for (auto& d : r.d)
        if (!(ls >> d)) throw bad("expected six strain offsets");
      if (r.t1 <= r.t0) throw bad("T1 must be after T0");
      for (auto d : r.d)
        if (d < -32768 || d > 32767) throw bad("strain offset out of range");
      st.ramps_.push_back(r);
    } else {
      throw bad("unknown event '" + kind + "' (skin or ft)");
    }
    std::string extra;
    if (ls >> extra) throw bad("trailing '" + extra + "'");
  }
  return st;
}

std::uint16_t Stimulus::skin_raw(std::uint32_t t_ms, int triangle, int taxel) const {
  int v = kSkinRest + triangle * 37 + taxel * 11;  // resting values differ per taxel, as on a real patch
  for (const auto& p : presses_)
    if (t_ms >= p.t0 && t_ms < p.t1 && p.triangle == triangle && (p.taxel < 0 || p.taxel == taxel)) v += p.delta;
  return static_cast<std::uint16_t>(v < 0 ? 0 : v > 65535 ? 65535 : v);
}

std::array<std::uint16_t, 6> Stimulus::strain_raw(std::uint32_t t_ms) const {
  std::array<std::uint16_t, 6> out{};
  for (int j = 0; j < 6; ++j) {
    double v = kStrainRest;
    for (const auto& r : ramps_) {
      if (t_ms < r.t0) continue;
      const double a = t_ms >= r.t1 ? 1.0 : double(t_ms - r.t0) / double(r.t1 - r.t0);
      v += a * r.d[static_cast<std::size_t>(j)];
    }
    out[static_cast<std::size_t>(j)] = static_cast<std::uint16_t>(v < 0 ? 0 : v > 65535 ? 65535 : v + 0.5);
  }
  return out;
}

}  // namespace skinwbc::posix

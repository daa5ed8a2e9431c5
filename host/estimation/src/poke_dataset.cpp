#include "skinwbc/estimation/poke_dataset.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <set>
#include <sstream>

#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::estimation {

int PokeDataset::datasets() const {
  int n = 0;
  for (const auto& e : events) n = std::max(n, e.dataset + 1);
  return n;
}

const std::vector<ArmPose> kTable21Poses = {
    {{-10, 20, 20, 94, 0}, 13}, {{-30, 30, 0, 15, -90}, 5}, {{-30, 30, 0, 35, -40}, 4},  {{-10, 20, 20, 94, 0}, 7},
    {{-30, 30, 0, 94, 0}, 7},   {{-10, 20, 20, 45, 0}, 7},  {{-10, 20, 20, 94, -90}, 7},
};

void write_dataset(std::ostream& out, const PokeDataset& d) {
  if (d.robot.empty() || d.sensor_frame.empty() || d.skin_frame.empty()) throw EstimationError("a dataset needs its robot, sensor and skin names");
  out << "skinwbc-pokes 1\nrobot " << d.robot << "\nsensor " << d.sensor_frame << "\nskin " << d.skin_frame << "\ntaxels " << d.ntaxels << "\njoints "
      << d.joints.size();
  for (const auto& j : d.joints) out << ' ' << j;
  out << '\n' << std::setprecision(9);
  for (const auto& e : d.events) {
    out << "e " << e.dataset;
    for (double q : e.q) out << ' ' << q;
    for (int i = 0; i < 6; ++i) out << ' ' << e.wrench[i];
    out << ' ' << e.taxels.size();
    for (const auto& [id, v] : e.taxels) out << ' ' << id << ':' << static_cast<int>(v);
    out << '\n';
  }
}

PokeDataset read_dataset(std::istream& in, const std::string& origin) {
  PokeDataset d;
  std::string line;
  int no = 0;
  bool ended = true;  // the last line read ended with a newline
  auto fail = [&](const std::string& why) { throw EstimationError(origin + ":" + std::to_string(no) + ": " + why); };
  auto next_line = [&]() {
    if (!std::getline(in, line)) return false;
    ++no;
    ended = !in.eof();
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a CRLF file
    return true;
  };
  auto header = [&](const char* key) {
    if (!next_line()) ++no, fail(std::string("missing '") + key + "' line");
    std::istringstream ls(line);
    std::string k;
    ls >> k;
    if (k != key) fail(std::string("expected '") + key + "', got '" + line + "'");
    std::string rest;
    std::getline(ls, rest);
    const auto b = rest.find_first_not_of(" \t"), e = rest.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : rest.substr(b, e - b + 1);
  };
  // A count in [lo, hi], read as a whole token (so "-1" and "1e9" are named as such, here).
  auto count = [&](std::istream& ls, long lo, long hi, const char* what) {
    std::string tok;
    long v = 0;
    std::size_t used = 0;
    if (!(ls >> tok)) fail(std::string("missing ") + what);
    try {
      v = std::stol(tok, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used != tok.size() || v < lo || v > hi)
      fail(std::string("bad ") + what + " '" + tok + "' (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
    return v;
  };
  const std::string version = header("skinwbc-pokes");
  if (version != "1") fail("not a version 1 poke dataset (version '" + version + "')");
  d.robot = header("robot");
  d.sensor_frame = header("sensor");
  d.skin_frame = header("skin");
  if (d.robot.empty() || d.sensor_frame.empty() || d.skin_frame.empty()) fail("an empty robot, sensor or skin name");
  {
    std::istringstream ls(header("taxels"));
    d.ntaxels = static_cast<int>(count(ls, 1, kMaxTaxels, "taxel count"));
    std::string extra;
    if (ls >> extra) fail("trailing text '" + extra + "'");
  }
  {
    std::istringstream ls(header("joints"));
    d.joints.resize(static_cast<std::size_t>(count(ls, 0, kMaxDatasetJoints, "joint count")));
    for (auto& j : d.joints)
      if (!(ls >> j)) fail("fewer joint names than the count");
    std::string extra;
    if (ls >> extra) fail("more joint names than the count ('" + extra + "')");
  }
  int last_dataset = -1;
  while (next_line()) {
    if (!ended) fail("the file ends inside this line: truncated?");  // its last value may be cut short
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string tag;
    PokeEvent e;
    if (!(ls >> tag) || tag != "e") fail("expected 'e DATASET ...', got '" + line.substr(0, 40) + "'");
    e.dataset = static_cast<int>(count(ls, 0, kMaxDatasets - 1, "dataset id"));
    if (e.dataset > last_dataset + 1)
      fail("dataset " + std::to_string(e.dataset) + " after dataset " + std::to_string(last_dataset) +
           ": datasets are numbered 0, 1, 2 ... without gaps");
    last_dataset = std::max(last_dataset, e.dataset);
    e.q.resize(d.joints.size());
    for (auto& q : e.q)
      if (!(ls >> q) || !std::isfinite(q) || std::abs(q) > 100) fail("bad joint position (finite, radians)");
    for (int i = 0; i < 6; ++i)
      if (!(ls >> e.wrench[i]) || !std::isfinite(e.wrench[i])) fail("bad wrench (six finite numbers)");
    const long n = count(ls, 0, d.ntaxels, "active-taxel count");
    std::vector<bool> seen(static_cast<std::size_t>(d.ntaxels), false);
    for (long k = 0; k < n; ++k) {
      std::string pair;
      if (!(ls >> pair)) fail("fewer 'taxel:value' pairs than the count " + std::to_string(n));
      int id = -1, v = -1;
      char colon = 0;
      std::string extra;
      std::istringstream ps(pair);
      if (!(ps >> id >> colon >> v) || colon != ':' || (ps >> extra) || id < 0 || id >= d.ntaxels || v < 0 || v > 255)
        fail("bad 'taxel:value' pair '" + pair + "' (taxel 0 to " + std::to_string(d.ntaxels - 1) + ", value 0 to 255)");
      if (seen[static_cast<std::size_t>(id)]) fail("taxel " + std::to_string(id) + " twice in one event");
      seen[static_cast<std::size_t>(id)] = true;
      e.taxels.emplace_back(static_cast<std::uint16_t>(id), static_cast<std::uint8_t>(v));
    }
    std::string extra;
    if (ls >> extra) fail("trailing text '" + extra + "'");
    if (d.events.size() >= kMaxDatasetEvents) fail("more than " + std::to_string(kMaxDatasetEvents) + " events");
    d.events.push_back(std::move(e));
  }
  return d;
}

void write_dataset_file(const std::string& path, const PokeDataset& d) {
  std::ofstream out(path);
  if (!out) throw EstimationError(path + ": cannot write the dataset");
  write_dataset(out, d);
  if (!out) throw EstimationError(path + ": write failed");
}

PokeDataset read_dataset_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw EstimationError(path + ": cannot open the dataset");
  return read_dataset(in, path);
}

namespace {
int joint_index_q(const model::Model& m, const std::string& name) {
  for (const auto& j : m.joints)
    if (j.name == name) return j.idx_q;
  throw EstimationError("the model has no joint '" + name + "'");
}
Vector3 any_perpendicular(const Vector3& n) {
  const Vector3 a = std::abs(n.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  return n.cross(a).normalized();
}
}  // namespace

Eigen::VectorXd event_configuration(const model::Model& m, const PokeDataset& d, const PokeEvent& e) {
  Eigen::VectorXd q = m.neutral();
  for (std::size_t k = 0; k < d.joints.size(); ++k) q[joint_index_q(m, d.joints[k])] = e.q[k];
  return q;
}

void check_options(const PokeSimulatorOptions& o) {
  auto in = [](const char* name, double v, double lo, double hi) {
    if (!(std::isfinite(v) && v >= lo && v <= hi))
      throw EstimationError(std::string("poke simulator: ") + name + " " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                            std::to_string(hi) + "]");
  };
  in("pokes_per_minute", o.pokes_per_minute, 0, kMaxPokesPerMinute);
  in("rest_samples", o.rest_samples, 1, 10000);
  in("force_min", o.force_min, 0, 1000);
  in("force_max", o.force_max, o.force_min, 1000);
  in("tilt_max_deg", o.tilt_max_deg, 0, 89);
  in("moment_arm", o.moment_arm, 0, 0.1);
  in("gain_per_newton", o.gain_per_newton, 0, 1e4);
  in("sigma", o.sigma, 1e-4, 0.1);
  in("taxel_noise", o.taxel_noise, 0, 255);
  in("threshold", o.threshold, 1, 255);
  in("force_noise", o.force_noise, 0, 100);
  in("torque_noise", o.torque_noise, 0, 10);
  in("force_offset", o.force_offset, 0, 1000);
  in("torque_offset", o.torque_offset, 0, 100);
  in("encoder_noise_deg", o.encoder_noise_deg, 0, 90);
  in("double_contact_rate", o.double_contact_rate, 0, 1);
  if (o.sensor_frame.empty()) throw EstimationError("poke simulator: name the arm's F/T sensor frame (sensor_frame)");
  for (const auto& j : o.joints)
    if (j.empty()) throw EstimationError("poke simulator: name the four joints that play Table 2.1's j0-j3 (joints)");
  for (double sign : o.joint_signs)
    if (sign != 1 && sign != -1) throw EstimationError("poke simulator: a joint's sign is 1 or -1, not " + std::to_string(sign));
}

PokeDataset simulate_pokes(const model::Model& m, const SkinPatch& patch, const PokeSimulatorOptions& o, std::vector<PokeTruth>* truth) {
  check_options(o);
  if (patch.taxels.empty() || patch.taxels.size() > static_cast<std::size_t>(kMaxTaxels))
    throw EstimationError("the patch has " + std::to_string(patch.taxels.size()) + " taxels (1 to " + std::to_string(kMaxTaxels) + ")");
  PokeDataset d;
  d.robot = m.name;
  d.skin_frame = patch.frame;
  d.ntaxels = static_cast<int>(patch.taxels.size());
  d.sensor_frame = o.sensor_frame;
  d.joints.assign(o.joints.begin(), o.joints.end());  // j0..j3; j4 (pronation) is not played
  const int sensor = m.frame_id(d.sensor_frame);
  model::require_transmitted_wrench(m, sensor);
  const auto& skin = m.frames[static_cast<std::size_t>(m.frame_id(d.skin_frame))];
  model::Data data(m);
  std::vector<Vector6> fext(static_cast<std::size_t>(m.nbodies() + 1), Vector6::Zero());
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  const double deg = M_PI / 180;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);

  // One poke: the contact point on the cover near a random taxel, its force and moment.
  using Poke = PokeContact;
  // Without a mesh, the cover is each taxel's tangent plane.
  auto poke_near = [&](int taxel) {
    const Taxel& t = patch.taxels[static_cast<std::size_t>(taxel)];
    const Vector3 u = any_perpendicular(t.n), v = t.n.cross(u);
    const double r = kTaxelPitch / 2 * std::sqrt(U(rng)), a = 2 * M_PI * U(rng);
    Poke p;
    p.c = t.p + r * (std::cos(a) * u + std::sin(a) * v);
    Vector3 n = t.n;
    if (!patch.mesh.empty()) {
      int tri = -1;
      p.c = project_to_mesh(patch.mesh, p.c, &tri);
      const auto& T = patch.mesh[static_cast<std::size_t>(tri)];
      n = (T.v[1] - T.v[0]).cross(T.v[2] - T.v[0]).normalized();
      if (n.dot(t.n) < 0) n = -n;
    }
    const double tilt = o.tilt_max_deg * deg * std::sqrt(U(rng)), az = 2 * M_PI * U(rng);
    const Vector3 tu = any_perpendicular(n), tv = n.cross(tu);
    const Vector3 dir = -std::cos(tilt) * n + std::sin(tilt) * (std::cos(az) * tu + std::sin(az) * tv);
    p.f = (o.force_min + (o.force_max - o.force_min) * U(rng)) * dir;
    p.mu = o.moment_arm * p.f.norm() * Vector3(N(rng), N(rng), N(rng));
    return p;
  };

  // The taxels that are there (a line of zeros in a taxel file is none): poked, and responding.
  std::vector<int> present;
  for (int j = 0; j < d.ntaxels; ++j)
    if (!(patch.taxels[static_cast<std::size_t>(j)].p.isZero(0) && patch.taxels[static_cast<std::size_t>(j)].n.isZero(0))) present.push_back(j);
  if (present.empty()) throw EstimationError("the patch has no taxel to poke");
  const int np = static_cast<int>(present.size());
  auto random_taxel = [&]() { return present[static_cast<std::size_t>(static_cast<int>(U(rng) * np) % np)]; };
  for (std::size_t pose = 0; pose < kTable21Poses.size(); ++pose) {
    const ArmPose& P = kTable21Poses[pose];
    Eigen::VectorXd q = m.neutral();
    double joints[4];
    for (int k = 0; k < 4; ++k) joints[k] = o.joint_signs[static_cast<std::size_t>(k)] * P.j[k] * deg;
    for (int k = 0; k < 4; ++k) q[joint_index_q(m, d.joints[static_cast<std::size_t>(k)])] = joints[k];
    Vector6 offset;
    for (int i = 0; i < 6; ++i) offset[i] = (2 * U(rng) - 1) * (i < 3 ? o.force_offset : o.torque_offset);
    const int pokes = static_cast<int>(std::lround(o.pokes_per_minute * P.minutes));
    for (int k = 0; k < o.rest_samples + pokes; ++k) {
      std::vector<Poke> pokes_now;
      if (k >= o.rest_samples) {
        const int t0 = random_taxel();
        pokes_now.push_back(poke_near(t0));
        if (U(rng) < o.double_contact_rate) {
          int t1 = t0;
          for (int tries = 0;
               tries < 100 && (patch.taxels[static_cast<std::size_t>(t1)].p - patch.taxels[static_cast<std::size_t>(t0)].p).norm() < 0.025; ++tries)
            t1 = random_taxel();
          pokes_now.push_back(poke_near(t1));
        }
      }
      PokeEvent e;
      e.dataset = static_cast<int>(pose);
      // Taxels: the response of every poke, summed, with noise, 8 bits.
      for (const int j : present) {
        double t = o.taxel_noise * N(rng);
        for (const auto& p : pokes_now)
          t +=
              o.gain_per_newton * p.f.norm() * std::exp(-(patch.taxels[static_cast<std::size_t>(j)].p - p.c).squaredNorm() / (2 * o.sigma * o.sigma));
        const long v = std::clamp(std::lround(t), 0L, 255L);
        if (v >= o.threshold) e.taxels.emplace_back(static_cast<std::uint16_t>(j), static_cast<std::uint8_t>(v));
      }
      // F/T: what the sensor measures with these contacts on the link, by RNEA.
      std::fill(fext.begin(), fext.end(), Vector6::Zero());
      for (const auto& p : pokes_now) {
        const Vector3 c = skin.placement.act(p.c), f = skin.placement.R * p.f, mu = skin.placement.R * p.mu;
        fext[static_cast<std::size_t>(skin.body)].head<3>() += f;
        fext[static_cast<std::size_t>(skin.body)].tail<3>() += c.cross(f) + mu;
      }
      model::rnea(m, data, q, zero, zero, fext);
      const Vector6 w = model::frame_transmitted_wrench(m, data, sensor);
      if (truth) truth->push_back({static_cast<int>(pose), std::vector<double>(joints, joints + 4), pokes_now, w});
      e.wrench = w + offset;
      for (int i = 0; i < 6; ++i) e.wrench[i] += (i < 3 ? o.force_noise : o.torque_noise) * N(rng);
      for (int kq = 0; kq < 4; ++kq) e.q.push_back(joints[kq] + o.encoder_noise_deg * deg * N(rng));
      d.events.push_back(std::move(e));
    }
  }
  return d;
}

}  // namespace skinwbc::estimation

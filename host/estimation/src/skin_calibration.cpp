#include "skinwbc/estimation/skin_calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace skinwbc::estimation {

Vector3 minimise_on_triangle(const TaxelNormalEquations& ne, const MeshTriangle& t) {
  // p = v0 + E x, x = (a, b): a, b >= 0, a + b <= 1. Cost x' Q x - 2 r' x + const.
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = t.v[1] - t.v[0];
  E.col(1) = t.v[2] - t.v[0];
  const Eigen::Matrix2d Q = E.transpose() * ne.H * E + 1e-12 * Eigen::Matrix2d::Identity();
  const Eigen::Vector2d r = E.transpose() * (ne.g - ne.H * t.v[0]);
  auto cost = [&](const Eigen::Vector2d& x) { return x.dot(Q * x) - 2 * r.dot(x); };
  const Eigen::Vector2d x0 = Q.ldlt().solve(r);
  if (x0.x() >= 0 && x0.y() >= 0 && x0.sum() <= 1) return t.v[0] + E * x0;
  // On an edge x = p0 + s (p1 - p0), s in [0, 1]: a 1-D quadratic, clamped.
  const Eigen::Vector2d corners[3] = {{0, 0}, {1, 0}, {0, 1}};
  Eigen::Vector2d best = corners[0];
  double bc = cost(best);
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector2d p0 = corners[e], d = corners[(e + 1) % 3] - p0;
    const double qq = d.dot(Q * d);
    const double s = qq > 0 ? std::clamp((r.dot(d) - p0.dot(Q * d)) / qq, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d x = p0 + s * d;
    if (const double c = cost(x); c < bc) bc = c, best = x;
  }
  return t.v[0] + E * best;
}

namespace {
bool solvable(const TaxelNormalEquations& n, int min_events) {
  if (n.events < min_events) return false;
  Eigen::JacobiSVD<Matrix3> svd(n.H);
  return svd.singularValues()[2] >= 1e-9 * svd.singularValues()[0];  // rank([F x]) = 3
}
}  // namespace

SkinCalibrator::SkinCalibrator(const model::Model& m, const PokeDataset& meta, const std::vector<MeshTriangle>& mesh,
                               CalibrationOptions o)
    : m_(m), data_(m), sensor_(m.frame_id(meta.sensor_frame)), skin_(m.frame_id(meta.skin_frame)), mesh_(mesh), o_(o),
      avg_unc_(static_cast<std::size_t>(meta.ntaxels)), avg_mesh_(static_cast<std::size_t>(meta.ntaxels)) {}

DatasetCalibration SkinCalibrator::calibrate(const PokeDataset& d, int dataset) {
  DatasetCalibration r;
  r.dataset = dataset;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m_.nv);
  FtCompensator ft(m_, sensor_);
  // The tare: this pose's rest samples.
  for (const auto& e : d.events)
    if (e.dataset == dataset && e.taxels.empty()) ft.add_tare_sample(e.wrench, ft.model_wrench(data_, event_configuration(m_, d, e), zero, zero));
  ft.finish_tare();
  r.offset = ft.offset();
  std::vector<TaxelNormalEquations> ne(static_cast<std::size_t>(d.ntaxels));
  for (const auto& e : d.events) {
    if (e.dataset != dataset || e.taxels.empty()) continue;
    const Eigen::VectorXd q = event_configuration(m_, d, e);
    const Vector6 w = ft.external(e.wrench, ft.model_wrench(data_, q, zero, zero));
    const Vector3 f = w.head<3>(), mo = w.tail<3>();
    const double fn = f.norm();
    // Single contacts only: few taxels, and (2.3) f.m = 0 up to noise and the tip's moment.
    if (static_cast<int>(e.taxels.size()) > o_.max_active || fn < o_.min_force || std::abs(f.dot(mo)) / (fn * fn) > o_.axis_offset_max) {
      ++r.events_dropped;
      continue;
    }
    ++r.events_used;
    // (2.8): the skin frame in the sensor frame, s_p = s_o_w + s_R_w w_p.
    model::forward_kinematics(m_, data_, q);
    const model::SE3 sMw = model::frame_placement(m_, data_, sensor_).inverse() * model::frame_placement(m_, data_, skin_);
    const Vector3 fh = f / fn;
    const Matrix3 A = model::skew(fh) * sMw.R;                 // (2.5), rows normalised by |f|
    const Vector3 b = -mo / fn - fh.cross(sMw.p);             // f x (o + R p) = -m
    std::uint8_t tmax = 0;
    for (const auto& [id, v] : e.taxels) tmax = std::max(tmax, v);
    for (const auto& [id, v] : e.taxels) ne[id].add(A, b, static_cast<double>(v) / tmax);  // (2.6)
  }
  r.unconstrained.resize(ne.size());
  r.mesh.resize(ne.size());
  for (std::size_t j = 0; j < ne.size(); ++j) {
    const auto& n = ne[j];
    if (!solvable(n, o_.min_events)) continue;
    r.unconstrained[j] = {true, n.H.ldlt().solve(n.g), n.weight};            // (2.7)
    if (!mesh_.empty()) r.mesh[j] = solve_mesh(n, r.unconstrained[j].p);
  }
  if (pooled_.size() != ne.size()) pooled_.assign(ne.size(), {});
  for (std::size_t j = 0; j < ne.size(); ++j) {
    pooled_[j].H += ne[j].H, pooled_[j].g += ne[j].g, pooled_[j].c += ne[j].c;
    pooled_[j].weight += ne[j].weight, pooled_[j].events += ne[j].events;
  }
  return r;
}

// (2.9) on the candidate triangles: those whose centroid fits the force axes best.
TaxelEstimate SkinCalibrator::solve_mesh(const TaxelNormalEquations& n, const Vector3&) const {
  std::vector<std::pair<double, int>> order(mesh_.size());
  for (std::size_t t = 0; t < mesh_.size(); ++t) order[t] = {n.cost(mesh_[t].centroid()), static_cast<int>(t)};
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(o_.candidate_triangles), order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<long>(k), order.end());
  TaxelEstimate best;
  double bc = 1e300;
  for (std::size_t c = 0; c < k; ++c) {
    const Vector3 p = minimise_on_triangle(n, mesh_[static_cast<std::size_t>(order[c].second)]);
    if (const double v = n.cost(p); v < bc) bc = v, best = {true, p, n.weight};
  }
  return best;
}

std::vector<TaxelEstimate> SkinCalibrator::pooled_unconstrained() const {
  std::vector<TaxelEstimate> out(pooled_.size());
  for (std::size_t j = 0; j < pooled_.size(); ++j)
    if (solvable(pooled_[j], o_.min_events)) out[j] = {true, pooled_[j].H.ldlt().solve(pooled_[j].g), pooled_[j].weight};
  return out;
}

std::vector<TaxelEstimate> SkinCalibrator::pooled_mesh() const {
  std::vector<TaxelEstimate> out(pooled_.size());
  if (mesh_.empty()) return out;
  for (std::size_t j = 0; j < pooled_.size(); ++j)
    if (solvable(pooled_[j], o_.min_events)) out[j] = solve_mesh(pooled_[j], Vector3::Zero());
  return out;
}

std::vector<TaxelEstimate> SkinCalibrator::neighbour_constrained(double smoothness, double spacing) const {
  std::vector<TaxelEstimate> out = pooled_unconstrained();
  // The module's lattice: neighbour pairs (one pitch apart) and lines of three (i, j, k).
  const auto L = module_layout();
  std::vector<std::pair<int, int>> pairs;
  std::vector<std::array<int, 3>> lines;
  for (int i = 0; i < kTaxelsPerModule; ++i)
    for (int k = 0; k < kTaxelsPerModule; ++k) {
      const double d = (L[static_cast<std::size_t>(i)] - L[static_cast<std::size_t>(k)]).norm();
      if (i < k && std::abs(d - kTaxelPitch) < 1e-9) pairs.push_back({i, k});
      if (i < k && std::abs(d - 2 * kTaxelPitch) < 1e-9)
        for (int j = 0; j < kTaxelsPerModule; ++j)
          if ((L[static_cast<std::size_t>(j)] - (L[static_cast<std::size_t>(i)] + L[static_cast<std::size_t>(k)]) / 2).norm() < 1e-9) lines.push_back({i, j, k});
    }
  constexpr int n = 3 * kTaxelsPerModule;
  const int modules = static_cast<int>(pooled_.size()) / kTaxelsPerModule;
  for (int mod = 0; mod < modules; ++mod) {
    const int base = mod * kTaxelsPerModule;
    bool all = true;
    double scale = 0;
    for (int i = 0; i < kTaxelsPerModule; ++i) {
      all = all && out[static_cast<std::size_t>(base + i)].valid;
      scale += pooled_[static_cast<std::size_t>(base + i)].H.trace() / (3 * kTaxelsPerModule);
    }
    if (!all) continue;  // a module with an unlocated taxel keeps the pooled solution
    Eigen::Matrix<double, n, 1> x;
    for (int i = 0; i < kTaxelsPerModule; ++i) x.segment<3>(3 * i) = out[static_cast<std::size_t>(base + i)].p;
    for (int it = 0; it < 20; ++it) {
      Eigen::Matrix<double, n, n> H = Eigen::Matrix<double, n, n>::Zero();
      Eigen::Matrix<double, n, 1> g = Eigen::Matrix<double, n, 1>::Zero();  // -gradient / 2
      for (int i = 0; i < kTaxelsPerModule; ++i) {
        const auto& ne = pooled_[static_cast<std::size_t>(base + i)];
        H.block<3, 3>(3 * i, 3 * i) += ne.H;
        g.segment<3>(3 * i) += ne.g - ne.H * x.segment<3>(3 * i);
      }
      // Smoothness: |p_i - 2 p_j + p_k|^2, linear.
      const double ws = smoothness * scale;
      for (const auto& l : lines) {
        const double c[3] = {1, -2, 1};
        Vector3 r = Vector3::Zero();
        for (int a = 0; a < 3; ++a) r += c[a] * x.segment<3>(3 * l[static_cast<std::size_t>(a)]);
        for (int a = 0; a < 3; ++a) {
          g.segment<3>(3 * l[static_cast<std::size_t>(a)]) -= ws * c[a] * r;
          for (int b = 0; b < 3; ++b) H.block<3, 3>(3 * l[static_cast<std::size_t>(a)], 3 * l[static_cast<std::size_t>(b)]) += ws * c[a] * c[b] * Matrix3::Identity();
        }
      }
      // Spacing: neighbours 4-6 mm apart, a hinge on |p_i - p_k| (Gauss-Newton on the distance).
      const double wd = spacing * scale;
      for (const auto& [i, k] : pairs) {
        const Vector3 d = x.segment<3>(3 * i) - x.segment<3>(3 * k);
        const double len = d.norm();
        const double viol = len < 0.004 ? len - 0.004 : len > 0.006 ? len - 0.006 : 0.0;
        if (viol == 0 || len < 1e-9) continue;
        const Vector3 u = d / len;
        const Matrix3 uu = u * u.transpose();
        g.segment<3>(3 * i) -= wd * viol * u, g.segment<3>(3 * k) += wd * viol * u;
        H.block<3, 3>(3 * i, 3 * i) += wd * uu, H.block<3, 3>(3 * k, 3 * k) += wd * uu;
        H.block<3, 3>(3 * i, 3 * k) -= wd * uu, H.block<3, 3>(3 * k, 3 * i) -= wd * uu;
      }
      const Eigen::Matrix<double, n, 1> step = H.ldlt().solve(g);
      if (!step.allFinite()) break;
      x += step;
      if (step.norm() < 1e-8) break;
    }
    for (int i = 0; i < kTaxelsPerModule; ++i) out[static_cast<std::size_t>(base + i)].p = x.segment<3>(3 * i);
  }
  return out;
}

void SkinCalibrator::accumulate(const DatasetCalibration& r) {
  auto fold = [](std::vector<TaxelEstimate>& avg, const std::vector<TaxelEstimate>& add) {
    for (std::size_t j = 0; j < avg.size() && j < add.size(); ++j) {
      if (!add[j].valid) continue;
      auto& a = avg[j];
      a.p = a.valid ? Vector3((a.weight * a.p + add[j].weight * add[j].p) / (a.weight + add[j].weight)) : add[j].p;
      a.weight += add[j].weight;
      a.valid = true;
    }
  };
  fold(avg_unc_, r.unconstrained);
  fold(avg_mesh_, r.mesh);
}

ErrorStats position_errors(const std::vector<TaxelEstimate>& est, const std::vector<Taxel>& reference) {
  ErrorStats s;
  std::vector<double> e;
  for (std::size_t j = 0; j < est.size() && j < reference.size(); ++j) {
    if (est[j].valid) e.push_back((est[j].p - reference[j].p).norm());
    else ++s.missing;
  }
  s.n = static_cast<int>(e.size());
  if (e.empty()) return s;
  s.mean = std::accumulate(e.begin(), e.end(), 0.0) / static_cast<double>(e.size());
  double v = 0;
  for (double x : e) v += (x - s.mean) * (x - s.mean), s.max = std::max(s.max, x);
  s.std = std::sqrt(v / static_cast<double>(e.size()));
  return s;
}

CalibrationReport run_calibration(const model::Model& m, const PokeDataset& d, const std::vector<MeshTriangle>& mesh,
                                  const std::vector<Taxel>* reference, const CalibrationOptions& o,
                                  const std::function<void(int, int)>& progress) {
  if (d.events.empty()) throw EstimationError("the dataset has no poking events: nothing to calibrate (was the skin or the F/T sensor recorded?)");
  if (reference && reference->size() != static_cast<std::size_t>(d.ntaxels))
    throw EstimationError("the reference has " + std::to_string(reference->size()) + " taxels, the dataset " + std::to_string(d.ntaxels));
  SkinCalibrator cal(m, d, mesh, o);
  CalibrationReport rep;
  const int n = d.datasets();
  for (int k = 0; k < n; ++k) {
    if (progress) progress(k, n);
    const DatasetCalibration r = cal.calibrate(d, k);
    cal.accumulate(r);
    CalibrationRow row;
    row.dataset = k;
    row.events_used = r.events_used;
    row.events_dropped = r.events_dropped;
    if (reference) {
      row.unconstrained = position_errors(r.unconstrained, *reference);
      row.mesh = position_errors(r.mesh, *reference);
      row.cumulative_unconstrained = position_errors(cal.averaged_unconstrained(), *reference);
      row.cumulative_mesh = position_errors(cal.averaged_mesh(), *reference);
    }
    rep.rows.push_back(row);
  }
  if (progress) progress(n, n);
  rep.unconstrained = cal.averaged_unconstrained();
  rep.mesh = cal.averaged_mesh();
  rep.pooled_unconstrained = cal.pooled_unconstrained();
  rep.pooled_mesh = cal.pooled_mesh();
  rep.neighbour_constrained = cal.neighbour_constrained(o.smoothness_weight, o.spacing_weight);
  if (reference) {
    rep.pooled_unconstrained_error = position_errors(rep.pooled_unconstrained, *reference);
    rep.pooled_mesh_error = position_errors(rep.pooled_mesh, *reference);
    rep.neighbour_constrained_error = position_errors(rep.neighbour_constrained, *reference);
  }
  return rep;
}

std::vector<Taxel> estimated_taxels(const std::vector<TaxelEstimate>& est, const std::vector<MeshTriangle>& mesh) {
  Vector3 centre = Vector3::Zero();
  for (const auto& t : mesh) centre += t.centroid();
  if (!mesh.empty()) centre /= static_cast<double>(mesh.size());
  std::vector<Taxel> out;
  for (const auto& e : est) {
    Taxel t;
    if (!e.valid) {  // no estimate: a line of zeros
      out.push_back({Vector3::Zero(), Vector3::Zero()});
      continue;
    }
    t.p = e.p;
    if (!mesh.empty()) {
      int tri = 0;
      project_to_mesh(mesh, e.p, &tri);
      const auto& T = mesh[static_cast<std::size_t>(tri)];
      t.n = (T.v[1] - T.v[0]).cross(T.v[2] - T.v[0]).normalized();
      if (t.n.dot(T.centroid() - centre) < 0) t.n = -t.n;
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace skinwbc::estimation

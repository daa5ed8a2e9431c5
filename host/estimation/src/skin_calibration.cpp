#include "skinwbc/estimation/skin_calibration.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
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

SkinCalibrator::SkinCalibrator(const model::Model& m, const PokeDataset& meta, const std::vector<MeshTriangle>& mesh, CalibrationOptions o)
    : m_(m),
      data_(m),
      sensor_(m.frame_id(meta.sensor_frame)),
      skin_(m.frame_id(meta.skin_frame)),
      mesh_(mesh),
      o_(o),
      avg_unc_(static_cast<std::size_t>(meta.ntaxels)),
      avg_mesh_(static_cast<std::size_t>(meta.ntaxels)) {}

DatasetCalibration SkinCalibrator::calibrate(const PokeDataset& d, int dataset) {
  DatasetCalibration r;
  r.dataset = dataset;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m_.nv);
  FtCompensator ft(m_, sensor_);
  // The tare: this pose's rest samples. Without them the offset is unknown (errors x 6 if zero).
  int rest = 0;
  for (const auto& e : d.events)
    if (e.dataset == dataset && e.taxels.empty())
      ft.add_tare_sample(e.wrench, ft.model_wrench(data_, event_configuration(m_, d, e), zero, zero)), ++rest;
  if (rest == 0)
    throw EstimationError("dataset " + std::to_string(dataset + 1) +
                          " has no rest samples (events without an active taxel): its F/T offset cannot be tared");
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
    const Matrix3 A = model::skew(fh) * sMw.R;     // (2.5), rows normalised by |f|
    const Vector3 b = -mo / fn - fh.cross(sMw.p);  // f x (o + R p) = -m
    std::uint8_t tmax = 0;
    for (const auto& [id, v] : e.taxels) tmax = std::max(tmax, v);
    for (const auto& [id, v] : e.taxels) ne[id].add(A, b, static_cast<double>(v) / tmax);  // (2.6)
  }
  r.unconstrained.resize(ne.size());
  r.mesh.resize(ne.size());
  for (std::size_t j = 0; j < ne.size(); ++j) {
    const auto& n = ne[j];
    if (!solvable(n, o_.min_events)) continue;
    r.unconstrained[j] = {true, n.H.ldlt().solve(n.g), n.weight};  // (2.7)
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

NeighbourGraph neighbours_from_layout(const std::vector<Taxel>& layout) {
  NeighbourGraph g;
  const int n = static_cast<int>(layout.size());
  auto present = [&](int i) { return !(layout[static_cast<std::size_t>(i)].p.isZero(0) && layout[static_cast<std::size_t>(i)].n.isZero(0)); };
  auto P = [&](int i) -> const Vector3& { return layout[static_cast<std::size_t>(i)].p; };
  // The layout's spacing: the median distance to the nearest distinct taxel. Taxels at one point
  // (iCub's files give some a module's centre) are no pair.
  std::vector<double> nearest;
  for (int i = 0; i < n; ++i) {
    if (!present(i)) continue;
    double best = 1e300;
    for (int k = 0; k < n; ++k)
      if (k != i && present(k))
        if (const double d = (P(i) - P(k)).norm(); d > 1e-6) best = std::min(best, d);
    if (best < 1e300) nearest.push_back(best);
  }
  if (nearest.empty()) return g;
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<long>(nearest.size() / 2), nearest.end());
  g.spacing = nearest[nearest.size() / 2];
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n && present(i); ++k)
      if (present(k))
        if (const double d = (P(i) - P(k)).norm(); d > 0.2 * g.spacing && d < 1.5 * g.spacing) {
          g.pairs.push_back({i, k, d});
          adj[static_cast<std::size_t>(i)].push_back(k), adj[static_cast<std::size_t>(k)].push_back(i);
        }
  // Lines of three: j between two of its neighbours i and k, near their midpoint.
  for (int j = 0; j < n; ++j) {
    const auto& a = adj[static_cast<std::size_t>(j)];
    for (std::size_t x = 0; x < a.size(); ++x)
      for (std::size_t y = x + 1; y < a.size(); ++y)
        if ((P(a[x]) + P(a[y]) - 2 * P(j)).norm() < 0.3 * g.spacing) g.lines.push_back({std::min(a[x], a[y]), j, std::max(a[x], a[y])});
  }
  return g;
}

std::vector<TaxelEstimate> SkinCalibrator::neighbour_constrained(const NeighbourGraph& graph, double smoothness, double spacing) const {
  std::vector<TaxelEstimate> out = pooled_unconstrained();
  // The unknowns: every located taxel in a pair or a line whose taxels are all located.
  const int nt = static_cast<int>(out.size());
  auto ok = [&](int i) { return i >= 0 && i < nt && out[static_cast<std::size_t>(i)].valid; };
  std::vector<int> var(static_cast<std::size_t>(nt), -1);
  int nv = 0;
  std::vector<NeighbourGraph::Pair> pairs;
  std::vector<std::array<int, 3>> lines;
  for (const auto& p : graph.pairs)
    if (ok(p.i) && ok(p.k)) pairs.push_back(p);
  for (const auto& l : graph.lines)
    if (ok(l[0]) && ok(l[1]) && ok(l[2])) lines.push_back(l);
  auto use = [&](int i) {
    if (var[static_cast<std::size_t>(i)] < 0) var[static_cast<std::size_t>(i)] = nv++;
  };
  for (const auto& p : pairs) use(p.i), use(p.k);
  for (const auto& l : lines) use(l[0]), use(l[1]), use(l[2]);
  if (nv == 0) return out;
  // A taxel's data weight: its pooled H's mean eigenvalue; a penalty's, its taxels' mean.
  auto weight = [&](int i) { return pooled_[static_cast<std::size_t>(i)].H.trace() / 3; };
  Eigen::VectorXd x(3 * nv);
  for (int i = 0; i < nt; ++i)
    if (const int v = var[static_cast<std::size_t>(i)]; v >= 0) x.segment<3>(3 * v) = out[static_cast<std::size_t>(i)].p;
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> trip;
  auto add_block = [&](int a, int b, const Matrix3& B) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (B(r, c) != 0) trip.emplace_back(3 * a + r, 3 * b + c, B(r, c));
  };
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  for (int it = 0; it < 20; ++it) {
    trip.clear();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * nv);  // -gradient / 2
    for (int i = 0; i < nt; ++i) {
      const int v = var[static_cast<std::size_t>(i)];
      if (v < 0) continue;
      const auto& ne = pooled_[static_cast<std::size_t>(i)];
      add_block(v, v, ne.H);
      g.segment<3>(3 * v) += ne.g - ne.H * x.segment<3>(3 * v);
    }
    // Smoothness: |p_i - 2 p_j + p_k|^2, linear.
    for (const auto& l : lines) {
      const double ws = smoothness * (weight(l[0]) + weight(l[1]) + weight(l[2])) / 3;
      const double c[3] = {1, -2, 1};
      Vector3 r = Vector3::Zero();
      for (int a = 0; a < 3; ++a) r += c[a] * x.segment<3>(3 * var[static_cast<std::size_t>(l[static_cast<std::size_t>(a)])]);
      for (int a = 0; a < 3; ++a) {
        const int va = var[static_cast<std::size_t>(l[static_cast<std::size_t>(a)])];
        g.segment<3>(3 * va) -= ws * c[a] * r;
        for (int b = 0; b < 3; ++b)
          add_block(va, var[static_cast<std::size_t>(l[static_cast<std::size_t>(b)])], ws * c[a] * c[b] * Matrix3::Identity());
      }
    }
    // Spacing: each pair within +-20 % of its layout distance, a hinge on |p_i - p_k|
    // (Gauss-Newton on the distance).
    for (const auto& p : pairs) {
      const int vi = var[static_cast<std::size_t>(p.i)], vk = var[static_cast<std::size_t>(p.k)];
      const Vector3 d = x.segment<3>(3 * vi) - x.segment<3>(3 * vk);
      const double len = d.norm(), lo = 0.8 * p.distance, hi = 1.2 * p.distance;
      const double viol = len < lo ? len - lo : len > hi ? len - hi : 0.0;
      if (viol == 0 || len < 1e-9) continue;
      const double wd = spacing * (weight(p.i) + weight(p.k)) / 2;
      const Vector3 u = d / len;
      const Matrix3 uu = wd * u * u.transpose();
      g.segment<3>(3 * vi) -= wd * viol * u, g.segment<3>(3 * vk) += wd * viol * u;
      add_block(vi, vi, uu), add_block(vk, vk, uu), add_block(vi, vk, -uu), add_block(vk, vi, -uu);
    }
    Eigen::SparseMatrix<double> H(3 * nv, 3 * nv);
    H.setFromTriplets(trip.begin(), trip.end());
    ldlt.compute(H);
    if (ldlt.info() != Eigen::Success) break;
    const Eigen::VectorXd step = ldlt.solve(g);
    if (!step.allFinite()) break;
    x += step;
    if (step.norm() < 1e-8) break;
  }
  for (int i = 0; i < nt; ++i)
    if (const int v = var[static_cast<std::size_t>(i)]; v >= 0) out[static_cast<std::size_t>(i)].p = x.segment<3>(3 * v);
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
  s.run = true;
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
                                  const std::vector<Taxel>* reference, const std::vector<Taxel>* layout, const CalibrationOptions& o,
                                  const std::function<void(int, int)>& progress) {
  if (d.events.empty()) throw EstimationError("the dataset has no poking events: nothing to calibrate (was the skin or the F/T sensor recorded?)");
  if (reference && reference->size() != static_cast<std::size_t>(d.ntaxels))
    throw EstimationError("the reference has " + std::to_string(reference->size()) + " taxels, the dataset " + std::to_string(d.ntaxels));
  if (std::none_of(d.events.begin(), d.events.end(), [](const PokeEvent& e) { return !e.taxels.empty(); }))
    throw EstimationError("every event is a rest sample (no active taxel): nothing to calibrate");
  if (layout && layout->size() != static_cast<std::size_t>(d.ntaxels))
    throw EstimationError("the layout has " + std::to_string(layout->size()) + " taxels, the dataset " + std::to_string(d.ntaxels));
  for (const auto& e : d.events)
    for (const auto& [id, v] : e.taxels)
      if (id >= d.ntaxels) throw EstimationError("an event names taxel " + std::to_string(id) + " of " + std::to_string(d.ntaxels));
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
      row.cumulative_unconstrained = position_errors(cal.averaged_unconstrained(), *reference);
      if (!mesh.empty()) row.mesh = position_errors(r.mesh, *reference), row.cumulative_mesh = position_errors(cal.averaged_mesh(), *reference);
    }
    rep.rows.push_back(row);
  }
  if (progress) progress(n, n);
  rep.unconstrained = cal.averaged_unconstrained();
  rep.mesh = cal.averaged_mesh();
  rep.pooled_unconstrained = cal.pooled_unconstrained();
  rep.pooled_mesh = cal.pooled_mesh();
  if (layout) rep.neighbour_constrained = cal.neighbour_constrained(neighbours_from_layout(*layout), o.smoothness_weight, o.spacing_weight);
  if (reference) {
    rep.pooled_unconstrained_error = position_errors(rep.pooled_unconstrained, *reference);
    if (!mesh.empty()) rep.pooled_mesh_error = position_errors(rep.pooled_mesh, *reference);
    if (layout) rep.neighbour_constrained_error = position_errors(rep.neighbour_constrained, *reference);
  }
  // A mesh in another frame than the skin's leaves the force-axis estimates far from it.
  if (!mesh.empty()) {
    std::vector<double> off;
    for (const auto& e : rep.pooled_unconstrained)
      if (e.valid) off.push_back((project_to_mesh(mesh, e.p) - e.p).norm());
    if (!off.empty()) {
      std::nth_element(off.begin(), off.begin() + static_cast<long>(off.size() / 2), off.end());
      if (const double med = off[off.size() / 2]; med > kMeshFarWarning)
        rep.warnings.push_back("the taxels' force-axis estimates lie a median " + std::to_string(static_cast<int>(std::lround(1e3 * med))) +
                               " mm off the mesh: is the mesh in the skin frame '" + d.skin_frame + "'?");
    }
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

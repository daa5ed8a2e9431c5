#include "skinwbc/estimation/contact_wrench.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace skinwbc::estimation {

void pick_contact_types(std::span<ContactPoint> contacts) {
  for (auto& c : contacts)
    if (c.type != ContactType::force_module) c.type = contacts.size() == 1 ? ContactType::wrench : ContactType::force;
}

namespace {
int columns(ContactType t) { return t == ContactType::wrench ? 6 : t == ContactType::force ? 3 : 1; }
}  // namespace

bool ContactWrenchEstimator::estimate(const Vector6& w_ext, std::span<const ContactPoint> contacts, std::span<ContactWrench> out,
                                      WrenchSolver solver) {
  if (contacts.empty() || contacts.size() > kMaxContacts || out.size() < contacts.size() || !w_ext.allFinite()) return false;
  Vector6 b = w_ext;  // (3.2.2): minus the known moments
  for (const auto& c : contacts) {
    if (!c.p.allFinite() || !c.inward.allFinite()) return false;
    if (c.type != ContactType::wrench) b.tail<3>() -= c.known_moment;
  }
  if (solver == WrenchSolver::cone) {
    if (!cone(b, contacts)) return false;
    for (std::size_t i = 0; i < contacts.size(); ++i)
      out[i] = {Vector3::Zero(), contacts[i].type == ContactType::wrench ? Vector3::Zero() : contacts[i].known_moment};
    for (int k = 0; k < unknowns_; ++k) {
      auto& o = out[static_cast<std::size_t>(owner_[static_cast<std::size_t>(k)])];
      if (k < kMaxConeColumns && edge_[static_cast<std::size_t>(k)].squaredNorm() > 0) o.force += x_[k] * edge_[static_cast<std::size_t>(k)];
    }
    return true;
  }
  // (3.2.1): A, column block by column block.
  int n = 0;
  for (const auto& c : contacts) n += columns(c.type);
  A_.resize(6, n);
  int col = 0;
  for (const auto& c : contacts) {
    const Matrix3 S = model::skew(c.p);
    if (c.type == ContactType::force_module) {
      const Vector3 u = c.inward.normalized();
      A_.col(col).head<3>() = u;
      A_.col(col).tail<3>() = c.p.cross(u);
    } else {
      A_.block<3, 3>(0, col).setIdentity();
      A_.block<3, 3>(3, col) = S;
      if (c.type == ContactType::wrench) {
        A_.block<3, 3>(0, col + 3).setZero();
        A_.block<3, 3>(3, col + 3).setIdentity();
      }
    }
    col += columns(c.type);
  }
  if (!pseudoinverse(b, n)) return false;
  col = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const auto& c = contacts[i];
    if (c.type == ContactType::force_module) {
      out[i] = {x_[col] * c.inward.normalized(), c.known_moment};
    } else {
      out[i].force = x_.segment<3>(col);
      out[i].moment = c.type == ContactType::wrench ? Vector3(x_.segment<3>(col + 3)) : c.known_moment;
    }
    col += columns(c.type);
  }
  return true;
}

// x = A^+ b = A^T (A A^T)^+ b: the least-squares solution of least norm (§3.2.3), from a 6x6
// eigen-decomposition (fixed size: no allocation).
bool ContactWrenchEstimator::pseudoinverse(const Vector6& b, int n) {
  unknowns_ = n;
  const model::Matrix6 AAt = A_ * A_.transpose();
  Eigen::SelfAdjointEigenSolver<model::Matrix6> es(AAt);
  if (es.info() != Eigen::Success) return false;
  const auto& lam = es.eigenvalues();
  const double tol = o_.rank_tolerance * std::max(lam.maxCoeff(), 1e-300);
  Vector6 y = es.eigenvectors().transpose() * b;
  rank_ = 0;
  for (int i = 0; i < 6; ++i) {
    if (lam[i] > tol) y[i] /= lam[i], ++rank_;
    else y[i] = 0;
  }
  x_.resize(n);
  x_.noalias() = A_.transpose() * (es.eigenvectors() * y);
  residual_ = (A_ * x_ - b).norm();
  return x_.allFinite();
}

// min |A_g l - b|^2 + eps |l|^2, l >= 0, over the cone edges (and +-moment columns of wrench
// contacts): Lawson-Hanson's active set on the normal equations.
bool ContactWrenchEstimator::cone(const Vector6& b, std::span<const ContactPoint> contacts) {
  const int G = o_.cone_edges;
  int n = 0;
  for (const auto& c : contacts) n += c.type == ContactType::force_module ? 1 : c.type == ContactType::force ? G : G + 6;
  if (n > kMaxConeColumns || G < 3) return false;
  A_.resize(6, n);
  int col = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const auto& c = contacts[i];
    const Vector3 axis = c.inward.normalized();
    auto add_force = [&](const Vector3& d) {
      edge_[static_cast<std::size_t>(col)] = d;
      owner_[static_cast<std::size_t>(col)] = static_cast<int>(i);
      A_.col(col).head<3>() = d;
      A_.col(col).tail<3>() = c.p.cross(d);
      ++col;
    };
    if (c.type == ContactType::force_module) {
      add_force(axis);
      continue;
    }
    const Vector3 t1 = axis.unitOrthogonal(), t2 = axis.cross(t1);
    for (int k = 0; k < G; ++k) {
      const double ph = 2 * M_PI * k / G;
      add_force(std::cos(o_.cone_half_angle) * axis + std::sin(o_.cone_half_angle) * (std::cos(ph) * t1 + std::sin(ph) * t2));
    }
    if (c.type == ContactType::wrench)  // a free moment: +-e_k, both non-negative
      for (int k = 0; k < 6; ++k) {
        edge_[static_cast<std::size_t>(col)] = Vector3::Zero();
        owner_[static_cast<std::size_t>(col)] = static_cast<int>(i);
        A_.col(col).setZero();
        A_(3 + k % 3, col) = k < 3 ? 1.0 : -1.0;
        ++col;
      }
  }
  unknowns_ = n;
  H_.resize(n, n);
  H_.noalias() = A_.transpose() * A_;
  H_.diagonal().array() += o_.cone_regularisation;
  g_.resize(n);
  g_.noalias() = A_.transpose() * b;
  x_.setZero(n);
  z_.resize(n);
  w_.resize(n);
  for (int i = 0; i < n; ++i) passive_[static_cast<std::size_t>(i)] = false;
  const double tol = 1e-12 * (1 + g_.cwiseAbs().maxCoeff());
  for (int outer = 0; outer < 3 * n + 10; ++outer) {
    w_.noalias() = g_ - H_ * x_;
    int j = -1;
    double best = tol;
    for (int i = 0; i < n; ++i)
      if (!passive_[static_cast<std::size_t>(i)] && w_[i] > best) best = w_[i], j = i;
    if (j < 0) break;  // KKT: every inactive gradient points outwards
    passive_[static_cast<std::size_t>(j)] = true;
    for (int inner = 0; inner < n + 1; ++inner) {
      // z: the unconstrained minimiser on the passive set.
      int m = 0;
      std::array<int, kMaxConeColumns> idx{};
      for (int i = 0; i < n; ++i)
        if (passive_[static_cast<std::size_t>(i)]) idx[static_cast<std::size_t>(m++)] = i;
      Hp_.resize(m, m);
      gp_.resize(m);
      for (int r = 0; r < m; ++r) {
        gp_[r] = g_[idx[static_cast<std::size_t>(r)]];
        for (int c = 0; c < m; ++c) Hp_(r, c) = H_(idx[static_cast<std::size_t>(r)], idx[static_cast<std::size_t>(c)]);
      }
      llt_.compute(Hp_);
      gp_ = llt_.solve(gp_);
      z_.setZero();
      bool positive = true;
      for (int r = 0; r < m; ++r) {
        z_[idx[static_cast<std::size_t>(r)]] = gp_[r];
        positive = positive && gp_[r] > 0;
      }
      if (positive) {
        x_ = z_;
        break;
      }
      double alpha = 1;
      for (int r = 0; r < m; ++r) {
        const int i = idx[static_cast<std::size_t>(r)];
        if (z_[i] <= 0) alpha = std::min(alpha, x_[i] / (x_[i] - z_[i]));
      }
      x_ += alpha * (z_ - x_);
      for (int r = 0; r < m; ++r) {
        const int i = idx[static_cast<std::size_t>(r)];
        if (x_[i] <= 1e-15) passive_[static_cast<std::size_t>(i)] = false, x_[i] = 0;
      }
    }
  }
  residual_ = (A_ * x_ - b).norm();
  rank_ = 0;
  return x_.allFinite();
}

const model::VectorX& joint_torques_with_contacts(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                                  model::ConstRefVector a, int body, const model::SE3& sensor_in_body,
                                                  std::span<const ContactPoint> contacts, std::span<const ContactWrench> wrenches,
                                                  std::vector<Vector6>& fext) {
  for (auto& f : fext) f.setZero();
  for (std::size_t i = 0; i < contacts.size() && i < wrenches.size(); ++i) {
    const Vector3 p = sensor_in_body.act(contacts[i].p), f = sensor_in_body.R * wrenches[i].force;
    fext[static_cast<std::size_t>(body)].head<3>() += f;
    fext[static_cast<std::size_t>(body)].tail<3>() += p.cross(f) + sensor_in_body.R * wrenches[i].moment;
  }
  return model::rnea(m, d, q, v, a, fext);
}

}  // namespace skinwbc::estimation

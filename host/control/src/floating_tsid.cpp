#include "skinwbc/control/floating_tsid.hpp"

#include "floating_tsid_types.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skinwbc/control/qp.hpp"

namespace skinwbc::control {

namespace {
using namespace floating_detail;

double quintic(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

}  // namespace

int Contact::dim() const { return static_cast<int>(std::count(axes.begin(), axes.end(), true)); }

void Contact::update(const model::Model& m, model::Data& d) {
  const auto& J6 = model::frame_jacobian(m, d, frame, model::ReferenceFrame::local_world_aligned);
  const Vector6 a6 = model::frame_classical_acceleration(m, d, frame, model::ReferenceFrame::local_world_aligned);
  J.resize(dim(), m.nv);
  drift.resize(dim());
  for (int a = 0, r = 0; a < 6; ++a)
    if (axes[static_cast<std::size_t>(a)]) J.row(r) = J6.row(a), drift[r++] = a6[a];
  R = model::frame_placement(m, d, frame).R;
}

ForceGenerator Contact::force_generator() const {
  ForceGenerator G = ForceGenerator::Zero(dim(), generator_cols());
  if (corners.empty()) {
    G.setIdentity();
    return G;
  }
  for (std::size_t i = 0; i < corners.size(); ++i) {
    Eigen::Matrix<double, 6, 3> W;  // [I; [R r]×]: the corner's force as a wrench at the frame
    W.topRows<3>().setIdentity();
    W.bottomRows<3>() = model::skew(R * corners[i]);
    for (int a = 0, r = 0; a < 6; ++a)
      if (axes[static_cast<std::size_t>(a)]) G.block<1, 3>(r++, 3 * static_cast<int>(i)) = W.row(a);
  }
  return G;
}

void Contact::friction_pyramid(Eigen::Matrix<double, 5, 3>& A, Eigen::Matrix<double, 5, 1>& b) const {
  const model::Vector3 n = R.col(2), t1 = R.col(0), t2 = R.col(1);
  const double mu_in = mu / std::sqrt(2.0);
  A.row(0) = -n.transpose(), b[0] = min_normal;
  A.row(1) = (-mu_in * n - t1).transpose(), A.row(2) = (-mu_in * n + t1).transpose();
  A.row(3) = (-mu_in * n - t2).transpose(), A.row(4) = (-mu_in * n + t2).transpose();
  b.tail<4>().setZero();
}

FloatingTsid::~FloatingTsid() = default;

FloatingTsid::FloatingTsid(const model::Model& m) : m_(m), d_(m), n_(m.nv - 6), tasks_(kMaxLevelRows), posture_(m) {
  require_dofs(m, "FloatingTsid");
  if (!m.floating()) throw std::invalid_argument(m.name + ": FloatingTsid needs a floating-base model");
  tau_ = tau_s_ = model::VectorX::Zero(n_);
}

Contact& FloatingTsid::add_contact(const std::string& name, int frame, std::array<bool, 6> axes, Contact::Mode mode) {
  for (const auto& c : contacts_)
    if (c.name == name) throw std::invalid_argument("FloatingTsid: contact '" + name + "' exists already");
  if (frame < 0 || frame >= static_cast<int>(m_.frames.size())) throw std::invalid_argument("FloatingTsid: contact '" + name + "': no such frame");
  Contact c;
  c.name = name, c.frame = frame, c.axes = axes, c.mode = mode;
  if (c.dim() == 0) throw std::invalid_argument("FloatingTsid: contact '" + name + "' selects no axis");
  if (contacts_.size() >= static_cast<std::size_t>(kMaxContacts))
    throw std::invalid_argument("FloatingTsid: at most " + std::to_string(kMaxContacts) + " contacts");
  int rows = c.dim();
  for (const auto& o : contacts_) rows += o.dim();
  if (rows > kMaxContactRows) throw std::invalid_argument("FloatingTsid: contact '" + name + "': more than 24 contact rows in all");
  c.f_desired = VectorXd::Zero(c.dim());
  c.force = VectorXd::Zero(c.dim());
  contacts_.push_back(std::move(c));
  table_built_ = false;
  ramps_.emplace_back();
  return contacts_.back();
}

Contact& FloatingTsid::contact(const std::string& name) {
  for (auto& c : contacts_)
    if (c.name == name) return c;
  throw std::invalid_argument("FloatingTsid: no contact '" + name + "'");
}

void FloatingTsid::add_task(Task& t, int priority) {
  if (t.rigid_contact()) throw std::invalid_argument("FloatingTsid: " + t.name() + ": a rigid force task is a Contact here");
  tasks_.add(t, priority);
}

void FloatingTsid::set_posture(const model::VectorX& q_r, double kp, double kd) {
  if (q_r.size() != m_.nq) throw std::invalid_argument("FloatingTsid: the posture needs nq values");
  posture_.q_r = q_r, posture_.kp = kp, posture_.kd = kd;
  tasks_.set_posture(posture_);
}

void FloatingTsid::release(const std::string& name, double duration) {
  Contact& c = contact(name);
  if (c.mode != Contact::Mode::support) throw std::invalid_argument("release: '" + name + "' is not a support");
  Ramp& r = ramps_[static_cast<std::size_t>(&c - contacts_.data())];
  c.mode = Contact::Mode::force;
  r = {Ramp::Kind::release, 0, std::max(duration, 0.0), c.force};  // from the force it carries now
  c.f_desired = c.force;
}

void FloatingTsid::engage(const std::string& name, double duration) {
  Contact& c = contact(name);
  if (c.mode == Contact::Mode::support) throw std::invalid_argument("engage: '" + name + "' is a support already");
  Ramp& r = ramps_[static_cast<std::size_t>(&c - contacts_.data())];
  if (c.mode == Contact::Mode::off) c.f_desired.setZero();
  c.mode = Contact::Mode::force;
  r = {Ramp::Kind::engage, 0, std::max(duration, 0.0), c.f_desired};
}

void FloatingTsid::turn_off(const std::string& name) {
  Contact& c = contact(name);
  c.mode = Contact::Mode::off;
  ramps_[static_cast<std::size_t>(&c - contacts_.data())] = {};
}

void FloatingTsid::make_support(const std::string& name) {
  Contact& c = contact(name);
  c.mode = Contact::Mode::support;
  ramps_[static_cast<std::size_t>(&c - contacts_.data())] = {};
}

void FloatingTsid::cancel_releases() {
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    Ramp& r = ramps_[k];
    if (r.kind != Ramp::Kind::release) continue;
    r = {Ramp::Kind::engage, 0, std::max(r.t, 0.1), contacts_[k].f_desired};  // from the last step's f*
  }
}

bool FloatingTsid::switching() const {
  return std::any_of(ramps_.begin(), ramps_.end(), [](const Ramp& r) { return r.kind != Ramp::Kind::none; });
}

// (6.28)'s test for each set of contacts, at the Jacobians of the first step: whether a set
// constrains the robot sufficiently is its structure's, not the posture's (away from singularities).
void FloatingTsid::build_sufficiency_table() {
  const unsigned sets = 1u << contacts_.size();
  for (unsigned mask = 1; mask < sets; ++mask) {
    int k = 0;
    for (std::size_t i = 0; i < contacts_.size(); ++i)
      if (mask & (1u << i)) k += contacts_[i].dim();
    MatrixXd Jc(k, m_.nv);
    for (std::size_t i = 0, r = 0; i < contacts_.size(); ++i)
      if (mask & (1u << i))
        Jc.middleRows(static_cast<Eigen::Index>(r), contacts_[i].dim()) = contacts_[i].J, r += static_cast<std::size_t>(contacts_[i].dim());
    sufficiency_table_[mask] = sufficiently_constrained(Jc, n_);
  }
  table_built_ = true;
}

void FloatingTsid::update_contacts(const model::Model& m) {
  for (auto& c : contacts_) c.update(m, d_);
}

// q̈* (6.26): the hierarchy in the null space of J_cf, the posture q̈₀* last; the supports and the
// force-controlled contacts.
void FloatingTsid::desired_accelerations(const model::VectorX& q, const model::VectorX& v, Indices& support, Indices& forced) {
  const int nv = m_.nv;
  int k = 0;
  for (int i = 0; i < static_cast<int>(contacts_.size()); ++i) {
    const auto mode = contacts_[static_cast<std::size_t>(i)].mode;
    if (mode == Contact::Mode::support) support.push(i);
    if (mode == Contact::Mode::force) forced.push(i);
    if (mode != Contact::Mode::off) k += contacts_[static_cast<std::size_t>(i)].dim();
  }
  RowsMatrix Jcf(k, nv);
  RowsVector drift(k);
  int r = 0;
  for (const auto& c : contacts_) {
    if (c.mode == Contact::Mode::off) continue;
    Jcf.middleRows(r, c.dim()) = c.J;
    drift.segment(r, c.dim()) = c.drift;
    r += c.dim();
  }
  // N_p = I - U Uᵀ with U an orthonormal basis of the rows removed so far (J_cf's, then each
  // level's): products with N_p cost O(nv r), and N_p is never formed.
  DofMatrix U(nv, 0);
  qdd_.setZero(nv);
  if (k > 0) {
    // J_cf J_cfᵀ = L Lᵀ: U = J_cfᵀ L⁻ᵀ, J_cf⁺ = U L⁻¹ (full row rank, the usual case), else by SVD.
    RowsSquare JJt(k, k);
    JJt.noalias() = Jcf * Jcf.transpose();
    const Eigen::LLT<RowsSquare> llt(JJt);
    const auto& L = llt.matrixLLT();
    const double dmax = L.diagonal().cwiseAbs().maxCoeff(), dmin = L.diagonal().cwiseAbs().minCoeff();
    if (llt.info() == Eigen::Success && dmin > 1e-6 * dmax) {
      RowsMatrix LiJ = llt.matrixL().solve(Jcf);
      U = LiJ.transpose();
      RowsVector Lid = llt.matrixL().solve(drift);
      qdd_.noalias() = -U * Lid;
    } else {
      Eigen::JacobiSVD<RowsMatrix> svd(Jcf, Eigen::ComputeThinU | Eigen::ComputeThinV);
      svd.setThreshold(1e-10);
      const int rk = static_cast<int>(svd.rank());
      U = svd.matrixV().leftCols(rk);
      qdd_ = -(U * (svd.singularValues().head(rk).cwiseInverse().asDiagonal() * (svd.matrixU().leftCols(rk).transpose() * drift)));
    }
  }
  for (const auto& L : tasks_.levels()) {
    int rows = 0;
    for (const auto* t : L.tasks) rows += t->enabled ? t->dim() : 0;
    if (rows == 0) continue;
    LevelMatrix J(rows, nv);
    LevelVector e(rows);
    r = 0;
    for (const auto* t : L.tasks) {
      if (!t->enabled) continue;
      J.middleRows(r, t->dim()) = t->J;
      e.segment(r, t->dim()) = t->xdd - t->drift;
      r += t->dim();
    }
    // A = J N_p; A⁺ by the eigen-decomposition of A Aᵀ (rows x rows): damped for the step,
    // undamped for the projector (§6.4.1); A's row space (Aᵀ v / σ) joins U.
    LevelMatrix A = J;
    if (U.cols() > 0) {
      LevelMatrix JU(rows, U.cols());
      JU.noalias() = J * U;
      A.noalias() -= JU * U.transpose();
    }
    LevelSquare AAt(rows, rows);
    AAt.noalias() = A * A.transpose();
    const Eigen::SelfAdjointEigenSolver<LevelSquare> es(AAt);
    const LevelVector lam = es.eigenvalues().cwiseMax(0.0);
    double top = 0;  // lam's largest (a loop: GCC 12 with AVX2 warns of maxCoeff's packets)
    for (Eigen::Index i = 0; i < lam.size(); ++i) top = std::max(top, lam[i]);
    LevelVector y(rows);
    y.noalias() = J * qdd_;
    e -= y;
    y.noalias() = es.eigenvectors().transpose() * e;
    int keep = 0;
    for (int i = 0; i < rows; ++i) {
      const bool kept = lam[i] > 1e-12 * top && lam[i] > 1e-300;
      keep += kept;
      y[i] = damping > 0 ? y[i] / (lam[i] + damping * damping) : kept ? y[i] / lam[i] : 0.0;
    }
    LevelVector z(rows);
    z.noalias() = es.eigenvectors() * y;
    qdd_.noalias() += A.transpose() * z;
    const int c0 = static_cast<int>(U.cols());
    U.conservativeResize(nv, c0 + keep);
    for (int i = 0, j = c0; i < rows; ++i)
      if (lam[i] > 1e-12 * top && lam[i] > 1e-300) U.col(j++).noalias() = A.transpose() * es.eigenvectors().col(i) / std::sqrt(lam[i]);
  }
  if (PostureTask* p = tasks_.posture()) {
    const DofVector& qdd0 = p->desired(RobotState{q, v});
    qdd_ += qdd0;
    if (U.cols() > 0) {
      DofVector Utq(U.cols());
      Utq.noalias() = U.transpose() * qdd0;
      qdd_.noalias() -= U * Utq;
    }
  }
}

const model::VectorX& FloatingTsid::compute(const model::VectorX& q, const model::VectorX& v, double dt) {
  if (q.size() != m_.nq || v.size() != m_.nv) throw std::invalid_argument("FloatingTsid::compute: q or v has the wrong size");
  const int nv = m_.nv;
  model::forward_kinematics(m_, d_, q, v, d_.zero);
  const RobotState s{q, v};
  tasks_.update_tasks(m_, d_, s);
  update_contacts(m_);
  if (!table_built_) build_sufficiency_table();  // allocates: once

  // The release ramps: f* from f0 to zero.
  for (std::size_t i = 0; i < contacts_.size(); ++i)
    if (ramps_[i].kind == Ramp::Kind::release) {
      Ramp& r = ramps_[i];
      contacts_[i].f_desired = (1 - quintic(r.duration > 0 ? r.t / r.duration : 1)) * r.f0;
    }

  Indices support, forced;
  desired_accelerations(q, v, support, forced);

  // M q̈* + h, by one RNEA on the forward pass above (the tasks read d_ and move nothing).
  const DofVector b = model::rnea_at_kinematics(m_, d_, q, v, qdd_);
  auto minus_forced = [&](DofVector& bb, int except) {
    bb = b;
    for (int i : forced)
      if (i != except) bb.noalias() += contacts_[static_cast<std::size_t>(i)].J.transpose() * contacts_[static_cast<std::size_t>(i)].f_desired;
  };
  // The engage ramps: f* from f0 towards the force the contact takes as a support now.
  DofVector bf(nv);
  for (int i : forced) {
    Ramp& rp = ramps_[static_cast<std::size_t>(i)];
    if (rp.kind != Ramp::Kind::engage) continue;
    Indices with = support;
    with.push(i);
    const ContactVector f_prev = contacts_[static_cast<std::size_t>(i)].force;
    minus_forced(bf, i);
    distribute(with, bf, inequalities.enabled, tau_s_);
    const ContactVector f_support = contacts_[static_cast<std::size_t>(i)].force;
    const double sg = quintic(rp.duration > 0 ? rp.t / rp.duration : 1);
    contacts_[static_cast<std::size_t>(i)].f_desired = (1 - sg) * rp.f0 + sg * f_support;
    contacts_[static_cast<std::size_t>(i)].force = f_prev;
  }
  minus_forced(bf, -1);
  distribute(support, bf, inequalities.enabled, tau_);
  for (int i : forced) contacts_[static_cast<std::size_t>(i)].force = contacts_[static_cast<std::size_t>(i)].f_desired;
  for (auto& c : contacts_)
    if (c.mode == Contact::Mode::off) c.force.setZero();

  // Advance the ramps; an engage that has arrived makes its contact a support.
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    Ramp& rp = ramps_[i];
    if (rp.kind == Ramp::Kind::none) continue;
    if (rp.t >= rp.duration) {
      if (rp.kind == Ramp::Kind::engage) contacts_[i].mode = Contact::Mode::support;
      rp.kind = Ramp::Kind::none;
      continue;
    }
    rp.t += dt;
  }
  return tau_;
}

}  // namespace skinwbc::control

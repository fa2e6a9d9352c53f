#include "analytic/chain_dynamics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stratosat {

namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;
using Eigen::Vector4d;

Vec3 ToVec3(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

ChainDynamics::ChainDynamics(const Params& p, const ChainSpec& spec) : p_(p), spec_(spec) {
  n_ = spec.segments;
  if (n_ < 1 || n_ > kMaxChainSegments) {
    throw std::invalid_argument("ChainDynamics: segments " + std::to_string(n_) + " outside [1, " +
                                std::to_string(kMaxChainSegments) + "]");
  }
  for (double v : {spec.EA, spec.stretch_damping_ratio}) {
    if (!(v >= 0) || !std::isfinite(v)) {
      throw std::invalid_argument(
          "ChainDynamics: EA and the damping ratio must be finite and >= 0");
    }
  }
  if (spec.hinge_damping != 0) {
    throw std::invalid_argument(
        "ChainDynamics: the analytic chain has no hinge damping (mujoco/chain_sim.h has)");
  }
  k_ = spec.EA > 0 ? 3 : 2;
  L_ = p.l / n_;
  m_seg_ = p.m_T / n_;
  k_stretch_ = spec.EA > 0 ? spec.EA / L_ : 0.0;
  c_stretch_ = 2.0 * spec.stretch_damping_ratio * std::sqrt(k_stretch_ * m_seg_);
  seg_.resize(static_cast<size_t>(n_));
  node_.assign(static_cast<size_t>(n_) + 1, Vector3d::Zero());
  node_v_ = node_;
  force_ = node_;
  acc_ = node_;
  top_.assign(static_cast<size_t>(n_), Vector3d::Zero());
  top_v_ = top_;
  ftop_ = top_;
  acc_top_ = top_;
  st_.assign(static_cast<size_t>(n_), 0.0);
  std_ = st_;
  lu9_.resize(static_cast<size_t>(n_) + 1);
  b9_.resize(static_cast<size_t>(n_) + 1);
  x9_.resize(static_cast<size_t>(n_) + 1);
  U9_.resize(static_cast<size_t>(n_) + 1);
  Dp_.resize(static_cast<size_t>(n_) + 1);
  bp_.resize(static_cast<size_t>(n_) + 1);
  lu_.resize(static_cast<size_t>(n_) + 1);
  x_.resize(static_cast<size_t>(n_) + 1);
  joints_.resize(static_cast<size_t>(n_));
  r_B_.setZero();
  f_B_.setZero();
}

void ChainDynamics::SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  if (q.size() != size() || qd.size() != size()) {
    throw std::invalid_argument("ChainDynamics::SetState: state of size " +
                                std::to_string(q.size()) + ", the chain has " +
                                std::to_string(size()));
  }
  r_B_ = q.head<3>();
  node_[0].setZero();
  node_v_[0] = spec_.fixed_balloon ? Vector3d::Zero() : Vector3d(qd.head<3>());
  psi_dot_ = qd[PsiIndex()];
  f_B_.setZero();
  sail_moment_ = 0;
  for (Vector3d& f : force_) f.setZero();
  for (Vector3d& f : ftop_) f.setZero();
  Matrix3d R_parent = Matrix3d::Identity();
  Vector3d w_parent = Vector3d::Zero();  // the balloon translates only
  for (int i = 0; i < n_; ++i) {
    Segment& s = seg_[static_cast<size_t>(i)];
    const double a = q[AlphaIndex(i)], b = q[BetaIndex(i)];
    const double ad = qd[AlphaIndex(i)], bd = qd[BetaIndex(i)];
    const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
    // R_rel = R_y(-alpha) R_x(-beta)
    Matrix3d Ry, Rx;
    Ry << ca, 0, -sa, 0, 1, 0, sa, 0, ca;
    Rx << 1, 0, 0, 0, cb, sb, 0, -sb, cb;
    const Matrix3d R_rel = Ry * Rx;
    s.E = R_rel.transpose();
    s.R = R_parent * R_rel;
    s.cb = cb;
    s.sb = sb;
    // the hinges' angular velocity S q' and S' q' (chain_dynamics.h), segment coordinates
    s.wJ = Vector3d(-bd, -cb * ad, -sb * ad);
    s.cJ = Vector3d(0, ad * bd * sb, -ad * bd * cb);
    s.w = s.E * w_parent + s.wJ;
    // the rod's top o_i = node i + s_i R_i e_z, node i + 1 = o_i + L R_i e_z, and their velocities
    const size_t k = static_cast<size_t>(i);
    st_[k] = k_ == 3 ? q[StretchIndex(i)] : 0.0;
    std_[k] = k_ == 3 ? qd[StretchIndex(i)] : 0.0;
    top_[k] = node_[k] + st_[k] * s.R.col(2);
    top_v_[k] = node_v_[k] + s.R * (s.w.cross(Vector3d(0, 0, st_[k])) + Vector3d(0, 0, std_[k]));
    node_[k + 1] = top_[k] + L_ * s.R.col(2);
    node_v_[k + 1] = top_v_[k] + s.R * s.w.cross(Vector3d(0, 0, L_));
    R_parent = s.R;
    w_parent = s.w;
  }
}

Vec3 ChainDynamics::BalloonPosition() const { return ToVec3(r_B_); }
Vec3 ChainDynamics::BalloonVelocity() const { return ToVec3(node_v_[0]); }

Vec3 ChainDynamics::SegmentCentre(int i) const {
  const size_t k = static_cast<size_t>(i);
  return ToVec3(r_B_ + 0.5 * (top_[k] + node_[k + 1]));
}

Vec3 ChainDynamics::SegmentCentreVelocity(int i) const {
  const size_t k = static_cast<size_t>(i);
  return ToVec3(0.5 * (top_v_[k] + node_v_[k + 1]));
}

Vec3 ChainDynamics::SegmentAxis(int i) const {
  return ToVec3(seg_[static_cast<size_t>(i)].R.col(2));
}

double ChainDynamics::SegmentStretch(int i) const { return st_[static_cast<size_t>(i)]; }

Vec3 ChainDynamics::SailPoint() const { return ToVec3(r_B_ + node_.back()); }
Vec3 ChainDynamics::SailVelocity() const { return ToVec3(node_v_.back()); }

std::vector<Vec3> ChainDynamics::NodePositions() const {
  std::vector<Vec3> r;
  r.reserve(node_.size());
  r.push_back(ToVec3(r_B_));
  for (int i = 1; i < n_; ++i) r.push_back(ToVec3(r_B_ + top_[static_cast<size_t>(i)]));
  r.push_back(ToVec3(r_B_ + node_.back()));
  return r;
}

void ChainDynamics::AddBalloonForce(const Vec3& f) {
  f_B_ += ToEigen(f);
  force_.front() += ToEigen(f);
}

void ChainDynamics::AddSegmentForce(int i, const Vec3& f) {
  // at the centre: half of its work at each end (chain_dynamics.h)
  const size_t k = static_cast<size_t>(i);
  ftop_[k] += 0.5 * ToEigen(f);
  force_[k + 1] += 0.5 * ToEigen(f);
}

void ChainDynamics::AddSailForce(const Vec3& f) { force_.back() += ToEigen(f); }

double ChainDynamics::Solve(Eigen::VectorXd* qdd) {
  qdd->setZero(size());
  const double tension = k_ == 3 ? SolveExtensible(qdd) : SolveInextensible(qdd);
  JointAccelerations(qdd);
  (*qdd)[PsiIndex()] = sail_moment_ / p_.J_z;
  return tension;
}

double ChainDynamics::SolveInextensible(Eigen::VectorXd* qdd) {
  const int n = n_;
  const double m3 = m_seg_ / 3.0, m6 = m_seg_ / 6.0;
  const bool fixed = spec_.fixed_balloon;
  // the blocks of row i (chain_dynamics.h (C1)): L_i x_{i-1} + D_i x_i + U_i x_{i+1} = b_i
  auto unit = [&](int k) -> Vector3d { return seg_[static_cast<size_t>(k)].R.col(2); };
  auto D = [&](int i) {
    Matrix4d d = Matrix4d::Zero();
    if (i == 0 && fixed) {
      d.topLeftCorner<3, 3>().setIdentity();  // a_0 = 0
    } else {
      double m = (i > 0 ? m3 : 0.0) + (i < n ? m3 : 0.0);
      if (i == 0) m += p_.m_B + p_.m_added;
      if (i == n) m += p_.m_S;
      d.topLeftCorner<3, 3>() = m * Matrix3d::Identity();
    }
    if (i < n) {
      const Vector3d u = unit(i);
      if (!(i == 0 && fixed)) d.block<3, 1>(0, 3) = -u;
      d.block<1, 3>(3, 0) = -u.transpose();
    } else {
      d(3, 3) = 1;  // no rod below the sail: T_N = 0
    }
    return d;
  };
  auto U = [&](int i) {  // i < n
    Matrix4d u = Matrix4d::Zero();
    if (!(i == 0 && fixed)) u.topLeftCorner<3, 3>() = m6 * Matrix3d::Identity();
    u.block<1, 3>(3, 0) = unit(i).transpose();
    return u;
  };
  auto Lower = [&](int i) {  // i > 0: node i's coupling to a_{i-1} and T_{i-1}
    Matrix4d l = Matrix4d::Zero();
    l.topLeftCorner<3, 3>() = m6 * Matrix3d::Identity();
    l.block<3, 1>(0, 3) = unit(i - 1);
    return l;
  };
  auto b = [&](int i) {
    Vector4d v;
    // the node's forces, and those at the top of its rod below (the same point here)
    const size_t k = static_cast<size_t>(i);
    v.head<3>() = (i == 0 && fixed) ? Vector3d::Zero()
                                    : Vector3d(force_[k] + (i < n ? ftop_[k] : Vector3d::Zero()));
    if (i < n) {
      v[3] = -(node_v_[k + 1] - node_v_[k]).squaredNorm() / L_;
    } else {
      v[3] = 0;
    }
    return v;
  };
  // block Gaussian elimination down the chain, then back substitution
  std::vector<Eigen::PartialPivLU<Matrix4d>>& lu = lu_;
  std::vector<Vector4d>& x = x_;
  Dp_[0] = D(0);
  bp_[0] = b(0);
  lu[0].compute(Dp_[0]);
  for (int i = 1; i <= n; ++i) {
    const size_t k = static_cast<size_t>(i);
    // W = L_i D'^-1_{i-1} (the inverse of the 4 x 4 block from its pivoted LU)
    const Matrix4d W = Lower(i) * lu[k - 1].inverse();
    Dp_[k] = D(i) - W * U(i - 1);
    bp_[k] = b(i) - W * bp_[k - 1];
    lu[k].compute(Dp_[k]);
  }
  x[static_cast<size_t>(n)] = lu[static_cast<size_t>(n)].solve(bp_[static_cast<size_t>(n)]);
  for (int i = n - 1; i >= 0; --i) {
    const size_t k = static_cast<size_t>(i);
    x[k] = lu[k].solve(bp_[k] - U(i) * x[k + 1]);
  }
  for (size_t k = 0; k < x.size(); ++k) acc_[k] = x[k].head<3>();
  for (size_t k = 0; k < acc_top_.size(); ++k) acc_top_[k] = acc_[k];
  if (!fixed) qdd->head<3>() = acc_[0];
  // the tether's pull on the balloon: node 0's equation without the balloon's own part
  // (balloon: (m_B + m') a_0 = F_B + f; rod 0's share: m/3 a_0 + m/6 a_1 = F_0 - F_B + T_0 u_0 - f)
  const Vector3d f =
      (force_[0] + ftop_[0] - f_B_) + x[0][3] * unit(0) - m3 * acc_[0] - m6 * acc_[1];
  return f.norm();
}

void ChainDynamics::JointAccelerations(Eigen::VectorXd* qdd) const {
  Vector3d wd_parent = Vector3d::Zero();
  for (int i = 0; i < n_; ++i) {
    const size_t k = static_cast<size_t>(i);
    const Segment& s = seg_[k];
    const Vector3d u = s.R.col(2), w = s.R * s.w;
    const Vector3d g = (acc_[k + 1] - acc_top_[k]) / L_ - w.cross(w.cross(u));
    const Vector3d req = s.R.transpose() * u.cross(g);  // w'_i across the rod, segment axes
    const Vector3d base = s.E * wd_parent + s.cJ + s.w.cross(s.wJ);
    const double bdd = base.x() - req.x();
    const double add = (base.y() - req.y()) / s.cb;
    (*qdd)[AlphaIndex(i)] = add;
    (*qdd)[BetaIndex(i)] = bdd;
    wd_parent = base + add * Vector3d(0, -s.cb, -s.sb) + bdd * Vector3d(-1, 0, 0);
    if (k_ == 3) {
      // s'' = (o'' - node'') . e + 2 (o' - node') . e' - s |e'|^2 (chain_dynamics.h)
      const Vector3d ed = w.cross(u);
      (*qdd)[StretchIndex(i)] = (acc_top_[k] - acc_[k]).dot(u) +
                                2.0 * (top_v_[k] - node_v_[k]).dot(ed) - st_[k] * ed.squaredNorm();
    }
  }
}

double ChainDynamics::SolveExtensible(Eigen::VectorXd* qdd) {
  // blocks b = 0 (the balloon: a_0 in slots 0-2, six unused slots held at 0) and b = i + 1 (rod
  // i: a(o_i) 0-2, a(node i+1) 3-5, the multipliers of (C2) at node i 6-7, the tension T_i 8);
  // rows: L_b x_{b-1} + D_b x_b + U_b x_{b+1} = r_b, symmetric as [[M, -G^T], [-G, 0]]
  const int n = n_;
  const double m3 = m_seg_ / 3.0, m6 = m_seg_ / 6.0;
  const bool fixed = spec_.fixed_balloon;
  const Matrix3d I3 = Matrix3d::Identity();
  std::vector<JointRows>& J = joints_;  // (C2) at every node (chain_dynamics.h)
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const Segment& s = seg_[k];
    const Vector3d e = s.R.col(2);
    const Vector3d X = node_[k] - top_[k], Xd = node_v_[k] - top_v_[k];
    const Vector3d dd = node_v_[k + 1] - top_v_[k];
    for (int j = 0; j < 2; ++j) {
      const Vector3d b = s.R.col(j);
      J[k].gP[j] = e.cross(b);  // (d x b) / L with d = L e
      J[k].gN[j] = b.cross(X) / L_;
      J[k].gO[j] = -(J[k].gP[j] + J[k].gN[j]);
      J[k].rhs[j] = -b.dot(2.0 * Xd.cross(dd)) / L_;
    }
    J[k].spring = -(k_stretch_ * st_[k] + c_stretch_ * std_[k]);
  }
  auto P_slot = [](int b) { return b == 0 ? 0 : 3; };  // where block b holds its lowest node
  // forward elimination
  Matrix9 Dprev, Uprev;
  for (int b = 0; b <= n; ++b) {
    const size_t kb = static_cast<size_t>(b);
    Matrix9 D = Matrix9::Zero(), U = Matrix9::Zero(), L = Matrix9::Zero();
    Vector9 r = Vector9::Zero();
    if (b == 0) {
      if (fixed) {
        D.topLeftCorner<3, 3>() = I3;
      } else {
        D.topLeftCorner<3, 3>() = (p_.m_B + p_.m_added) * I3;
        r.head<3>() = force_[0] - J[0].spring * seg_[0].R.col(2);
      }
      D.bottomRightCorner<6, 6>().setIdentity();
    } else {
      const int i = b - 1;
      const size_t k = static_cast<size_t>(i);
      const Vector3d e = seg_[k].R.col(2);
      const JointRows& j = J[k];
      // o_i's and node i+1's masses (the rod's, the sail's at node N)
      D.block<3, 3>(0, 0) = m3 * I3;
      D.block<3, 3>(0, 3) = m6 * I3;
      D.block<3, 3>(3, 0) = m6 * I3;
      D.block<3, 3>(3, 3) = (m3 + (i == n - 1 ? p_.m_S : 0.0)) * I3;
      for (int c = 0; c < 2; ++c) {
        D.block<3, 1>(0, 6 + c) = -j.gO[c];
        D.block<3, 1>(3, 6 + c) = -j.gN[c];
        D.block<1, 3>(6 + c, 0) = -j.gO[c].transpose();
        D.block<1, 3>(6 + c, 3) = -j.gN[c].transpose();
        r[6 + c] = -j.rhs[c];
        // node i is in the block above (the balloon's slots 0-2, a rod's 3-5)
        L.block<1, 3>(6 + c, P_slot(b - 1)) = -j.gP[c].transpose();
      }
      D.block<3, 1>(0, 8) = e;  // -(-u) T
      D.block<3, 1>(3, 8) = -e;
      D.block<1, 3>(8, 0) = e.transpose();
      D.block<1, 3>(8, 3) = -e.transpose();
      r[8] = (node_v_[k + 1] - top_v_[k]).squaredNorm() / L_;  // -gamma_T
      r.head<3>() = ftop_[k] + j.spring * e;
      r.segment<3>(3) =
          force_[k + 1] - (i + 1 < n ? J[k + 1].spring : 0.0) *
                              (i + 1 < n ? Vector3d(seg_[k + 1].R.col(2)) : Vector3d::Zero());
    }
    if (b < n) {
      // the lowest node of block b takes the multipliers of joint b (the rod below)
      const JointRows& j = J[static_cast<size_t>(b)];
      if (!(b == 0 && fixed)) {
        for (int c = 0; c < 2; ++c) U.block<3, 1>(P_slot(b), 6 + c) = -j.gP[c];
      }
    }
    U9_[kb] = U;
    if (b > 0) {
      const Matrix9 W = L * lu9_[kb - 1].inverse();
      D -= W * U9_[kb - 1];
      r -= W * b9_[kb - 1];
    }
    b9_[kb] = r;
    lu9_[kb].compute(D);
  }
  // back substitution
  x9_[static_cast<size_t>(n)] = lu9_[static_cast<size_t>(n)].solve(b9_[static_cast<size_t>(n)]);
  for (int b = n - 1; b >= 0; --b) {
    const size_t kb = static_cast<size_t>(b);
    x9_[kb] = lu9_[kb].solve(b9_[kb] - U9_[kb] * x9_[kb + 1]);
  }
  acc_[0] = x9_[0].head<3>();
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    acc_top_[k] = x9_[k + 1].head<3>();
    acc_[k + 1] = x9_[k + 1].segment<3>(3);
  }
  if (!fixed) qdd->head<3>() = acc_[0];
  // the tether's pull on the balloon: the multipliers' forces at node 0 and the spring's reaction
  const JointRows& j0 = J[0];
  const Vector3d f = j0.gP[0] * x9_[1][6] + j0.gP[1] * x9_[1][7] - j0.spring * seg_[0].R.col(2);
  return f.norm();
}

double ChainDynamics::KineticEnergy() const {
  double t = 0.5 * (p_.m_B + p_.m_added) * node_v_[0].squaredNorm() +
             0.5 * p_.m_S * node_v_.back().squaredNorm() + 0.5 * p_.J_z * psi_dot_ * psi_dot_;
  for (int i = 0; i < n_; ++i) {
    const Vector3d& a = top_v_[static_cast<size_t>(i)];
    const Vector3d& b = node_v_[static_cast<size_t>(i) + 1];
    t += m_seg_ / 6.0 * (a.squaredNorm() + a.dot(b) + b.squaredNorm());
  }
  return t;
}

}  // namespace stratosat

#include "analytic/analytic_chain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "model/aero.h"
#include "model/tether_drag.h"

namespace stratosat {

AnalyticChain::AnalyticChain(const Params& p, const ChainSpec& spec, double timestep,
                             std::shared_ptr<const Air> air)
    : p_(p), spec_(spec), dyn_(p, spec), air_(std::move(air)), h_(timestep) {
  if (!(timestep > 0) || !std::isfinite(timestep)) {
    throw std::invalid_argument("AnalyticChain: timestep must be positive and finite");
  }
  if (!air_) throw std::invalid_argument("AnalyticChain: no air");
  const int n = dyn_.size();
  q_.setZero(n);
  qd_.setZero(n);
  q0_.setZero(n);
  v0_.setZero(n);
  kq_.setZero(n);
  kv_.setZero(n);
  qs_.setZero(n);
  vs_.setZero(n);
  acc_.setZero(n);
  State start;
  start.q[kZ] = -35000.0;
  SetStraightState(start);
}

void AnalyticChain::SetStraightState(const State& s, double t) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(dyn_.size()), qd = q;
  for (int i = 0; i < 3; ++i) {
    q[i] = s.q[i];
    qd[i] = spec_.fixed_balloon ? 0.0 : s.qd[i];
  }
  q[dyn_.AlphaIndex(0)] = s.q[kAlpha];
  q[dyn_.BetaIndex(0)] = s.q[kBeta];
  qd[dyn_.AlphaIndex(0)] = s.qd[kAlpha];
  qd[dyn_.BetaIndex(0)] = s.qd[kBeta];
  q[dyn_.PsiIndex()] = s.q[kPsi];
  qd[dyn_.PsiIndex()] = s.qd[kPsi];
  // an extensible tether at the hanging chain's static stretch (model/chain_spec.h, as ChainSim)
  for (int i = 0; i < dyn_.segments(); ++i) {
    if (dyn_.StretchIndex(i) >= 0) q[dyn_.StretchIndex(i)] = StaticStretch(p_, spec_, i);
  }
  SetState(q, qd, t);
}

void AnalyticChain::SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) {
  if (q.size() != dyn_.size() || qd.size() != dyn_.size()) {
    throw std::invalid_argument("AnalyticChain::SetState: wrong state size");
  }
  q_ = q;
  qd_ = qd;
  t0_ = t;
  steps_ = 0;
}

void AnalyticChain::Accelerations(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  double delta, Eigen::VectorXd* qdd, ChainReport* report) {
  dyn_.SetState(q, qd);
  const Vec3 r_B = dyn_.BalloonPosition(), v_B = dyn_.BalloonVelocity();
  const Vec3 r_S = dyn_.SailPoint(), v_S = dyn_.SailVelocity();
  const double psi = q[dyn_.PsiIndex()];
  const Vec3 r_T = {0.5 * (r_B[0] + r_S[0]), 0.5 * (r_B[1] + r_S[1]), 0.5 * (r_B[2] + r_S[2])};
  const Surroundings air = air_->AtBodies(t, r_B, r_T, r_S);
  // balloon
  if (!spec_.fixed_balloon) {
    Vec3 f{0, 0, 0};
    if (loads_ & kChainGravityBuoyancy) f[2] += p_.m_B * air.g_B - air.B;
    if (loads_ & kChainBodyAero) {
      const Vec3 A = BalloonDrag(p_, air, v_B);
      for (int i = 0; i < 3; ++i) f[i] += A[i];
    }
    dyn_.AddBalloonForce(f);
  }
  // segments
  const int n = dyn_.segments();
  const double L = dyn_.SegmentLength(), m_seg = dyn_.SegmentMass();
  Vec3 drag{0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const Vec3 r_i = dyn_.SegmentCentre(i);
    Vec3 f{0, 0, 0};
    if (loads_ & kChainGravityBuoyancy) {
      f[2] += m_seg * (n == 1 ? air.g_T : air_->GravityAt(t, r_i));
    }
    if (loads_ & kChainTetherDrag) {
      const Vec3 v = dyn_.SegmentCentreVelocity(i), wind = air_->WindAt(t, r_i);
      const Vec3 rel = {v[0] - wind[0], v[1] - wind[1], v[2] - wind[2]};
      const Vec3 fl = TetherDragPerLength(p_, air_->DensityAt(t, r_i), rel, dyn_.SegmentAxis(i));
      const double len = L + dyn_.SegmentStretch(i);  // the rod and its gap (as ChainSim)
      for (int c = 0; c < 3; ++c) {
        f[c] += len * fl[c];
        drag[c] += len * fl[c];
      }
    }
    dyn_.AddSegmentForce(i, f);
  }
  // sail: the forces at O_S and their vertical moment (analytic_chain.h)
  const AeroLoads a = ComputeAero(p_, air, v_B, v_S, psi, delta);
  {
    Vec3 f{0, 0, 0};
    double m_z = 0;
    const double sp = std::sin(psi), cp = std::cos(psi);
    if (loads_ & kChainGravityBuoyancy) f[2] += p_.m_S * air.g_S;
    if (loads_ & kChainBodyAero) {
      for (int c = 0; c < 3; ++c) f[c] += a.A_S[c];
      m_z += p_.x_OA * (-a.A_S[0] * sp + a.A_S[1] * cp);
    }
    if (loads_ & kChainRudder) {
      for (int c = 0; c < 3; ++c) f[c] += a.A_R[c];
      m_z += p_.x_OR * (-a.A_R[0] * sp + a.A_R[1] * cp);
    }
    dyn_.AddSailForce(f);
    dyn_.AddSailYawMoment(m_z);
  }
  const double tension = dyn_.Solve(qdd);
  if (report) {
    report->t = t;
    report->air = air;
    report->aero = a;
    report->tether_drag = drag;
    report->sail_P = r_S;
    report->top_tension = tension;
  }
}

void AnalyticChain::Step(double delta) {
  delta_ = std::clamp(delta, -p_.delta_max, p_.delta_max);
  const double h = h_, t = time();
  // the stages of ChainSim::Step (MuJoCo's mj_RungeKutta tableau): t, t + h/2, t + h/2, t + h
  const double c[3] = {0.5, 0.5, 1.0};
  const double w[4] = {1.0, 2.0, 2.0, 1.0};
  q0_ = q_;
  v0_ = qd_;
  kq_.setZero();
  kv_.setZero();
  qs_ = q_;
  vs_ = qd_;
  for (int s = 0; s < 4; ++s) {
    if (s > 0) {
      const double f = c[s - 1] * h;
      for (int i = 0; i < q_.size(); ++i) {
        const double vi = vs_[i], ai = acc_[i];
        qs_[i] = q0_[i] + f * vi;
        vs_[i] = v0_[i] + f * ai;
      }
    }
    Accelerations(s == 0 ? t : t + c[s - 1] * h, qs_, vs_, delta_, &acc_,
                  s == 0 ? &step_start_ : nullptr);
    for (int i = 0; i < q_.size(); ++i) {
      kq_[i] += w[s] * vs_[i];
      kv_[i] += w[s] * acc_[i];
    }
  }
  for (int i = 0; i < q_.size(); ++i) {
    q_[i] = q0_[i] + h / 6.0 * kq_[i];
    qd_[i] = v0_[i] + h / 6.0 * kv_[i];
  }
  ++steps_;
}

PlantKinematics AnalyticChain::Kinematics() {
  dyn_.SetState(q_, qd_);
  PlantKinematics k;
  k.r_B = dyn_.BalloonPosition();
  k.v_B = dyn_.BalloonVelocity();
  k.r_S = dyn_.SailPoint();
  k.v_S = dyn_.SailVelocity();
  k.psi = q_[dyn_.PsiIndex()];
  k.psi_dot = qd_[dyn_.PsiIndex()];
  return k;
}

std::vector<Vec3> AnalyticChain::NodePositions() {
  dyn_.SetState(q_, qd_);
  return dyn_.NodePositions();
}

ChainReport AnalyticChain::Report() {
  ChainReport r;
  Accelerations(time(), q_, qd_, delta_, &acc_, &r);
  return r;
}

double AnalyticChain::Energy() {
  dyn_.SetState(q_, qd_);
  // V = (B - W) z_B - sum_b m_b g_b (z_b - z_B), Table 1's constants (ChainSim::Energy)
  const Vec3 r_B = dyn_.BalloonPosition();
  double v = (p_.B - p_.Weight()) * r_B[2];
  for (int i = 0; i < dyn_.segments(); ++i) {
    v -= dyn_.SegmentMass() * p_.g_T * (dyn_.SegmentCentre(i)[2] - r_B[2]);
  }
  v -= p_.m_S * p_.g_S * (dyn_.SailPoint()[2] - r_B[2]);
  return dyn_.KineticEnergy() + v;
}

}  // namespace stratosat

// The O(N) analytic chain dynamics (analytic/chain_dynamics.h) against MuJoCo's own forward
// dynamics of the same chain (mujoco/chain_mjcf.h), against the rigid Lagrange model for one
// segment, and its top tension against the momentum balance of everything below the balloon.
#include "analytic/chain_dynamics.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>

#include "analytic/lagrange_model.h"
#include "model/frames.h"
#include "mujoco/chain_mjcf.h"
#include "mujoco/mjcf_builder.h"
#include "mujoco/mjcf_load.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

// a bent, moving chain: every coordinate away from zero, rates of the paper's order
void BentState(const ChainDynamics& c, Eigen::VectorXd* q, Eigen::VectorXd* qd) {
  *q = Eigen::VectorXd::Zero(c.size());
  *qd = Eigen::VectorXd::Zero(c.size());
  (*q)[0] = 120;
  (*q)[1] = 1000;
  (*q)[2] = -35000;
  (*qd)[0] = 30;
  (*qd)[1] = -2;
  (*qd)[2] = 0.5;
  for (int i = 0; i < c.segments(); ++i) {
    (*q)[c.AlphaIndex(i)] = 0.05 * std::sin(1.0 + i);
    (*q)[c.BetaIndex(i)] = 0.04 * std::cos(2.0 + 3 * i);
    (*qd)[c.AlphaIndex(i)] = 1e-3 * std::cos(0.5 + i);
    (*qd)[c.BetaIndex(i)] = -2e-3 * std::sin(0.3 + 2 * i);
    if (c.StretchIndex(i) >= 0) {
      (*q)[c.StretchIndex(i)] = 10.0 + i;
      (*qd)[c.StretchIndex(i)] = 0.1 * std::sin(i);
    }
  }
  (*q)[c.PsiIndex()] = 0.3;
  (*qd)[c.PsiIndex()] = 0.01;
}

// the forces both sides apply (paper frame): on the balloon, on each segment's centre, on O_S and
// the sail's vertical moment
Vec3 BalloonForce() { return {15.0, -40.0, -300.0}; }
Vec3 SegmentForce(int i) { return {3.0 + i, -1.0 + 0.5 * i, 11.0}; }
Vec3 SailForce() { return {120.0, 80.0, 880.0}; }
constexpr double kSailMoment = 35.0;

struct Compared {
  double worst = 0, scale = 0;
};

// MuJoCo's qacc of the chain's dofs and the analytic q'' at the same state under the same loads
Compared CompareWithMujoco(const ChainSpec& spec) {
  const Params& p = PaperParams();
  ChainDynamics c(p, spec);
  Eigen::VectorXd q, qd, qdd;
  BentState(c, &q, &qd);
  if (spec.fixed_balloon) qd.head<3>().setZero();
  c.SetState(q, qd);
  c.AddBalloonForce(BalloonForce());
  for (int i = 0; i < spec.segments; ++i) c.AddSegmentForce(i, SegmentForce(i));
  c.AddSailForce(SailForce());
  c.AddSailYawMoment(kSailMoment);
  c.Solve(&qdd);

  ModelPtr m = LoadMjcfText(BuildChainMjcf(p, spec), "chain");
  DataPtr d(mj_makeData(m.get()));
  auto jnt = [&](const std::string& name) {
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, name.c_str());
    EXPECT_GE(j, 0) << name;
    return j;
  };
  // the chain's coordinates are MuJoCo's joints (nq = nv: hinges and slides)
  std::vector<std::pair<int, int>> map;  // (analytic index, MuJoCo dof)
  if (!spec.fixed_balloon) {
    map.push_back({0, m->jnt_dofadr[jnt(mjcf_names::kBalloonX)]});
    map.push_back({1, m->jnt_dofadr[jnt(mjcf_names::kBalloonY)]});
    map.push_back({2, m->jnt_dofadr[jnt(mjcf_names::kBalloonZ)]});
  }
  for (int i = 0; i < spec.segments; ++i) {
    map.push_back({c.AlphaIndex(i), m->jnt_dofadr[jnt(ChainJointName(i, "alpha"))]});
    map.push_back({c.BetaIndex(i), m->jnt_dofadr[jnt(ChainJointName(i, "beta"))]});
    if (c.StretchIndex(i) >= 0) {
      map.push_back({c.StretchIndex(i), m->jnt_dofadr[jnt(ChainJointName(i, "stretch"))]});
    }
  }
  for (auto [a, dof] : map) {
    d->qpos[dof] = q[a];
    d->qvel[dof] = qd[a];
  }
  // the sail level with heading psi, turning about the vertical at psi' (chain_mjcf.h): the
  // gimbal's angles undo the last segment's tilt, its rates cancel the segment's horizontal spin
  const int lb = jnt(mjcf_names::kLevelBeta), la = jnt(mjcf_names::kLevelAlpha);
  const int yaw = jnt(mjcf_names::kYaw);
  const int last = mj_name2id(m.get(), mjOBJ_BODY, ChainSegmentName(spec.segments - 1).c_str());
  const int sail = mj_name2id(m.get(), mjOBJ_BODY, mjcf_names::kSail);
  mj_kinematics(m.get(), d.get());
  const mjtNum* R = d->xmat + 9 * last;
  const double u[3] = {R[6], R[7], R[8]};  // R^T (0, 0, 1): the world's up in the segment's axes
  // R_x(lb) R_y(-la) (0, 0, 1) = (-sin la, -sin lb cos la, cos lb cos la) = u (MuJoCo local axes:
  // the level hinges turn about (1, 0, 0) and (0, -1, 0), chain_mjcf.cc)
  d->qpos[m->jnt_qposadr[la]] = -std::asin(u[0]);
  d->qpos[m->jnt_qposadr[lb]] = std::atan2(-u[1], u[2]);
  mj_kinematics(m.get(), d.get());
  {
    const mjtNum* Rs = d->xmat + 9 * sail;
    double x_P[3];
    const double x_W[3] = {Rs[0], Rs[3], Rs[6]};
    WorldToPaper(x_W, x_P);
    d->qpos[m->jnt_qposadr[yaw]] = q[c.PsiIndex()] - std::atan2(x_P[1], x_P[0]);
  }
  mj_forward(m.get(), d.get());
  {
    // omega_sail = omega_last + lb' a_lb + la' a_la + yaw' a_yaw = psi' e_z(paper), world axes
    mjtNum vel[6];
    mj_objectVelocity(m.get(), d.get(), mjOBJ_BODY, last, vel, 0);
    Eigen::Matrix3d A;
    const int js[3] = {lb, la, yaw};
    for (int k = 0; k < 3; ++k) {
      for (int r = 0; r < 3; ++r) A(r, k) = d->xaxis[3 * js[k] + r];
    }
    const Eigen::Vector3d target =
        Eigen::Vector3d(0, 0, -qd[c.PsiIndex()]) - Eigen::Vector3d(vel[0], vel[1], vel[2]);
    const Eigen::Vector3d rates = A.partialPivLu().solve(target);
    for (int k = 0; k < 3; ++k) d->qvel[m->jnt_dofadr[js[k]]] = rates[k];
  }
  mj_forward(m.get(), d.get());
  // the same loads as generalized forces
  mju_zero(d->qfrc_applied, m->nv);
  auto apply = [&](int body, const Vec3& f_P, const mjtNum* point) {
    mjtNum f[3], torque[3] = {0, 0, 0}, pt[3] = {point[0], point[1], point[2]};
    PaperToWorld(f_P.data(), f);
    mj_applyFT(m.get(), d.get(), f, torque, pt, body, d->qfrc_applied);
  };
  const int balloon = mj_name2id(m.get(), mjOBJ_BODY, mjcf_names::kBalloon);
  if (!spec.fixed_balloon) apply(balloon, BalloonForce(), d->xpos + 3 * balloon);
  for (int i = 0; i < spec.segments; ++i) {
    const int b = mj_name2id(m.get(), mjOBJ_BODY, ChainSegmentName(i).c_str());
    apply(b, SegmentForce(i), d->xipos + 3 * b);
  }
  apply(sail, SailForce(), d->xpos + 3 * sail);
  {
    mjtNum f[3] = {0, 0, 0}, torque[3], pt[3];
    const double t_P[3] = {0, 0, kSailMoment};
    PaperToWorld(t_P, torque);
    mju_copy3(pt, d->xpos + 3 * sail);
    mj_applyFT(m.get(), d.get(), f, torque, pt, sail, d->qfrc_applied);
  }
  mj_forward(m.get(), d.get());
  Compared out;
  for (auto [a, dof] : map) {
    out.worst = std::max(out.worst, std::fabs(qdd[a] - d->qacc[dof]));
    out.scale = std::max(out.scale, std::fabs(d->qacc[dof]));
  }
  // the heading's acceleration: the sail's angular acceleration about the vertical
  mj_rnePostConstraint(m.get(), d.get());
  mjtNum acc[6];
  mj_objectAcceleration(m.get(), d.get(), mjOBJ_BODY, sail, acc, 0);
  out.worst = std::max(out.worst, std::fabs(qdd[c.PsiIndex()] - (-acc[2])));
  return out;
}

TEST(ChainDynamics, AccelerationsMatchMujoco) {
  for (int n : {1, 2, 7, 20, 40, 80}) {
    for (double EA : {0.0, 7.85e4}) {
      for (bool fixed : {false, true}) {
        ChainSpec spec;
        spec.segments = n;
        spec.EA = EA;
        spec.stretch_damping_ratio = 0.1;
        spec.fixed_balloon = fixed;
        const Compared c = CompareWithMujoco(spec);
        std::printf(
            "N = %2d, EA %.3g, %s balloon: max |q''_analytic - qacc_MuJoCo| %.3g (scale %.3g)\n", n,
            EA, fixed ? "fixed" : "free", c.worst, c.scale);
        // two independent computations of the same equations, O(N) here and MuJoCo's dense mass
        // matrix, formed about the tree's centre of mass 15 km away with entries of 1e12 kg m^2;
        // MuJoCo's segments also have an axial inertia (1.4e-5 kg m^2, 2e-11 of their inertia
        // across) that these thin rods lack. Measured, inextensible with the balloon fixed: 2e-16
        // at every N (the bound: an absolute floor of 1e-15 rad/s^2, the rounding of accelerations
        // of order 1e-2). Otherwise the gap grows with N: balloon free, inextensible, 3e-14,
        // 9e-11, 1.1e-9, 7e-9 of the scale at N = 7, 20, 40, 80; extensible (the slides 10-90 m
        // open), 5e-14, 1e-11, 4e-10, 8e-9. The bound leaves a factor 6 at N = 80; which side
        // loses these digits was not established (both conserve energy to 1e-8 over 2000 s).
        const double bound = fixed && EA == 0 ? 1e-15 + 1e-12 * c.scale : 5e-8 * c.scale;
        EXPECT_LT(c.worst, bound) << "N " << n << " EA " << EA << " fixed " << fixed;
        EXPECT_GT(c.scale, 1e-6);  // the loads do accelerate the chain
      }
    }
  }
}

TEST(ChainDynamics, OneSegmentIsTheRigidLagrangeModel) {
  // N = 1 in the paper's loads: the same q'' as the independently derived rigid model
  // (lagrange_model.h), whose equations the paper's errata state
  const Params& p = PaperParams();
  ChainDynamics c(p, ChainSpec{});
  LagrangeModel rigid(p);
  Vec6 q6, qd6;
  q6 << 50, 1000, -35000, 0.2, -0.15, 0.4;
  qd6 << 30, -1, 0.2, 1e-3, -2e-3, 0.02;
  Eigen::VectorXd q(c.size()), qd(c.size()), qdd;
  q << q6[0], q6[1], q6[2], q6[3], q6[4], q6[5];
  qd << qd6[0], qd6[1], qd6[2], qd6[3], qd6[4], qd6[5];
  const double delta = 0.05;
  const Surroundings air = PaperSurroundings(p);
  const AeroLoads a = rigid.Aero(q6, qd6, delta, air);
  c.SetState(q, qd);
  c.AddBalloonForce({a.A_B[0], a.A_B[1], p.m_B * air.g_B - air.B});
  c.AddSegmentForce(0, {0, 0, p.m_T * air.g_T});
  c.AddSailForce({a.A_S[0] + a.A_R[0], a.A_S[1] + a.A_R[1], p.m_S * air.g_S});
  const double sp = std::sin(q6[kPsi]), cp = std::cos(q6[kPsi]);
  c.AddSailYawMoment(p.x_OA * (-a.A_S[0] * sp + a.A_S[1] * cp) +
                     p.x_OR * (-a.A_R[0] * sp + a.A_R[1] * cp));
  c.Solve(&qdd);
  const Vec6 ref = rigid.Acceleration(q6, qd6, delta, air);
  double worst = 0;
  for (int i = 0; i < 6; ++i) worst = std::max(worst, std::fabs(qdd[i] - ref[i]));
  std::printf("N = 1 against the Lagrange model: max |dq''| %.3g (largest %.3g)\n", worst,
              ref.cwiseAbs().maxCoeff());
  for (int i = 0; i < 6; ++i) {
    // rounding of two different algorithms on terms up to 1e4 (forces) over inertias up to 1e10
    EXPECT_NEAR(qdd[i], ref[i], 1e-11 + 1e-10 * std::fabs(ref[i])) << i;
  }
}

TEST(ChainDynamics, TopTensionIsTheMomentumBalanceBelowTheBalloon) {
  // the tension from the articulated-body force f_0 = I^A_0 a_0 + p^A_0 against an independent
  // figure: sum of m_b a_b of the segments' and sail's centres of mass, minus their external forces,
  // the accelerations by central differences of the centres' velocities along q' and q''
  const Params& p = PaperParams();
  ChainSpec spec;
  spec.segments = 5;
  ChainDynamics c(p, spec);
  Eigen::VectorXd q, qd, qdd;
  BentState(c, &q, &qd);
  c.SetState(q, qd);
  c.AddBalloonForce(BalloonForce());
  Eigen::Vector3d ext = Eigen::Vector3d::Zero();
  for (int i = 0; i < spec.segments; ++i) {
    c.AddSegmentForce(i, SegmentForce(i));
    ext += Eigen::Vector3d(SegmentForce(i)[0], SegmentForce(i)[1], SegmentForce(i)[2]);
  }
  c.AddSailForce(SailForce());
  ext += Eigen::Vector3d(SailForce()[0], SailForce()[1], SailForce()[2]);
  const double tension = c.Solve(&qdd);
  const double h = 1e-3;  // s: truncation h^2 a''' ~ 1e-8 N, rounding 1e-16 v / h ~ 1e-12
  auto momentum = [&](double dt) {
    ChainDynamics e(p, spec);
    e.SetState(q + dt * qd + 0.5 * dt * dt * qdd, qd + dt * qdd);
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int i = 0; i < spec.segments; ++i) {
      const Vec3 v = e.SegmentCentreVelocity(i);
      m += e.SegmentMass() * Eigen::Vector3d(v[0], v[1], v[2]);
    }
    const Vec3 v = e.SailVelocity();
    m += p.m_S * Eigen::Vector3d(v[0], v[1], v[2]);
    return m;
  };
  const Eigen::Vector3d pull = (momentum(h) - momentum(-h)) / (2 * h) - ext;
  std::printf("top tension %.9f N, momentum balance %.9f N\n", tension, pull.norm());
  // the difference quotient's truncation of q(t) to second order: O(h^2) of the jerk's momentum
  EXPECT_NEAR(tension, pull.norm(), 1e-5 * tension);
}

TEST(ChainDynamics, RejectsBadSpecsAndStates) {
  const Params& p = PaperParams();
  ChainSpec s;
  s.segments = 0;
  EXPECT_THROW(ChainDynamics(p, s), std::invalid_argument);
  s.segments = kMaxChainSegments + 1;
  EXPECT_THROW(ChainDynamics(p, s), std::invalid_argument);
  s.segments = 2;
  s.hinge_damping = 1.0;  // MuJoCo's chain only
  EXPECT_THROW(ChainDynamics(p, s), std::invalid_argument);
  s.hinge_damping = 0;
  s.EA = -1;
  EXPECT_THROW(ChainDynamics(p, s), std::invalid_argument);
  s.EA = std::nan("");
  EXPECT_THROW(ChainDynamics(p, s), std::invalid_argument);
  s.EA = 0;
  ChainDynamics c(p, s);
  EXPECT_THROW(c.SetState(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}

}  // namespace
}  // namespace stratosat

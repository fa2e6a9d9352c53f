// The segmented tether's MJCF (mujoco/chain_mjcf.h): it loads in MuJoCo for any N, has the
// segments' masses and inertias, and N = 1 has the rigid model's mass matrix.
#include "mujoco/chain_mjcf.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <stdexcept>

#include "mujoco/engine_sim.h"
#include "mujoco/mjcf_builder.h"
#include "mujoco/mjcf_load.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

TEST(ChainMjcf, LoadsForAnyNumberOfSegments) {
  const Params& p = PaperParams();
  for (int n : {1, 2, 5, 20, 80}) {
    for (double EA : {0.0, 7.85e4}) {
      ChainSpec spec;
      spec.segments = n;
      spec.EA = EA;
      spec.stretch_damping_ratio = 0.1;
      ModelPtr m = LoadMjcfText(BuildChainMjcf(p, spec), "chain");
      const int per = EA > 0 ? 3 : 2;
      EXPECT_EQ(m->nv, 3 + per * n + 3) << n;
      // no constraint: the sail's gimbal is free (chain_mjcf.h)
      EXPECT_EQ(m->neq, 0);
      EXPECT_EQ(m->ntendon, 0);
      // total mass: balloon, tether, sail (the yaw body's 1e-9 kg included), to rounding
      double mass = 0;
      for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
      EXPECT_NEAR(mass, p.m_B + p.m_T + p.m_S, 1e-9);
      const int seg = mj_name2id(m.get(), mjOBJ_BODY, ChainSegmentName(n - 1).c_str());
      ASSERT_GE(seg, 0);
      const double L = p.l / n;
      EXPECT_DOUBLE_EQ(m->body_mass[seg], p.m_T / n);
      EXPECT_DOUBLE_EQ(m->body_inertia[3 * seg], p.m_T / n * L * L / 12);
      if (EA > 0) {
        const int j = mj_name2id(m.get(), mjOBJ_JOINT, ChainJointName(0, "stretch").c_str());
        ASSERT_GE(j, 0);
        EXPECT_DOUBLE_EQ(m->jnt_stiffness[j], EA / L);
      }
    }
  }
}

TEST(ChainMjcf, OneSegmentHasTheRigidMassMatrix) {
  const Params& p = PaperParams();
  ModelPtr chain = LoadMjcfText(BuildChainMjcf(p, ChainSpec{}), "chain");
  ModelPtr rigid = LoadMjcfText(BuildMjcf(p), "rigid");
  ASSERT_EQ(chain->nv, rigid->nv);
  DataPtr dc(mj_makeData(chain.get())), dr(mj_makeData(rigid.get()));
  // the same joints in the same order (chain_mjcf.h): the same qpos means the same state
  const double q[8] = {10, 1000, -35000, 0.3, -0.2, -0.2, 0.3, 0.5};
  for (int i = 0; i < 8; ++i) dc->qpos[i] = dr->qpos[i] = q[i];
  mj_forward(chain.get(), dc.get());
  mj_forward(rigid.get(), dr.get());
  Eigen::Matrix<double, 8, 8> Mc, Mr;
  mj_fullM(chain.get(), Mc.data(), dc->qM);
  mj_fullM(rigid.get(), Mr.data(), dr->qM);
  // same bodies, masses and axes, but for the gimbal's inertia: J_z about every axis in the rigid
  // model, 1e-9 kg m^2 in the chain (chain_mjcf.cc says why). A spherical inertia J adds J a_i.a_j
  // to M_ij for every pair of hinges i, j that turn it (world axes a: MuJoCo's cdof), so
  // Mr - Mc = (J_z - 1e-9) a_i.a_j over tether_alpha, tether_beta and the two level hinges
  const int gimbal = mj_name2id(rigid.get(), mjOBJ_BODY, "sail_gimbal");
  ASSERT_GE(gimbal, 0);
  Eigen::Matrix<double, 8, 8> expected = Eigen::Matrix<double, 8, 8>::Zero();
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      // dofs whose motion turns the gimbal: its own and its ancestors' hinges
      auto turns = [&](int dof) {
        for (int b = gimbal; b > 0; b = rigid->body_parentid[b]) {
          if (rigid->dof_bodyid[dof] == b)
            return rigid->jnt_type[rigid->dof_jntid[dof]] == mjJNT_HINGE;
        }
        return false;
      };
      if (!turns(i) || !turns(j)) continue;
      const mjtNum* ai = dr->cdof + 6 * i;
      const mjtNum* aj = dr->cdof + 6 * j;
      expected(i, j) = (p.J_z - 1e-9) * (ai[0] * aj[0] + ai[1] * aj[1] + ai[2] * aj[2]);
    }
  }
  ASSERT_GT(expected.cwiseAbs().maxCoeff(), 100.0);  // the difference is there, J_z = 226.9
  // the rest equal to rounding of the largest entry (1.5e12 kg m^2)
  EXPECT_LT((Mr - Mc - expected).cwiseAbs().maxCoeff(), 1e-13 * Mr.cwiseAbs().maxCoeff());
}

TEST(ChainMjcf, RejectsBadSpecs) {
  const Params& p = PaperParams();
  ChainSpec s;
  s.segments = 0;
  EXPECT_THROW(BuildChainMjcf(p, s), std::invalid_argument);
  s.segments = kMaxChainSegments + 1;
  EXPECT_THROW(BuildChainMjcf(p, s), std::invalid_argument);
  s.segments = 3;
  s.EA = -1;
  EXPECT_THROW(BuildChainMjcf(p, s), std::invalid_argument);
  s.EA = std::nan("");
  EXPECT_THROW(BuildChainMjcf(p, s), std::invalid_argument);
}

}  // namespace
}  // namespace stratosat

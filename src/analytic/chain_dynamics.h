// Analytic forward dynamics of the segmented tether in O(N), in the paper frame (x east, y south,
// z down), independent of MuJoCo (mujoco/chain_sim.h is the engine it validates).
//
// Coordinates: those of mujoco/chain_mjcf.h's inextensible chain,
//   q = [x, y, z, alpha_0, beta_0, ..., alpha_{N-1}, beta_{N-1}, psi]
//   x, y, z      the balloon's tether point r_B = node 0 (three slides, the added mass m' on each)
//   alpha_i      segment i's hinge about the paper's -y axis of the segment above (for seg0: of
//                the balloon, whose axes are the paper's), then
//   beta_i       its hinge about the paper's -x axis so turned: R_i = R_{i-1} R_y(-alpha_i)
//                R_x(-beta_i); segment i runs from node i to node i+1 = node i + L R_i e_z, and
//                for one segment e = R e_z = (-sin a cos b, sin b, cos a cos b), the rigid model's
//   psi          the sail's heading about the paper's z (down), from east toward south
//
// The mechanics (derived here). Segment i is a thin uniform rigid rod of mass m = m_T / N between
// nodes a and b: its velocity along it is linear, v(s) = (1 - s) v_a + s v_b, so its kinetic
// energy is m/6 (|v_a|^2 + v_a . v_b + |v_b|^2) (the inertia m L^2 / 12 across it; the axial
// inertia of a thin rod is nil: MuJoCo's segments carry m r^2 / 2 = 1.4e-5 kg m^2 along, 2e-11 of
// their inertia across) and a force at its centre does the work of half of it at each end. The
// balloon (m_B + m') is a point at node 0, the sail's mass m_S a point at node N, and the sail
// turns about the vertical only (chain_mjcf.h: on its free gimbal it stays level), so its yaw is
// its own equation J_z psi'' = M_z. With the node accelerations a_i and the rods' tensions T_k as
// unknowns (u_k the unit vector of rod k, from node k to k+1), the equations are
//   node i:  m_i,i-1 a_{i-1} + m_ii a_i + m_i,i+1 a_{i+1} - T_i u_i + T_{i-1} u_{i-1} = F_i     (C1)
//            m_ii = m/3 per rod at the node (+ m_B + m' at node 0, + m_S at node N), m_i,i+1 = m/6
//   rod k:   u_k . (a_{k+1} - a_k) = -|v_{k+1} - v_k|^2 / L   (the length held, differentiated twice)
// a symmetric block-tridiagonal system in x_i = (a_i, T_i) (4 x 4 blocks), solved by block
// Gaussian elimination (the block Thomas algorithm) in O(N). Unlike the articulated-body
// algorithm, whose articulated inertias of a long hanging chain come from differences of terms of
// size m d^2 (d up to 15 km) and lose digits at every segment (measured: its accelerations off by
// 1e-8 at N = 20 and unstable at N = 40), this system has only the masses, the unit vectors and the
// velocities' squares in it.
// The joint coordinates' accelerations follow from the nodes': rod i's angular acceleration
// across it from (a_{i+1} - a_i) / L = w' x u + w x (w x u), and the hinges' rates in segment i's
// axes (Featherstone, Rigid Body Dynamics Algorithms, 2008, (7.x): w'_i = E w'_{i-1} + S q_i'' +
// S' q_i' + w_i x S q_i') with S = [(0, -cos b, -sin b), (-1, 0, 0)] and
// S' q' = alpha' beta' (0, sin b, -cos b): its two components across the rod give alpha_i'' and
// beta_i'', its component along the rod (the twist the two hinges impose) follows.
// The tether's pull on the balloon is f = (m_B + m') a_0 - F_B; its magnitude is the top tension.
#ifndef STRATOSAT_ANALYTIC_CHAIN_DYNAMICS_H_
#define STRATOSAT_ANALYTIC_CHAIN_DYNAMICS_H_

#include <Eigen/Dense>
#include <vector>

#include "model/chain_spec.h"
#include "model/frames.h"
#include "model/params.h"

namespace stratosat {

class ChainDynamics {
 public:
  // throws std::invalid_argument for segments outside [1, kMaxChainSegments], an extensible
  // tether (EA > 0) or hinge damping (this model has neither: mujoco/chain_sim.h does)
  ChainDynamics(const Params& p, const ChainSpec& spec);

  int segments() const { return n_; }
  int size() const { return 3 + 2 * n_ + 1; }  // the coordinates q
  int AlphaIndex(int i) const { return 3 + 2 * i; }
  int BetaIndex(int i) const { return 3 + 2 * i + 1; }
  int PsiIndex() const { return 3 + 2 * n_; }
  double SegmentLength() const { return L_; }  // L = l / N [m]
  double SegmentMass() const { return m_seg_; }

  // the kinematics at the state (q, q'), which every query below reads; the loads are cleared
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

  // kinematics at the state, paper frame
  Vec3 BalloonPosition() const;
  Vec3 BalloonVelocity() const;
  Vec3 SegmentCentre(int i) const;          // [m]
  Vec3 SegmentCentreVelocity(int i) const;  // [m/s]
  Vec3 SegmentAxis(int i) const;            // R_i e_z, from its top toward its lower end
  Vec3 SailPoint() const;                   // O_S = node N
  Vec3 SailVelocity() const;
  // the nodes r_B = node 0, ..., O_S = node N (as ChainSim::NodePositions)
  std::vector<Vec3> NodePositions() const;

  // external loads at the state (paper frame): a force on the balloon at r_B, on segment i at its
  // centre, on the sail's mass at O_S, and the sail's vertical moment about O_S [N m]
  void AddBalloonForce(const Vec3& f);
  void AddSegmentForce(int i, const Vec3& f);
  void AddSailForce(const Vec3& f);
  void AddSailYawMoment(double m_z) { sail_moment_ += m_z; }

  // q'' at the state under the loads; returns the top tension [N]
  double Solve(Eigen::VectorXd* qdd);

  // kinetic energy at the state, with the balloon's added mass [J]
  double KineticEnergy() const;

 private:
  struct Segment {
    Eigen::Matrix3d R;      // segment to paper frame
    Eigen::Matrix3d E;      // parent to segment coordinates, R_rel^T
    Eigen::Vector3d w;      // angular velocity, segment coordinates
    Eigen::Vector3d wJ;     // the hinges' part S q', segment coordinates
    Eigen::Vector3d cJ;     // S' q', segment coordinates
    double cb = 1, sb = 0;  // cos beta_i, sin beta_i
  };
  Params p_;
  ChainSpec spec_;
  int n_ = 1;
  double L_ = 0, m_seg_ = 0;
  std::vector<Segment> seg_;
  std::vector<Eigen::Vector3d> node_, node_v_;  // nodes relative to r_B, and their velocities
  std::vector<Eigen::Vector3d> force_;          // at the nodes
  Eigen::Vector3d r_B_, f_B_;
  double psi_dot_ = 0, sail_moment_ = 0;
  // the block-tridiagonal solve's scratch
  std::vector<Eigen::Matrix4d> Dp_;
  std::vector<Eigen::Vector4d> bp_, x_;
  std::vector<Eigen::PartialPivLU<Eigen::Matrix4d>> lu_;
  std::vector<Eigen::Vector3d> acc_;
};

}  // namespace stratosat

#endif  // STRATOSAT_ANALYTIC_CHAIN_DYNAMICS_H_

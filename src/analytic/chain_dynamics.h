// Analytic forward dynamics of the segmented tether in O(N), in the paper frame (x east, y south,
// z down), independent of MuJoCo (mujoco/chain_sim.h is the engine it validates).
//
// Coordinates: those of mujoco/chain_mjcf.h's chain,
//   q = [x, y, z, alpha_0, beta_0 (, s_0), ..., alpha_{N-1}, beta_{N-1} (, s_{N-1}), psi]
//   x, y, z      the balloon's tether point r_B = node 0 (three slides, the added mass m' on each)
//   alpha_i      segment i's hinge about the paper's -y axis of the segment above (for seg0: of
//                the balloon, whose axes are the paper's), then
//   beta_i       its hinge about the paper's -x axis so turned: R_i = R_{i-1} R_y(-alpha_i)
//                R_x(-beta_i); segment i runs from node i to node i+1 = node i + L R_i e_z, and
//                for one segment e = R e_z = (-sin a cos b, sin b, cos a cos b), the rigid model's
//   s_i          (with EA > 0) the slide along segment i's axis after its hinges: the rod's top o_i
//                is s_i below node i, o_i = node i + s_i R_i e_z, its lower end node i+1 = o_i +
//                L R_i e_z; spring -k s_i and damper -c s_i' (k = EA / L, c = 2 zeta sqrt(k m))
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
// With stretch (EA > 0) the rod's top o_i is a point of its own: the unknowns of rod i are the
// accelerations of o_i and node i+1, its tension T_i and the two multipliers that keep node i on
// the rod's line (the hinges at node i and the slide after them). That constraint is
// C = ((node i - o_i) x (node i+1 - o_i)) / L = 0 across the rod (two components b_j . C, b_j the
// rod's x and y axes); differentiated twice,
//   b_j . (A x d + X x D) / L = -b_j . (2 X' x d') / L,  X = node i - o_i, d = node i+1 - o_i,
//   A = X'', D = d''                                                                        (C2)
// whose coefficients are (d x b_j) / L on node i, (b_j x X) / L on node i+1 and minus their sum on
// o_i. The spring's force -(k s + c s') R_i e_z acts on the rod (at o_i) and its reaction on node i,
// with s = (o_i - node i) . e, s' = (o_i' - node i') . e. Blocks of 9 unknowns per rod (o_i, node
// i+1, two multipliers, T_i), block-tridiagonal again, and
//   s'' = (o_i'' - node i'') . e + 2 (o_i' - node i') . e' - s |e'|^2.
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
  // throws std::invalid_argument for segments outside [1, kMaxChainSegments], EA or the damping
  // ratio negative or not finite, or hinge damping (this model has none: mujoco/chain_sim.h does)
  ChainDynamics(const Params& p, const ChainSpec& spec);

  int segments() const { return n_; }
  int size() const { return 3 + k_ * n_ + 1; }  // the coordinates q
  int AlphaIndex(int i) const { return 3 + k_ * i; }
  int BetaIndex(int i) const { return 3 + k_ * i + 1; }
  int StretchIndex(int i) const { return k_ == 3 ? 3 + k_ * i + 2 : -1; }  // -1: inextensible
  int PsiIndex() const { return 3 + k_ * n_; }
  double SegmentLength() const { return L_; }  // L = l / N, the rod's [m]
  double SegmentMass() const { return m_seg_; }
  double StretchStiffness() const { return k_stretch_; }  // EA / L [N/m] (0: inextensible)

  // the kinematics at the state (q, q'), which every query below reads; the loads are cleared
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

  // kinematics at the state, paper frame
  Vec3 BalloonPosition() const;
  Vec3 BalloonVelocity() const;
  Vec3 SegmentCentre(int i) const;          // [m]
  Vec3 SegmentCentreVelocity(int i) const;  // [m/s]
  Vec3 SegmentAxis(int i) const;            // R_i e_z, from its top toward its lower end
  double SegmentStretch(int i) const;       // s_i [m] (0 when inextensible)
  Vec3 SailPoint() const;                   // O_S = node N
  Vec3 SailVelocity() const;
  // as ChainSim::NodePositions: r_B, the rods' tops o_1 .. o_{N-1}, O_S = node N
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
  int n_ = 1, k_ = 2;
  double L_ = 0, m_seg_ = 0, k_stretch_ = 0, c_stretch_ = 0;
  double SolveInextensible(Eigen::VectorXd* qdd);
  double SolveExtensible(Eigen::VectorXd* qdd);
  // the hinges' (and slides') accelerations from the rods' ends' (chain_dynamics.h)
  void JointAccelerations(Eigen::VectorXd* qdd) const;
  std::vector<Segment> seg_;
  std::vector<Eigen::Vector3d> node_, node_v_;  // nodes relative to r_B, and their velocities
  std::vector<Eigen::Vector3d> top_, top_v_;    // the rods' tops o_i (= node i when inextensible)
  std::vector<double> st_, std_;                // s_i, s_i'
  std::vector<Eigen::Vector3d> force_, ftop_;   // at the nodes, at the rods' tops
  std::vector<Eigen::Vector3d> acc_top_;        // the tops' accelerations
  Eigen::Vector3d r_B_, f_B_;
  double psi_dot_ = 0, sail_moment_ = 0;
  // the block-tridiagonal solve's scratch
  std::vector<Eigen::Matrix4d> Dp_;
  std::vector<Eigen::Vector4d> bp_, x_;
  std::vector<Eigen::PartialPivLU<Eigen::Matrix4d>> lu_;
  using Matrix9 = Eigen::Matrix<double, 9, 9>;
  using Vector9 = Eigen::Matrix<double, 9, 1>;
  std::vector<Eigen::PartialPivLU<Matrix9>> lu9_;
  std::vector<Vector9> b9_, x9_;
  std::vector<Matrix9> U9_;
  // per node i of an extensible chain: the coefficients of (C2) and its right side, and the
  // spring's force on rod i along e_i (its reaction on node i)
  struct JointRows {
    Eigen::Vector3d gP[2], gO[2], gN[2];
    double rhs[2] = {0, 0};
    double spring = 0;
  };
  std::vector<JointRows> joints_;
  std::vector<Eigen::Vector3d> acc_;
};

}  // namespace stratosat

#endif  // STRATOSAT_ANALYTIC_CHAIN_DYNAMICS_H_

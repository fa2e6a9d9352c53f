#include "mujoco/chain_sim.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "env/environment.h"
#include "model/aero.h"
#include "model/frames.h"
#include "model/tether_drag.h"
#include "mujoco/mjcf_builder.h"

namespace stratosat {

namespace {

int Need(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error("ChainSim: generated model lacks " + name);
  return id;
}

}  // namespace

ChainSim::ChainSim(const Params& p, const ChainSpec& spec, double timestep) : p_(p), spec_(spec) {
  if (!(timestep > 0) || !std::isfinite(timestep)) {
    throw std::invalid_argument("ChainSim: timestep must be positive and finite");
  }
  m_ = LoadMjcfText(BuildChainMjcf(p, spec), "generated chain MJCF");
  m_->opt.timestep = timestep;
  d_.reset(mj_makeData(m_.get()));
  using namespace mjcf_names;
  const mjModel* m = m_.get();
  body_balloon_ = Need(m, mjOBJ_BODY, kBalloon);
  body_gimbal_ = Need(m, mjOBJ_BODY, kSailGimbal);
  body_sail_mass_ = Need(m, mjOBJ_BODY, kSailMass);
  body_sail_ = Need(m, mjOBJ_BODY, kSail);
  if (!spec.fixed_balloon) {
    const char* names[3] = {kBalloonX, kBalloonY, kBalloonZ};
    for (int i = 0; i < 3; ++i) dof_balloon_[i] = m->jnt_dofadr[Need(m, mjOBJ_JOINT, names[i])];
  }
  for (int i = 0; i < spec.segments; ++i) {
    body_seg_.push_back(Need(m, mjOBJ_BODY, ChainSegmentName(i)));
    const int a = Need(m, mjOBJ_JOINT, ChainJointName(i, "alpha"));
    const int b = Need(m, mjOBJ_JOINT, ChainJointName(i, "beta"));
    qpos_alpha_.push_back(m->jnt_qposadr[a]);
    qpos_beta_.push_back(m->jnt_qposadr[b]);
    dof_alpha_.push_back(m->jnt_dofadr[a]);
    dof_beta_.push_back(m->jnt_dofadr[b]);
    const int s = mj_name2id(m, mjOBJ_JOINT, ChainJointName(i, "stretch").c_str());
    dof_stretch_.push_back(s < 0 ? -1 : m->jnt_dofadr[s]);
  }
  const int la = Need(m, mjOBJ_JOINT, kLevelAlpha), lb = Need(m, mjOBJ_JOINT, kLevelBeta);
  const int yaw = Need(m, mjOBJ_JOINT, kYaw);
  qpos_level_alpha_ = m->jnt_qposadr[la];
  qpos_level_beta_ = m->jnt_qposadr[lb];
  dof_level_alpha_ = m->jnt_dofadr[la];
  dof_level_beta_ = m->jnt_dofadr[lb];
  qpos_yaw_ = m->jnt_qposadr[yaw];
  dof_yaw_ = m->jnt_dofadr[yaw];
  actuator_ = Need(m, mjOBJ_ACTUATOR, kRudder);
  w_.resize(static_cast<size_t>(m->nbody));
  const size_t nq = static_cast<size_t>(m->nq), nv = static_cast<size_t>(m->nv);
  q0_.resize(nq);
  v0_.resize(nv);
  ka_.resize(nv);
  kv_.resize(nv);
  State start;
  start.q[kZ] = -35000.0;
  SetAir(Environment::Paper(p, start));
  SetStraightState(start);
}

void ChainSim::SetAir(std::shared_ptr<const Air> air) {
  if (!air) throw std::invalid_argument("ChainSim::SetAir: no air");
  air_ = std::move(air);
}

void ChainSim::SetPolicy(RudderPolicy* policy, int control_every) {
  policy_ = policy;
  control_every_ = control_every < 1 ? 1 : control_every;
}

void ChainSim::SetDelta(double delta) {
  policy_ = nullptr;
  d_->ctrl[actuator_] = delta;
}

double ChainSim::Delta() const {
  return mju_clip(d_->ctrl[actuator_], m_->actuator_ctrlrange[2 * actuator_],
                  m_->actuator_ctrlrange[2 * actuator_ + 1]);
}

void ChainSim::SetStraightState(const State& s, double t) {
  mjData* d = d_.get();
  mju_zero(d->qpos, m_->nq);
  mju_zero(d->qvel, m_->nv);
  for (int i = 0; i < 3; ++i) {
    if (dof_balloon_[i] < 0) continue;
    d->qpos[m_->jnt_qposadr[m_->dof_jntid[dof_balloon_[i]]]] = s.q[i];
    d->qvel[dof_balloon_[i]] = s.qd[i];
  }
  d->qpos[qpos_alpha_[0]] = s.q[kAlpha];
  d->qpos[qpos_beta_[0]] = s.q[kBeta];
  d->qvel[dof_alpha_[0]] = s.qd[kAlpha];
  d->qvel[dof_beta_[0]] = s.qd[kBeta];
  // the level hinges follow the sums of the relative angles (chain_mjcf.h)
  d->qpos[qpos_level_alpha_] = s.q[kAlpha];
  d->qpos[qpos_level_beta_] = s.q[kBeta];
  d->qvel[dof_level_alpha_] = s.qd[kAlpha];
  d->qvel[dof_level_beta_] = s.qd[kBeta];
  d->qpos[qpos_yaw_] = s.q[kPsi];
  d->qvel[dof_yaw_] = s.qd[kPsi];
  // an extensible tether starts at the static stretch of the hanging chain (model/chain_spec.h)
  for (int i = 0; i < spec_.segments; ++i) {
    const int ds = dof_stretch_[static_cast<size_t>(i)];
    if (ds >= 0) d->qpos[m_->jnt_qposadr[m_->dof_jntid[ds]]] = StaticStretch(p_, spec_, i);
  }
  mju_zero(d->qacc_warmstart, m_->nv);
  t0_ = t;
  steps_ = 0;
  d->time = t;
}

void ChainSim::AddForce(int b, const double f_W[3], const double p_W[3]) {
  // moment about the tree's reference point c (MuJoCo's com-based frame: subtree_com of the root)
  const mjtNum* c = d_->subtree_com + 3 * m_->body_rootid[b];
  const double r[3] = {p_W[0] - c[0], p_W[1] - c[1], p_W[2] - c[2]};
  double rf[3];
  mju_cross(rf, r, f_W);
  Wrench& w = w_[static_cast<size_t>(b)];
  for (int i = 0; i < 3; ++i) {
    w.tau[i] += rf[i];
    w.f[i] += f_W[i];
  }
}

void ChainSim::WrenchesToQfrc(mjtNum* qfrc) {
  // subtree sums (a body's parent has a smaller id), then the power of each dof's unit motion
  // cdof = [angular; linear] at c against [moment about c; force]
  for (int b = m_->nbody - 1; b > 0; --b) {
    const int parent = m_->body_parentid[b];
    if (parent <= 0) continue;
    for (int i = 0; i < 3; ++i) {
      w_[static_cast<size_t>(parent)].tau[i] += w_[static_cast<size_t>(b)].tau[i];
      w_[static_cast<size_t>(parent)].f[i] += w_[static_cast<size_t>(b)].f[i];
    }
  }
  for (int j = 0; j < m_->nv; ++j) {
    const Wrench& w = w_[static_cast<size_t>(m_->dof_bodyid[j])];
    const mjtNum* cd = d_->cdof + 6 * j;
    qfrc[j] += cd[0] * w.tau[0] + cd[1] * w.tau[1] + cd[2] * w.tau[2] + cd[3] * w.f[0] +
               cd[4] * w.f[1] + cd[5] * w.f[2];
  }
}

void ChainSim::AddWrenchForTest(int b, const double f[3], const double p[3], mjtNum* qfrc) {
  for (Wrench& w : w_) w = Wrench{};
  AddForce(b, f, p);
  WrenchesToQfrc(qfrc);
}

PlantKinematics ChainSim::ReadKinematics() const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  PlantKinematics k;
  WorldToPaper(d->xpos + 3 * body_balloon_, k.r_B.data());
  for (int i = 0; i < 3; ++i) k.v_B[i] = dof_balloon_[i] < 0 ? 0.0 : d->qvel[dof_balloon_[i]];
  WorldToPaper(d->xpos + 3 * body_sail_, k.r_S.data());
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, body_sail_, vel, 0);
  WorldToPaper(vel + 3, k.v_S.data());
  // heading of the sail's x axis, continued from the yaw hinge's angle (no wrap at +-pi)
  const mjtNum* R = d->xmat + 9 * body_sail_;
  const double x_W[3] = {R[0], R[3], R[6]};
  double x_P[3], w_P[3];
  WorldToPaper(x_W, x_P);
  const double hinge = d->qpos[qpos_yaw_];
  const double heading = std::atan2(x_P[1], x_P[0]);
  k.psi = hinge + std::remainder(heading - hinge, 2.0 * M_PI);
  WorldToPaper(vel, w_P);
  k.psi_dot = w_P[2];  // about the paper's downward z: psi > 0 from east toward south
  return k;
}

void ChainSim::ApplyLoads(mjtNum* qfrc) {
  const mjModel* m = m_.get();
  mjData* d = d_.get();
  const double t = d->time;
  for (Wrench& w : w_) w = Wrench{};
  const PlantKinematics k = ReadKinematics();
  const Vec3 r_T = {0.5 * (k.r_B[0] + k.r_S[0]), 0.5 * (k.r_B[1] + k.r_S[1]),
                    0.5 * (k.r_B[2] + k.r_S[2])};
  const Surroundings air = air_->AtBodies(t, k.r_B, r_T, k.r_S);
  last_air_ = air;
  last_drag_ = {0, 0, 0};
  auto force_P = [&](int b, const Vec3& f_P, const mjtNum* p_W) {
    double f_W[3];
    PaperToWorld(f_P.data(), f_W);
    AddForce(b, f_W, p_W);
  };
  // balloon (nothing when it is welded to the world: the world takes its loads)
  if (!spec_.fixed_balloon) {
    Vec3 f{0, 0, 0};
    if (loads_ & kChainGravityBuoyancy) f[2] += p_.m_B * air.g_B - air.B;
    if (loads_ & kChainBodyAero) {
      const Vec3 A = BalloonDrag(p_, air, k.v_B);
      for (int i = 0; i < 3; ++i) f[i] += A[i];
    }
    force_P(body_balloon_, f, d->xpos + 3 * body_balloon_);
  }
  // segments
  const int n = spec_.segments;
  const double L = p_.l / n, m_seg = p_.m_T / n;
  for (int i = 0; i < n; ++i) {
    const int b = body_seg_[static_cast<size_t>(i)];
    Vec3 r_i;
    WorldToPaper(d->xipos + 3 * b, r_i.data());
    Vec3 f{0, 0, 0};
    if (loads_ & kChainGravityBuoyancy) {
      // N = 1: the rigid model's gravity at the rod's centre, the same point as r_T
      const double g = n == 1 ? air.g_T : air_->GravityAt(t, r_i);
      f[2] += m_seg * g;
    }
    mjtNum vel[6];
    Vec3 v{0, 0, 0};
    if ((loads_ & kChainTetherDrag) || relax_ > 0) {
      mj_objectVelocity(m, d, mjOBJ_BODY, b, vel, 0);
      WorldToPaper(vel + 3, v.data());
    }
    if (relax_ > 0) {
      for (int c = 0; c < 3; ++c) f[c] -= relax_ * m_seg * v[c];
    }
    if (loads_ & kChainTetherDrag) {
      Vec3 e;
      const mjtNum* R = d->xmat + 9 * b;
      const double e_W[3] = {-R[2], -R[5], -R[8]};  // the segment runs along its local -z
      WorldToPaper(e_W, e.data());
      const Vec3 wind = air_->WindAt(t, r_i);
      const Vec3 rel = {v[0] - wind[0], v[1] - wind[1], v[2] - wind[2]};
      const int ds = dof_stretch_[static_cast<size_t>(i)];
      const double len = L + (ds < 0 ? 0.0 : d->qpos[m->jnt_qposadr[m->dof_jntid[ds]]]);
      const Vec3 fl = TetherDragPerLength(p_, air_->DensityAt(t, r_i), rel, e);
      for (int c = 0; c < 3; ++c) {
        f[c] += len * fl[c];
        last_drag_[c] += len * fl[c];
      }
    }
    force_P(b, f, d->xipos + 3 * b);
  }
  // sail: one wrench at O_S on the yaw body (force_callbacks.cc's ApplySailLoads): the force sum,
  // and of the moment of each force about O_S (its offset in the sail frame rotated by the sail's
  // orientation) only the vertical part; the horizontal moments the paper's level sail never feels
  // (chain_mjcf.h)
  {
    const int sail = body_sail_;
    double f_sum[3] = {0, 0, 0}, tau[3] = {0, 0, 0};
    auto add = [&](const Vec3& f_P, double x, double z) {
      mjtNum f[3], r[3], local[3], rf[3];
      PaperToWorld(f_P.data(), f);
      const double off_S[3] = {x, 0.0, z};
      PaperToWorld(off_S, local);
      mju_rotVecMat(r, local, d->xmat + 9 * sail);
      mju_cross(rf, r, f);
      mju_addTo3(f_sum, f);
      mju_addTo3(tau, rf);
    };
    if (loads_ & kChainGravityBuoyancy) add({0, 0, p_.m_S * air.g_S}, 0.0, p_.z_OC);
    if (relax_ > 0)
      add({-relax_ * p_.m_S * k.v_S[0], -relax_ * p_.m_S * k.v_S[1], -relax_ * p_.m_S * k.v_S[2]},
          0.0, p_.z_OC);
    if (loads_ & (kChainBodyAero | kChainRudder)) {
      const AeroLoads a = ComputeAero(p_, air, k.v_B, k.v_S, k.psi, Delta());
      last_aero_ = a;
      if (loads_ & kChainBodyAero) add(a.A_S, p_.x_OA, p_.z_OA);
      if (loads_ & kChainRudder) add(a.A_R, p_.x_OR, p_.z_OR);
    }
    AddForce(sail, f_sum, d->xpos + 3 * sail);
    w_[static_cast<size_t>(sail)].tau[2] += tau[2];  // a pure moment: the same about any point
  }
  // the external force on everything below the balloon, before the subtree sums
  below_force_W_ = {0, 0, 0};
  for (int b = 0; b < m->nbody; ++b) {
    if (b == 0 || b == body_balloon_) continue;
    for (int i = 0; i < 3; ++i) below_force_W_[i] += w_[static_cast<size_t>(b)].f[i];
  }
  WrenchesToQfrc(qfrc);
}

void ChainSim::Eval(double t, bool control_due) {
  const mjModel* m = m_.get();
  mjData* d = d_.get();
  d->time = t;
  mj_fwdPosition(m, d);
  mj_fwdVelocity(m, d);
  if (control_due && policy_) {
    d->ctrl[actuator_] = policy_->Update(t, ChordObservation(ReadKinematics()));
  }
  mju_zero(d->qfrc_applied, m->nv);
  ApplyLoads(d->qfrc_applied);
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
}

void ChainSim::Step() {
  const mjModel* m = m_.get();
  mjData* d = d_.get();
  const int nq = m->nq, nv = m->nv;
  const double h = m->opt.timestep, t = time();
  // only hinges and slides: qpos and qvel share their indices (nq = nv)
  mju_copy(q0_.data(), d->qpos, nq);
  mju_copy(v0_.data(), d->qvel, nv);
  mju_zero(ka_.data(), nv);
  mju_zero(kv_.data(), nv);
  const double c[3] = {0.5, 0.5, 1.0};       // stage offsets
  const double w[4] = {1.0, 2.0, 2.0, 1.0};  // RK4 weights (sum 6)
  try {
    for (int s = 0; s < 4; ++s) {
      if (s > 0) {
        for (int i = 0; i < nv; ++i) {
          const double vi = d->qvel[i], ai = d->qacc[i];
          d->qpos[i] = q0_[static_cast<size_t>(i)] + c[s - 1] * h * vi;
          d->qvel[i] = v0_[static_cast<size_t>(i)] + c[s - 1] * h * ai;
        }
      }
      Eval(s == 0 ? t : t + c[s - 1] * h, s == 0 && steps_ % control_every_ == 0);
      for (int i = 0; i < nv; ++i) {
        kv_[static_cast<size_t>(i)] += w[s] * d->qvel[i];
        ka_[static_cast<size_t>(i)] += w[s] * d->qacc[i];
      }
      mju_copy(d->qacc_warmstart, d->qacc, nv);
      if (s == 0) step_start_ = StageReport();
    }
  } catch (...) {
    // the policy or a load threw at a stage: back to the state before the step
    mju_copy(d->qpos, q0_.data(), nq);
    mju_copy(d->qvel, v0_.data(), nv);
    d->time = t;
    throw;
  }
  for (int i = 0; i < nv; ++i) {
    d->qpos[i] = q0_[static_cast<size_t>(i)] + h / 6.0 * kv_[static_cast<size_t>(i)];
    d->qvel[i] = v0_[static_cast<size_t>(i)] + h / 6.0 * ka_[static_cast<size_t>(i)];
  }
  ++steps_;
  d->time = time();
}

void ChainSim::EvalCurrent() {
  const double ctrl = d_->ctrl[actuator_];
  Eval(time(), false);
  d_->ctrl[actuator_] = ctrl;
}

PlantKinematics ChainSim::Kinematics() {
  mj_fwdPosition(m_.get(), d_.get());
  mj_fwdVelocity(m_.get(), d_.get());
  return ReadKinematics();
}

State ChainSim::Observe() { return ChordObservation(Kinematics()); }

ChainReport ChainSim::Report() {
  EvalCurrent();
  return StageReport();
}

std::vector<Vec3> ChainSim::NodePositions() {
  mj_kinematics(m_.get(), d_.get());
  std::vector<Vec3> r;
  Vec3 x;
  WorldToPaper(d_->xpos + 3 * body_balloon_, x.data());
  r.push_back(x);
  for (size_t i = 1; i < body_seg_.size(); ++i) {
    WorldToPaper(d_->xpos + 3 * body_seg_[i], x.data());
    r.push_back(x);
  }
  WorldToPaper(d_->xpos + 3 * body_sail_, x.data());
  r.push_back(x);
  return r;
}

Vec3 ChainSim::SailPosition() { return NodePositions().back(); }

double ChainSim::TopTension() {
  EvalCurrent();
  return StageReport().top_tension;
}

ChainReport ChainSim::StageReport() {
  // momentum balance of everything below the balloon: the tether's pull on it is
  // sum_b m_b a_b - F_ext (world frame), its magnitude the top tension
  ChainReport r;
  r.t = d_->time;
  mj_rnePostConstraint(m_.get(), d_.get());
  double T[3] = {0, 0, 0};
  for (int b = 1; b < m_->nbody; ++b) {
    if (b == body_balloon_) continue;
    mjtNum acc[6];
    mj_objectAcceleration(m_.get(), d_.get(), mjOBJ_BODY, b, acc, 0);
    for (int i = 0; i < 3; ++i) T[i] += m_->body_mass[b] * acc[3 + i];
  }
  for (int i = 0; i < 3; ++i) T[i] -= below_force_W_[i];
  r.top_tension = std::sqrt(T[0] * T[0] + T[1] * T[1] + T[2] * T[2]);
  r.air = last_air_;
  if (loads_ & (kChainBodyAero | kChainRudder)) {
    r.aero = last_aero_;
  } else {
    const PlantKinematics k = ReadKinematics();
    r.aero = ComputeAero(p_, last_air_, k.v_B, k.v_S, k.psi, Delta());
  }
  r.tether_drag = last_drag_;
  WorldToPaper(d_->xpos + 3 * body_sail_, r.sail_P.data());
  return r;
}

double ChainSim::Energy() {
  const mjModel* m = m_.get();
  mjData* d = d_.get();
  mj_fwdPosition(m, d);
  std::vector<mjtNum> M(static_cast<size_t>(m->nv) * static_cast<size_t>(m->nv)), Mv(m->nv);
  mj_fullM(m, M.data(), d->qM);
  double ke = 0;
  for (int i = 0; i < m->nv; ++i) {
    for (int j = 0; j < m->nv; ++j)
      ke += 0.5 * d->qvel[i] * M[static_cast<size_t>(i * m->nv + j)] * d->qvel[j];
  }
  // paper z of each body's centre of mass relative to the balloon's (no cancellation of m g z at
  // 35 km): V = (B - W) z_B - sum_b m_b g_b (z_b - z_B)
  auto z_rel = [&](int b) {
    double r_W[3], r_P[3];
    for (int i = 0; i < 3; ++i) r_W[i] = d->xipos[3 * b + i] - d->xipos[3 * body_balloon_ + i];
    WorldToPaper(r_W, r_P);
    return r_P[2];
  };
  double z_B[3];
  WorldToPaper(d->xipos + 3 * body_balloon_, z_B);
  double pe = (p_.B - p_.Weight()) * z_B[2];
  for (int b : body_seg_) pe -= m->body_mass[b] * p_.g_T * z_rel(b);
  pe -= (m->body_mass[body_sail_mass_] + m->body_mass[body_gimbal_] + m->body_mass[body_sail_]) *
        p_.g_S * z_rel(body_gimbal_);
  return ke + pe;
}

double ChainSim::MaxLevelTilt() {
  mj_kinematics(m_.get(), d_.get());
  const mjtNum* R = d_->xmat + 9 * body_sail_;
  return std::acos(std::fmax(-1.0, std::fmin(1.0, R[8])));
}

}  // namespace stratosat

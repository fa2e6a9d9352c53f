#include "render/analytic_display.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "control/observation.h"
#include "model/frames.h"
#include "mujoco/chain_mjcf.h"
#include "mujoco/mjcf_builder.h"
#include "mujoco/mjcf_check.h"
#include "render/chain_display.h"

namespace stratosat {

namespace {

int Need(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error("AnalyticChainDisplay: the chain's model lacks " + name);
  return id;
}

}  // namespace

AnalyticChainDisplay::AnalyticChainDisplay(const Params& p, const ChainSpec& spec)
    : segments_(spec.segments) {
  if (spec.fixed_balloon) {
    throw std::invalid_argument("AnalyticChainDisplay: the balloon must be free");
  }
  per_segment_ = spec.EA > 0 ? 3 : 2;
  const ModelPtr chain = LoadMjcfText(BuildChainMjcf(p, spec), "generated chain MJCF");
  model_ = ChainDisplayModel(p, spec, chain.get());
  data_.reset(mj_makeData(model_.get()));
  const mjModel* m = model_.get();
  using namespace mjcf_names;
  std::vector<int> joints = {Need(m, mjOBJ_JOINT, kBalloonX), Need(m, mjOBJ_JOINT, kBalloonY),
                             Need(m, mjOBJ_JOINT, kBalloonZ)};
  for (int i = 0; i < segments_; ++i) {
    joints.push_back(Need(m, mjOBJ_JOINT, ChainJointName(i, "alpha")));
    joints.push_back(Need(m, mjOBJ_JOINT, ChainJointName(i, "beta")));
    if (per_segment_ == 3) joints.push_back(Need(m, mjOBJ_JOINT, ChainJointName(i, "stretch")));
  }
  for (int j : joints) {
    qpos_of_.push_back(m->jnt_qposadr[j]);
    dof_of_.push_back(m->jnt_dofadr[j]);
  }
  jnt_level_alpha_ = Need(m, mjOBJ_JOINT, kLevelAlpha);
  jnt_level_beta_ = Need(m, mjOBJ_JOINT, kLevelBeta);
  jnt_yaw_ = Need(m, mjOBJ_JOINT, kYaw);
  body_last_ = Need(m, mjOBJ_BODY, ChainSegmentName(segments_ - 1));
  body_sail_ = Need(m, mjOBJ_BODY, kSail);
  actuator_ = Need(m, mjOBJ_ACTUATOR, mjcf_names::kRudder);
  // every dof is one of these or the sail's three hinges
  if (m->nq != m->nv || m->nv != static_cast<int>(joints.size()) + 3) {
    throw std::logic_error("AnalyticChainDisplay: the chain's model has joints this file lacks");
  }
}

void AnalyticChainDisplay::SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t,
                                    double delta) {
  const int n = 3 + per_segment_ * segments_ + 1;  // chain_dynamics.h's coordinates
  if (q.size() != n || qd.size() != n) {
    throw std::invalid_argument("AnalyticChainDisplay::SetState: wrong state size");
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (size_t k = 0; k < qpos_of_.size(); ++k) {
    d->qpos[qpos_of_[k]] = q[static_cast<Eigen::Index>(k)];
    d->qvel[dof_of_[k]] = qd[static_cast<Eigen::Index>(k)];
  }
  const int qa = m->jnt_qposadr[jnt_level_alpha_], qb = m->jnt_qposadr[jnt_level_beta_];
  const int qy = m->jnt_qposadr[jnt_yaw_];
  d->qpos[qa] = d->qpos[qb] = d->qpos[qy] = 0;
  const int js[3] = {jnt_level_beta_, jnt_level_alpha_, jnt_yaw_};
  for (int j : js) d->qvel[m->jnt_dofadr[j]] = 0;
  // (D1): the level hinges from the last segment's tilt (they do not move the segment)
  mj_kinematics(m, d);
  const mjtNum* R = d->xmat + 9 * body_last_;
  const double u[3] = {R[6], R[7], R[8]};  // R^T (0, 0, 1)
  d->qpos[qa] = -std::asin(u[0]);
  d->qpos[qb] = std::atan2(-u[1], u[2]);
  // (D2): the yaw hinge from the sail's heading at zero yaw
  mj_kinematics(m, d);
  const mjtNum* Rs = d->xmat + 9 * body_sail_;
  const double x_W[3] = {Rs[0], Rs[3], Rs[6]};
  double x_P[3];
  WorldToPaper(x_W, x_P);
  d->qpos[qy] = q[n - 1] - std::atan2(x_P[1], x_P[0]);
  mj_kinematics(m, d);
  // (D3): the gimbal's rates, with theirs at zero in the last segment's velocity
  mj_comPos(m, d);
  mj_comVel(m, d);
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, body_last_, vel, 0);  // [angular; linear], world axes
  Eigen::Matrix3d A;
  for (int k = 0; k < 3; ++k) {
    for (int r = 0; r < 3; ++r) A(r, k) = d->xaxis[3 * js[k] + r];
  }
  const Eigen::Vector3d target =
      Eigen::Vector3d(0, 0, -qd[n - 1]) - Eigen::Vector3d(vel[0], vel[1], vel[2]);
  const Eigen::Vector3d rates = A.partialPivLu().solve(target);
  for (int k = 0; k < 3; ++k) d->qvel[m->jnt_dofadr[js[k]]] = rates[k];
  mj_comVel(m, d);
  d->ctrl[actuator_] = delta;
  d->time = t;
}

RenderSource AnalyticChainRenderSource(AnalyticChain& chain, AnalyticChainDisplay& display,
                                       std::function<void(double)> advance,
                                       std::function<double(double)> y_d) {
  display.Show(chain);
  RenderSource s;
  s.model = display.model();
  s.data = display.data();
  s.time = [&chain] { return chain.time(); };
  s.advance = [&chain, &display, advance = std::move(advance)](double t) {
    if (advance) advance(t);
    display.Show(chain);
  };
  s.overlay = [&chain, y_d = std::move(y_d)] {
    const State x = ChordObservation(chain.Kinematics());
    return SegmentedOverlay(chain.time(), x, y_d, chain.Delta(), chain.NodePositions(),
                            chain.Report().top_tension);
  };
  return s;
}

RigidDisplay::RigidDisplay(const Params& p, const std::string& mjcf_path) {
  const std::string source = mjcf_path.empty() ? "generated MJCF" : mjcf_path;
  model_ = mjcf_path.empty() ? LoadMjcfText(BuildMjcf(p), source) : LoadMjcfFile(mjcf_path);
  idx_ = ResolveModel(model_.get(), source);
  if (!mjcf_path.empty()) CheckMjcfAgainstParams(model_.get(), p, source);
  data_.reset(mj_makeData(model_.get()));
}

void RigidDisplay::SetState(const State& s, double t, double delta) {
  WriteJointState(idx_, s, data_->qpos, data_->qvel);
  data_->ctrl[idx_.actuator_rudder] = delta;
  data_->time = t;
  mj_kinematics(model_.get(), data_.get());
}

RenderSource PaperStateRenderSource(RigidDisplay& display, std::function<double()> time,
                                    std::function<State()> state, std::function<double()> delta,
                                    std::function<void(double)> advance,
                                    std::function<double(double)> y_d) {
  if (!time || !state || !delta) {
    throw std::invalid_argument("PaperStateRenderSource: time, state and delta are required");
  }
  display.SetState(state(), time(), delta());
  RenderSource s;
  s.model = display.model();
  s.data = display.data();
  s.time = time;
  s.advance = [&display, time, state, delta, advance = std::move(advance)](double t) {
    if (advance) advance(t);
    display.SetState(state(), time(), delta());
  };
  s.overlay = [time, state, delta, y_d = std::move(y_d)] {
    const State x = state();
    Overlay o;
    o.t = time();
    o.y = x.q[kY];
    if (y_d) o.y_d = y_d(o.t);
    o.delta = delta();
    o.psi = x.q[kPsi];
    return o;
  };
  return s;
}

}  // namespace stratosat

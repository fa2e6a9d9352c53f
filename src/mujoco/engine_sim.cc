#include "mujoco/engine_sim.h"

#include <cmath>
#include <cstring>
#include <vector>

#include "io/input_error.h"
#include "model/frames.h"
#include "mujoco/mjcf_builder.h"

namespace stratosat {

namespace {

// compiles MJCF text held in memory through MuJoCo's virtual file system
mjModel* LoadFromString(const std::string& xml, char* err, int err_size) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "stratosat_generated.xml";
  mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size()));
  const int file = mj_findFileVFS(&vfs, name);
  std::memcpy(vfs.filedata[file], xml.data(), xml.size());
  mjModel* m = mj_loadXML(name, &vfs, err, err_size);
  mj_deleteVFS(&vfs);
  return m;
}

}  // namespace

EngineSim::EngineSim(const Params& p, double timestep, const std::string& mjcf_path) {
  char err[1024] = "";
  const std::string source = mjcf_path.empty() ? "generated MJCF" : mjcf_path;
  m_ = mjcf_path.empty() ? LoadFromString(BuildMjcf(p), err, sizeof err)
                         : mj_loadXML(mjcf_path.c_str(), nullptr, err, sizeof err);
  if (!m_) throw InputError(source, "", std::string("MuJoCo could not load the model: ") + err);
  try {
    ctx_.idx = ResolveModel(m_, source);
  } catch (...) {
    mj_deleteModel(m_);
    throw;
  }
  if (!(timestep > 0) || !std::isfinite(timestep)) {
    mj_deleteModel(m_);
    throw InputError(source, "timestep", "must be a positive finite number of seconds");
  }
  m_->opt.timestep = timestep;
  d_ = mj_makeData(m_);
  ctx_.model = m_;
  ctx_.params = p;
  G_ = PaperToEngineMap(ctx_.idx);
  AttachContext(d_, &ctx_);
  AcquireCallbacks();
}

EngineSim::~EngineSim() {
  ReleaseCallbacks();
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void EngineSim::SetState(const State& s, double t) {
  const Eigen::Matrix<double, 8, 1> v8 = G_ * s.qd;
  const Eigen::Matrix<double, 8, 1> q8 =
      G_ * s.q;  // G also maps positions: the constraints are linear
  for (int j = 0; j < 8; ++j) {
    d_->qpos[ctx_.idx.qpos[j]] = q8[ctx_.idx.dof[j]];
    d_->qvel[ctx_.idx.dof[j]] = v8[ctx_.idx.dof[j]];
  }
  d_->time = t;
  t0_ = t;
  ctx_.steps = 0;
  mj_forward(m_, d_);
}

State EngineSim::GetState() const { return ReadState(d_, ctx_); }

void EngineSim::SetPolicy(RudderPolicy* policy, int control_every) {
  ctx_.policy = policy;
  ctx_.control_every = control_every < 1 ? 1 : control_every;
}

void EngineSim::SetDelta(double delta) {
  ctx_.policy = nullptr;
  d_->ctrl[ctx_.idx.actuator_rudder] = delta;
}

double EngineSim::Delta() const { return RudderDeflection(m_, d_, ctx_); }

void EngineSim::Step() {
  // time as t0 + k dt (not a running sum), so the controller sees the same times as the
  // analytic run
  d_->time = t0_ + static_cast<double>(ctx_.steps) * m_->opt.timestep;
  ctx_.control_due = (ctx_.steps % ctx_.control_every) == 0;
  mj_step(m_, d_);
  ctx_.control_due = false;
  ++ctx_.steps;
  d_->time = t0_ + static_cast<double>(ctx_.steps) * m_->opt.timestep;
}

Mat6 EngineSim::MassMatrix() {
  mj_forward(m_, d_);
  Eigen::Matrix<double, 8, 8, Eigen::RowMajor> M8;
  mj_fullM(m_, M8.data(), d_->qM);
  return G_.transpose() * M8 * G_;
}

Vec6 EngineSim::Bias() {
  mj_forward(m_, d_);
  std::vector<mjtNum> grav(m_->nv, 0.0);
  ApplyGravityBuoyancy(m_, d_, ctx_, grav.data());
  Eigen::Matrix<double, 8, 1> n8;
  for (int i = 0; i < 8; ++i) n8[i] = d_->qfrc_bias[i] - grav[i];
  return G_.transpose() * n8;
}

Vec6 EngineSim::GeneralizedForce() {
  mj_forward(m_, d_);
  std::vector<mjtNum> f(m_->nv, 0.0);
  ApplyBodyAero(m_, d_, ctx_, f.data());
  ApplyRudderLoad(m_, d_, ctx_, Delta(), f.data());
  return G_.transpose() * Eigen::Map<const Eigen::Matrix<double, 8, 1>>(f.data());
}

Vec6 EngineSim::Acceleration() {
  mj_forward(m_, d_);
  Vec6 a;
  for (int i = 0; i < 6; ++i) a[i] = d_->qacc[ctx_.idx.paper_dof[i]];
  return a;
}

double EngineSim::KineticEnergy() {
  mj_forward(m_, d_);
  Eigen::Matrix<double, 8, 8, Eigen::RowMajor> M8;
  mj_fullM(m_, M8.data(), d_->qM);
  const Eigen::Map<const Eigen::Matrix<double, 8, 1>> v(d_->qvel);
  return 0.5 * v.dot(M8 * v);
}

double EngineSim::PotentialEnergy() {
  mj_forward(m_, d_);
  const Params& p = ctx_.params;
  // paper frame, z down: V = -sum m_i g_i z_i + B z_B at the centres of mass
  auto z_P = [&](int body) {
    double p_W[3] = {d_->xipos[3 * body], d_->xipos[3 * body + 1], d_->xipos[3 * body + 2]}, p_P[3];
    WorldToPaper(p_W, p_P);
    return p_P[2];
  };
  const double zB = z_P(ctx_.idx.body_balloon), zT = z_P(ctx_.idx.body_tether),
               zS = z_P(ctx_.idx.body_sail_gimbal);
  // V = -m_B g_B z_B - m_T g_T z_T - m_S g_S z_S + B z_B, grouped as (B - W) z_B minus the
  // tether's and sail's weights times their heights relative to the balloon: the large m g z terms
  // at z = -35 km would otherwise cancel in floating point (|V| ~ 1e9 J against swings of ~1e3 J)
  return (p.B - p.Weight()) * zB - p.m_T * p.g_T * (zT - zB) - p.m_S * p.g_S * (zS - zB);
}

AeroLoads EngineSim::Aero() {
  mj_forward(m_, d_);
  const EngineKinematics k = ReadKinematics(m_, d_, ctx_);
  return ComputeAero(ctx_.params, k.v_B_P, k.v_S_P, k.psi, Delta());
}

double EngineSim::ConstraintViolation() const {
  const EngineIndex& i = ctx_.idx;
  return std::max(std::fabs(d_->qpos[i.qpos[5]] - d_->qpos[i.qpos[4]]),
                  std::fabs(d_->qpos[i.qpos[6]] - d_->qpos[i.qpos[3]]));
}

}  // namespace stratosat

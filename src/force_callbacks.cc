#include "force_callbacks.h"

#include <cmath>
#include <cstring>
#include <mutex>

#include "frames.h"

namespace stratosat {

namespace {

static_assert(sizeof(EngineContext*) <= sizeof(mjtNum), "context pointer must fit a userdata slot");

// force f_P (paper frame) at world point p_W on body b, as generalized force into qfrc
void ApplyForceP(const mjModel* m, mjData* d, const Vec3& f_P, const mjtNum* p_W, int body,
                 mjtNum* qfrc) {
  mjtNum f_W[3];
  PaperToWorld(f_P.data(), f_W);
  mjtNum torque[3] = {0, 0, 0};
  mjtNum point[3] = {p_W[0], p_W[1], p_W[2]};
  mj_applyFT(m, d, f_W, torque, point, body, qfrc);
}

// world position of a sail-frame offset [x, 0, z] (paper-style axes: x_S forward, z_S down)
void SailPointWorld(const mjData* d, int sail, double x, double z, mjtNum* out_W) {
  mjtNum local[3];
  const double off_S[3] = {x, 0.0, z};
  PaperToWorld(off_S, local);  // the sail body's axes are MuJoCo-style (y left, z up)
  mju_rotVecMat(out_W, local, d->xmat + 9 * sail);
  mju_addTo3(out_W, d->xpos + 3 * sail);
}

void PassiveCallback(const mjModel* m, mjData* d) {
  EngineContext* ctx = FindContext(m, d);
  if (!ctx) return;
  ApplyGravityBuoyancy(m, d, *ctx, d->qfrc_passive);
  ApplyBodyAero(m, d, *ctx, d->qfrc_passive);
}

void ControlCallback(const mjModel* m, mjData* d) {
  EngineContext* ctx = FindContext(m, d);
  if (!ctx) return;
  if (ctx->control_due && ctx->policy) d->ctrl[ctx->idx.actuator_rudder] = ctx->policy->Update(d->time, ReadState(d, *ctx));
  ctx->control_due = false;
  ApplyRudderLoad(m, d, *ctx, RudderDeflection(m, d, *ctx), d->qfrc_passive);
}

std::mutex g_callback_mutex;  // guards g_callback_users and the installation itself
int g_callback_users = 0;

}  // namespace

EngineKinematics ReadKinematics(const mjModel* m, const mjData* d, const EngineContext& ctx) {
  EngineKinematics k;
  const int b = ctx.idx.body_balloon, s = ctx.idx.body_sail;
  // 6D velocities [angular; linear] at the body frames' origins, world orientation
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, b, vel, 0);
  WorldToPaper(vel + 3, k.v_B_P.data());
  mj_objectVelocity(m, d, mjOBJ_BODY, s, vel, 0);
  WorldToPaper(vel + 3, k.v_S_P.data());
  // yaw: heading of the sail's x axis (first column of xmat) in the paper frame
  const mjtNum* R = d->xmat + 9 * s;
  double x_axis_W[3] = {R[0], R[3], R[6]}, x_axis_P[3];
  WorldToPaper(x_axis_W, x_axis_P);
  k.psi = std::atan2(x_axis_P[1], x_axis_P[0]);
  mju_copy3(k.p_balloon_W, d->xpos + 3 * b);
  SailPointWorld(d, s, ctx.params.x_OA, ctx.params.z_OA, k.p_sail_aero_W);
  SailPointWorld(d, s, ctx.params.x_OR, ctx.params.z_OR, k.p_rudder_W);
  return k;
}

double RudderDeflection(const mjModel* m, const mjData* d, const EngineContext& ctx) {
  const int a = ctx.idx.actuator_rudder;
  return mju_clip(d->ctrl[a], m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
}

void ApplyGravityBuoyancy(const mjModel* m, mjData* d, const EngineContext& ctx, mjtNum* qfrc) {
  const Params& p = ctx.params;
  const EngineIndex& idx = ctx.idx;
  // paper frame, z down: weights +m g, buoyancy -B, each at its body's centre of mass (the balloon's
  // is r_B; the tether's its midpoint; the sail's O_S + z_OC)
  ApplyForceP(m, d, {0, 0, p.m_B * p.g_B - p.B}, d->xipos + 3 * idx.body_balloon,
              idx.body_balloon, qfrc);
  ApplyForceP(m, d, {0, 0, p.m_T * p.g_T}, d->xipos + 3 * idx.body_tether, idx.body_tether, qfrc);
  ApplyForceP(m, d, {0, 0, p.m_S * p.g_S}, d->xipos + 3 * idx.body_sail_gimbal,
              idx.body_sail_gimbal, qfrc);
}

void ApplyBodyAero(const mjModel* m, mjData* d, const EngineContext& ctx, mjtNum* qfrc) {
  const EngineKinematics k = ReadKinematics(m, d, ctx);
  // delta does not enter A_B or A_S
  const AeroLoads a = ComputeAero(ctx.params, k.v_B_P, k.v_S_P, k.psi, 0.0);
  ApplyForceP(m, d, a.A_B, k.p_balloon_W, ctx.idx.body_balloon, qfrc);
  ApplyForceP(m, d, a.A_S, k.p_sail_aero_W, ctx.idx.body_sail, qfrc);
}

void ApplyRudderLoad(const mjModel* m, mjData* d, const EngineContext& ctx, double delta,
                     mjtNum* qfrc) {
  const EngineKinematics k = ReadKinematics(m, d, ctx);
  const AeroLoads a = ComputeAero(ctx.params, k.v_B_P, k.v_S_P, k.psi, delta);
  ApplyForceP(m, d, a.A_R, k.p_rudder_W, ctx.idx.body_sail, qfrc);
}

State ReadState(const mjData* d, const EngineContext& ctx) {
  State s;
  const int joint_of_paper[6] = {0, 1, 2, 3, 4, 7};
  for (int i = 0; i < 6; ++i) {
    s.q[i] = d->qpos[ctx.idx.qpos[joint_of_paper[i]]];
    s.qd[i] = d->qvel[ctx.idx.dof[joint_of_paper[i]]];
  }
  return s;
}

void AttachContext(mjData* d, EngineContext* ctx) { std::memcpy(&d->userdata[0], &ctx, sizeof ctx); }

EngineContext* FindContext(const mjModel* m, const mjData* d) {
  if (m->nuserdata < 1) return nullptr;
  EngineContext* ctx;
  std::memcpy(&ctx, &d->userdata[0], sizeof ctx);
  return (ctx && ctx->model == m) ? ctx : nullptr;
}

void AcquireCallbacks() {
  std::lock_guard<std::mutex> lock(g_callback_mutex);
  if (g_callback_users++ == 0) {
    mjcb_passive = PassiveCallback;
    mjcb_control = ControlCallback;
  }
}

void ReleaseCallbacks() {
  std::lock_guard<std::mutex> lock(g_callback_mutex);
  if (--g_callback_users == 0) {
    mjcb_passive = nullptr;
    mjcb_control = nullptr;
  }
}

}  // namespace stratosat

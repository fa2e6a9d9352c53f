// Loads of the stratospheric satellite injected into MuJoCo, and the thin global callbacks.
//
// MuJoCo 2.2.2 calls, at every RK4 stage, mjcb_passive (inside mj_fwdVelocity) and then mjcb_control
// (before mj_fwdActuation). Both are process-wide function pointers without a context argument, so
// each mjData carries a pointer to its own EngineContext in d->userdata[0] (the MJCF reserves the
// slot): several simulations run side by side, in threads, without any registry.
//
//   mjcb_passive -> ApplyBodyLoads: per-body gravity g_B, g_T, g_S (world gravity is off), buoyancy,
//                   balloon drag and sail side force, all into qfrc_passive.
//   mjcb_control -> on the first stage of a control period, the context's RudderPolicy sets ctrl
//                   (held over the stages); then ApplyRudderLoad adds the rudder force of that ctrl.
// The rudder force depends on the control, and in 2.2.2 the passive callback runs before the control
// callback of the same stage, so the rudder force is applied after the control is known, in the
// control callback: every stage then sees the same, current delta.
#ifndef STRATOSAT_FORCE_CALLBACKS_H_
#define STRATOSAT_FORCE_CALLBACKS_H_

#include <mujoco/mujoco.h>

#include "aero.h"
#include "engine_model.h"
#include "params.h"
#include "rudder_policy.h"
#include "state.h"

namespace stratosat {

// everything a callback needs to find and do for one simulation
struct EngineContext {
  const mjModel* model = nullptr;  // the model this context belongs to (checked by the callbacks)
  Params params;
  EngineIndex idx;
  RudderPolicy* policy = nullptr;  // not owned; null: ctrl is left as the caller set it
  bool control_due = false;        // set by the stepper when a new control period starts
  int control_every = 1;           // control period in steps
  long steps = 0;                  // steps taken, counts control periods
};

// where the loads act and how the air meets the sail, read from MuJoCo's kinematics (needs
// mj_kinematics, mj_comPos and mj_comVel of the current state)
struct EngineKinematics {
  Vec3 v_B_P{};  // balloon velocity, paper frame [m/s]
  Vec3 v_S_P{};  // velocity of the sail point O_S, paper frame [m/s]
  double psi = 0;  // sail yaw from the sail body's orientation [rad]
  mjtNum p_balloon_W[3] = {};  // r_B, world
  mjtNum p_sail_aero_W[3] = {};  // sail aerodynamic centre, world
  mjtNum p_rudder_W[3] = {};     // rudder centre, world
};
EngineKinematics ReadKinematics(const mjModel* m, const mjData* d, const EngineContext& ctx);

// the rudder deflection the engine applies: ctrl clamped to the actuator's ctrlrange [rad]
double RudderDeflection(const mjModel* m, const mjData* d, const EngineContext& ctx);

// generalized force of gravity and buoyancy, added to qfrc (length nv)
void ApplyGravityBuoyancy(const mjModel* m, mjData* d, const EngineContext& ctx, mjtNum* qfrc);
// generalized force of balloon drag and the sail side force, added to qfrc
void ApplyBodyAero(const mjModel* m, mjData* d, const EngineContext& ctx, mjtNum* qfrc);
// generalized force of the rudder at deflection delta, added to qfrc
void ApplyRudderLoad(const mjModel* m, mjData* d, const EngineContext& ctx, double delta,
                     mjtNum* qfrc);

// paper-frame state of the simulation (qpos/qvel of the paper's joints)
State ReadState(const mjData* d, const EngineContext& ctx);

// attach ctx to d (after mj_makeData and after every mj_resetData) / find it again
void AttachContext(mjData* d, EngineContext* ctx);
EngineContext* FindContext(const mjModel* m, const mjData* d);

// install the callbacks while at least one simulation lives (reference counted, thread-safe);
// the last Release resets MuJoCo's callbacks to null
void AcquireCallbacks();
void ReleaseCallbacks();

}  // namespace stratosat

#endif  // STRATOSAT_FORCE_CALLBACKS_H_

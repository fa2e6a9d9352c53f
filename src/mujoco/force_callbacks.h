// Loads of the stratospheric satellite injected into MuJoCo, and the thin global callbacks.
//
// MuJoCo 2.2.2 calls, at every RK4 stage, mjcb_passive (inside mj_fwdVelocity) and then
// mjcb_control (before mj_fwdActuation). Both are process-wide function pointers without a context
// argument, so each mjData carries a pointer to its own EngineContext in d->userdata[0] (the MJCF
// reserves the slot): several simulations run side by side, in threads, without any registry.
//
//   mjcb_passive -> ApplyBalloonTetherLoads: the balloon's weight m_B g_B, buoyancy and drag,
//                   and the tether's weight m_T g_T (world gravity is off), into qfrc_passive.
//   mjcb_control -> on the first stage of a control period, the context's RudderPolicy sets ctrl
//                   (held over the stages); then ApplySailLoads adds the sail body's loads: its
//                   weight m_S g_S, the sail side force and the rudder force of that ctrl.
// The rudder force depends on the control, and in 2.2.2 the passive callback runs before the
// control callback of the same stage, so the sail's loads are applied once the control is known, in
// the control callback: every stage then sees the same, current delta. The loads go in as two
// wrenches per stage (one mj_applyFT each): balloon and tether on the tether body at r_B, the
// sail's on the sail body at O_S.
#ifndef STRATOSAT_MUJOCO_FORCE_CALLBACKS_H_
#define STRATOSAT_MUJOCO_FORCE_CALLBACKS_H_

#include <mujoco/mujoco.h>

#include "control/rudder_policy.h"
#include "model/aero.h"
#include "model/params.h"
#include "model/state.h"
#include "mujoco/engine_model.h"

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

// how the air meets the balloon and the sail, read from MuJoCo's kinematics (needs
// mj_kinematics, mj_comPos and mj_comVel of the current state)
struct EngineKinematics {
  Vec3 v_B_P{};    // balloon velocity, paper frame [m/s]
  Vec3 v_S_P{};    // velocity of the sail point O_S, paper frame [m/s]
  double psi = 0;  // sail yaw from the sail body's orientation [rad]
};
EngineKinematics ReadKinematics(const mjModel* m, const mjData* d, const EngineContext& ctx);

// the rudder deflection the engine applies: ctrl clamped to the actuator's ctrlrange [rad]
double RudderDeflection(const mjModel* m, const mjData* d, const EngineContext& ctx);

// which loads to add
enum LoadSet : unsigned {
  kGravityBuoyancy = 1u,  // weights and buoyancy
  kBodyAero = 2u,         // balloon drag and sail side force
  kRudder = 4u,           // rudder force
  kAllLoads = 7u,
};
// balloon (weight, buoyancy, drag) and tether (weight) loads, added to qfrc (length nv)
void ApplyBalloonTetherLoads(const mjModel* m, mjData* d, const EngineContext& ctx, unsigned which,
                             mjtNum* qfrc);
// sail body loads (weight, sail side force, rudder force at deflection delta), added to qfrc
void ApplySailLoads(const mjModel* m, mjData* d, const EngineContext& ctx, unsigned which,
                    double delta, mjtNum* qfrc);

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

#endif  // STRATOSAT_MUJOCO_FORCE_CALLBACKS_H_

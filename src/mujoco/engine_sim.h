// A MuJoCo simulation of the stratospheric satellite: owns mjModel, mjData, the callback context.
//
// All inputs and outputs are in the paper's coordinates (state.h); the map to MuJoCo's 8
// coordinates is engine_model.h's. Several EngineSim objects can live and step at once, in
// different threads.
#ifndef STRATOSAT_MUJOCO_ENGINE_SIM_H_
#define STRATOSAT_MUJOCO_ENGINE_SIM_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "control/rudder_policy.h"
#include "model/aero.h"
#include "model/params.h"
#include "model/state.h"
#include "mujoco/engine_model.h"
#include "mujoco/force_callbacks.h"

namespace stratosat {

class EngineSim {
 public:
  // Builds the MJCF from p, or loads the MJCF file mjcf_path when it is not empty (then checks that
  // it has the expected structure). timestep [s] overrides the model's. Throws InputError.
  EngineSim(const Params& p, double timestep, const std::string& mjcf_path = "");
  ~EngineSim();
  EngineSim(const EngineSim&) = delete;
  EngineSim& operator=(const EngineSim&) = delete;

  // state in paper coordinates; the level hinges are set to (beta, alpha) so the constraints hold
  void SetState(const State& s, double t = 0.0);
  State GetState() const;
  double time() const { return d_->time; }

  // the rudder: a policy called once every control_every steps (not owned), or a constant delta
  void SetPolicy(RudderPolicy* policy, int control_every = 1);
  void SetDelta(double delta);
  // the deflection applied now [rad] (ctrl clamped to the actuator range)
  double Delta() const;

  // one mj_step (RK4 by default) with the loads and the rudder policy
  void Step();

  // analysis at the current state in paper coordinates (each runs mj_forward first)
  Mat6 MassMatrix();         // H = G^T M8 G from mj_fullM
  Vec6 Bias();               // n = G^T (qfrc_bias - gravity - buoyancy)
  Vec6 GeneralizedForce();   // Q = G^T (balloon drag + sail + rudder at Delta())
  Vec6 Acceleration();       // qacc of the paper's coordinates (constraint forces included)
  double KineticEnergy();    // 1/2 v8^T M8 v8 [J]
  double PotentialEnergy();  // gravity and buoyancy, from the bodies' centres of mass [J]
  AeroLoads Aero();          // aerodynamic loads at the current state and Delta()
  double ConstraintViolation() const;  // max |level hinge - tether angle| [rad]

  const mjModel* model() const { return m_; }
  mjData* data() { return d_; }
  const Params& params() const { return ctx_.params; }
  const EngineIndex& index() const { return ctx_.idx; }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  EngineContext ctx_;
  Mat86 G_;
  double t0_ = 0;  // time of the last SetState [s]
};

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_ENGINE_SIM_H_

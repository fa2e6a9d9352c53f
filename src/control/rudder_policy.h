// What sets the rudder deflection delta of a simulation: a constant (open loop) or a controller.
//
// The engine calls Update once per control period, at the start of a step, with the state measured
// at that instant; the returned delta is held over the step's RK4 stages. Any memory a controller
// needs lives in the policy object, never in the MuJoCo callbacks.
#ifndef STRATOSAT_CONTROL_RUDDER_POLICY_H_
#define STRATOSAT_CONTROL_RUDDER_POLICY_H_

#include "model/state.h"

namespace stratosat {

class RudderPolicy {
 public:
  virtual ~RudderPolicy() = default;
  // t: simulated time [s]; s: measured state (paper coordinates); returns delta [rad]
  virtual double Update(double t, const State& s) = 0;
};

// open loop: delta constant [rad]
class ConstantRudder : public RudderPolicy {
 public:
  explicit ConstantRudder(double delta) : delta_(delta) {}
  double Update(double, const State&) override { return delta_; }

 private:
  double delta_;
};

}  // namespace stratosat

#endif  // STRATOSAT_CONTROL_RUDDER_POLICY_H_

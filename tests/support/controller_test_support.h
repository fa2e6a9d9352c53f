// Shared set-up of the controller tests: a state near the paper's operating point in the middle of
// the maneuver (the parameters are support/test_params.h's PaperParams()).
#ifndef STRATOSAT_TESTS_SUPPORT_CONTROLLER_TEST_SUPPORT_H_
#define STRATOSAT_TESTS_SUPPORT_CONTROLLER_TEST_SUPPORT_H_

#include "model/state.h"
#include "support/test_params.h"

namespace stratosat {

// mid-maneuver (t = 4800 s of the paper scenario, rounded from its timeseries.csv), with the
// tracking error, tether angle error and yaw rate enlarged so every term of the laws matters
inline State MidManeuverState() {
  State s;
  s.q << 143996.66, 600.5, -34999.9977, 7.85e-5, -4.4e-3, -0.0727;
  s.qd << 29.9935, -0.4805, -3.16e-6, -7.4e-8, 3.3e-6, 4.3e-4;
  return s;
}

}  // namespace stratosat

#endif  // STRATOSAT_TESTS_SUPPORT_CONTROLLER_TEST_SUPPORT_H_

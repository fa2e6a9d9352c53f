// A hierarchical controller that cannot compute a command: one of its quantities (a reference, a
// derivative, the desired sail force or the rudder command) is NaN or infinite.
//
// The controller never turns such a value into a harmless-looking command (delta = 0 or a
// saturated rudder): it throws, and the run ends with status "controller_failed" naming the
// quantity, its level of the hierarchy (hierarchical_controller.h), the time and the cause.
#ifndef STRATOSAT_CONTROL_CONTROLLER_ERROR_H_
#define STRATOSAT_CONTROL_CONTROLLER_ERROR_H_

#include <stdexcept>
#include <string>

namespace stratosat {

class ControllerError : public std::runtime_error {
 public:
  // t: simulated time of the update [s]; level: 1..4; quantity: e.g. "psi_d'"; value: what it
  // came out as; cause: why, in words (may be empty)
  ControllerError(double t, int level, const std::string& quantity, double value,
                  const std::string& cause);

  double t;
  int level;
  std::string quantity;
  double value;
  std::string cause;

  // "level 3 (sail yaw reference, eq. (15))"
  static std::string LevelName(int level);
};

}  // namespace stratosat

#endif  // STRATOSAT_CONTROL_CONTROLLER_ERROR_H_

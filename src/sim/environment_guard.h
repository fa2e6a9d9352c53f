// The world as a run's engines see it: the run's Environment behind a guard that turns the
// environment's refusals of a lookup into one error, OutsideEnvironmentError, which ScenarioRun
// reports as the run's failure "outside_environment" (run_failure.h): a clear end with its time,
// the last finite state and the cause, instead of an exception of the atmosphere or the wind
// escaping the run as an internal error.
//
// The refusals (and only these, and only while the Environment answers a query; any other
// exception is a defect and passes unchanged):
//   GriddedWindRangeError  a gridded file's times or area left (env/gridded_wind.h); its text
//                          names the file, the time and place, and the file's range
//   std::out_of_range      the U.S. Standard Atmosphere 1976 outside -5 .. 86 km (env/ussa76.h),
//                          also for the buoyancy of a superpressure balloon (env/superpressure.h)
//   std::domain_error      the turbulence's span of time and altitude (env/turbulent_wind.h)
// A lookup at a non-finite time or point is not the world's limit but a state that has already
// diverged (an integrator stage of a blowing-up step): the error says so (finite == false) and the
// run reports a divergence.
//
// Every query is forwarded unchanged (the same calls, the same numbers: a run's results do not
// depend on the guard). Thread safety: that of the Environment.
#ifndef STRATOSAT_SIM_ENVIRONMENT_GUARD_H_
#define STRATOSAT_SIM_ENVIRONMENT_GUARD_H_

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "env/environment.h"
#include "model/surroundings.h"

namespace stratosat {

class OutsideEnvironmentError : public std::runtime_error {
 public:
  OutsideEnvironmentError(double t, bool finite, const std::string& cause)
      : std::runtime_error(cause), t(t), finite(finite) {}
  double t;     // the time of the refused lookup [s]
  bool finite;  // its time and points were finite (false: the state had diverged)
};

class EnvironmentGuard : public Air {
 public:
  // env must not be null (std::invalid_argument)
  explicit EnvironmentGuard(std::shared_ptr<const Environment> env);

  // the Environment's answers; its refusals as OutsideEnvironmentError, whose text is the
  // refusal's followed by the bodies' (or the tether point's) altitudes and the time
  Surroundings AtBodies(double t, const Vec3& r_B, const Vec3& r_T, const Vec3& r_S) const override;
  double DensityAt(double t, const Vec3& r_P) const override;
  Vec3 WindAt(double t, const Vec3& r_P) const override;
  double GravityAt(double t, const Vec3& r_P) const override;
  const std::vector<double>& Kinks() const override { return env_->Kinks(); }

  const Environment& environment() const { return *env_; }

 private:
  std::shared_ptr<const Environment> env_;
};

}  // namespace stratosat

#endif  // STRATOSAT_SIM_ENVIRONMENT_GUARD_H_

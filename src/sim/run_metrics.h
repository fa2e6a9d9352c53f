// The figures of a run's summary.json, accumulated from every step's sample.
#ifndef STRATOSAT_SIM_RUN_METRICS_H_
#define STRATOSAT_SIM_RUN_METRICS_H_

#include <nlohmann/json.hpp>

#include "sim/scenario_run.h"

namespace stratosat {

class RunMetrics {
 public:
  void Add(const Sample& s);
  // the metrics (see README, "Outputs"); angles in the units their names say
  nlohmann::json ToJson() const;

 private:
  struct Peak {
    double value = 0, time = 0;  // signed value at the largest |value|, and when
    void Add(double v, double t) {
      if (std::fabs(v) > std::fabs(value)) value = v, time = t;
    }
  };
  bool any_ = false;
  double h0_ = 0;  // initial altitude [m]
  Peak tracking_, rudder_, rudder_after_1s_, incidence_, beta_, psi_, alpha_, altitude_;
  double final_error_ = NAN, last_t_ = 0;
};

}  // namespace stratosat

#endif  // STRATOSAT_SIM_RUN_METRICS_H_

#include "sim/run_metrics.h"

#include <cmath>

namespace stratosat {

namespace {
constexpr double kDeg = 180.0 / M_PI;
// the paper's operating range of the rudder's airflow angle, |beta_S + delta| < 10 deg (Sec. 2)
constexpr double kIncidenceLimitDeg = 10.0;
}  // namespace

void RunMetrics::Add(const Sample& s) {
  if (!any_) h0_ = -s.s.q[kZ];
  any_ = true;
  last_t_ = s.t;
  if (!std::isnan(s.y_d)) {
    const double e = s.s.q[kY] - s.y_d;
    tracking_.Add(e, s.t);
    final_error_ = e;
  }
  rudder_.Add(s.delta, s.t);
  if (s.t >= 1.0) rudder_after_1s_.Add(s.delta, s.t);
  incidence_.Add(s.aero.beta_S + s.delta, s.t);
  alpha_.Add(s.s.q[kAlpha], s.t);
  beta_.Add(s.s.q[kBeta], s.t);
  psi_.Add(s.s.q[kPsi], s.t);
  altitude_.Add(-s.s.q[kZ] - h0_, s.t);
}

nlohmann::json RunMetrics::ToJson() const {
  nlohmann::json j;
  auto put = [&](const char* name, const Peak& p, double scale) {
    j[name] = p.value * scale;
    j[std::string(name) + "_time_s"] = p.time;
  };
  put("max_abs_tracking_error_m", tracking_, 1.0);
  j["max_abs_tracking_error_m"] = std::fabs(tracking_.value);
  j["signed_peak_tracking_error_m"] = tracking_.value;
  j["final_tracking_error_m"] = final_error_;
  put("rudder_peak_deg", rudder_, kDeg);
  put("rudder_peak_after_1s_deg", rudder_after_1s_, kDeg);
  put("max_abs_betaS_plus_delta_deg", incidence_, kDeg);
  j["max_abs_betaS_plus_delta_deg"] = std::fabs(incidence_.value) * kDeg;
  j["betaS_plus_delta_within_10deg"] = std::fabs(incidence_.value) * kDeg < kIncidenceLimitDeg;
  put("alpha_peak_rad", alpha_, 1.0);
  put("beta_peak_rad", beta_, 1.0);
  put("psi_peak_deg", psi_, kDeg);
  put("altitude_excursion_m", altitude_, 1.0);
  j["simulated_time_s"] = last_t_;
  return j;
}

}  // namespace stratosat

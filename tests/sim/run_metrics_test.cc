// The run metrics of summary.json (src/sim/run_metrics.cc), fed hand-made samples: signed peaks
// and their times, null where nothing was measured (never 0 or true), the 10 deg flag.
#include "sim/run_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stratosat {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// a sample at t with the given rudder deflection, tracking error e = y - y_d (NaN y_d: open loop),
// airflow angle beta_S and state angles
Sample Make(double t, double delta, double y, double y_d, double beta_S = 0, double alpha = 0,
            double beta = 0, double psi = 0, double altitude = 35000) {
  Sample s;
  s.t = t;
  s.delta = delta;
  s.s.q << 0, y, -altitude, alpha, beta, psi;
  s.s.qd.setZero();
  s.y_d = y_d;
  s.aero.beta_S = beta_S;
  return s;
}

const char* kMetrics[] = {"max_abs_tracking_error_m",
                          "max_abs_tracking_error_m_time_s",
                          "signed_peak_tracking_error_m",
                          "final_tracking_error_m",
                          "rudder_peak_deg",
                          "rudder_peak_deg_time_s",
                          "rudder_peak_after_1s_deg",
                          "rudder_peak_after_1s_deg_time_s",
                          "max_abs_betaS_plus_delta_deg",
                          "max_abs_betaS_plus_delta_deg_time_s",
                          "betaS_plus_delta_within_10deg",
                          "alpha_peak_rad",
                          "alpha_peak_rad_time_s",
                          "beta_peak_rad",
                          "beta_peak_rad_time_s",
                          "psi_peak_deg",
                          "psi_peak_deg_time_s",
                          "altitude_excursion_m",
                          "altitude_excursion_m_time_s"};

TEST(RunMetricsTest, NothingMeasuredIsNullNeverZeroOrTrue) {
  const RunMetrics none;
  const nlohmann::json j = none.ToJson();
  for (const char* key : kMetrics) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
  }
  EXPECT_EQ(j["metric_samples"], 0);
}

TEST(RunMetricsTest, FinalSampleOfARunWithoutStepsMeasuresNothing) {
  // a run of duration 0: the CSV has the initial state, the metrics have nothing (no step taken)
  RunMetrics m;
  m.AddFinal(Make(0, 0.1, 1000, 999));
  const nlohmann::json j = m.ToJson();
  for (const char* key : kMetrics) EXPECT_TRUE(j[key].is_null()) << key;
  EXPECT_EQ(m.samples(), 0);
}

TEST(RunMetricsTest, FinalSampleCountsAfterSteps) {
  RunMetrics m;
  m.Add(Make(0, 0.01, 1000, 1000));
  m.AddFinal(Make(0.1, -0.02, 1000, 1000));
  EXPECT_EQ(m.samples(), 2);
  EXPECT_DOUBLE_EQ(m.ToJson()["rudder_peak_deg"].get<double>(), -0.02 * kDeg);
}

TEST(RunMetricsTest, PeaksKeepTheirSignAndTime) {
  RunMetrics m;
  // delta: 0.01, -0.05, 0.03 rad; tracking error e = y - y_d: 0.5, -2, 1 m
  m.Add(Make(0.0, 0.01, 1000.5, 1000, 0, 1e-4, -2e-3, 0.01, 35000));
  m.Add(Make(0.5, -0.05, 998, 1000, 0, -3e-4, 1e-3, -0.02, 34999.5));
  m.Add(Make(2.0, 0.03, 1001, 1000, 0, 2e-4, 4e-3, 0.015, 35000.25));
  const nlohmann::json j = m.ToJson();
  // exact: the figures are the samples' own numbers (times kDeg for degrees), no arithmetic
  // beyond one subtraction or multiplication
  EXPECT_EQ(j["rudder_peak_deg"].get<double>(), -0.05 * kDeg);
  EXPECT_EQ(j["rudder_peak_deg_time_s"].get<double>(), 0.5);
  EXPECT_EQ(j["rudder_peak_after_1s_deg"].get<double>(), 0.03 * kDeg);
  EXPECT_EQ(j["rudder_peak_after_1s_deg_time_s"].get<double>(), 2.0);
  EXPECT_EQ(j["max_abs_tracking_error_m"].get<double>(), 2.0);
  EXPECT_EQ(j["signed_peak_tracking_error_m"].get<double>(), -2.0);
  EXPECT_EQ(j["max_abs_tracking_error_m_time_s"].get<double>(), 0.5);
  EXPECT_EQ(j["final_tracking_error_m"].get<double>(), 1.0);
  EXPECT_EQ(j["alpha_peak_rad"].get<double>(), -3e-4);
  EXPECT_EQ(j["alpha_peak_rad_time_s"].get<double>(), 0.5);
  EXPECT_EQ(j["beta_peak_rad"].get<double>(), 4e-3);
  EXPECT_EQ(j["beta_peak_rad_time_s"].get<double>(), 2.0);
  EXPECT_EQ(j["psi_peak_deg"].get<double>(), -0.02 * kDeg);
  // the altitude excursion is signed and measured from the first sample's altitude
  EXPECT_EQ(j["altitude_excursion_m"].get<double>(), -0.5);
  EXPECT_EQ(j["altitude_excursion_m_time_s"].get<double>(), 0.5);
  EXPECT_EQ(j["metric_samples"], 3);
}

TEST(RunMetricsTest, EqualPeaksKeepTheFirst) {
  RunMetrics m;
  m.Add(Make(0.0, 0.0, 1000, 1000));
  m.Add(Make(1.0, 0.02, 1000, 1000));
  m.Add(Make(2.0, -0.02, 1000, 1000));
  const nlohmann::json j = m.ToJson();
  EXPECT_EQ(j["rudder_peak_deg"].get<double>(), 0.02 * kDeg);
  EXPECT_EQ(j["rudder_peak_deg_time_s"].get<double>(), 1.0);
}

TEST(RunMetricsTest, AllZeroSeriesHasAZeroPeakAtItsStart) {
  // a measured 0 is 0 (not null): the peak of a series that never moves is 0, at the first sample
  RunMetrics m;
  m.Add(Make(0.0, 0.0, 1000, 1000));
  m.Add(Make(0.1, 0.0, 1000, 1000));
  const nlohmann::json j = m.ToJson();
  EXPECT_EQ(j["rudder_peak_deg"].get<double>(), 0.0);
  EXPECT_EQ(j["rudder_peak_deg_time_s"].get<double>(), 0.0);
  EXPECT_EQ(j["max_abs_tracking_error_m"].get<double>(), 0.0);
}

TEST(RunMetricsTest, OpenLoopHasNoTrackingError) {
  RunMetrics m;
  m.Add(Make(0.0, 0.01, 1000, NAN));
  m.Add(Make(1.5, 0.01, 1200, NAN));
  const nlohmann::json j = m.ToJson();
  for (const char* key : {"max_abs_tracking_error_m", "max_abs_tracking_error_m_time_s",
                          "signed_peak_tracking_error_m", "final_tracking_error_m"}) {
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
  }
  // the rest is measured
  EXPECT_EQ(j["rudder_peak_deg"].get<double>(), 0.01 * kDeg);
  EXPECT_TRUE(j["betaS_plus_delta_within_10deg"].get<bool>());
}

TEST(RunMetricsTest, RunShorterThanOneSecondHasNoRudderPeakAfter1s) {
  RunMetrics m;
  m.Add(Make(0.0, 0.3, 1000, 1000));
  m.Add(Make(0.9, 0.2, 1000, 1000));
  const nlohmann::json j = m.ToJson();
  EXPECT_TRUE(j["rudder_peak_after_1s_deg"].is_null());
  EXPECT_TRUE(j["rudder_peak_after_1s_deg_time_s"].is_null());
  EXPECT_EQ(j["rudder_peak_deg"].get<double>(), 0.3 * kDeg);
}

TEST(RunMetricsTest, IncidenceFlagAtTheTenDegreeLimit) {
  // |beta_S + delta| of the paper's operating range, strictly below 10 deg; beta_S and delta of
  // opposite signs partly cancel, so the flag is about their sum
  auto flag = [](double beta_S, double delta) {
    RunMetrics m;
    m.Add(Make(0, delta, 1000, 1000, beta_S));
    return m.ToJson();
  };
  const double deg = 1.0 / kDeg;
  EXPECT_TRUE(flag(-0.2, 0.2 + 9.99 * deg)["betaS_plus_delta_within_10deg"].get<bool>());
  // a rudder of 20 deg against an airflow angle of -12 deg: 8 deg, within
  EXPECT_TRUE(flag(-12 * deg, 20 * deg)["betaS_plus_delta_within_10deg"].get<bool>());
  EXPECT_FALSE(flag(0.0, -10.5 * deg)["betaS_plus_delta_within_10deg"].get<bool>());
  EXPECT_FALSE(flag(0.0, 10 * deg * (1 + 1e-12))["betaS_plus_delta_within_10deg"].get<bool>());
  const nlohmann::json j = flag(3 * deg, -15 * deg);
  EXPECT_FALSE(j["betaS_plus_delta_within_10deg"].get<bool>());
  // 12 deg up to the rounding of the degree conversions (1e-12 relative is far above it)
  EXPECT_NEAR(j["max_abs_betaS_plus_delta_deg"].get<double>(), 12.0, 12.0 * 1e-12);
}

TEST(RunMetricsTest, NonFiniteValuesAreNotPeaks) {
  // the row of a failed controller update has delta = NaN: no peak, no flag from it
  RunMetrics m;
  m.Add(Make(0.0, 0.02, 1000, 1000));
  m.Add(Make(0.1, NAN, 1000, 1000));
  m.Add(Make(0.2, INFINITY, 1000, 1000));
  const nlohmann::json j = m.ToJson();
  EXPECT_EQ(j["rudder_peak_deg"].get<double>(), 0.02 * kDeg);
  EXPECT_EQ(j["rudder_peak_deg_time_s"].get<double>(), 0.0);
  EXPECT_TRUE(j["betaS_plus_delta_within_10deg"].get<bool>());
  // only NaN commands: nothing measured for the rudder
  RunMetrics only_nan;
  only_nan.Add(Make(0.0, NAN, 1000, 1000));
  const nlohmann::json k = only_nan.ToJson();
  EXPECT_TRUE(k["rudder_peak_deg"].is_null());
  EXPECT_TRUE(k["betaS_plus_delta_within_10deg"].is_null());
  EXPECT_EQ(k["beta_peak_rad"].get<double>(), 0.0);  // the state was measured
}

}  // namespace
}  // namespace stratosat

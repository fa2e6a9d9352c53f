// The world the plant flies in: an atmosphere, a buoyancy law and a wind field, as the Air of
// model/surroundings.h that both engines (MuJoCo's callbacks and the analytic plant) evaluate at
// every RK4 stage.
//
//   atmosphere "paper":  Table 1's constants: rho_B and g_B at the balloon, g_T at the tether's
//                        midpoint, rho_S and g_S at the sail, whatever their altitudes. Along the
//                        tether the density is rho_B above the interface altitude and rho_S below
//                        it (the same two layers as the two-level wind, two_level_wind.h).
//   atmosphere "ussa76": the U.S. Standard Atmosphere 1976 (ussa76.h) at each body's own altitude,
//                        every stage: rho and g at r_B and r_S, g at the tether's midpoint r_T, rho
//                        at each point of the tether.
//   buoyancy "constant":      B fixed. The parameter file's B = "balance" is the balance of the
//                             weights at the start, with the atmosphere's gravities there (Table
//                             1's: 44039.675 N, the paper's Assumption 2; USSA76's at the start
//                             altitudes otherwise); a number is used as it is.
//   buoyancy "superpressure": a balloon of fixed volume V, B = rho(Z_B) g(Z_B) V (superpressure.h),
//                             with V sized so that B balances the weights at the start: the balloon
//                             has a vertical stiffness. Needs the "ussa76" atmosphere (the paper's
//                             density does not change with altitude).
#ifndef STRATOSAT_ENV_ENVIRONMENT_H_
#define STRATOSAT_ENV_ENVIRONMENT_H_

#include <memory>
#include <vector>

#include "env/wind_field.h"
#include "model/params.h"
#include "model/state.h"
#include "model/surroundings.h"

namespace stratosat {

struct EnvironmentConfig {
  enum class Atmosphere { kPaper, kUssa76 };
  enum class Buoyancy { kConstant, kSuperpressure };
  Atmosphere atmosphere = Atmosphere::kPaper;
  Buoyancy buoyancy = Buoyancy::kConstant;
  // the paper atmosphere's density layers meet here [m]; NaN: midway between the start altitudes
  // of the balloon and the sail
  double interface_altitude = NAN;
};

class Environment : public Air {
 public:
  // initial: the start state (it sizes the buoyancy). wind: shared, read-only (a turbulent field
  // is one per simulation: not thread-safe). Throws std::invalid_argument for superpressure with the
  // paper atmosphere and std::out_of_range for a start outside the standard atmosphere's range.
  Environment(const Params& p, const EnvironmentConfig& c, std::shared_ptr<const WindField> wind,
              const State& initial);

  // the paper's world of Table 1: paper atmosphere, constant B, two-level wind V35 / V20
  static std::shared_ptr<Environment> Paper(const Params& p, const State& initial);

  Surroundings AtBodies(double t, const Vec3& r_B, const Vec3& r_T, const Vec3& r_S) const override;
  double DensityAt(double t, const Vec3& r_P) const override;
  Vec3 WindAt(double t, const Vec3& r_P) const override { return wind_->At(t, r_P); }
  // AtBodies's g_T for a tether midpoint at r_P, without the rest of its lookups
  double GravityAt(double t, const Vec3& r_P) const override;
  const std::vector<double>& Kinks() const override { return kinks_; }

  // the bodies' points of the paper coordinates q (r_B, the tether's midpoint, r_S) and their
  // surroundings at time t
  Surroundings AtState(double t, const Vec6& q) const;

  const EnvironmentConfig& config() const { return config_; }
  const WindField& wind() const { return *wind_; }
  double interface_altitude() const { return interface_; }
  double balloon_volume() const { return volume_; }  // superpressure V [m^3] (0 otherwise)
  double start_buoyancy() const { return B0_; }      // B at the start [N]

 private:
  double Buoyancy(double altitude_B) const;

  Params p_;
  EnvironmentConfig config_;
  std::shared_ptr<const WindField> wind_;
  double interface_ = 0;  // [m]
  double volume_ = 0;     // [m^3]
  double B0_ = 0;         // [N]
  std::vector<double> kinks_;
};

// r_B, the tether's midpoint and r_S of the paper coordinates q (PAPER_ERRATA.md: r = r_B + s e)
void BodyPoints(const Params& p, const Vec6& q, Vec3* r_B, Vec3* r_T, Vec3* r_S);

}  // namespace stratosat

#endif  // STRATOSAT_ENV_ENVIRONMENT_H_

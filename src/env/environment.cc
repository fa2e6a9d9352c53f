#include "env/environment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "env/superpressure.h"
#include "env/two_level_wind.h"
#include "env/ussa76.h"

namespace stratosat {

void BodyPoints(const Params& p, const Vec6& q, Vec3* r_B, Vec3* r_T, Vec3* r_S) {
  // e = (-sin(alpha) cos(beta), sin(beta), cos(alpha) cos(beta)) (errata, "Conventions")
  const double a = q[kAlpha], b = q[kBeta];
  const Vec3 e = {-std::sin(a) * std::cos(b), std::sin(b), std::cos(a) * std::cos(b)};
  *r_B = {q[kX], q[kY], q[kZ]};
  for (int i = 0; i < 3; ++i) {
    (*r_T)[i] = q[i] + 0.5 * p.l * e[i];
    (*r_S)[i] = q[i] + p.l * e[i];
  }
}

Environment::Environment(const Params& p, const EnvironmentConfig& c,
                         std::shared_ptr<const WindField> wind, const State& initial)
    : p_(p), config_(c), wind_(std::move(wind)) {
  if (!wind_) throw std::invalid_argument("Environment: no wind field");
  Vec3 r_B, r_T, r_S;
  BodyPoints(p, initial.q, &r_B, &r_T, &r_S);
  const double h_B = AltitudeFromPaperZ(r_B[2]), h_S = AltitudeFromPaperZ(r_S[2]),
               h_T = AltitudeFromPaperZ(r_T[2]);
  interface_ = std::isnan(c.interface_altitude) ? 0.5 * (h_B + h_S) : c.interface_altitude;
  const bool standard = c.atmosphere == EnvironmentConfig::Atmosphere::kUssa76;
  // the weight at the start with this atmosphere's gravities
  const double W0 = standard ? p.m_B * StandardGravity(h_B) + p.m_T * StandardGravity(h_T) +
                                   p.m_S * StandardGravity(h_S)
                             : p.Weight();
  if (c.buoyancy == EnvironmentConfig::Buoyancy::kSuperpressure) {
    if (!standard) {
      throw std::invalid_argument(
          "a superpressure balloon needs the \"ussa76\" atmosphere (the paper's density does not "
          "change with altitude)");
    }
    volume_ = SuperpressureVolumeFor(W0, h_B);
    B0_ = SuperpressureBuoyancy(volume_, h_B);
  } else {
    B0_ = p.B_is_balance ? W0 : p.B;
  }
  // the kinks of the density (the paper atmosphere's interface) and of the wind, merged
  kinks_ = wind_->Kinks();
  if (!standard) kinks_.push_back(interface_);
  std::sort(kinks_.begin(), kinks_.end());
  kinks_.erase(std::unique(kinks_.begin(), kinks_.end()), kinks_.end());
}

std::shared_ptr<Environment> Environment::Paper(const Params& p, const State& initial) {
  EnvironmentConfig c;
  Vec3 r_B, r_T, r_S;
  BodyPoints(p, initial.q, &r_B, &r_T, &r_S);
  const double interface = 0.5 * (AltitudeFromPaperZ(r_B[2]) + AltitudeFromPaperZ(r_S[2]));
  c.interface_altitude = interface;
  return std::make_shared<Environment>(
      p, c, std::make_shared<TwoLevelWind>(p.V35, p.V20, interface), initial);
}

double Environment::Buoyancy(double altitude_B) const {
  return volume_ > 0 ? SuperpressureBuoyancy(volume_, altitude_B) : B0_;
}

Surroundings Environment::AtBodies(double t, const Vec3& r_B, const Vec3& r_T,
                                   const Vec3& r_S) const {
  Surroundings s;
  const double h_B = AltitudeFromPaperZ(r_B[2]);
  if (config_.atmosphere == EnvironmentConfig::Atmosphere::kUssa76) {
    const double h_S = AltitudeFromPaperZ(r_S[2]);
    s.rho_B = StandardDensity(h_B);
    s.g_B = StandardGravity(h_B);
    s.rho_S = StandardDensity(h_S);
    s.g_S = StandardGravity(h_S);
    s.g_T = StandardGravity(AltitudeFromPaperZ(r_T[2]));
  } else {
    s.rho_B = p_.rho_B;
    s.rho_S = p_.rho_S;
    s.g_B = p_.g_B;
    s.g_T = p_.g_T;
    s.g_S = p_.g_S;
  }
  s.B = Buoyancy(h_B);
  s.wind_B = wind_->At(t, r_B);
  s.wind_S = wind_->At(t, r_S);
  return s;
}

double Environment::GravityAt(double, const Vec3& r_P) const {
  if (config_.atmosphere == EnvironmentConfig::Atmosphere::kUssa76) {
    return StandardGravity(AltitudeFromPaperZ(r_P[2]));
  }
  return p_.g_T;
}

double Environment::DensityAt(double, const Vec3& r_P) const {
  const double h = AltitudeFromPaperZ(r_P[2]);
  if (config_.atmosphere == EnvironmentConfig::Atmosphere::kUssa76) {
    return StandardDensity(h);
  }
  return h >= interface_ ? p_.rho_B : p_.rho_S;
}

Surroundings Environment::AtState(double t, const Vec6& q) const {
  Vec3 r_B, r_T, r_S;
  BodyPoints(p_, q, &r_B, &r_T, &r_S);
  return AtBodies(t, r_B, r_T, r_S);
}

}  // namespace stratosat

#include "sim/environment_guard.h"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>

#include "env/gridded_wind.h"
#include "io/number_text.h"

namespace stratosat {

namespace {

struct Where {
  const char* what;  // "balloon", "sail", ...
  const Vec3* r;     // paper frame [m]
};

[[noreturn]] void Refused(double t, std::initializer_list<Where> points, const char* why) {
  bool finite = std::isfinite(t);
  std::string at;
  for (const Where& p : points) {
    for (double c : *p.r) finite = finite && std::isfinite(c);
    at += std::string(at.empty() ? "" : ", ") + p.what + " at altitude " +
          NumberText(AltitudeFromPaperZ((*p.r)[2])) + " m";
  }
  throw OutsideEnvironmentError(
      t, finite, std::string(why) + " (lookup at t = " + NumberText(t) + " s: " + at + ")");
}

// f() with the environment's refusals turned into OutsideEnvironmentError
template <class F>
auto Guarded(double t, std::initializer_list<Where> points, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const GriddedWindRangeError& e) {
    Refused(t, points, e.what());
  } catch (const std::out_of_range& e) {
    Refused(t, points, e.what());
  } catch (const std::domain_error& e) {
    Refused(t, points, e.what());
  }
}

}  // namespace

EnvironmentGuard::EnvironmentGuard(std::shared_ptr<const Environment> env) : env_(std::move(env)) {
  if (!env_) throw std::invalid_argument("EnvironmentGuard: no environment");
}

Surroundings EnvironmentGuard::AtBodies(double t, const Vec3& r_B, const Vec3& r_T,
                                        const Vec3& r_S) const {
  return Guarded(t, {{"balloon", &r_B}, {"tether's midpoint", &r_T}, {"sail", &r_S}},
                 [&] { return env_->AtBodies(t, r_B, r_T, r_S); });
}

double EnvironmentGuard::DensityAt(double t, const Vec3& r_P) const {
  return Guarded(t, {{"tether point", &r_P}}, [&] { return env_->DensityAt(t, r_P); });
}

double EnvironmentGuard::GravityAt(double t, const Vec3& r_P) const {
  return Guarded(t, {{"tether point", &r_P}}, [&] { return env_->GravityAt(t, r_P); });
}

Vec3 EnvironmentGuard::WindAt(double t, const Vec3& r_P) const {
  return Guarded(t, {{"tether point", &r_P}}, [&] { return env_->WindAt(t, r_P); });
}

}  // namespace stratosat

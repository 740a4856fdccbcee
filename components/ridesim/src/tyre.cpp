#include "aras/ridesim/tyre.hpp"

#include <algorithm>
#include <cmath>

namespace aras::ridesim {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;
}

double lateral_force_ratio(const TyreParameters& tyre, double slip, double camber, double mu) {
  // Camber thrust as the slip angle that would give the same force in the linear range, so that
  // slip and camber saturate together against the same friction.
  const double equivalent_slip = slip + tyre.camber_stiffness / tyre.cornering_stiffness * camber;
  const double c = tyre.lateral_shape;
  const double b = tyre.cornering_stiffness / (c * mu);  // slope B C D = cornering stiffness
  const double bx = b * equivalent_slip;
  const double e = tyre.lateral_curvature;
  return mu * std::sin(c * std::atan(bx - e * (bx - std::atan(bx))));
}

double slip_ratio_for(const TyreParameters& tyre, double ratio, double mu) {
  const double c = tyre.longitudinal_shape;
  const double b = tyre.slip_stiffness / (c * mu);
  const double peak_slip = std::tan(kHalfPi / c) / b;
  const double fraction = ratio / mu;
  if (std::abs(fraction) >= 1.0) return std::copysign(peak_slip, ratio);
  return std::tan(std::asin(fraction) / c) / b;
}

TyreForces combined_forces(const TyreParameters& tyre, double load, double longitudinal_demand,
                           double slip, double camber, double mu) {
  TyreForces out;
  if (load <= 0.0) return out;
  const double limit = mu * load;
  const double lateral = load * lateral_force_ratio(tyre, slip, camber, mu);
  out.utilisation = std::hypot(longitudinal_demand, lateral) / limit;
  const double scale = out.utilisation > 1.0 ? 1.0 / out.utilisation : 1.0;
  out.longitudinal = longitudinal_demand * scale;
  out.lateral = lateral * scale;
  out.slip_ratio = slip_ratio_for(tyre, out.longitudinal / load, mu);
  return out;
}

}  // namespace aras::ridesim

// The tyre of the ride simulator's plant: a Pacejka magic formula for the pure lateral force,
// with camber thrust as an equivalent slip angle, a magic formula for the longitudinal force, and
// a friction ellipse that combines them under the road's friction coefficient. Quasi-static: no
// relaxation length, no wheel-spin state (see the plant's README for what that leaves out).
#pragma once

namespace aras::ridesim {

struct TyreParameters {
  double cornering_stiffness = 12.0;  // lateral force per load per rad of slip angle [1/rad] > 0
  double camber_stiffness = 0.9;      // lateral force per load per rad of camber [1/rad] >= 0
  double lateral_shape = 1.1;         // magic formula C of the lateral force [-], 1..1.6
  double lateral_curvature = 0.0;     // magic formula E of the lateral force [-], -1..0.9
  double slip_stiffness = 16.0;       // longitudinal force per load per unit slip ratio [-] > 0
  double longitudinal_shape = 1.4;    // magic formula C of the longitudinal force [-], 1.05..1.8
};

// The pure lateral force per load F_y0 / F_z [-] at slip angle `slip` and camber `camber` (both
// positive to the left, camber = lean to the left) on a road of friction coefficient `mu`.
double lateral_force_ratio(const TyreParameters& tyre, double slip, double camber, double mu);

// The longitudinal slip ratio at which the tyre delivers force-per-load `ratio` [-] (|ratio| <
// mu); at or past mu, the slip of the peak, with ratio's sign.
double slip_ratio_for(const TyreParameters& tyre, double ratio, double mu);

// Both forces of one wheel once the friction ellipse is applied: the demanded longitudinal force
// and the pure lateral force, scaled together onto the ellipse when their combination exceeds
// mu times the load.
struct TyreForces {
  double longitudinal = 0.0;  // [N], + forward
  double lateral = 0.0;       // [N], + left
  double utilisation = 0.0;   // |F| / (mu F_z) before scaling [-]; > 1 means saturated
  double slip_ratio = 0.0;    // of the delivered longitudinal force [-]
};
TyreForces combined_forces(const TyreParameters& tyre, double load, double longitudinal_demand,
                           double slip, double camber, double mu);

}  // namespace aras::ridesim

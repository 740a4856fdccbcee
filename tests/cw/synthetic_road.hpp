// Roads made of straights, clothoid transitions and arcs, sampled into the planner's RoadAhead:
// the curve-warning tests and benchmark need exact, known geometry independent of any map file.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "aras/cw/types.hpp"

namespace aras::cw::testing {

// A curve starting at `start` (arc length of the lane centre): clothoid from 0 to 1/radius over
// `transition`, arc of `arc_length`, clothoid back to 0. Positive radius turns left.
struct Curve {
  double start = 200.0;      // [m]
  double radius = 50.0;      // [m], > 0 left, < 0 right
  double arc_length = 60.0;  // [m]
  double transition = 20.0;  // [m]

  double curvature(double s) const {
    const double k = 1.0 / radius;
    const double d = s - start;
    if (d < 0.0) return 0.0;
    if (d < transition) return k * d / transition;
    if (d < transition + arc_length) return k;
    if (d < 2.0 * transition + arc_length)
      return k * (2.0 * transition + arc_length - d) / transition;
    return 0.0;
  }
};

struct SyntheticRoad {
  std::vector<Curve> curves;
  double lane_half_width = 1.75;  // [m]

  double curvature(double s) const {
    double k = 0.0;
    for (const auto& curve : curves) k += curve.curvature(s);
    return k;
  }

  // The curvature a rider at `speed` follows at `s`: the lane's, averaged over a quarter second
  // either side, since no motorcycle can follow a step in curvature (an arc straight off a line)
  // the instant it comes [1/m].
  double followed_curvature(double s, double speed) const {
    const double half = 0.25 * speed;
    if (half <= 0.0) return curvature(s);
    constexpr int kPoints = 21;
    double sum = 0.0;
    for (int i = 0; i < kPoints; ++i) sum += curvature(s - half + 2.0 * half * i / (kPoints - 1));
    return sum / kPoints;
  }

  // The road ahead of `s` over `length` metres every `spacing` metres.
  RoadAhead ahead(double s, double length = 400.0, double spacing = 1.0) const {
    RoadAhead road;
    road.s = s;
    road.spacing = spacing;
    const int samples = static_cast<int>(length / spacing) + 1;
    for (int i = 0; i < samples; ++i) {
      road.kappa.push_back(curvature(s + i * spacing));
      road.b_left.push_back(lane_half_width);
      road.b_right.push_back(-lane_half_width);
    }
    road.distance_to_next_curve = -1.0;
    for (const auto& curve : curves) {
      if (curve.start >= s) {
        const double d = curve.start - s;
        road.distance_to_next_curve =
            road.distance_to_next_curve < 0.0 ? d : std::min(road.distance_to_next_curve, d);
      } else if (s < curve.start + 2.0 * curve.transition + curve.arc_length) {
        road.distance_to_next_curve = 0.0;
      }
    }
    return road;
  }
};

}  // namespace aras::cw::testing

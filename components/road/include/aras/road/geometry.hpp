// Exact evaluation of a road's reference line and lanes at any s. Spirals use Fresnel integrals,
// poly3 inverts its arc length by Gauss-Legendre quadrature and Newton, paramPoly3 maps s to p
// linearly (pRange arcLength: p = ds; normalized: p = ds / length), as OpenDRIVE tools do.
#pragma once

#include "aras/road/map.hpp"

namespace aras::road {

// A point of a curve with its tangent direction, curvature (positive turning left) and the
// curvature's derivative along s.
struct Pose {
  double x = 0.0, y = 0.0;  // [m]
  double hdg = 0.0;         // [rad], not wrapped
  double kappa = 0.0;       // [1/m]
  double dkappa = 0.0;      // [1/m^2]
};

Pose geometry_pose(const Geometry& geometry, double ds);

// The reference line at s, clamped into [0, road.length].
Pose reference_pose(const Road& road, double s);

// A lateral offset t(s) (positive left of the reference line) with its first two derivatives.
struct Offset {
  double t = 0.0, dt = 0.0, ddt = 0.0;
};

Offset lane_offset(const Road& road, double s);
// Outer border of lane `id` (0: the centre lane, i.e. the lane offset).
Offset lane_border(const Road& road, double s, int id);
// Centre line of lane `id`: midway between its inner and outer borders.
Offset lane_centre(const Road& road, double s, int id);
// The two borders of lane `id` at s as lateral offsets (left > right), whichever side it is on.
struct LaneBorders {
  double left = 0.0, right = 0.0;  // [m]
};
LaneBorders lane_borders(const Road& road, double s, int id);

// Width of lane `id` at s (its width polynomial of the lane section at s) [m].
double lane_width(const Road& road, double s, int id);

// The curve P(s) = R(s) + t(s) N(s) parallel to the reference line, e.g. a lane centre, oriented
// along +s, with the arc length of P per unit s.
struct OffsetPose {
  Pose pose;
  double t = 0.0;          // lateral offset used [m]
  double arc_per_s = 1.0;  // d(arc length of P)/ds [-]
};
OffsetPose offset_pose(const Road& road, double s, const Offset& offset);

// Speed limit of lane `id` at s: the lane's own record, else the road type's [m/s]; NaN where
// it is not known, +inf for "no limit".
double speed_limit(const Road& road, double s, int id);

// Heading wrapped to (-pi, pi].
double wrap_angle(double angle);

}  // namespace aras::road

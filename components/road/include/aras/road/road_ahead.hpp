// The road ahead of a vehicle on a lane: the next L metres along the driven lane's centre line,
// across lane sections, successor roads and junctions, sampled every `step` metres of that
// centre line. Values are in the driving direction: a lane driven against its road's s (left
// lanes under right-hand traffic) has its curvature negated and its sides swapped.
#pragma once

#include <string>
#include <vector>

#include "aras/road/map.hpp"

namespace aras::road {

struct LanePosition {
  const Road* road = nullptr;
  int lane = 0;    // OpenDRIVE lane id
  double s = 0.0;  // on the road's reference line [m]
};

// +1 when lane `lane` is driven along its road's s, -1 against it (by the road's rule).
int driving_direction(const Road& road, int lane);

// The narrowest lane a motorcycle is taken to ride in by default [m].
inline constexpr double kMinDrivenLaneWidth = 2.0;

// The driving lane a vehicle in the road's +s direction keeps to at s: the outermost driving lane
// of the +s side (right under RHT, left under LHT) at least kMinDrivenLaneWidth wide there, or the
// outermost driving lane if none is. Throws MapError if there is no driving lane.
int default_lane(const Road& road, double s);

struct RoadAheadOptions {
  double length = 300.0;           // how far ahead [m] > 0
  double step = 1.0;               // sample spacing along the lane centre [m] > 0
  double curve_curvature = 0.002;  // a curve starts where |kappa| reaches this [1/m]
  double integration_step = 0.25;  // s step for the lane centre's arc length [m]
};

struct AheadSample {
  double distance = 0.0;  // along the lane centre from the start [m]
  const Road* road = nullptr;
  int lane = 0;
  double s = 0.0;                         // on that road's reference line [m]
  double x = 0.0, y = 0.0;                // lane centre in the map frame [m]
  double hdg = 0.0;                       // driving direction [rad]
  double kappa = 0.0;                     // lane centre curvature, + turning left [1/m]
  double b_left = 0.0;                    // lane centre to the left border, > 0 [m]
  double b_right = 0.0;                   // lane centre to the right border, < 0 [m]
  double speed_limit = kUnsetSpeedLimit;  // [m/s], NaN not known, +inf no limit
};

struct RoadAhead {
  std::vector<AheadSample> samples;
  double next_curve_start = -1.0;  // distance of the first sample in a curve, -1 none [m]
  bool dead_end = false;           // the lane ended before `length`
};

RoadAhead road_ahead(const Map& map, const LanePosition& start, const RoadAheadOptions& options);

}  // namespace aras::road

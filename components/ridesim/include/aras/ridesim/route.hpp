// The lane the simulated rider rides: the digital road's road ahead from the scenario's start,
// sampled once for the whole ride, and the projection of the plant's map position onto it (the
// truth's s, n, alpha). Kept by index, so a projection step costs a few segments, not a search.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "aras/road/road_ahead.hpp"

namespace aras::ridesim {

struct RoutePosition {
  double distance = 0.0;  // along the lane centre from the start [m]
  double n = 0.0;         // from the lane centre, + left [m]
  double alpha = 0.0;     // heading relative to the lane direction, + left [rad]
  const road::AheadSample* sample = nullptr;  // the sample at or before `distance`
  double road_s = 0.0;                        // on that sample's road's reference line [m]
};

class Route {
 public:
  // The lane from `start` for `length` metres (shorter if the lane ends), every `step` metres.
  Route(const road::Map& map, const road::LanePosition& start, double length, double step = 0.5);

  // The nearest point of the lane centre to (x, y), searched from the last projection.
  RoutePosition project(double x, double y, double yaw);
  // The lane centre at `distance` [m] (clamped into the route).
  road::AheadSample at(double distance) const;
  double length() const;
  bool dead_end() const { return ahead_.dead_end; }
  const std::vector<road::AheadSample>& samples() const { return ahead_.samples; }

 private:
  road::RoadAhead ahead_;
  double step_;
  std::size_t hint_ = 0;
};

}  // namespace aras::ridesim

// The digital road's road ahead as the planner's RoadAhead, for the tools that plan on an
// OpenDRIVE map directly (aras-plan, the convergence sweep over the shared roads); the node gets
// the same from aras/road/ahead.
#pragma once

#include "aras/cw/types.hpp"
#include "aras/road/road_ahead.hpp"

namespace aras::cw {

// `ahead` sampled every `spacing` metres, at arc length `s` of the plan's axis [m].
inline RoadAhead planner_road(const road::RoadAhead& ahead, double s, double spacing) {
  RoadAhead road;
  road.s = s;
  road.spacing = spacing;
  for (const auto& sample : ahead.samples) {
    road.kappa.push_back(sample.kappa);
    road.b_left.push_back(sample.b_left);
    road.b_right.push_back(sample.b_right);
  }
  road.distance_to_next_curve = ahead.next_curve_start;
  return road;
}

}  // namespace aras::cw

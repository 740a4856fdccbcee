// The sections of config/road/road.yaml that more than the road node reads: the road ahead, whose
// curve_curvature is the one definition of a curve (aras-plan must judge curves as the node does).
#pragma once

#include "aras/road/road_ahead.hpp"
#include "aras/runtime/config.hpp"

namespace aras::road {

// The `ahead:` section (length, step, curve_curvature), each required and range-checked; a bad
// one throws runtime::ConfigError naming file and key.
RoadAheadOptions load_road_ahead_options(const runtime::ConfigNode& section);

}  // namespace aras::road

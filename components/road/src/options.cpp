#include "aras/road/options.hpp"

namespace aras::road {

RoadAheadOptions load_road_ahead_options(const runtime::ConfigNode& ahead) {
  RoadAheadOptions o;
  o.length = ahead.number("length", 50.0, 5000.0);
  o.step = ahead.number("step", 0.1, 50.0);
  o.curve_curvature = ahead.number("curve_curvature", 1e-5, 1.0);
  return o;
}

}  // namespace aras::road

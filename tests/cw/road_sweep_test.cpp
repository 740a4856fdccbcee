// Plans converge wherever a rider can be: on every road of the shared esmini and maliput files,
// every 40 m of the right-hand driving lane, at 10, 18 and 25 m/s in steady cornering below 6 m/s^2
// of lateral acceleration (on the lane's curvature over the next half second), a cold plan and the
// two warm-started plans after it (0.1 s apart, as the node plans) all converge. Places whose road
// ahead ends before half the horizon are not plans but UNAVAILABLE by design; they are counted, not
// planned.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "aras/cw/preview_planner.hpp"
#include "aras/road/geometry.hpp"
#include "aras/road/map.hpp"
#include "aras/road/road_ahead.hpp"
#include "planner_road.hpp"
#include "shipped_options.hpp"

namespace aras::cw {
namespace {

constexpr double kSpacing = 40.0;          // between planned places [m]
constexpr double kMaxSteadyLateral = 6.0;  // a rider can corner steadily below this [m/s^2]

struct SweepCounts {
  int places = 0;       // (road, s, speed) planned [-]
  int too_short = 0;    // road ahead shorter than half the horizon [-]
  int cold_failed = 0;  // cold plans that did not converge [-]
  int warm_failed = 0;  // warm plans that did not converge [-]
};

class RoadSweep : public ::testing::TestWithParam<std::string> {
 protected:
  CwOptions options_ = testing::untimed_options();
  PreviewPlanner planner_{options_.planner, options_.vehicle, options_.rider, options_.friction};
};

TEST_P(RoadSweep, ColdAndWarmPlansConvergeEverywhereARiderCanBe) {
  const road::Map map = road::load_opendrive(std::string(ARAS_TEST_ROADS_DIR "/") + GetParam());
  road::RoadAheadOptions ahead_options;
  ahead_options.length = 400.0;
  ahead_options.step = 1.0;
  SweepCounts counts;
  const vehicle::VehicleParameters& vehicle = options_.vehicle;
  for (const road::Road& road : map.roads) {
    for (double s = 0.0; s < road.length; s += kSpacing) {
      const int lane = road::default_lane(road, s);
      for (const double speed : {10.0, 18.0, 25.0}) {
        double distance = 0.0;
        for (int plan = 0; plan < 3; ++plan) {
          const double here = s + distance;  // lanes of the +s side: s grows along the lane
          if (here > road.length) break;
          const road::RoadAhead ahead =
              road::road_ahead(map, road::LanePosition{&road, lane, here}, ahead_options);
          const RoadAhead planned = planner_road(ahead, distance, ahead_options.step);
          if (ahead.samples.empty()) break;
          // A rider following the lane steadily: its curvature over the next half second (a
          // metre-long kink between two geometries is no state a motorcycle can be in).
          double kappa = 0.0;
          const std::size_t reach =
              std::min(ahead.samples.size(), static_cast<std::size_t>(0.5 * speed) + 1);
          for (std::size_t i = 0; i < reach; ++i) kappa += ahead.samples[i].kappa / reach;
          if (plan == 0 && speed * speed * std::abs(kappa) >= kMaxSteadyLateral) break;
          VehicleState state;
          state.speed = speed;
          state.yaw_rate = speed * kappa;
          state.roll = vehicle::steady_turn_roll(vehicle, speed, state.yaw_rate);
          if (plan == 0) planner_.reset();
          const PreviewManoeuvre& p = planner_.plan(state, planned);
          if (plan == 0) ++counts.places;
          if (p.status != PlanStatus::kOk) {
            if (*p.failure != '\0' && std::string(p.failure).find("shorter") != std::string::npos) {
              ++counts.too_short;
              break;
            }
            (plan == 0 ? counts.cold_failed : counts.warm_failed)++;
            ADD_FAILURE() << GetParam() << " road " << road.id << " lane " << lane << " s " << here
                          << " at " << speed << " m/s, kappa " << kappa << ": "
                          << (plan == 0 ? "cold" : "warm") << " plan " << p.failure << " after "
                          << p.iterations << " iterations";
          }
          distance += 0.1 * speed;
        }
      }
    }
  }
  std::printf("%s: %d places, %d with too short a road ahead, %d cold and %d warm failures\n",
              GetParam().c_str(), counts.places, counts.too_short, counts.cold_failed,
              counts.warm_failed);
  EXPECT_GT(counts.places - counts.too_short, 0);
}

INSTANTIATE_TEST_SUITE_P(SharedRoads, RoadSweep,
                         ::testing::Values("esmini_curves.xodr", "esmini_tunnels.xodr",
                                           "maliput_SpiralRoad.xodr",
                                           "maliput_ParametricCubicCurveComplexRoad.xodr"),
                         [](const auto& param_info) {
                           std::string name =
                               param_info.param.substr(0, param_info.param.find('.'));
                           for (char& c : name) {
                             if (c == '_') c = 'X';
                           }
                           return name;
                         });

}  // namespace
}  // namespace aras::cw

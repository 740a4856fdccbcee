// One ride: the plant integrated with fixed-step RK4 at `plant_step`, the rider acting every
// `rider_period`, the lead vehicle, the truth, and the sensors' frames, all on the simulated
// clock from the scenario's start. Deterministic for a scenario and seed: nothing reads a clock
// or an unseeded random source, so the same ride gives the same frames byte for byte.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "aras/gateway/can_frame.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/ridesim/plant.hpp"
#include "aras/ridesim/rider.hpp"
#include "aras/ridesim/route.hpp"
#include "aras/ridesim/scenario.hpp"
#include "aras/ridesim/sensors.hpp"
#include "aras/ridesim/truth.hpp"
#include "aras/road/geo_projection.hpp"
#include "aras/road/map.hpp"

namespace aras::ridesim {

struct SimulationOptions {
  double plant_step = 0.002;   // RK4 step [s]: 500 Hz, every DBC cycle time a multiple of it
  double rider_period = 0.01;  // the rider's control period [s], a multiple of plant_step
  double margin = 200.0;       // road beyond the end distance the route covers [m]
};

// What a finished (or stopped) ride did.
struct RideSummary {
  double time = 0.0;                // simulated [s]
  double distance = 0.0;            // along the lane [m]
  double max_speed = 0.0;           // [m/s]
  double max_lean = 0.0;            // |roll| [rad]
  double min_curve_margin = 1.0;    // [-]
  double max_offset = 0.0;          // |n| from the lane centre [m]
  std::uint64_t frames = 0;         // sent on CAN [-]
  std::uint64_t warnings_seen = 0;  // HMI warning onsets the rider saw [-]
  std::string ended;                // why it ended; empty while it runs
};

class Simulation {
 public:
  Simulation(const Scenario& scenario, const gateway::Dbc& dbc,
             const SimulationOptions& options = {});

  // Advances to `until` [s] (rounded to the plant step), appending the frames sent on the way.
  // Once the ride has ended it stays where it is.
  void advance_to(double until, std::vector<gateway::CanFrame>& frames);
  // A frame from the bus: the HMI's command (HMI_Command) tells the rider what is shown. Other
  // frames, and frames that fail their E2E check, are ignored (counted).
  void receive(const gateway::CanFrame& frame);

  const Truth& truth() const { return truth_; }
  const RideSummary& summary() const { return summary_; }
  bool ended() const { return !summary_.ended.empty(); }
  const Scenario& scenario() const { return scenario_; }
  const road::Map& map() const { return *map_; }
  // The map's geoReference (null: the map has none).
  const road::GeoProjection* projection() const { return projection_.get(); }
  std::uint64_t ignored_frames() const { return ignored_; }

 private:
  void step_plant();
  void update_truth();
  void check_end();

  Scenario scenario_;
  SimulationOptions options_;
  const gateway::Dbc& dbc_;
  std::unique_ptr<road::Map> map_;
  std::unique_ptr<road::GeoProjection> projection_;
  std::unique_ptr<Route> route_;
  Plant plant_;
  Rider rider_;
  Sensors sensors_;
  gateway::E2eChecker hmi_checker_;
  PlantState state_;
  RiderControls controls_;
  RoutePosition position_;
  Truth truth_;
  RideSummary summary_;
  std::int64_t step_count_ = 0;
  int rider_every_ = 5;
  bool warning_shown_ = false;
  double lead_distance_ = 0.0;  // along the route [m]
  double lead_speed_ = 0.0;     // [m/s]
  std::uint64_t ignored_ = 0;
};

}  // namespace aras::ridesim

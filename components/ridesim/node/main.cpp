// aras-ridesim: the ride simulator. A motorcycle and its rider on an OpenDRIVE road, the sensors'
// frames on CAN, the truth on aras/sim/truth, and the simulated clock of the run.
//   aras-ridesim --scenario FILE [--rider FILE] [--clock real|fast|lockstep] [--can URL]
//                [--duration S] [--real-time-factor F] [--participants NAME,...] [--truth FILE]
//                [--truth-state] [--config FILE]
// The simulation is the core (aras/ridesim/simulation.hpp); this file owns the clock, moves
// frames between the core and the CAN backend (or a candump file), converts the truth into its
// IDL type, and prints a status line per simulated second and a summary at the end.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "aras/bus/topics.hpp"
#include "aras/gateway/can_bus.hpp"
#include "aras/gateway/candump.hpp"
#include "aras/msg/simPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/ridesim/scenario.hpp"
#include "aras/ridesim/simulation.hpp"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/files.hpp"
#include "aras/runtime/json.hpp"
#include "aras/runtime/node.hpp"
#include "aras/runtime/paths.hpp"

namespace {

using namespace aras::ridesim;
using aras::runtime::ConfigError;
using aras::runtime::ConfigNode;

constexpr const char* kUsage =
    "usage: aras-ridesim --scenario FILE [--rider FILE] [--clock real|fast|lockstep] [--can URL]\n"
    "                    [--duration S] [--real-time-factor F] [--participants NAME,...]\n"
    "                    [--truth FILE] [--truth-state] [--config FILE]\n"
    "URL: udp-multicast://GROUP:PORT (default: the scenario's can) | socketcan:IFNAME |\n"
    "     candump:FILE (write a candump log with simulated-time stamps, send nothing)";

constexpr double kPi = 3.14159265358979323846;
constexpr double kClockStep = 0.01;  // one aras/clock step, one truth sample [s]

struct Arguments {
  std::string scenario;
  std::string rider;  // in place of the scenario's, "" its own
  std::string clock = "real";
  std::string can;
  double duration = 0.0;
  double real_time_factor = -1.0;  // < 0: the clock mode's default
  std::vector<std::string> participants;
  std::string truth_file;
  bool truth_state = false;  // also publish the truth as aras/state/vehicle (a perfect fusion)
  std::string config_file;
};

aras::msg::RiderIntent to_idl(RiderIntent intent) {
  switch (intent) {
    case RiderIntent::kCruising:
      return aras::msg::RIDER_CRUISING;
    case RiderIntent::kBrakingForCurve:
      return aras::msg::RIDER_BRAKING_FOR_CURVE;
    case RiderIntent::kReactingToHmi:
      return aras::msg::RIDER_REACTING_TO_HMI;
  }
  return aras::msg::RIDER_CRUISING;
}

void to_idl(const Truth& t, aras::msg::SimTruth& out) {
  out.x(t.x);
  out.y(t.y);
  out.yaw(t.yaw);
  out.speed(t.speed);
  out.accel_x(t.accel_x);
  out.yaw_rate(t.yaw_rate);
  out.yaw_accel(t.yaw_accel);
  out.roll(t.roll);
  out.roll_rate(t.roll_rate);
  out.road_id(t.road_id);
  out.lane(t.lane);
  out.s(t.s);
  out.n(t.n);
  out.alpha(t.alpha);
  out.distance(t.distance);
  out.curvature(t.curvature);
  out.curve_margin(t.curve_margin);
  out.throttle(t.throttle);
  out.front_brake_pressure(t.front_brake_pressure);
  out.rear_brake_pressure(t.rear_brake_pressure);
  out.steer(t.steer);
  out.intent(to_idl(t.intent));
  out.hmi_warning(t.hmi_warning);
  out.lead_present(t.lead_present);
  out.lead_range(t.lead_range);
  out.lead_speed(t.lead_speed);
}

// The truth as fusion would estimate it with perfect sensors: no uncertainty, always valid.
void to_idl(const Truth& t, const aras::road::GeoProjection* projection,
            aras::msg::VehicleState& out) {
  out.x(t.x);
  out.y(t.y);
  out.yaw(t.yaw);
  out.speed(t.speed);
  out.accel_x(t.accel_x);
  out.yaw_rate(t.yaw_rate);
  out.yaw_accel(t.yaw_accel);
  out.roll(t.roll);
  out.roll_rate(t.roll_rate);
  double latitude = 0.0, longitude = 0.0;
  if (projection != nullptr) projection->to_geodetic(t.x, t.y, latitude, longitude);
  out.latitude_deg(latitude);
  out.longitude_deg(longitude);
  out.valid(true);
  out.position_std(0.0);
  out.yaw_std(0.0);
  out.speed_std(0.0);
  out.roll_std(0.0);
}

void print_status(const Truth& t) {
  std::printf(
      "t %6.1f s  d %7.1f m  %5.1f m/s  roll %+6.1f deg  n %+5.2f m  throttle %3.0f %%  "
      "brake %5.1f bar  %s%s\n",
      t.time, t.distance, t.speed, t.roll * 180.0 / kPi, t.n, t.throttle * 100.0,
      t.front_brake_pressure / 1e5, to_string(t.intent), t.hmi_warning ? "  [HMI]" : "");
  std::fflush(stdout);
}

void print_summary(const Simulation& sim, double wall_seconds) {
  const RideSummary& s = sim.summary();
  aras::runtime::Json j;
  j["event"] = "summary";
  j["scenario"] = sim.scenario().name;
  j["ended"] = s.ended.empty() ? "stopped before its end" : s.ended;
  j["time"] = s.time;
  j["distance"] = s.distance;
  j["max_speed"] = s.max_speed;
  j["max_lean_deg"] = s.max_lean * 180.0 / kPi;
  j["min_curve_margin"] = s.min_curve_margin;
  j["max_offset"] = s.max_offset;
  j["frames"] = s.frames;
  j["warnings_seen"] = s.warnings_seen;
  j["wall_time"] = wall_seconds;
  std::printf("%s\n", aras::runtime::dump_json(j).c_str());
  std::fflush(stdout);
}

int run(const Arguments& args) {
  const ConfigNode config = ConfigNode::load_file(args.config_file);
  const std::string dbc_file = aras::runtime::beside(args.config_file, config.text("dbc"));
  const std::string plant_file = aras::runtime::beside(args.config_file, config.text("plant"));
  const aras::runtime::NodeOptions node_options =
      aras::runtime::load_node_options(config, "ridesim");
  config.finish();

  const aras::gateway::Dbc dbc = aras::gateway::load_dbc(dbc_file);
  const Scenario scenario = load_scenario(args.scenario, dbc, plant_file, args.rider);
  Simulation sim(scenario, dbc);

  const std::string url = args.can.empty() ? scenario.can : args.can;
  std::ofstream candump;
  std::unique_ptr<aras::gateway::CanBus> bus;
  if (url.rfind("candump:", 0) == 0) {
    candump.open(url.substr(8));
    if (!candump) throw ConfigError(url + ": cannot write the candump log");
  } else {
    aras::gateway::CanBusOptions bus_options;
    if (const auto* hmi = dbc.message("HMI_Command"))
      bus_options.receive_ids = {{hmi->id, hmi->extended}};
    bus = aras::gateway::open_can_bus(url, bus_options);
  }

  std::ofstream truth_csv;
  if (!args.truth_file.empty()) {
    truth_csv.open(args.truth_file);
    if (!truth_csv) throw ConfigError(args.truth_file + ": cannot write the truth");
    write_truth_header(truth_csv);
    write_truth_row(truth_csv, sim.truth());
  }

  aras::runtime::ClockOwnerOptions owner;
  owner.step = kClockStep;
  owner.duration = args.duration;
  owner.lockstep = args.clock == "lockstep";
  owner.real_time_factor = args.real_time_factor >= 0.0 ? args.real_time_factor
                           : args.clock == "real"       ? 1.0
                           : args.clock == "fast"       ? 10.0
                                                        : 0.0;
  owner.participants = args.participants;
  aras::runtime::Node node(node_options, owner);
  auto& truth_writer = node.advertise(aras::bus::kSimTruth);
  aras::msg::SimTruth truth;
  aras::runtime::Publisher<aras::msg::VehicleStatePubSubType>* state_writer =
      args.truth_state ? &node.advertise(aras::bus::kVehicleState) : nullptr;
  aras::msg::VehicleState state;
  std::vector<aras::gateway::CanFrame> frames, inbox;
  std::uint64_t failed_sends = 0, frames_sent = 0, frames_received = 0;
  // What the bus holds now, into the inbox; polled by lockstep while a step waits for frames.
  const auto take_received = [&] {
    aras::gateway::CanFrame received;
    while (bus && bus->receive(received, 0)) {
      inbox.push_back(received);
      ++frames_received;
    }
    return frames_received;
  };
  if (bus && !bus->lockstep_channel().empty()) {
    node.lockstep_received(bus->lockstep_channel(), take_received);
    node.lockstep_sent(bus->lockstep_channel(), [&] { return frames_sent; });
  }
  double next_status = 0.0;
  const std::uint64_t wall_start = aras::runtime::monotonic_ns();

  node.every(kClockStep, [&] {
    take_received();
    for (const auto& received : inbox) sim.receive(received);
    inbox.clear();
    frames.clear();
    sim.advance_to(node.now(), frames);
    for (const auto& frame : frames) {
      if (candump.is_open()) {
        candump << aras::gateway::format_candump_line(frame) << '\n';
      } else if (bus->send(frame)) {
        ++frames_sent;
      } else {
        ++failed_sends;
        node.count_drop();
      }
    }
    to_idl(sim.truth(), truth);
    truth_writer.publish(truth);
    if (state_writer != nullptr) {
      to_idl(sim.truth(), sim.projection(), state);
      state_writer->publish(state);
    }
    if (truth_csv.is_open()) write_truth_row(truth_csv, sim.truth());
    if (sim.truth().time + 1e-9 >= next_status) {
      print_status(sim.truth());
      next_status += 1.0;
    }
    if (failed_sends > 0) {
      node.set_health(
          aras::runtime::HealthState::kDegraded,
          "CAN: " + std::to_string(failed_sends) + " frames not sent: " + bus->last_error());
    }
    if (sim.ended()) node.request_stop();
  });
  const int code = node.spin();
  print_summary(sim, aras::runtime::ns_to_s(
                         static_cast<std::int64_t>(aras::runtime::monotonic_ns() - wall_start)));
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using aras::runtime::number_in;
  Arguments args;
  const auto app = aras::runtime::make_cli("aras-ridesim", kUsage);
  app->add_option("--scenario", args.scenario, "the ride (config/scenarios/*.yaml)")
      ->type_name("FILE")
      ->required();
  app->add_option("--rider", args.rider,
                  "ride the scenario with this rider (config/scenarios/riders/*.yaml) in place of "
                  "its own")
      ->type_name("FILE");
  app->add_option("--clock", args.clock, "real (default), fast or lockstep")
      ->type_name("MODE")
      ->check(CLI::IsMember({"real", "fast", "lockstep"}));
  app->add_option("--can", args.can, "CAN bus (default: the scenario's can)")->type_name("URL");
  app->add_option("--duration", args.duration, "simulated time to run at most, 0 = the ride [s]")
      ->type_name("S")
      ->check(number_in(0.0, 1e6));
  app->add_option("--real-time-factor", args.real_time_factor,
                  "simulated over wall time (real 1, fast 10, lockstep 0 = as fast as possible)")
      ->type_name("F")
      ->check(number_in(0.0, 1000.0));
  app->add_option("--participants", args.participants,
                  "lockstep: the components to wait for before the first step")
      ->type_name("NAME,...")
      ->delimiter(',');
  app->add_option("--truth", args.truth_file, "also write the truth of every step to FILE (CSV)")
      ->type_name("FILE");
  app->add_flag("--truth-state", args.truth_state,
                "also publish the truth as aras/state/vehicle, in place of fusion");
  aras::runtime::add_config_option(*app, args.config_file, "ridesim/ridesim.yaml");
  return aras::runtime::run_cli(*app, argc, argv, [&] { return run(args); });
}

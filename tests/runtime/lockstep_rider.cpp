// Test helper process: a rider holding speed on a straight line of the map (aras/state/vehicle
// every 10 ms of the node's clock) and the recorder of what the chain answers: one JSON line per
// aras/warning and aras/cw/preview sample received, every number in C99 hex-float notation so
// that two runs compare bit for bit. Feeds the road node in any clock mode; in lockstep under a
// clock owner its record is deterministic.
//   lockstep_rider --x X --y Y --yaw RAD --speed MPS
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "aras/msg/cwPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/node.hpp"

namespace {

// FNV-1a over the bytes of the numbers: a whole trajectory in one comparable value.
std::uint64_t fingerprint(const std::vector<const std::vector<double>*>& arrays) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (const auto* array : arrays) {
    for (const double value : *array) {
      unsigned char bytes[sizeof value];
      std::memcpy(bytes, &value, sizeof value);
      for (const unsigned char byte : bytes) hash = (hash ^ byte) * 1099511628211ULL;
    }
  }
  return hash;
}

}  // namespace

int main(int argc, char** argv) {
  double x = 0.0, y = 0.0, yaw = 0.0, speed = 20.0;  // [m], [m], [rad], [m/s]
  const auto app = aras::runtime::make_cli(
      "lockstep_rider", "usage: lockstep_rider [--x X] [--y Y] [--yaw RAD] [--speed MPS]");
  app->add_option("--x", x, "start, map frame east [m]")->check(aras::runtime::any_number());
  app->add_option("--y", y, "start, map frame north [m]")->check(aras::runtime::any_number());
  app->add_option("--yaw", yaw, "heading from east [rad]")->check(aras::runtime::any_number());
  app->add_option("--speed", speed, "[m/s]")->check(aras::runtime::any_number());
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    aras::runtime::Node node(aras::runtime::load_node_options(
        aras::runtime::ConfigNode::from_string("", "(defaults)"), "rider"));
    auto& writer = node.advertise(aras::bus::kVehicleState);
    node.subscribe(aras::bus::kWarning, [&](const aras::msg::Warning& w) {
      std::printf("{\"topic\":\"aras/warning\",\"t\":%.3f,\"stamp_ns\":%" PRIu64 ",\"seq\":%" PRIu64
                  ",\"level\":%d,\"risk_index\":\"%a\",\"distance_to_event\":\"%a\","
                  "\"time_to_event\":\"%a\",\"recommended_accel\":\"%a\",\"reason\":\"%s\"}\n",
                  node.now(), w.header().stamp_ns(), w.header().sequence_number(),
                  static_cast<int>(w.level()), w.risk_index(), w.distance_to_event(),
                  w.time_to_event(), w.recommended_accel(), w.reason().c_str());
      std::fflush(stdout);
    });
    node.subscribe(aras::bus::kPreview, [&](const aras::msg::PreviewManoeuvre& p) {
      // solve_time is wall time, the one field a lockstep run does not fix.
      std::printf("{\"topic\":\"aras/cw/preview\",\"t\":%.3f,\"stamp_ns\":%" PRIu64
                  ",\"seq\":%" PRIu64
                  ",\"status\":%d,\"iterations\":%u,\"cost\":\"%a\","
                  "\"trajectory\":\"%016" PRIx64 "\"}\n",
                  node.now(), p.header().stamp_ns(), p.header().sequence_number(),
                  static_cast<int>(p.status()), p.iterations(), p.cost(),
                  fingerprint({&p.s(), &p.u(), &p.a_x(), &p.j_x(), &p.phi(), &p.n()}));
      std::fflush(stdout);
    });
    aras::msg::VehicleState state;
    state.valid(true);
    state.yaw(yaw);
    state.speed(speed);
    const double start = node.now();  // simulated time: 0, the first step's
    node.every(0.01, [&] {
      const double d = speed * (node.now() - start);
      state.x(x + d * std::cos(yaw));
      state.y(y + d * std::sin(yaw));
      writer.publish(state);
    });
    return node.spin();
  });
}

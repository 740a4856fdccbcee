#include "aras/ridesim/truth.hpp"

#include <cstdio>

namespace aras::ridesim {

namespace {

// One table of the columns, so that header and rows cannot disagree.
struct Column {
  const char* name;
  double (*value)(const Truth&);
};

const Column kColumns[] = {
    {"time", [](const Truth& t) { return t.time; }},
    {"x", [](const Truth& t) { return t.x; }},
    {"y", [](const Truth& t) { return t.y; }},
    {"yaw", [](const Truth& t) { return t.yaw; }},
    {"speed", [](const Truth& t) { return t.speed; }},
    {"accel_x", [](const Truth& t) { return t.accel_x; }},
    {"yaw_rate", [](const Truth& t) { return t.yaw_rate; }},
    {"yaw_accel", [](const Truth& t) { return t.yaw_accel; }},
    {"roll", [](const Truth& t) { return t.roll; }},
    {"roll_rate", [](const Truth& t) { return t.roll_rate; }},
    {"lateral_speed", [](const Truth& t) { return t.lateral_speed; }},
    {"inertial_accel_x", [](const Truth& t) { return t.inertial_accel_x; }},
    {"com_accel_y", [](const Truth& t) { return t.com_accel_y; }},
    {"com_accel_z", [](const Truth& t) { return t.com_accel_z; }},
    {"s", [](const Truth& t) { return t.s; }},
    {"n", [](const Truth& t) { return t.n; }},
    {"alpha", [](const Truth& t) { return t.alpha; }},
    {"distance", [](const Truth& t) { return t.distance; }},
    {"curvature", [](const Truth& t) { return t.curvature; }},
    {"curve_margin", [](const Truth& t) { return t.curve_margin; }},
    {"throttle", [](const Truth& t) { return t.throttle; }},
    {"front_brake_pressure", [](const Truth& t) { return t.front_brake_pressure; }},
    {"rear_brake_pressure", [](const Truth& t) { return t.rear_brake_pressure; }},
    {"steer", [](const Truth& t) { return t.steer; }},
    {"front_wheel_speed", [](const Truth& t) { return t.front_wheel_speed; }},
    {"rear_wheel_speed", [](const Truth& t) { return t.rear_wheel_speed; }},
    {"engine_speed", [](const Truth& t) { return t.engine_speed; }},
    {"gear", [](const Truth& t) { return static_cast<double>(t.gear); }},
    {"abs_active", [](const Truth& t) { return t.abs_active ? 1.0 : 0.0; }},
    {"hmi_warning", [](const Truth& t) { return t.hmi_warning ? 1.0 : 0.0; }},
    {"lead_present", [](const Truth& t) { return t.lead_present ? 1.0 : 0.0; }},
    {"lead_range", [](const Truth& t) { return t.lead_range; }},
    {"lead_speed", [](const Truth& t) { return t.lead_speed; }},
};

}  // namespace

void write_truth_header(std::ostream& out) {
  for (const Column& c : kColumns) out << c.name << ',';
  out << "road_id,lane,intent\n";
}

void write_truth_row(std::ostream& out, const Truth& t) {
  char number[32];
  for (const Column& c : kColumns) {
    std::snprintf(number, sizeof number, "%.9g,", c.value(t));
    out << number;
  }
  out << t.road_id << ',' << t.lane << ',' << to_string(t.intent) << '\n';
}

}  // namespace aras::ridesim

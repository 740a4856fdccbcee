// The shipped gateway mapping against the vehicle DBC: assembly, validity from status bits and
// cycle times, enum and integer fields by their IDL names, transmit encoding, and configuration
// errors.
#include "aras/gateway/mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "aras/gateway/e2e.hpp"

namespace aras::gateway {
namespace {

const Dbc& dbc() {
  static const Dbc d = load_dbc(ARAS_CAN_CONFIG_DIR "/motorcycle.dbc");
  return d;
}

std::string shipped_text() {
  std::ifstream in(ARAS_CAN_CONFIG_DIR "/gateway.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

GatewayMapping shipped() {
  static const auto config = runtime::ConfigNode::from_string(shipped_text(), "gateway.yaml");
  return load_mapping(config, dbc());
}

std::vector<DecodedSignal> decoded(const std::string& message,
                                   const std::map<std::string, std::int64_t>& raw) {
  std::vector<DecodedSignal> out;
  for (const DbcSignal& s : dbc().message(message)->signals) {
    const auto found = raw.find(s.name);
    const std::int64_t r = found == raw.end() ? 0 : found->second;
    out.push_back({&s, r, to_physical(s, r), true});
  }
  return out;
}

const ReceiveMapping& receive_of(const GatewayMapping& mapping, const std::string& topic) {
  for (const auto& r : mapping.receive) {
    if (r.topic->name == topic) return r;
  }
  throw std::runtime_error("no receive mapping of " + topic);
}

const TransmitMapping& transmit_of(const GatewayMapping& mapping, const std::string& topic) {
  for (const auto& t : mapping.transmit) {
    if (t.topic->name == topic) return t;
  }
  throw std::runtime_error("no transmit mapping of " + topic);
}

// The value of field `name` in an assembled sample, and its validity flag.
double value(const TopicSample& s, const std::string& name) {
  for (std::size_t i = 0; i < s.mapping->fields.size(); ++i) {
    if (s.mapping->fields[i].field.info->name == name) return s.values[i];
  }
  throw std::runtime_error("no field " + name);
}

bool valid(const TopicSample& s, const std::string& name) {
  for (std::size_t i = 0; i < s.mapping->validity.size(); ++i) {
    if (s.mapping->validity[i].field.info->name == name) return s.validity[i];
  }
  throw std::runtime_error("no validity field " + name);
}

TEST(GatewayMapping, AssemblesImuSamplesAndFlagsFaults) {
  const GatewayMapping mapping = shipped();
  SensorAssembler assembler(mapping);
  std::vector<const TopicSample*> samples;
  assembler.on_frame(*dbc().message("IMU_Accel"), decoded("IMU_Accel", {{"IMU_AccelZ", 9810}}),
                     1.000, samples);
  EXPECT_TRUE(samples.empty()) << "IMU samples are published on IMU_Rates";
  assembler.on_frame(*dbc().message("IMU_Rates"), decoded("IMU_Rates", {{"IMU_YawRate", 1500}}),
                     1.005, samples);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0]->mapping->topic->name, "aras/sensor/imu");
  EXPECT_DOUBLE_EQ(value(*samples[0], "yaw_rate"), 0.15);
  EXPECT_DOUBLE_EQ(value(*samples[0], "accel_z"), 9.81);
  EXPECT_TRUE(valid(*samples[0], "rates_valid"));
  EXPECT_TRUE(valid(*samples[0], "accel_valid"));
  samples.clear();
  assembler.on_frame(*dbc().message("IMU_Rates"), decoded("IMU_Rates", {{"IMU_RatesStatus", 1}}),
                     1.010, samples);
  EXPECT_FALSE(valid(*samples[0], "rates_valid")) << "status bit 0: sensor fault";
  samples.clear();
  // IMU_Accel last seen at 1.000 s; its cycle is 10 ms: overdue after 25 ms.
  assembler.on_frame(*dbc().message("IMU_Rates"), decoded("IMU_Rates", {}), 1.040, samples);
  EXPECT_FALSE(valid(*samples[0], "accel_valid"));
  EXPECT_FALSE(valid(*samples[0], "rates_valid")) << "fields fed by a stale message";
  const auto late = assembler.overdue(1.040);
  EXPECT_NE(std::find(late.begin(), late.end(), "IMU_Accel"), late.end());
  EXPECT_NE(std::find(late.begin(), late.end(), "GNSS_Position"), late.end()) << "never seen";
}

TEST(GatewayMapping, EnumFieldsMapByEnumeratorNameAndIntegersByIdlRange) {
  const GatewayMapping mapping = shipped();
  SensorAssembler assembler(mapping);
  std::vector<const TopicSample*> samples;
  assembler.on_frame(*dbc().message("GNSS_Position"), decoded("GNSS_Position", {}), 0.99, samples);
  assembler.on_frame(*dbc().message("GNSS_Velocity"),
                     decoded("GNSS_Velocity", {{"GNSS_FixType", 3}, {"GNSS_NumSats", 11}}), 1.0,
                     samples);
  ASSERT_EQ(samples.size(), 1u);
  const TopicSample& gnss = *samples[0];
  EXPECT_TRUE(gnss.error.empty()) << gnss.error;
  const ReceiveMapping& r = receive_of(mapping, "aras/sensor/gnss");
  std::size_t fix = 0;
  while (r.fields[fix].field.info->name != "fix_type") ++fix;
  EXPECT_EQ(runtime::enumerator_name(*r.fields[fix].field.info, gnss.values[fix]), "GNSS_FIX_3D");
  EXPECT_EQ(value(gnss, "satellites"), 11.0);
  EXPECT_TRUE(valid(gnss, "valid")) << "a 3D fix";
  // The DBC's 3-bit signal carries 7, which no GnssFixType of the mapping names: not passed on.
  samples.clear();
  assembler.on_frame(*dbc().message("GNSS_Velocity"),
                     decoded("GNSS_Velocity", {{"GNSS_FixType", 7}}), 1.1, samples);
  EXPECT_EQ(samples[0]->error,
            "GNSS_Velocity.GNSS_FixType: raw value 7 is no GnssFixType of the mapping");
}

TEST(GatewayMapping, EncodesWarningsWithEnumeratorsAndClamping) {
  const GatewayMapping mapping = shipped();
  const TransmitMapping& warning = transmit_of(mapping, "aras/warning");
  // Values in the order of the mapping's signals, enums as enumerator index.
  std::map<std::string, double> by_field = {
      {"function", 0.0},  // ARAS_FUNCTION_CURVE_WARNING
      {"level", 2.0},     // WARNING_LEVEL_IMMINENT
      {"risk_index", 62.5},
      {"distance_to_event", 48.3},
      {"time_to_event", 30.0},  // beyond the 12.7 s the signal carries: clamped
      {"recommended_accel", -3.2}};
  const auto values = [&] {
    std::vector<double> out;
    for (const TransmitRule& rule : warning.signals)
      out.push_back(by_field.at(std::string(rule.field.info->name)));
    return out;
  };
  CanFrame frame;
  std::string error;
  ASSERT_TRUE(encode_transmit(warning, values(), frame, error)) << error;
  EXPECT_EQ(frame.id, 0x300u);
  std::vector<DecodedSignal> out;
  ASSERT_TRUE(decode_message(*warning.message, frame, out));
  std::map<std::string, double> signals;
  for (const auto& d : out) signals[d.signal->name] = d.value;
  EXPECT_EQ(signals["ARAS_Function"], 1);
  EXPECT_EQ(signals["ARAS_Level"], 2);
  EXPECT_DOUBLE_EQ(signals["ARAS_RiskIndex"], 62.5);
  EXPECT_NEAR(signals["ARAS_DistanceToEvent"], 48.3, 0.05);
  EXPECT_DOUBLE_EQ(signals["ARAS_TimeToEvent"], 12.7);
  EXPECT_NEAR(signals["ARAS_RecommendedAccel"], -3.2, 0.05);
  // No event ahead (-1) is the DBC's NoEvent, not "at the hazard" (0 m, 0 s).
  by_field["distance_to_event"] = -1.0;
  by_field["time_to_event"] = -1.0;
  ASSERT_TRUE(encode_transmit(warning, values(), frame, error)) << error;
  ASSERT_TRUE(decode_message(*warning.message, frame, out));
  for (const auto& d : out) {
    if (d.signal->name == "ARAS_DistanceToEvent" || d.signal->name == "ARAS_TimeToEvent") {
      EXPECT_EQ(d.signal->values.at(d.raw), "NoEvent") << d.signal->name;
    }
  }
  // A value no enumerator has (a foreign writer's bytes) is refused, never sent as another one.
  by_field["level"] = 9.0;
  EXPECT_FALSE(encode_transmit(warning, values(), frame, error));
  EXPECT_EQ(error, "aras/warning.level: 9.000000 is no WarningLevel");
  by_field["level"] = 2.0;
  by_field["risk_index"] = std::nan("");
  EXPECT_FALSE(encode_transmit(warning, values(), frame, error));
}

TEST(GatewayMapping, AnEnumeratorWithoutCanValueIsNamedAndNotSent) {
  std::string text = shipped_text();
  const std::string lane = ", ARAS_FUNCTION_LANE_CHANGE_SUPPORT: 5";
  text.replace(text.find(lane), lane.size(), "");
  const GatewayMapping mapping =
      load_mapping(runtime::ConfigNode::from_string(text, "gateway.yaml"), dbc());
  EXPECT_EQ(unmapped_enumerators(mapping),
            std::vector<std::string>{"aras/warning.function: ARAS_FUNCTION_LANE_CHANGE_SUPPORT"});
  const TransmitMapping& warning = transmit_of(mapping, "aras/warning");
  std::vector<double> values(warning.signals.size(), 0.0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (warning.signals[i].field.info->name == "function") values[i] = 4.0;
  }
  CanFrame frame;
  std::string error;
  EXPECT_FALSE(encode_transmit(warning, values, frame, error));
  EXPECT_EQ(error, "aras/warning.function: no DBC value for ARAS_FUNCTION_LANE_CHANGE_SUPPORT");
}

TEST(GatewayMapping, ConfigurationErrorsNameFileAndKey) {
  auto error_of = [](const std::string& text) {
    try {
      load_mapping(runtime::ConfigNode::from_string(text, "gateway.yaml"), dbc());
    } catch (const runtime::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string text = shipped_text();
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    return changed;
  };
  EXPECT_EQ(error_of(replace("IMU_Rates.IMU_YawRate", "IMU_Rates.IMU_Yaw")),
            "gateway.yaml: receive.aras/sensor/imu.fields.yaw_rate: message IMU_Rates has no "
            "signal 'IMU_Yaw'");
  EXPECT_EQ(error_of(replace("publish_on: RADAR_Target", "publish_on: LIDAR")),
            "gateway.yaml: receive.aras/sensor/radar.publish_on: no message 'LIDAR' in the DBC");
  EXPECT_EQ(error_of(replace("      yaw_rate: IMU_Rates", "      yaw_rat: IMU_Rates")),
            "gateway.yaml: receive.aras/sensor/imu.fields.yaw_rat: aras::msg::Imu has no number, "
            "boolean or enum field 'yaw_rat' (it has: roll_rate, pitch_rate, yaw_rate, accel_x, "
            "accel_y, accel_z, rates_valid, accel_valid)");
  EXPECT_EQ(error_of(replace("aras/sensor/radar:\n", "aras/sensor/lidar:\n")),
            "gateway.yaml: receive.aras/sensor/lidar: not a topic of the bus");
  EXPECT_EQ(
      error_of(replace("WARNING_LEVEL_IMMINENT: 2", "WARNING_LEVEL_PANIC: 2")),
      "gateway.yaml: transmit.aras/warning.signals.ARAS_Level.values.WARNING_LEVEL_PANIC: not an "
      "enumerator of WarningLevel");
  const std::string fix_type = text.substr(text.find("fix_type: {"));
  EXPECT_EQ(error_of(replace(fix_type.substr(0, fix_type.find('\n')),
                             "fix_type: GNSS_Velocity.GNSS_FixType")),
            "gateway.yaml: receive.aras/sensor/gnss.fields.fix_type: fix_type is a GnssFixType: "
            "give its DBC values as {signal or field: ..., values: {GNSS_FIX_NONE: RAW, ...}}");
  EXPECT_EQ(error_of(replace("rates_valid: {status", "roll_rate: {status")),
            "gateway.yaml: receive.aras/sensor/imu.validity.roll_rate: roll_rate is a double; "
            "validity fills booleans");
}

}  // namespace
}  // namespace aras::gateway

// The shipped gateway mapping against the vehicle DBC: assembly, validity from status bits and
// cycle times, transmit encoding, and configuration errors.
#include "aras/gateway/mapping.hpp"

#include <gtest/gtest.h>

#include <fstream>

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

TEST(GatewayMapping, AssemblesImuSamplesAndFlagsFaults) {
  const GatewayMapping mapping = shipped();
  SensorAssembler assembler(mapping);
  std::vector<TopicSample> samples;
  assembler.on_frame(*dbc().message("IMU_Accel"), decoded("IMU_Accel", {{"IMU_AccelZ", 9810}}),
                     1.000, samples);
  EXPECT_TRUE(samples.empty()) << "IMU samples are published on IMU_Rates";
  assembler.on_frame(*dbc().message("IMU_Rates"), decoded("IMU_Rates", {{"IMU_YawRate", 1500}}),
                     1.005, samples);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].mapping->topic, "aras/sensor/imu");
  EXPECT_DOUBLE_EQ(samples[0].values.at("yaw_rate"), 0.15);
  EXPECT_DOUBLE_EQ(samples[0].values.at("accel_z"), 9.81);
  EXPECT_TRUE(samples[0].validity.at("rates_valid"));
  EXPECT_TRUE(samples[0].validity.at("accel_valid"));
  samples.clear();
  assembler.on_frame(*dbc().message("IMU_Rates"), decoded("IMU_Rates", {{"IMU_RatesStatus", 1}}),
                     1.010, samples);
  EXPECT_FALSE(samples[0].validity.at("rates_valid")) << "status bit 0: sensor fault";
  samples.clear();
  // IMU_Accel last seen at 1.000 s; its cycle is 10 ms: overdue after 25 ms.
  assembler.on_frame(*dbc().message("IMU_Rates"), decoded("IMU_Rates", {}), 1.040, samples);
  EXPECT_FALSE(samples[0].validity.at("accel_valid"));
  EXPECT_FALSE(samples[0].validity.at("rates_valid")) << "fields fed by a stale message";
  const auto late = assembler.overdue(1.040);
  EXPECT_NE(std::find(late.begin(), late.end(), "IMU_Accel"), late.end());
  EXPECT_NE(std::find(late.begin(), late.end(), "GNSS_Position"), late.end()) << "never seen";
}

TEST(GatewayMapping, EncodesWarningsWithEnumeratorsAndClamping) {
  const GatewayMapping mapping = shipped();
  const TransmitMapping* warning = nullptr;
  for (const auto& t : mapping.transmit) {
    if (t.topic == "aras/warning") warning = &t;
  }
  ASSERT_NE(warning, nullptr);
  CanFrame frame;
  std::string error;
  std::map<std::string, FieldValue> fields = {
      {"function", std::string("ARAS_FUNCTION_CURVE_WARNING")},
      {"level", std::string("WARNING_LEVEL_IMMINENT")},
      {"risk_index", 62.5},
      {"distance_to_event", 48.3},
      {"time_to_event", 30.0},  // beyond the 12.75 s the signal carries: clamped
      {"recommended_accel", -3.2}};
  ASSERT_TRUE(encode_transmit(*warning, fields, frame, error)) << error;
  EXPECT_EQ(frame.id, 0x300u);
  std::vector<DecodedSignal> out;
  ASSERT_TRUE(decode_message(*warning->message, frame, out));
  std::map<std::string, double> values;
  for (const auto& d : out) values[d.signal->name] = d.value;
  EXPECT_EQ(values["ARAS_Function"], 1);
  EXPECT_EQ(values["ARAS_Level"], 2);
  EXPECT_DOUBLE_EQ(values["ARAS_RiskIndex"], 62.5);
  EXPECT_NEAR(values["ARAS_DistanceToEvent"], 48.3, 0.05);
  EXPECT_DOUBLE_EQ(values["ARAS_TimeToEvent"], 12.75);
  EXPECT_NEAR(values["ARAS_RecommendedAccel"], -3.2, 0.05);
  fields["level"] = std::string("WARNING_LEVEL_PANIC");
  EXPECT_FALSE(encode_transmit(*warning, fields, frame, error));
  EXPECT_EQ(error, "aras/warning.level: no DBC value for WARNING_LEVEL_PANIC");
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
}

}  // namespace
}  // namespace aras::gateway

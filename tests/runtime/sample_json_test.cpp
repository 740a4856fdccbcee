// SampleJson: any bus payload as the IDL's JSON, each sample exactly as it was published.
#include "aras/runtime/sample_json.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "aras/msg/healthPubSubTypes.h"
#include "aras/msg/roadPubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/user_error.hpp"

namespace aras::runtime {
namespace {

template <class PubSubType>
std::vector<std::uint8_t> payload_of(typename PubSubType::type sample) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

TEST(SampleJson, FieldsByIdlNameAndEnumeratorsByName) {
  SampleJson decoder("aras/warning");
  msg::Warning warning;
  warning.function(msg::ARAS_FUNCTION_SPEED_ALERT);
  warning.level(msg::WARNING_LEVEL_IMMINENT);
  warning.header().source("speed_alert");
  warning.reason("over the limit");
  Json out;
  ASSERT_TRUE(decoder.decode(payload_of<msg::WarningPubSubType>(warning), out));
  EXPECT_EQ(out["function"], "ARAS_FUNCTION_SPEED_ALERT");
  EXPECT_EQ(out["level"], "WARNING_LEVEL_IMMINENT");
  EXPECT_EQ(out["header"]["source"], "speed_alert");
  EXPECT_EQ(out["reason"], "over the limit");
  EXPECT_EQ(out.begin().key(), "function") << "IDL order";
}

// echo must not show the previous sample's elements when a sequence shrinks.
TEST(SampleJson, EachSampleAsPublishedWhenSequencesShrink) {
  SampleJson decoder("aras/road/ahead");
  msg::RoadAhead long_one;
  long_one.valid(true);
  long_one.kappa(std::vector<double>(401, 0.02));
  long_one.speed_limit(std::vector<double>(401, 13.9));
  msg::RoadAhead empty;
  empty.valid(false);
  Json out;
  ASSERT_TRUE(decoder.decode(payload_of<msg::RoadAheadPubSubType>(long_one), out));
  EXPECT_EQ(out["kappa"].size(), 401u);
  ASSERT_TRUE(decoder.decode(payload_of<msg::RoadAheadPubSubType>(empty), out));
  EXPECT_EQ(out["valid"], false);
  EXPECT_TRUE(out["kappa"].empty()) << out["kappa"].size() << " curvatures of the previous sample";
  EXPECT_TRUE(out["speed_limit"].empty());

  SampleJson health_decoder("aras/health");
  msg::Health cw;
  cw.component_name("cw");
  cw.inputs().resize(3);
  msg::Health road;
  road.component_name("road");
  ASSERT_TRUE(health_decoder.decode(payload_of<msg::HealthPubSubType>(cw), out));
  ASSERT_TRUE(health_decoder.decode(payload_of<msg::HealthPubSubType>(road), out));
  EXPECT_EQ(out["component_name"], "road");
  EXPECT_TRUE(out["inputs"].empty()) << "inputs of another component's sample";
}

TEST(SampleJson, WhatIsNotTheTypeIsRefused) {
  EXPECT_THROW(SampleJson("aras/sensor/lidar"), UserError);
  SampleJson decoder("aras/road/ahead");
  Json out;
  EXPECT_FALSE(decoder.decode({0, 1, 0, 0, 0xff, 0xff, 0xff, 0x7f}, out)) << "a huge length";
  EXPECT_FALSE(decoder.decode({}, out));
}

}  // namespace
}  // namespace aras::runtime

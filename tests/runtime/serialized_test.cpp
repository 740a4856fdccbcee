// Untyped endpoints: a recorder's reader gets a typed writer's samples byte for byte, and a
// replayer's writer republishes them so that typed readers get them exactly as recorded.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <thread>

#include "aras/msg/sensorPubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/node.hpp"

namespace aras::runtime {
namespace {

NodeOptions test_options(const std::string& component) {
  NodeOptions options = load_node_options(ConfigNode::from_string("", "(test)"), component);
  options.clock = ClockMode::kWall;
  return options;
}

TEST(Serialized, EveryBusTopicHasItsTypeAndTheIdlItsText) {
  for (const auto& topic : bus::kTopics) {
    const BusType* type = find_bus_type(topic.name);
    ASSERT_NE(type, nullptr) << topic.name;
    std::unique_ptr<eprosima::fastdds::dds::TopicDataType> made(type->make());
    EXPECT_EQ(made->getName(), std::string(topic.type_name));
    const std::string_view idl = idl_text(topic.idl_file);
    const std::string struct_name(topic.type_name.substr(topic.type_name.rfind(':') + 1));
    EXPECT_NE(idl.find("struct " + struct_name + " {"), std::string_view::npos) << topic.name;
  }
  EXPECT_NE(idl_text("common.idl").find("struct Header"), std::string_view::npos);
  EXPECT_EQ(find_bus_type("aras/no/such/topic"), nullptr);
  EXPECT_TRUE(idl_text("nope.idl").empty());
}

TEST(Serialized, ARecorderOfATypeItsNodeUsesTypedGetsItsSamplesSerializedAgain) {
  Node node(test_options("mixed"));
  EXPECT_THROW(node.advertise_serialized("aras/no/such/topic"), NodeError);
  // As a recorder's own aras/health: the type is registered typed first.
  auto& imu = node.advertise(bus::kImu);
  std::vector<SerializedSample> recorded;
  node.subscribe_serialized(bus::kImu.name(), [&](const SerializedSample& s) {
    recorded.push_back(s);
    if (recorded.size() == 2) node.request_stop();
  });
  aras::msg::Imu sample;
  sample.yaw_rate(0.5);
  node.every(0.02, [&] { imu.publish(sample, 777); });
  std::atomic<bool> ended{false};
  std::thread guard([&] {  // a test that cannot hang: at most 10 s
    for (int i = 0; i < 1000 && !ended.load(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    node.request_stop();
  });
  node.spin();
  ended.store(true);
  guard.join();
  ASSERT_EQ(recorded.size(), 2u);
  EXPECT_EQ(recorded[0].header.stamp_ns, 777u);
  EXPECT_EQ(recorded[0].header.source, "mixed");
  aras::msg::ImuPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      static_cast<std::uint32_t>(recorded[0].payload.size()));
  std::memcpy(payload.data, recorded[0].payload.data(), recorded[0].payload.size());
  payload.length = static_cast<std::uint32_t>(recorded[0].payload.size());
  aras::msg::Imu decoded;
  ASSERT_TRUE(type.deserialize(&payload, &decoded));
  EXPECT_DOUBLE_EQ(decoded.yaw_rate(), 0.5) << "the CDR of the typed sample";
  // The other way round a participant's one type per name cannot be typed.
  Node other(test_options("other"));
  other.subscribe_serialized(bus::kWarning.name(), nullptr);
  EXPECT_THROW(other.advertise(bus::kWarning, aras::msg::Warning()), NodeError);
}

TEST(Serialized, RecordedSamplesAreReplayedExactlyAsRecorded) {
  Node source(test_options("source"));
  Node recorder(test_options("recorder"));

  auto& imu = source.advertise(bus::kImu);
  std::vector<aras::msg::Warning> replayed;
  source.subscribe(bus::kWarning, [&](const aras::msg::Warning& w) {
    replayed.push_back(w);
    source.request_stop();
  });
  aras::msg::Imu sample;
  sample.yaw_rate(0.25);
  source.every(0.02, [&] { imu.publish(sample, 1234); });

  std::vector<SerializedSample> recorded;
  recorder.subscribe_serialized(bus::kImu.name(),
                                [&](const SerializedSample& s) { recorded.push_back(s); });
  auto& replay = recorder.advertise_serialized(bus::kWarning.name());
  recorder.every(0.02, [&] {
    if (recorded.size() < 3) return;
    // A warning as a recorder would have kept it from another node.
    aras::msg::Warning warning;
    warning.function(aras::msg::ARAS_FUNCTION_SPEED_ALERT);
    warning.level(aras::msg::WARNING_LEVEL_IMMINENT);
    warning.header().stamp_ns(987654321);
    warning.header().sequence_number(42);
    warning.header().source("speed_alert");
    aras::msg::WarningPubSubType type;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
    ASSERT_TRUE(type.serialize(&warning, &payload));
    SerializedSample out;
    out.payload.assign(payload.data, payload.data + payload.length);
    out.header = {987654321, 42, "speed_alert"};
    replay.publish(out);
  });
  std::thread recording([&] { recorder.spin(); });
  std::atomic<bool> ended{false};
  std::thread guard([&] {  // a test that cannot hang: at most 10 s
    for (int i = 0; i < 1000 && !ended.load(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    source.request_stop();
  });
  source.spin();
  ended.store(true);
  recorder.request_stop();
  recording.join();
  guard.join();

  ASSERT_GE(recorded.size(), 3u);
  EXPECT_EQ(recorded[0].header.source, "source");
  EXPECT_EQ(recorded[1].header.sequence_number, recorded[0].header.sequence_number + 1);
  EXPECT_EQ(recorded[0].header.stamp_ns, 1234u);
  ASSERT_FALSE(replayed.empty());
  EXPECT_EQ(replayed[0].function(), aras::msg::ARAS_FUNCTION_SPEED_ALERT);
  EXPECT_EQ(replayed[0].level(), aras::msg::WARNING_LEVEL_IMMINENT);
  // The recorded header, not the replayer's.
  EXPECT_EQ(replayed[0].header().source(), "speed_alert");
  EXPECT_EQ(replayed[0].header().sequence_number(), 42u);
  EXPECT_EQ(replayed[0].header().stamp_ns(), 987654321u);
}

}  // namespace
}  // namespace aras::runtime

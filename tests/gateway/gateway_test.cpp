// The gateway core against an in-memory CAN bus: frames through the receive thread into queued
// topic samples, drops counted and named per message and reason, the bounded queue, transmitted
// frames protected end to end, refused sends and a finished replay in health; and against a
// loopback udp-multicast bus, the backlog of before its start discarded.
#include "aras/gateway/gateway.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <deque>
#include <mutex>
#include <sstream>
#include <thread>

#include "shipped_config.hpp"

namespace aras::gateway {
namespace {

const Dbc& dbc() { return testing_support::vehicle_dbc(); }
const GatewayMapping& shipped() { return testing_support::shipped_mapping(); }

// Frames the test queues come out of receive(); what the gateway sends is kept.
class BufferBus final : public CanBus {
 public:
  void push(const CanFrame& frame) {
    std::lock_guard<std::mutex> lock(mutex_);
    incoming_.push_back(frame);
  }
  void finish() { finished_ = true; }
  bool receive(CanFrame& frame, int) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (incoming_.empty()) {
      if (finished_) ended_ = true;
      return false;
    }
    frame = incoming_.front();
    incoming_.pop_front();
    return true;
  }
  bool send(const CanFrame& frame) override {
    if (refuse_) {
      last_error_ = "no buffer space";
      return false;
    }
    sent.push_back(frame);
    return true;
  }
  bool end_of_input() const override { return ended_; }

  std::vector<CanFrame> sent;
  bool refuse_ = false;

 private:
  std::mutex mutex_;
  std::deque<CanFrame> incoming_;
  std::atomic<bool> finished_{false}, ended_{false};
};

CanFrame frame_of(const std::string& message, const std::map<std::string, std::int64_t>& raw,
                  E2eProtector& protector) {
  return testing_support::protected_frame(message, raw, protector);
}

double value(const TopicSample& s, const std::string& name) {
  for (std::size_t i = 0; i < s.mapping->fields.size(); ++i) {
    if (s.mapping->fields[i].field.info->name == name) return s.values[i];
  }
  throw std::runtime_error("no field " + name);
}

TEST(Gateway, ReceiveThreadQueuesSamplesAndReportsTheEndOfAReplay) {
  BufferBus bus;
  std::ostringstream record;
  Gateway gateway(dbc(), shipped(), bus, &record);
  E2eProtector sender;
  for (int i = 0; i < 3; ++i) {
    bus.push(frame_of("IMU_Accel", {{"IMU_AccelZ", 9810}}, sender));
    bus.push(frame_of("IMU_Rates", {{"IMU_YawRate", 100 * i}}, sender));
  }
  bus.finish();
  gateway.start();
  std::string health;
  for (int i = 0; i < 500 && health != "CAN replay finished"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    health = gateway.health(0.0);
  }
  ASSERT_EQ(health, "CAN replay finished");
  std::vector<TopicSample> samples;
  gateway.take_samples(samples);
  ASSERT_EQ(samples.size(), 3u) << "one aras/sensor/imu sample per IMU_Rates frame";
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(samples[i].mapping->topic->name, "aras/sensor/imu");
    EXPECT_DOUBLE_EQ(value(samples[i], "yaw_rate"), 0.01 * i) << "oldest first";
    EXPECT_DOUBLE_EQ(value(samples[i], "accel_z"), 9.81);
  }
  gateway.take_samples(samples);
  EXPECT_TRUE(samples.empty()) << "taken once";
  EXPECT_EQ(gateway.drops(), 0u);
  std::size_t lines = 0;
  for (char c : record.str()) lines += c == '\n';
  EXPECT_EQ(lines, 6u) << "every frame recorded";
}

// Frames that arrived while the node started are not published as current: a real bus (the
// udp-multicast one, on loopback) with a backlog before start(), then one frame after it.
TEST(Gateway, FramesQueuedBeforeTheStartAreDiscarded) {
  const std::string url = "udp-multicast://239.74.163.36:43218";
  const auto bus = open_can_bus(url, {});
  const auto sender = open_can_bus(url, {});
  E2eProtector protector;
  for (int i = 0; i < 5; ++i)
    ASSERT_TRUE(sender->send(frame_of("IMU_Rates", {{"IMU_YawRate", 100}}, protector)));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the backlog in the kernel
  Gateway gateway(dbc(), shipped(), *bus, nullptr);
  gateway.start();
  ASSERT_TRUE(sender->send(frame_of("IMU_Accel", {{"IMU_AccelZ", 9810}}, protector)));
  for (int i = 0; i < 200 && gateway.frames_received() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // any other frame would be in
  EXPECT_EQ(gateway.frames_received(), 1u) << "the 5 queued before start() dropped";
}

TEST(Gateway, DropsAreCountedPerMessageAndReasonAndReportedPerSecond) {
  BufferBus bus;
  Gateway gateway(dbc(), shipped(), bus, nullptr);
  E2eProtector sender;
  gateway.on_frame(frame_of("IMU_Accel", {}, sender), 10.000);
  CanFrame corrupt = frame_of("IMU_Rates", {}, sender);
  corrupt.data[7] ^= 0x5a;  // the CRC byte
  gateway.on_frame(corrupt, 10.005);
  CanFrame unknown;
  unknown.id = 0x7ff;
  unknown.length = 8;
  gateway.on_frame(unknown, 10.006);
  gateway.on_frame(frame_of("GNSS_Velocity", {{"GNSS_FixType", 7}}, sender), 10.007);
  EXPECT_EQ(gateway.drops(), 3u);
  std::vector<TopicSample> samples;
  gateway.take_samples(samples);
  EXPECT_TRUE(samples.empty()) << "the GNSS sample with no GnssFixType is not passed on";

  EXPECT_EQ(gateway.health(10.008).find("dropped"), std::string::npos)
      << "the first window has not ended";
  const std::string health = gateway.health(11.1);
  EXPECT_NE(health.find("dropped in the last second: GNSS_Velocity.GNSS_FixType: raw value 7 is "
                        "no GnssFixType of the mapping x1; IMU_Rates: wrong CRC x1; unknown "
                        "identifier x1"),
            std::string::npos)
      << health;
  EXPECT_EQ(health.rfind("no recent frame: ", 0), 0u) << "11.1 s: every message is overdue";
  EXPECT_EQ(gateway.health(12.2).find("dropped"), std::string::npos) << "a quiet second";
}

TEST(Gateway, FramesLostOnTheWireAreCountedNotTheNextGoodOneDropped) {
  BufferBus bus;
  Gateway gateway(dbc(), shipped(), bus, nullptr,
                  load_gateway_options(
                      runtime::ConfigNode::from_string("e2e: {max_delta_counter: 3}", "gw.yaml")));
  E2eProtector sender;
  gateway.on_frame(frame_of("IMU_Rates", {}, sender), 1.00);
  frame_of("IMU_Rates", {}, sender);  // never arrives
  frame_of("IMU_Rates", {}, sender);  // nor this one
  gateway.on_frame(frame_of("IMU_Rates", {}, sender), 1.03);
  std::vector<TopicSample> samples;
  gateway.take_samples(samples);
  EXPECT_EQ(samples.size(), 2u);
  EXPECT_EQ(gateway.drops(), 0u);
  gateway.health(1.0);
  EXPECT_NE(gateway.health(2.0).find("lost (E2E counter) in the last second: IMU_Rates x2"),
            std::string::npos);
}

TEST(Gateway, AFullQueueDropsWhatDoesNotFit) {
  BufferBus bus;
  GatewayOptions options;
  options.queue_capacity = 2;
  Gateway gateway(dbc(), shipped(), bus, nullptr, options);
  E2eProtector sender;
  for (int i = 0; i < 5; ++i) gateway.on_frame(frame_of("IMU_Rates", {}, sender), 1.0 + 0.01 * i);
  std::vector<TopicSample> samples;
  gateway.take_samples(samples);
  EXPECT_EQ(samples.size(), 2u);
  EXPECT_EQ(gateway.drops(), 3u);
  gateway.on_frame(frame_of("IMU_Rates", {}, sender), 1.06);
  gateway.take_samples(samples);
  EXPECT_EQ(samples.size(), 1u) << "room again once taken";
  gateway.health(1.0);
  EXPECT_NE(gateway.health(2.1).find("receive queue full x3"), std::string::npos);
}

TEST(Gateway, TransmitsProtectedFramesAndReportsRefusedSends) {
  BufferBus bus;
  Gateway gateway(dbc(), shipped(), bus, nullptr);
  const TransmitMapping* warning = nullptr;
  for (const auto& t : shipped().transmit) {
    if (t.topic->name == "aras/warning") warning = &t;
  }
  ASSERT_NE(warning, nullptr);
  const std::vector<double> values(warning->signals.size(), 1.0);
  ASSERT_TRUE(gateway.transmit(*warning, values));
  ASSERT_TRUE(gateway.transmit(*warning, values));
  ASSERT_EQ(bus.sent.size(), 2u);
  E2eChecker receiver;
  const auto e2e = e2e_signals(*warning->message);
  EXPECT_EQ(receiver.check(*warning->message, *e2e, bus.sent[0]), E2eResult::kOk);
  EXPECT_EQ(receiver.check(*warning->message, *e2e, bus.sent[1]), E2eResult::kOk)
      << "the counter advances per frame";

  bus.refuse_ = true;
  EXPECT_FALSE(gateway.transmit(*warning, values));
  std::vector<double> nan = values;
  nan[2] = std::nan("");
  bus.refuse_ = false;
  EXPECT_FALSE(gateway.transmit(*warning, nan));
  EXPECT_EQ(gateway.send_failures(), 2u);
  gateway.health(5.0);
  const std::string health = gateway.health(6.0);
  EXPECT_NE(health.find("failed to send in the last second: ARAS_Warning: no buffer space x1"),
            std::string::npos)
      << health;
}

}  // namespace
}  // namespace aras::gateway

namespace aras::gateway {
namespace {

// A datagram is exactly one python-can frame, or refused with why: never taken in part, never
// allowed to ask for unbounded memory (the fuzzer's 128 GiB array).
TEST(UdpMulticastDatagram, OnlyExactlyOneFrameIsAccepted) {
  CanFrame frame;
  const char huge_array[] = {'\xdd', '\xff', '\xff', '\xff', '\xff'};
  EXPECT_NE(decode_udp_multicast_datagram(huge_array, sizeof huge_array, frame), "");
  const char not_a_map[] = {'\x93', '\x01', '\x02', '\x03'};  // [1, 2, 3]
  EXPECT_EQ(decode_udp_multicast_datagram(not_a_map, sizeof not_a_map, frame), "not a msgpack map");
  const char empty_map_and_junk[] = {'\x80', '\x00', '\x00'};
  EXPECT_EQ(decode_udp_multicast_datagram(empty_map_and_junk, sizeof empty_map_and_junk, frame),
            "2 bytes after the frame");
}

}  // namespace
}  // namespace aras::gateway

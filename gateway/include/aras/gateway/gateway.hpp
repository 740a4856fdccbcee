// The gateway's work between the CAN bus and its node, without DDS: a receive thread that records
// every frame, checks it (frame_check.hpp), assembles topic samples (mapping.hpp) and queues them
// for the node; the transmission of topic samples as E2E-protected frames; and what the
// gateway's health must say about both. The node only converts samples to and from IDL types.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "aras/gateway/can_bus.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"
#include "aras/gateway/mapping.hpp"
#include "aras/gateway/message_encoder.hpp"

namespace aras::gateway {

struct GatewayOptions {
  // Samples the receive thread holds until the node takes them [-]; a sample that finds the
  // queue full is a counted drop ("receive queue full"). 256 is over 0.5 s of the vehicle's
  // sensor traffic at the node's 2 ms pace.
  std::size_t queue_capacity = 256;
  // A received E2E counter may advance by up to this much since the last good frame, the frames
  // in between counted as lost [-], 1..15 (e2e.max_delta_counter).
  int max_delta_counter = 3;
  // Frames (received and sent) kept for take_frames() [-]; 0: none kept (`frames.publish`
  // false). A frame that finds the queue full is counted in take_frames()'s `dropped`.
  std::size_t frame_queue_capacity = 0;
};

// A frame as the gateway handled it, for aras/can/frames.
struct HandledFrame {
  CanFrame frame;
  double time = 0.0;  // received or sent, the gateway's clock [s]
  bool sent = false;  // transmitted by the gateway, else received [-]
};

// The `e2e` and `frames` sections of the gateway's configuration.
GatewayOptions load_gateway_options(const runtime::ConfigNode& config);

// Reasons counted per window: what went wrong in the last complete one, as
// "IMU_Rates: bad CRC x3; unknown identifier x1".
class ReasonCounter {
 public:
  explicit ReasonCounter(double window) : window_(window) {}
  void count(const std::string& reason, std::uint64_t times = 1);
  // The reasons of the last complete window before `now` (empty: none).
  const std::string& recent(double now);
  std::uint64_t total() const { return total_; }

 private:
  double window_;                                 // [s]
  double window_start_ = -1.0;                    // [s], < 0 before the first call
  std::map<std::string, std::uint64_t> current_;  // this window's counts
  std::string recent_;
  std::uint64_t total_ = 0;
};

class Gateway {
 public:
  // `bus`, `dbc` and `mapping` outlive the gateway; `record` (may be null) gets every frame
  // received as a candump line.
  Gateway(const Dbc& dbc, const GatewayMapping& mapping, CanBus& bus, std::ostream* record,
          const GatewayOptions& options = {});
  ~Gateway();
  Gateway(const Gateway&) = delete;
  Gateway& operator=(const Gateway&) = delete;

  // Starts the receive thread: frames from the bus into on_frame() at monotonic time; those the
  // bus queued before are dropped (CanBus::discard_queued) and the number logged.
  void start();
  // One frame as the receive thread handles it (tests call it directly): recorded, checked,
  // assembled, and the samples it completes queued, or counted as a drop with its reason.
  void on_frame(const CanFrame& frame, double now);
  // The samples queued since the last call, oldest first, in `out` (its storage is reused).
  void take_samples(std::vector<TopicSample>& out);
  // Encodes values[i] for mapping.signals[i], protects and sends the frame; false (counted and
  // reported in health) when a value cannot be encoded or the bus refuses the frame.
  // `now` [s] is the frame's time among take_frames()'s.
  bool transmit(const TransmitMapping& mapping, const std::vector<double>& values,
                double now = 0.0);
  // The frames kept since the last call, oldest first, in `out` (its storage is reused); the
  // number that found the queue full since then.
  std::uint64_t take_frames(std::vector<HandledFrame>& out);

  // Lockstep over CAN: the frames the receive thread has taken (each once its samples are
  // queued) and those sent, since start [-]; `notify` runs on the receive thread after each
  // frame (the node wakes its loop). Set before start().
  std::uint64_t frames_received() const { return frames_received_.load(); }
  std::uint64_t frames_sent() const { return frames_sent_.load(); }
  void on_each_frame(std::function<void()> notify) { on_each_frame_ = std::move(notify); }

  std::uint64_t drops() const;          // frames and samples not passed on, since start [-]
  std::uint64_t send_failures() const;  // [-]
  // Frames the kernel dropped before the gateway read them (its receive queue was full) [-]
  std::uint64_t frames_overflowed() const { return frames_overflowed_.load(); }
  // Empty when all is well; else why the gateway is DEGRADED at `now` [s, monotonic]: the
  // messages overdue, the drops, lost frames and failed sends of the last second, a replay that
  // finished.
  std::string health(double now);

 private:
  void receive_loop();
  void queue(const TopicSample& sample);
  void keep(const CanFrame& frame, double now, bool sent);  // mutex_ held

  const Dbc& dbc_;
  const GatewayMapping& mapping_;
  CanBus& bus_;
  std::ostream* record_;
  GatewayOptions options_;

  // Receive thread only.
  E2eChecker checker_;
  std::vector<DecodedSignal> decoded_;
  std::vector<const TopicSample*> completed_;

  MessageEncoder encoder_;  // node thread only

  mutable std::mutex mutex_;  // guards what both threads touch:
  SensorAssembler assembler_;
  std::vector<TopicSample> ring_;  // the queue, queue_capacity long
  std::size_t head_ = 0, queued_ = 0;
  std::vector<HandledFrame> frames_;  // frame_queue_capacity long
  std::size_t frames_head_ = 0, frames_queued_ = 0;
  std::uint64_t frames_dropped_ = 0;
  ReasonCounter dropped_;
  ReasonCounter lost_;  // per message, frames its E2E counter says never arrived
  ReasonCounter failed_sends_;

  std::atomic<bool> running_{false};
  std::atomic<bool> input_ended_{false};
  std::atomic<std::uint64_t> frames_received_{0}, frames_sent_{0}, frames_overflowed_{0};
  std::function<void()> on_each_frame_;
  std::thread receiver_;
};

}  // namespace aras::gateway

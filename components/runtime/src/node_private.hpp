// Private to the runtime: a node's health writer, what it keeps to follow or to own the
// simulated clock, and the systemd watchdog every spin loop keeps on the wall clock.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "aras/msg/clockPubSubTypes.h"
#include "aras/msg/healthPubSubTypes.h"
#include "aras/runtime/node.hpp"

namespace aras::runtime {

// WATCHDOG=1 at half of systemd's WatchdogSec=, always on the wall clock: a node waiting for a
// simulated step is alive.
class Watchdog {
 public:
  Watchdog();
  // Notifies when due; returns when next to call, UINT64_MAX when systemd set no watchdog
  // [ns, CLOCK_MONOTONIC].
  std::uint64_t kick();

 private:
  std::uint64_t period_ns_ = 0;
  std::uint64_t next_ns_ = UINT64_MAX;
};

std::vector<WriterMark> from_idl(const std::vector<aras::msg::WriterMark>& marks);
std::vector<aras::msg::WriterMark> to_idl(const std::vector<WriterMark>& marks);

struct Node::HealthWriter {
  std::unique_ptr<Publisher<aras::msg::HealthPubSubType>> publisher;
  aras::msg::Health sample;
  HealthReport last;
};

struct Node::SimulatedTime {
  explicit SimulatedTime(Node& node);

  // Follower: the newest step received and not run yet, and the last step run.
  std::unique_ptr<Subscription<aras::msg::ClockPubSubType>> clock_input;
  std::optional<aras::msg::Clock> pending;
  std::uint64_t step = 0;
  bool started = false;
  bool ended = false;  // the owner announced the end of its run (Clock::last)
  // Lockstep follower: "step done" (and, before the first step, "joining").
  std::unique_ptr<Publisher<aras::msg::ClockAckPubSubType>> ack_writer;
  aras::msg::ClockAck ack;
  // Owner.
  std::unique_ptr<Subscription<aras::msg::ClockAckPubSubType>> acks;
  std::unique_ptr<Publisher<aras::msg::ClockPubSubType>> clock_writer;
  std::unique_ptr<LockstepBarrier> barrier;
  aras::msg::Clock tick;
};

}  // namespace aras::runtime

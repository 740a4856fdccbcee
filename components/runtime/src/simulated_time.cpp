// Simulated and lockstep time: a node following aras/clock, and a node owning it.
#include <systemd/sd-daemon.h>

#include <algorithm>
#include <cstdio>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include "aras/runtime/log.hpp"
#include "node_private.hpp"

namespace aras::runtime {

namespace {

constexpr std::uint64_t kPollNs = 50'000'000;  // wall-clock checks while waiting
// ... while a step waits for a channel outside DDS, which wakes nothing
constexpr std::uint64_t kChannelPollNs = 500'000;
constexpr std::uint64_t kJoinRepeatNs = 200'000'000;  // until the owner has matched our ack
// A step's ack, and the owner's step, sent again while the other side has not answered: a
// message the transport lost must not stall the run (seen in long runs over Fast DDS's shared
// memory: the owner waited for ever for an ack the participant had sent). Both sides ignore
// what they already have.
constexpr std::uint64_t kRepeatNs = 1'000'000'000;
// A follower's clock owner unmatched this long mid-run is gone, not a lease that lapsed while a
// loaded machine starved it; it is unmatched at once when it exits, within its 0.5 s
// participant lease when it is killed.
constexpr std::uint64_t kOwnerGoneNs = 3'000'000'000;

std::uint64_t seconds_ns(double seconds) {
  return static_cast<std::uint64_t>(std::max<std::int64_t>(0, s_to_ns(seconds)));
}

}  // namespace

Watchdog::Watchdog() {
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0) {
    period_ns_ = usec * 1000 / 2;
    next_ns_ = monotonic_ns();
  }
}

std::uint64_t Watchdog::kick() {
  if (period_ns_ == 0) return UINT64_MAX;
  const std::uint64_t now = monotonic_ns();
  if (now >= next_ns_) {
    sd_notify(0, "WATCHDOG=1");
    next_ns_ = now + period_ns_;
  }
  return next_ns_;
}

std::vector<WriterMark> from_idl(const std::vector<aras::msg::WriterMark>& marks) {
  std::vector<WriterMark> out;
  out.reserve(marks.size());
  for (const auto& mark : marks)
    out.push_back({mark.source(), mark.topic(), mark.sequence_number()});
  return out;
}

std::vector<aras::msg::WriterMark> to_idl(const std::vector<WriterMark>& marks) {
  std::vector<aras::msg::WriterMark> out(marks.size());
  for (std::size_t i = 0; i < marks.size(); ++i) {
    out[i].source(marks[i].source);
    out[i].topic(marks[i].topic);
    out[i].sequence_number(marks[i].sequence_number);
  }
  return out;
}

// The clock topics are the runtime's own: delivered at once (never held for a step) and not
// inputs in aras/health.
Node::SimulatedTime::SimulatedTime(Node& node) {
  const auto wake = [&node] { node.wake(); };
  if (node.owner_) {
    const std::string ack_topic(bus::kClockAck.name());
    acks = std::make_unique<Subscription<aras::msg::ClockAckPubSubType>>(
        ack_topic, node.clock_, 0.0, 0.0, 0.0, false, wake,
        [this](const aras::msg::ClockAck& sample) {
          barrier->on_ack(sample.participant(), sample.step(), from_idl(sample.published()));
        });
    node.create_reader(ack_topic, new aras::msg::ClockAckPubSubType(), acks.get());
    const std::string clock_topic(bus::kClock.name());
    auto listener = std::make_unique<WriterListener>();
    auto* writer =
        node.create_writer(clock_topic, new aras::msg::ClockPubSubType(), listener.get());
    clock_writer = std::make_unique<Publisher<aras::msg::ClockPubSubType>>(
        writer, std::move(listener), node.options_.component, clock_topic, node.clock_);
    barrier = std::make_unique<LockstepBarrier>(node.owner_->participants);
    tick.lockstep(node.owner_->lockstep);
    tick.real_time_factor(node.owner_->real_time_factor);
    return;
  }
  const std::string clock_topic(bus::kClock.name());
  clock_input = std::make_unique<Subscription<aras::msg::ClockPubSubType>>(
      clock_topic, node.clock_, 0.0, 0.0, 0.0, false, wake, [this](const aras::msg::Clock& sample) {
        if (sample.last()) ended = true;
        if (sample.step() > step && (!pending || sample.step() > pending->step())) {
          pending = sample;
        }
      });
  node.create_reader(clock_topic, new aras::msg::ClockPubSubType(), clock_input.get());
  if (node.clock_.mode() == ClockMode::kLockstep) {
    const std::string ack_topic(bus::kClockAck.name());
    auto listener = std::make_unique<WriterListener>();
    auto* writer = node.create_writer(ack_topic, new aras::msg::ClockAckPubSubType(),
                                      listener.get(), node.options_.component);
    ack_writer = std::make_unique<Publisher<aras::msg::ClockAckPubSubType>>(
        writer, std::move(listener), node.options_.component, ack_topic, node.clock_,
        node.options_.component);
    ack.participant(node.options_.component);
  }
}

std::vector<WriterMark> Node::own_marks() const {
  std::vector<WriterMark> out;
  for (const auto& publisher : publishers_) {
    const auto marks = publisher->marks();
    out.insert(out.end(), marks.begin(), marks.end());
  }
  const auto& health = *health_->publisher;
  out.push_back({health.source(), health.topic(), health.last_sequence_number()});
  for (const Channel& channel : sent_channels_)
    out.push_back({options_.component, channel.name, channel.count()});
  return out;
}

void Node::lockstep_sent(const std::string& channel, std::function<std::uint64_t()> sent) {
  sent_channels_.push_back({channel, std::move(sent)});
}

void Node::lockstep_received(const std::string& channel, std::function<std::uint64_t()> received) {
  received_channels_.push_back({channel, std::move(received)});
}

bool Node::inputs_arrived(const StepMarks& marks, std::string& waiting) const {
  for (const auto& subscription : subscriptions_) {
    if (!subscription->has_all(marks, waiting)) return false;
  }
  for (const Channel& channel : received_channels_) {
    std::uint64_t expected = 0;
    for (const WriterMark& mark : marks.on_topic(channel.name))
      if (mark.source != options_.component) expected += mark.sequence_number;
    const std::uint64_t received = channel.count();
    if (received < expected) {
      waiting = channel.name + " message " + std::to_string(received + 1) + " of " +
                std::to_string(expected);
      return false;
    }
  }
  return true;
}

void Node::run_step(std::uint64_t time_ns, const StepMarks* marks) {
  clock_.advance_to(time_ns);
  const auto health_period_ns = s_to_ns(options_.health_period);
  if (!sim_->started) {
    sim_->started = true;
    for (auto& subscription : subscriptions_) subscription->monitor().restart(time_ns);
    for (auto& timer : timers_) timer.next_ns = next_on_grid(time_ns, timer.period_ns);
    next_health_ns_ = time_ns;
  }
  run_posted();
  for (auto& subscription : subscriptions_) subscription->deliver(marks);
  assess_inputs();
  run_timers();
  // Lockstep: what the step started belongs to it.
  while (lockstep() && job_running_.load() && !stop_.load()) {
    wait_until(monotonic_ns() + kPollNs);
    run_posted();
  }
  if (time_ns >= next_health_ns_) {
    publish_health(true);
    next_health_ns_ = next_on_grid(time_ns, health_period_ns);
  }
}

int Node::spin_follower() {
  SimulatedTime& sim = *sim_;
  const bool participant = clock_.mode() == ClockMode::kLockstep;
  const std::uint64_t patience = seconds_ns(options_.lockstep_timeout);
  Watchdog watchdog;
  std::uint64_t next_ack = monotonic_ns();  // the join, or the last step's ack, again
  std::uint64_t waiting_since = 0, owner_lost_since = 0;
  bool reported = false;
  while (!stop_.load()) {
    run_posted();
    sim.clock_input->process();
    take_inputs();
    std::uint64_t now = monotonic_ns();
    if (sim.step > 0 && !sim.ended && sim.clock_input->matched_writers() == 0) {
      if (owner_lost_since == 0) owner_lost_since = now;
      if (now - owner_lost_since > kOwnerGoneNs) {
        char what[200];
        std::snprintf(what, sizeof what,
                      "aras/clock: its owner is gone after step %llu (t = %.3f s) without ending "
                      "its run (no writer for %.1f s)",
                      static_cast<unsigned long long>(sim.step),
                      ns_to_s(static_cast<std::int64_t>(clock_.now_ns())),
                      ns_to_s(static_cast<std::int64_t>(kOwnerGoneNs)));
        throw NodeError(what);
      }
    } else {
      owner_lost_since = 0;
    }
    if (sim.pending) {
      const aras::msg::Clock& tick = *sim.pending;
      const bool in_lockstep = participant && tick.lockstep();
      const StepMarks marks(in_lockstep ? from_idl(tick.published()) : std::vector<WriterMark>{});
      std::string waiting;
      if (!in_lockstep || inputs_arrived(marks, waiting)) {
        const std::uint64_t step = tick.step();
        run_step(tick.time_ns(), in_lockstep ? &marks : nullptr);
        sim.step = step;
        if (sim.pending && sim.pending->step() == step) sim.pending.reset();
        if (participant) {
          sim.ack.step(step);
          sim.ack.published(to_idl(own_marks()));
          sim.ack_writer->publish(sim.ack);
          next_ack = monotonic_ns() + kRepeatNs;
        }
        waiting_since = 0;
        reported = false;
        continue;
      }
      if (waiting_since == 0) waiting_since = now;
      if (!reported && now - waiting_since > patience) {
        log(LogLevel::kWarning,
            "lockstep step " + std::to_string(tick.step()) + " waits for " + waiting);
        reported = true;
      }
    }
    // Joining: repeated until the first step, since the owner may not have matched us yet;
    // then the last step's ack while no next step comes.
    if (participant && now >= next_ack && (sim.step == 0 || !sim.pending)) {
      if (sim.step == 0) {
        sim.ack.step(0);
        sim.ack.published(to_idl(own_marks()));
      }
      sim.ack_writer->publish(sim.ack);
      next_ack = now + (sim.step == 0 ? kJoinRepeatNs : kRepeatNs);
    }
    const bool step_waits = sim.pending.has_value() && !received_channels_.empty();
    wait_until(std::min(watchdog.kick(), monotonic_ns() + (step_waits ? kChannelPollNs : kPollNs)));
  }
  return 0;
}

int Node::spin_owner() {
  SimulatedTime& sim = *sim_;
  const ClockOwnerOptions& run = *owner_;
  LockstepBarrier& barrier = *sim.barrier;
  const std::uint64_t patience = seconds_ns(options_.lockstep_timeout);
  Watchdog watchdog;
  // Waits on the wall clock until `done`, taking acks and inputs, calling `again` (if any) every
  // kRepeatNs; false when the wall-clock patience ran out.
  const auto await = [&](const std::function<bool()>& done,
                         const std::function<void()>& again = nullptr) {
    const std::uint64_t give_up = monotonic_ns() + patience;
    std::uint64_t next_again = monotonic_ns() + kRepeatNs;
    while (!stop_.load()) {
      sim.acks->process();
      take_inputs();
      if (done()) return true;
      const std::uint64_t now = monotonic_ns();
      if (now > give_up) return false;
      if (again && now >= next_again) {
        again();
        next_again = now + kRepeatNs;
      }
      const std::uint64_t poll = received_channels_.empty() ? kPollNs : kChannelPollNs;
      wait_until(std::min(watchdog.kick(), monotonic_ns() + poll));
    }
    return true;
  };

  char what[160];
  if (run.lockstep && !await([&] { return barrier.not_joined().empty(); })) {
    std::snprintf(what, sizeof what, "lockstep: %s did not join within %.1f s",
                  join_names(barrier.not_joined()).c_str(), options_.lockstep_timeout);
    throw NodeError(what);
  }
  const std::uint64_t step_ns = seconds_ns(run.step);
  const std::uint64_t end_ns = seconds_ns(run.duration);
  const std::uint64_t wall_start = monotonic_ns();
  for (std::uint64_t step = 1; !stop_.load(); ++step) {
    const std::uint64_t time_ns = (step - 1) * step_ns;
    if (end_ns > 0 && time_ns > end_ns) break;
    // This node's own step sees what the participants published up to the previous one.
    const StepMarks marks(run.lockstep ? barrier.marks() : std::vector<WriterMark>{});
    std::string waiting;
    if (run.lockstep && !await([&] { return inputs_arrived(marks, waiting); })) {
      throw NodeError("lockstep: step " + std::to_string(step) + " waits for " + waiting);
    }
    run_step(time_ns, run.lockstep ? &marks : nullptr);

    std::vector<WriterMark> published = run.lockstep ? barrier.marks() : std::vector<WriterMark>{};
    if (run.lockstep) {
      const auto own = own_marks();
      published.insert(published.end(), own.begin(), own.end());
    }
    sim.tick.step(step);
    sim.tick.time_ns(time_ns);
    sim.tick.published(to_idl(published));
    barrier.begin(step);
    sim.clock_writer->publish(sim.tick, time_ns);
    if (run.lockstep && !await([&] { return barrier.not_done(step).empty(); },
                               [&] { sim.clock_writer->publish(sim.tick, time_ns); })) {
      std::snprintf(
          what, sizeof what, "lockstep: no ack of step %llu (t = %.3f s) from %s within %.1f s",
          static_cast<unsigned long long>(step), ns_to_s(static_cast<std::int64_t>(time_ns)),
          join_names(barrier.not_done(step)).c_str(), options_.lockstep_timeout);
      throw NodeError(what);
    }
    if (run.real_time_factor > 0.0) {
      const std::uint64_t due =
          wall_start +
          seconds_ns(ns_to_s(static_cast<std::int64_t>(time_ns + step_ns)) / run.real_time_factor);
      while (!stop_.load() && monotonic_ns() < due) {
        sim.acks->process();
        wait_until(std::min({due, watchdog.kick()}));
      }
    }
  }
  // The end announced, so that followers do not take it for the owner's death.
  if (sim.tick.step() > 0) {
    sim.tick.last(true);
    sim.clock_writer->publish(sim.tick, sim.tick.time_ns());
    sim.clock_writer->writer()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  }
  return 0;
}

}  // namespace aras::runtime

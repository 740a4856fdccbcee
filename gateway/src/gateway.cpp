#include "aras/gateway/gateway.hpp"

#include "aras/gateway/candump.hpp"
#include "aras/gateway/frame_check.hpp"
#include "aras/runtime/clock.hpp"
#include "aras/runtime/log.hpp"

namespace aras::gateway {

void ReasonCounter::count(const std::string& reason, std::uint64_t times) {
  current_[reason] += times;
  total_ += times;
}

GatewayOptions load_gateway_options(const runtime::ConfigNode& config) {
  GatewayOptions options;
  if (config.has("e2e")) {
    const runtime::ConfigNode e2e = config.child("e2e");
    options.max_delta_counter =
        static_cast<int>(e2e.integer_or("max_delta_counter", options.max_delta_counter, 1, 15));
  }
  if (config.has("frames")) {
    const runtime::ConfigNode frames = config.child("frames");
    const auto capacity = frames.integer_or("queue_capacity", 4096, 16, 4096);
    if (frames.flag_or("publish", false))
      options.frame_queue_capacity = static_cast<std::size_t>(capacity);
  }
  return options;
}

const std::string& ReasonCounter::recent(double now) {
  if (window_start_ < 0.0) window_start_ = now;
  if (now - window_start_ < window_) return recent_;
  recent_.clear();
  for (const auto& [reason, count] : current_)
    recent_ += (recent_.empty() ? "" : "; ") + reason + " x" + std::to_string(count);
  current_.clear();
  window_start_ = now;
  return recent_;
}

Gateway::Gateway(const Dbc& dbc, const GatewayMapping& mapping, CanBus& bus, std::ostream* record,
                 const GatewayOptions& options)
    : dbc_(dbc),
      mapping_(mapping),
      bus_(bus),
      record_(record),
      options_(options),
      checker_(options.max_delta_counter),
      encoder_(dbc),
      assembler_(mapping),
      ring_(std::max<std::size_t>(options.queue_capacity, 1)),
      frames_(options.frame_queue_capacity),
      dropped_(1.0),
      lost_(1.0),
      failed_sends_(1.0) {}

Gateway::~Gateway() {
  running_.store(false);
  if (receiver_.joinable()) receiver_.join();
}

void Gateway::start() {
  if (const std::uint64_t stale = bus_.discard_queued(); stale > 0) {
    runtime::log(runtime::LogLevel::kInfo, std::to_string(stale) +
                                               " CAN frame(s) queued before the start discarded: "
                                               "they would pass for current");
  }
  running_.store(true);
  receiver_ = std::thread([this] { receive_loop(); });
}

void Gateway::receive_loop() {
  std::uint64_t malformed = 0, overflowed = 0;
  while (running_.load()) {
    CanFrame frame;
    // The timeout bounds how long stopping waits for a quiet bus.
    const bool received = bus_.receive(frame, 100);
    if (const std::uint64_t total = bus_.malformed(); total > malformed) {
      // What the backend itself refused (bad datagrams, bad log lines), with its last reason.
      std::lock_guard<std::mutex> lock(mutex_);
      dropped_.count(bus_.last_receive_error(), total - malformed);
      malformed = total;
    }
    if (const std::uint64_t total = bus_.overflowed(); total > overflowed) {
      std::lock_guard<std::mutex> lock(mutex_);
      dropped_.count("receive queue full (kernel)", total - overflowed);
      overflowed = total;
      frames_overflowed_.store(total);
    }
    if (!received) {
      if (bus_.end_of_input()) {
        input_ended_.store(true);
        return;
      }
      continue;
    }
    on_frame(frame, runtime::ns_to_s(static_cast<std::int64_t>(runtime::monotonic_ns())));
    frames_received_.fetch_add(1);
    if (on_each_frame_) on_each_frame_();
  }
}

void Gateway::on_frame(const CanFrame& frame, double now) {
  if (record_ != nullptr) *record_ << format_candump_line(frame) << '\n';
  const FrameCheck check = check_frame(dbc_, frame, checker_, decoded_);
  std::lock_guard<std::mutex> lock(mutex_);
  keep(frame, now, false);
  if (!check.error.empty()) {
    dropped_.count(check.message == nullptr ? check.error
                                            : check.message->name + ": " + check.error);
    return;
  }
  if (check.lost > 0) lost_.count(check.message->name, static_cast<std::uint64_t>(check.lost));
  // Our own transmissions, looped back by multicast, decode like any frame and feed no topic.
  completed_.clear();
  assembler_.on_frame(*check.message, decoded_, now, completed_);
  for (const TopicSample* sample : completed_) {
    if (!sample->error.empty()) {
      dropped_.count(sample->error);
    } else if (queued_ == ring_.size()) {
      dropped_.count("receive queue full");
    } else {
      ring_[(head_ + queued_++) % ring_.size()] = *sample;
    }
  }
}

void Gateway::keep(const CanFrame& frame, double now, bool sent) {
  if (frames_.empty()) return;
  if (frames_queued_ == frames_.size()) {
    ++frames_dropped_;
    return;
  }
  HandledFrame& f = frames_[(frames_head_ + frames_queued_++) % frames_.size()];
  f.frame = frame;
  f.time = now;
  f.sent = sent;
}

std::uint64_t Gateway::take_frames(std::vector<HandledFrame>& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  out.resize(frames_queued_);
  for (std::size_t i = 0; i < frames_queued_; ++i)
    out[i] = frames_[(frames_head_ + i) % frames_.size()];
  frames_head_ = frames_.empty() ? 0 : (frames_head_ + frames_queued_) % frames_.size();
  frames_queued_ = 0;
  const std::uint64_t dropped = frames_dropped_;
  frames_dropped_ = 0;
  return dropped;
}

void Gateway::take_samples(std::vector<TopicSample>& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  out.resize(queued_);
  for (std::size_t i = 0; i < queued_; ++i) out[i] = ring_[(head_ + i) % ring_.size()];
  head_ = (head_ + queued_) % ring_.size();
  queued_ = 0;
}

bool Gateway::transmit(const TransmitMapping& mapping, const std::vector<double>& values,
                       double now) {
  CanFrame frame;
  std::string error;
  if (encode_transmit(mapping, values, frame, error)) {
    encoder_.protect(*mapping.message, frame);
    if (bus_.send(frame)) {
      frames_sent_.fetch_add(1);
      std::lock_guard<std::mutex> lock(mutex_);
      keep(frame, now, true);
      return true;
    }
    error = mapping.message->name + ": " + bus_.last_error();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  failed_sends_.count(error);
  return false;
}

std::uint64_t Gateway::drops() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_.total();
}

std::uint64_t Gateway::send_failures() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_sends_.total();
}

std::string Gateway::health(double now) {
  if (input_ended_.load()) return "CAN replay finished";
  std::lock_guard<std::mutex> lock(mutex_);
  std::string reason;
  for (const std::string& name : assembler_.overdue(now))
    reason += (reason.empty() ? "no recent frame: " : ", ") + name;
  const auto add = [&](const char* what, const std::string& reasons) {
    if (reasons.empty()) return;
    reason += (reason.empty() ? "" : "; ") + std::string(what) + " in the last second: " + reasons;
  };
  add("dropped", dropped_.recent(now));
  add("lost (E2E counter)", lost_.recent(now));
  add("failed to send", failed_sends_.recent(now));
  return reason;
}

}  // namespace aras::gateway

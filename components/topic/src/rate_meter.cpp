#include "aras/topic/rate_meter.hpp"

#include <algorithm>
#include <cmath>

namespace aras::topic {

RateMeter::RateMeter(std::size_t window) : periods_(std::max<std::size_t>(window, 1), 0.0) {}

void RateMeter::on_sample(std::uint64_t arrival_ns) {
  if (samples_ > 0 && arrival_ns >= last_ns_) {
    periods_[next_] = static_cast<double>(arrival_ns - last_ns_) * 1e-9;
    next_ = (next_ + 1) % periods_.size();
    filled_ = std::min(filled_ + 1, periods_.size());
  }
  last_ns_ = arrival_ns;
  ++samples_;
}

RateStats RateMeter::stats() const {
  RateStats out;
  out.intervals = filled_;
  if (filled_ == 0) return out;
  double sum = 0.0;
  out.min_period = periods_[0];
  out.max_period = periods_[0];
  for (std::size_t i = 0; i < filled_; ++i) {
    sum += periods_[i];
    out.min_period = std::min(out.min_period, periods_[i]);
    out.max_period = std::max(out.max_period, periods_[i]);
  }
  const double mean = sum / static_cast<double>(filled_);
  double squares = 0.0;
  for (std::size_t i = 0; i < filled_; ++i) squares += (periods_[i] - mean) * (periods_[i] - mean);
  out.std_period = std::sqrt(squares / static_cast<double>(filled_));
  out.rate = mean > 0.0 ? 1.0 / mean : 0.0;
  return out;
}

}  // namespace aras::topic

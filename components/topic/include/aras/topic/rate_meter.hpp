// Publication rate of a topic from sample arrival times over a sliding window, as `hz` reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aras::topic {

struct RateStats {
  std::size_t intervals = 0;  // intervals in the window [-]
  double rate = 0.0;          // mean rate over the window [Hz]
  double min_period = 0.0;    // [s]
  double max_period = 0.0;    // [s]
  double std_period = 0.0;    // standard deviation of the period [s]
};

class RateMeter {
 public:
  // `window`: number of most recent intervals the statistics cover, >= 1.
  explicit RateMeter(std::size_t window);

  void on_sample(std::uint64_t arrival_ns);
  RateStats stats() const;
  std::uint64_t samples() const { return samples_; }

 private:
  std::vector<double> periods_;  // ring buffer [s]
  std::size_t next_ = 0;
  std::size_t filled_ = 0;
  std::uint64_t last_ns_ = 0;
  std::uint64_t samples_ = 0;
};

}  // namespace aras::topic

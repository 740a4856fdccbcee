// Map matching: a map-frame pose (x, y, heading) to (road, lane, s, n, alpha). Each road is
// indexed by points of its reference line in a grid; the nearest candidates are projected
// exactly onto their reference lines. Continuity keeps a noisy position on the road it was on
// (or one linked to it): another road must fit better by more than `switch_margin`, several
// matches in a row, to win, so the match never jumps to a parallel or crossing road on noise.
#pragma once

#include <unordered_map>
#include <vector>

#include "aras/road/map.hpp"

namespace aras::road {

struct MatchOptions {
  double max_off_lane = 1.0;       // valid up to this far outside the matched lane [m] >= 0
  double max_heading_error = 1.0;  // valid up to this heading error to the lane [rad]
  double search_radius = 25.0;     // candidates' reference lines within this [m] > 0
  double switch_margin = 2.0;      // an unlinked road must score this much better [m]
  int switch_after = 3;            // ... in this many consecutive matches before it is taken
  // The current road is kept while within this of a lane: no vehicle moves this far sideways
  // between two fixes, so a fix farther out is noise or a real change confirmed by the next ones.
  double retain_distance = 5.0;  // [m]
  double lane_hysteresis = 0.5;  // the current lane is kept this far past its border [m]
  double heading_weight = 5.0;   // score of one radian of heading error [m/rad]
  double index_spacing = 2.0;    // spacing of the indexed reference-line points [m]
};

struct MapMatch {
  bool valid = false;  // inside the map's lanes, heading plausible
  const Road* road = nullptr;
  int lane = 0;           // OpenDRIVE lane id
  double s = 0.0;         // on the road's reference line [m]
  double n = 0.0;         // from the lane centre, + left in the driving direction [m]
  double alpha = 0.0;     // heading relative to the lane's driving direction [rad]
  double off_lane = 0.0;  // distance outside the lane's borders, 0 inside [m]
};

class MapMatcher {
 public:
  MapMatcher(const Map& map, const MatchOptions& options);

  MapMatch match(double x, double y, double heading);
  void reset() {
    previous_ = MapMatch{};
    challenger_ = nullptr;
    challenger_count_ = 0;
  }
  const MapMatch& previous() const { return previous_; }

 private:
  struct IndexPoint {
    const Road* road;
    double s;
  };
  MapMatch candidate(const Road& road, double s_guess, double x, double y, double heading,
                     int preferred_lane) const;
  bool linked(const Road& a, const Road& b) const;
  double score(const MapMatch& m) const;

  const Map& map_;
  MatchOptions options_;
  double cell_;
  std::unordered_map<long long, std::vector<IndexPoint>> grid_;
  MapMatch previous_;
  const Road* challenger_ = nullptr;  // unlinked road that fitted better last time
  int challenger_count_ = 0;
};

}  // namespace aras::road

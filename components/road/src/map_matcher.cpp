#include "aras/road/map_matcher.hpp"

#include <algorithm>
#include <cmath>

#include "aras/road/geometry.hpp"
#include "aras/road/road_ahead.hpp"

namespace aras::road {

namespace {

constexpr double kPi = 3.14159265358979323846;

long long cell_key(long long i, long long j) { return (i << 32) ^ (j & 0xffffffffLL); }

}  // namespace

MapMatcher::MapMatcher(const Map& map, const MatchOptions& options)
    : map_(map), options_(options), cell_(std::max(options.search_radius, 1.0)) {
  for (const Road& road : map.roads) {
    const int count = static_cast<int>(road.length / options.index_spacing) + 1;
    for (int i = 0; i <= count; ++i) {
      const double s = std::min(road.length, i * options.index_spacing);
      const Pose p = reference_pose(road, s);
      const auto gi = static_cast<long long>(std::floor(p.x / cell_));
      const auto gj = static_cast<long long>(std::floor(p.y / cell_));
      auto& points = grid_[cell_key(gi, gj)];
      points.push_back({&road, s});
    }
  }
}

// Exact projection onto the road's reference line near s_guess, then the lane containing it.
MapMatch MapMatcher::candidate(const Road& road, double s_guess, double x, double y, double heading,
                               int preferred_lane) const {
  double s = s_guess;
  for (int i = 0; i < 20; ++i) {
    const Pose r = reference_pose(road, s);
    const double dx = x - r.x, dy = y - r.y;
    const double along = dx * std::cos(r.hdg) + dy * std::sin(r.hdg);
    const double across = -dx * std::sin(r.hdg) + dy * std::cos(r.hdg);
    const double step = along / std::max(0.1, 1.0 - r.kappa * across);
    s = std::clamp(s + std::clamp(step, -options_.index_spacing, options_.index_spacing), 0.0,
                   road.length);
    if (std::abs(step) < 1e-6) break;
  }
  const Pose r = reference_pose(road, s);
  const double t = -(x - r.x) * std::sin(r.hdg) + (y - r.y) * std::cos(r.hdg);
  const LaneSection& section = road.section_at(s);

  MapMatch m;
  m.road = &road;
  m.s = s;
  // The lane that best explains position and heading: distance outside its borders plus the
  // weighted heading error to its driving direction. The lane held so far wins while the
  // position is within the hysteresis past its border.
  double best_rank = 1e18;
  for (const auto* side : {&section.right, &section.left}) {
    for (const Lane& lane : *side) {
      if (lane.type == "none") continue;
      const LaneBorders borders = lane_borders(road, s, lane.id);
      const double lo = std::min(borders.left, borders.right);
      const double hi = std::max(borders.left, borders.right);
      const double outside = t < lo ? lo - t : (t > hi ? t - hi : 0.0);
      const int direction = driving_direction(road, lane.id);
      const Offset centre = lane_centre(road, s, lane.id);
      const double lane_heading =
          offset_pose(road, s, centre).pose.hdg + (direction > 0 ? 0.0 : kPi);
      const double alpha = wrap_angle(heading - lane_heading);
      double rank = outside + options_.heading_weight * std::abs(alpha);
      if (lane.id == preferred_lane && outside <= options_.lane_hysteresis) {
        rank = options_.heading_weight * std::abs(alpha) - 1.0;
      }
      if (rank < best_rank) {
        best_rank = rank;
        m.lane = lane.id;
        m.off_lane = outside;
        m.n = direction * (t - centre.t);
        m.alpha = alpha;
      }
    }
  }
  if (m.lane == 0) m.off_lane = 1e9;
  return m;
}

bool MapMatcher::linked(const Road& a, const Road& b) const {
  if (&a == &b) return true;
  for (const RoadLink* link : {&a.predecessor, &a.successor}) {
    if (link->element == RoadLink::Element::kRoad && link->id == b.id) return true;
    if (link->element == RoadLink::Element::kJunction && link->id == b.junction) return true;
  }
  for (const RoadLink* link : {&b.predecessor, &b.successor}) {
    if (link->element == RoadLink::Element::kRoad && link->id == a.id) return true;
    if (link->element == RoadLink::Element::kJunction && link->id == a.junction) return true;
  }
  return a.junction != "-1" && a.junction == b.junction;  // siblings inside one junction
}

double MapMatcher::score(const MapMatch& m) const {
  return m.off_lane + options_.heading_weight * std::abs(m.alpha);
}

MapMatch MapMatcher::match(double x, double y, double heading) {
  const auto gi = static_cast<long long>(std::floor(x / cell_));
  const auto gj = static_cast<long long>(std::floor(y / cell_));
  // The nearest indexed point of each road near (x, y) seeds that road's projection.
  std::vector<std::pair<const Road*, double>> seeds;
  std::vector<double> seed_distance;
  for (long long di = -1; di <= 1; ++di) {
    for (long long dj = -1; dj <= 1; ++dj) {
      const auto found = grid_.find(cell_key(gi + di, gj + dj));
      if (found == grid_.end()) continue;
      for (const IndexPoint& point : found->second) {
        const Pose p = reference_pose(*point.road, point.s);
        const double d = std::hypot(p.x - x, p.y - y);
        if (d > options_.search_radius) continue;
        const auto known = std::find_if(seeds.begin(), seeds.end(),
                                        [&](const auto& seed) { return seed.first == point.road; });
        if (known == seeds.end()) {
          seeds.emplace_back(point.road, point.s);
          seed_distance.push_back(d);
        } else if (d < seed_distance[static_cast<std::size_t>(known - seeds.begin())]) {
          known->second = point.s;
          seed_distance[static_cast<std::size_t>(known - seeds.begin())] = d;
        }
      }
    }
  }
  MapMatch best;        // among the previous road and those linked to it
  MapMatch challenger;  // among the others
  double best_score = 1e18, challenger_score = 1e18;
  // A fix flagged invalid by noise still anchors continuity while its road is near.
  const bool continuing =
      previous_.road != nullptr && previous_.off_lane <= options_.retain_distance;
  for (const auto& [road, s] : seeds) {
    const int preferred = previous_.road == road ? previous_.lane : 0;
    const MapMatch m = candidate(*road, s, x, y, heading, preferred);
    const double value = score(m);
    if (!continuing || linked(*previous_.road, *road)) {
      if (value < best_score) best_score = value, best = m;
    } else if (value < challenger_score) {
      challenger_score = value, challenger = m;
    }
  }
  // While the current road is still near, an unlinked road wins only by the margin, several
  // times in a row; once the current road is clearly left, the best road wins at once.
  const bool current_near = best.road != nullptr && best.off_lane <= options_.retain_distance &&
                            std::abs(best.alpha) <= options_.max_heading_error;
  if (challenger.road != nullptr && challenger_score + options_.switch_margin < best_score) {
    challenger_count_ = challenger.road == challenger_ ? challenger_count_ + 1 : 1;
    challenger_ = challenger.road;
    if (challenger_count_ >= options_.switch_after || !current_near) {
      best = challenger;
      challenger_ = nullptr;
      challenger_count_ = 0;
    }
  } else {
    challenger_ = nullptr;
    challenger_count_ = 0;
    if (!current_near && challenger.road != nullptr && challenger_score < best_score) {
      best = challenger;
    }
  }
  best.valid = best.road != nullptr && best.off_lane <= options_.max_off_lane &&
               std::abs(best.alpha) <= options_.max_heading_error;
  previous_ = best;
  return best;
}

}  // namespace aras::road

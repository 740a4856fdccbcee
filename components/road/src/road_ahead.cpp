#include "aras/road/road_ahead.hpp"

#include <algorithm>
#include <cmath>

#include "aras/road/geometry.hpp"

namespace aras::road {

namespace {

struct Walker {
  const Road* road;
  int lane;
  double s;
  int direction;  // +1 along s, -1 against
};

// The sample of `lane` at s, oriented along the driving direction.
AheadSample sample_at(const Road& road, int lane, double s, int direction, double distance) {
  const Offset centre = lane_centre(road, s, lane);
  const OffsetPose pose = offset_pose(road, s, centre);
  const LaneBorders borders = lane_borders(road, s, lane);
  const double left_border = borders.left;
  const double right_border = borders.right;
  AheadSample sample;
  sample.distance = distance;
  sample.road = &road;
  sample.lane = lane;
  sample.s = s;
  sample.x = pose.pose.x;
  sample.y = pose.pose.y;
  sample.speed_limit = speed_limit(road, s, lane);
  if (direction > 0) {
    sample.hdg = wrap_angle(pose.pose.hdg);
    sample.kappa = pose.pose.kappa;
    sample.b_left = left_border - centre.t;
    sample.b_right = right_border - centre.t;
  } else {
    sample.hdg = wrap_angle(pose.pose.hdg + 3.14159265358979323846);
    sample.kappa = -pose.pose.kappa;
    sample.b_left = centre.t - right_border;
    sample.b_right = centre.t - left_border;
  }
  return sample;
}

// Heading change over a connecting road driven from `contact`.
double turn_of(const Road& road, ContactPoint contact) {
  const double start = reference_pose(road, 0.0).hdg;
  const double end = reference_pose(road, road.length).hdg;
  const double turn = wrap_angle(end - start);
  return contact == ContactPoint::kStart ? turn : -turn;
}

// Moves the walker onto the next road at the end of its current one; false at a dead end.
bool next_road(const Map& map, Walker& w) {
  const Road& road = *w.road;
  const RoadLink& link = w.direction > 0 ? road.successor : road.predecessor;
  const LaneSection& section = w.direction > 0 ? road.sections.back() : road.sections.front();
  const Lane* lane = section.find(w.lane);
  if (lane == nullptr) return false;
  const bool has_lane_link = w.direction > 0 ? lane->has_successor : lane->has_predecessor;
  const int linked_lane = w.direction > 0 ? lane->successor : lane->predecessor;

  const Road* next = nullptr;
  ContactPoint contact = ContactPoint::kNone;
  int next_lane = has_lane_link ? linked_lane : w.lane;
  if (link.element == RoadLink::Element::kRoad) {
    next = map.find_road(link.id);
    contact = link.contact;
  } else if (link.element == RoadLink::Element::kJunction) {
    const Junction* junction = map.find_junction(link.id);
    if (junction == nullptr) return false;
    // Of the connections that continue this lane, the straightest.
    double best_turn = 1e9;
    for (const Connection& c : junction->connections) {
      if (c.incoming_road != road.id) continue;
      for (const auto& [from, to] : c.lane_links) {
        if (from != w.lane) continue;
        const Road* candidate = map.find_road(c.connecting_road);
        if (candidate == nullptr) continue;
        const double turn = std::abs(turn_of(*candidate, c.contact));
        if (turn < best_turn) {
          best_turn = turn;
          next = candidate;
          contact = c.contact;
          next_lane = to;
        }
      }
    }
  }
  if (next == nullptr || contact == ContactPoint::kNone) return false;
  w.road = next;
  w.direction = contact == ContactPoint::kStart ? 1 : -1;
  w.s = contact == ContactPoint::kStart ? 0.0 : next->length;
  w.lane = next_lane;
  const LaneSection& entry = w.direction > 0 ? next->sections.front() : next->sections.back();
  return entry.find(w.lane) != nullptr && w.lane != 0;
}

// Moves the lane id across a lane-section boundary just crossed; false if the lane ends.
bool cross_section(Walker& w, std::size_t from_index, std::size_t to_index) {
  const Lane* lane = w.road->sections[from_index].find(w.lane);
  if (lane == nullptr) return false;
  if (w.direction > 0 && lane->has_successor) w.lane = lane->successor;
  if (w.direction < 0 && lane->has_predecessor) w.lane = lane->predecessor;
  return w.lane != 0 && w.road->sections[to_index].find(w.lane) != nullptr;
}

}  // namespace

int driving_direction(const Road& road, int lane) {
  const bool right = lane < 0;
  return (right != road.left_hand_traffic) ? 1 : -1;
}

int default_lane(const Road& road, double s) {
  const LaneSection& section = road.section_at(s);
  const std::vector<Lane>& side = road.left_hand_traffic ? section.left : section.right;
  // The outermost driving lane a vehicle fits in here: lanes that open or close (a zero width
  // before a junction, a lane drop) are driving lanes too.
  int fallback = 0;
  for (auto lane = side.rbegin(); lane != side.rend(); ++lane) {
    if (lane->type != "driving") continue;
    if (lane_width(road, s, lane->id) >= kMinDrivenLaneWidth) return lane->id;
    if (fallback == 0) fallback = lane->id;
  }
  if (fallback != 0) return fallback;
  throw MapError("road " + road.id +
                 ": no driving lane in the +s direction at s = " + std::to_string(s));
}

RoadAhead road_ahead(const Map& map, const LanePosition& start, const RoadAheadOptions& options) {
  RoadAhead result;
  if (start.road == nullptr) throw MapError("road ahead: no road");
  const Road& first = *start.road;
  if (start.s < 0.0 || start.s > first.length) {
    throw MapError("road " + first.id + ": s = " + std::to_string(start.s) +
                   " is off the road (0.." + std::to_string(first.length) + ")");
  }
  if (first.section_at(start.s).find(start.lane) == nullptr || start.lane == 0) {
    throw MapError("road " + first.id + ": no lane " + std::to_string(start.lane) +
                   " at s = " + std::to_string(start.s));
  }
  Walker w{&first, start.lane, start.s, driving_direction(first, start.lane)};
  double distance = 0.0;
  double next_target = 0.0;
  const int max_samples = static_cast<int>(options.length / options.step + 1.5);
  int road_changes = 0;
  result.samples.reserve(static_cast<std::size_t>(max_samples));
  while (static_cast<int>(result.samples.size()) < max_samples) {
    if (distance >= next_target - 1e-9) {
      result.samples.push_back(sample_at(*w.road, w.lane, w.s, w.direction, next_target));
      next_target += options.step;
      continue;
    }
    const double end = w.direction > 0 ? w.road->length : 0.0;
    if (std::abs(end - w.s) < 1e-9) {
      if (++road_changes > 10000 || !next_road(map, w)) {
        result.dead_end = true;
        break;
      }
      continue;
    }
    // One integration step, not past the road's end, a section boundary or the next sample.
    const std::size_t section = w.road->section_index(w.s + 1e-9 * w.direction);
    double limit = end;
    if (w.direction > 0) {
      limit = std::min(limit, w.road->section_end(section));
    } else {
      limit = std::max(limit, w.road->sections[section].s);
    }
    double h = std::min(options.integration_step, std::abs(limit - w.s));
    const double rate = offset_pose(*w.road, w.s + 0.5 * h * w.direction,
                                    lane_centre(*w.road, w.s + 0.5 * h * w.direction, w.lane))
                            .arc_per_s;
    if (distance + rate * h > next_target) h = (next_target - distance) / rate;
    const double before = w.s;
    w.s += h * w.direction;
    distance += rate * h;
    if (w.s == before && distance < next_target - 1e-9) {  // no progress left in double precision
      result.dead_end = true;
      break;
    }
    if (std::abs(w.s - limit) < 1e-9 && std::abs(limit - end) > 1e-9) {
      const std::size_t next_section = w.direction > 0 ? section + 1 : section - 1;
      if (!cross_section(w, section, next_section)) {
        result.dead_end = true;
        break;
      }
      w.s = limit + 1e-9 * w.direction;
    }
  }
  for (const AheadSample& sample : result.samples) {
    if (std::abs(sample.kappa) >= options.curve_curvature) {
      result.next_curve_start = sample.distance;
      break;
    }
  }
  return result;
}

}  // namespace aras::road

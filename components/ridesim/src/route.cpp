#include "aras/ridesim/route.hpp"

#include <algorithm>
#include <cmath>

#include "aras/road/geometry.hpp"

namespace aras::ridesim {

Route::Route(const road::Map& map, const road::LanePosition& start, double length, double step)
    : step_(step) {
  road::RoadAheadOptions options;
  options.length = length;
  options.step = step;
  ahead_ = road::road_ahead(map, start, options);
  if (ahead_.samples.size() < 2) throw road::MapError("the lane at the start is shorter than 1 m");
}

double Route::length() const { return ahead_.samples.back().distance; }

RoutePosition Route::project(double x, double y, double yaw) {
  const auto& s = ahead_.samples;
  // Walk from the last segment towards the nearest one; the rider moves far less than a segment
  // per call, so this ends within a step or two.
  const auto distance_to = [&](std::size_t i) { return std::hypot(x - s[i].x, y - s[i].y); };
  std::size_t i = std::min(hint_, s.size() - 2);
  while (i + 2 < s.size() && distance_to(i + 1) < distance_to(i)) ++i;
  while (i > 0 && distance_to(i - 1) < distance_to(i)) --i;
  // The segment on which the foot of the perpendicular lies: i-1..i or i..i+1.
  if (i > 0) {
    const double ex = s[i].x - s[i - 1].x, ey = s[i].y - s[i - 1].y;
    if ((x - s[i].x) * ex + (y - s[i].y) * ey < 0.0) --i;
  }
  i = std::min(i, s.size() - 2);
  hint_ = i;
  const road::AheadSample& p = s[i];
  const road::AheadSample& q = s[i + 1];
  const double ex = q.x - p.x, ey = q.y - p.y;
  const double segment = std::max(std::hypot(ex, ey), 1e-9);
  const double t = std::clamp(((x - p.x) * ex + (y - p.y) * ey) / (segment * segment), 0.0, 1.0);
  RoutePosition out;
  out.sample = &p;
  out.distance = p.distance + t * (q.distance - p.distance);
  const double foot_x = p.x + t * ex, foot_y = p.y + t * ey;
  // + left of the lane direction.
  out.n = (-(x - foot_x) * ey + (y - foot_y) * ex) / segment;
  const double hdg = p.hdg + t * road::wrap_angle(q.hdg - p.hdg);
  out.alpha = road::wrap_angle(yaw - hdg);
  out.road_s = q.road == p.road ? p.s + t * (q.s - p.s) : p.s;
  return out;
}

road::AheadSample Route::at(double distance) const {
  const auto& s = ahead_.samples;
  const double clamped = std::clamp(distance, 0.0, s.back().distance);
  std::size_t i = std::min(static_cast<std::size_t>(clamped / step_), s.size() - 2);
  while (i + 2 < s.size() && s[i + 1].distance <= clamped) ++i;
  while (i > 0 && s[i].distance > clamped) --i;
  const road::AheadSample& p = s[i];
  const road::AheadSample& q = s[i + 1];
  const double t = (clamped - p.distance) / std::max(q.distance - p.distance, 1e-9);
  road::AheadSample out = p;
  out.distance = clamped;
  out.x = p.x + t * (q.x - p.x);
  out.y = p.y + t * (q.y - p.y);
  out.hdg = p.hdg + t * road::wrap_angle(q.hdg - p.hdg);
  out.kappa = p.kappa + t * (q.kappa - p.kappa);
  out.b_left = p.b_left + t * (q.b_left - p.b_left);
  out.b_right = p.b_right + t * (q.b_right - p.b_right);
  if (q.road == p.road) out.s = p.s + t * (q.s - p.s);
  return out;
}

}  // namespace aras::ridesim

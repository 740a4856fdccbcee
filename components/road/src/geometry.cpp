#include "aras/road/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "aras/road/fresnel.hpp"

namespace aras::road {

namespace {

constexpr double kPi = 3.14159265358979323846;

// 16-point Gauss-Legendre nodes and weights on [-1, 1] (positive half; symmetric).
constexpr std::array<double, 8> kGaussNodes = {
    0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
    0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> kGaussWeights = {
    0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
    0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};

template <class F>
double integrate(F&& f, double a, double b) {
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussNodes.size(); ++i) {
    sum += kGaussWeights[i] * (f(mid - half * kGaussNodes[i]) + f(mid + half * kGaussNodes[i]));
  }
  return half * sum;
}

Pose local_to_world(const Geometry& g, double u, double v) {
  Pose p;
  p.x = g.x + u * std::cos(g.hdg) - v * std::sin(g.hdg);
  p.y = g.y + u * std::sin(g.hdg) + v * std::cos(g.hdg);
  return p;
}

Pose arc_pose(const Geometry& g, double curvature, double ds) {
  Pose p;
  if (std::abs(curvature) < 1e-15) {
    p.x = g.x + ds * std::cos(g.hdg);
    p.y = g.y + ds * std::sin(g.hdg);
  } else {
    p.x = g.x + (std::sin(g.hdg + curvature * ds) - std::sin(g.hdg)) / curvature;
    p.y = g.y - (std::cos(g.hdg + curvature * ds) - std::cos(g.hdg)) / curvature;
  }
  p.hdg = g.hdg + curvature * ds;
  p.kappa = curvature;
  return p;
}

Pose spiral_pose(const Geometry& g, double ds) {
  const double k0 = g.curv_start;
  const double rate = g.length > 0.0 ? (g.curv_end - g.curv_start) / g.length : 0.0;
  if (std::abs(rate) * std::pow(std::max(g.length, 1.0), 3) < 1e-6) {
    // Position deviation from the mean-curvature arc is below rate ds^3 / 6 < 1e-6 m here,
    // where the Fresnel difference would lose precision.
    Pose p = arc_pose(g, k0 + rate * ds / 3.0, ds);
    p.hdg = g.hdg + k0 * ds + 0.5 * rate * ds * ds;
    p.kappa = k0 + rate * ds;
    p.dkappa = rate;
    return p;
  }
  // heading(t) = hdg + k0 t + rate t^2 / 2 = phase + sign (pi/2) w^2, w = (t + k0/rate) a.
  const double a = std::sqrt(std::abs(rate) / kPi);
  const double sign = rate > 0.0 ? 1.0 : -1.0;
  const double phase = g.hdg - k0 * k0 / (2.0 * rate);
  const double w0 = (k0 / rate) * a;
  const double w1 = (ds + k0 / rate) * a;
  double c0, s0, c1, s1;
  fresnel(w0, c0, s0);
  fresnel(w1, c1, s1);
  const double re = (c1 - c0) / a;
  const double im = sign * (s1 - s0) / a;
  Pose p;
  p.x = g.x + re * std::cos(phase) - im * std::sin(phase);
  p.y = g.y + re * std::sin(phase) + im * std::cos(phase);
  p.hdg = g.hdg + k0 * ds + 0.5 * rate * ds * ds;
  p.kappa = k0 + rate * ds;
  p.dkappa = rate;
  return p;
}

// poly3: s is arc length of v(u); u(s) by Newton on the Gauss-Legendre arc length.
Pose poly3_pose(const Geometry& g, double ds) {
  const Cubic& v = g.poly3;
  auto speed = [&](double u) { return std::sqrt(1.0 + v.slope(u) * v.slope(u)); };
  double u = ds;  // start: the chord
  for (int i = 0; i < 30; ++i) {
    const double length = integrate(speed, 0.0, u);
    const double step = (length - ds) / speed(u);
    u -= step;
    if (std::abs(step) < 1e-12) break;
  }
  Pose p = local_to_world(g, u, v.value(u));
  const double d1 = v.slope(u);
  const double d2 = v.second(u);
  const double d3 = 6.0 * v.d;
  const double q = 1.0 + d1 * d1;
  p.hdg = g.hdg + std::atan(d1);
  p.kappa = d2 / std::pow(q, 1.5);
  p.dkappa = (d3 * q - 3.0 * d1 * d2 * d2) / std::pow(q, 3.0);  // (dk/du) (du/ds)
  return p;
}

Pose param_poly3_pose(const Geometry& g, double ds) {
  const double scale = g.normalized && g.length > 0.0 ? 1.0 / g.length : 1.0;  // dp/ds
  const double t = ds * scale;
  const double u1 = g.u.slope(t), v1 = g.v.slope(t);
  const double u2 = g.u.second(t), v2 = g.v.second(t);
  const double u3 = 6.0 * g.u.d, v3 = 6.0 * g.v.d;
  Pose p = local_to_world(g, g.u.value(t), g.v.value(t));
  const double speed2 = u1 * u1 + v1 * v1;
  const double cross = u1 * v2 - v1 * u2;
  p.hdg = g.hdg + std::atan2(v1, u1);
  if (speed2 > 0.0) {
    p.kappa = cross / std::pow(speed2, 1.5);
    const double dcross = u1 * v3 - v1 * u3;
    const double dspeed2 = 2.0 * (u1 * u2 + v1 * v2);
    const double dkappa_dp = (dcross * speed2 - 1.5 * cross * dspeed2) / std::pow(speed2, 2.5);
    p.dkappa = dkappa_dp / std::sqrt(speed2);  // per unit arc length
  }
  return p;
}

const Cubic* record_at(const std::vector<Cubic>& records, double s) {
  const Cubic* found = nullptr;
  for (const Cubic& record : records) {
    if (record.s0 <= s + 1e-12) found = &record;
  }
  return found;
}

}  // namespace

double wrap_angle(double angle) {
  double wrapped = std::fmod(angle + kPi, 2.0 * kPi);
  if (wrapped <= 0.0) wrapped += 2.0 * kPi;
  return wrapped - kPi;
}

Pose geometry_pose(const Geometry& g, double ds) {
  switch (g.type) {
    case GeometryType::kLine:
      return arc_pose(g, 0.0, ds);
    case GeometryType::kArc:
      return arc_pose(g, g.curvature, ds);
    case GeometryType::kSpiral:
      return spiral_pose(g, ds);
    case GeometryType::kPoly3:
      return poly3_pose(g, ds);
    case GeometryType::kParamPoly3:
      return param_poly3_pose(g, ds);
  }
  return arc_pose(g, 0.0, ds);
}

Pose reference_pose(const Road& road, double s) {
  s = std::clamp(s, 0.0, road.length);
  const Geometry* geometry = &road.plan_view.front();
  for (const Geometry& g : road.plan_view) {
    if (g.s <= s + 1e-12) geometry = &g;
  }
  return geometry_pose(*geometry, std::clamp(s - geometry->s, 0.0, geometry->length));
}

Offset lane_offset(const Road& road, double s) {
  const Cubic* record = record_at(road.lane_offsets, s);
  if (record == nullptr) return {};
  return {record->value(s), record->slope(s), record->second(s)};
}

namespace {

Offset width_of(const Lane& lane, double ds_section) {
  const Cubic* record = record_at(lane.widths, ds_section);
  if (record == nullptr) return {};
  return {record->value(ds_section), record->slope(ds_section), record->second(ds_section)};
}

// Sum of the widths of lanes 1..|id| on the side of id (inner to outer), and that lane's width.
void widths_to(const Road& road, double s, int id, Offset& inner, Offset& own) {
  const std::size_t index = road.section_index(s);
  const LaneSection& section = road.sections[index];
  const double ds = s - section.s;
  const std::vector<Lane>& side = id > 0 ? section.left : section.right;
  const std::size_t count = static_cast<std::size_t>(std::abs(id));
  if (count > side.size()) {
    throw MapError("road " + road.id + ": no lane " + std::to_string(id) +
                   " at s = " + std::to_string(s));
  }
  inner = {};
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const Offset w = width_of(side[i], ds);
    inner.t += w.t, inner.dt += w.dt, inner.ddt += w.ddt;
  }
  own = width_of(side[count - 1], ds);
}

}  // namespace

Offset lane_border(const Road& road, double s, int id) {
  Offset base = lane_offset(road, s);
  if (id == 0) return base;
  Offset inner, own;
  widths_to(road, s, id, inner, own);
  const double side = id > 0 ? 1.0 : -1.0;
  return {base.t + side * (inner.t + own.t), base.dt + side * (inner.dt + own.dt),
          base.ddt + side * (inner.ddt + own.ddt)};
}

Offset lane_centre(const Road& road, double s, int id) {
  Offset base = lane_offset(road, s);
  if (id == 0) return base;
  Offset inner, own;
  widths_to(road, s, id, inner, own);
  const double side = id > 0 ? 1.0 : -1.0;
  return {base.t + side * (inner.t + 0.5 * own.t), base.dt + side * (inner.dt + 0.5 * own.dt),
          base.ddt + side * (inner.ddt + 0.5 * own.ddt)};
}

LaneBorders lane_borders(const Road& road, double s, int id) {
  const double outer = lane_border(road, s, id).t;
  const double inner = lane_border(road, s, id > 0 ? id - 1 : id + 1).t;
  return id > 0 ? LaneBorders{outer, inner} : LaneBorders{inner, outer};
}

double lane_width(const Road& road, double s, int id) {
  Offset inner, own;
  widths_to(road, s, id, inner, own);
  return own.t;
}

OffsetPose offset_pose(const Road& road, double s, const Offset& offset) {
  const Pose r = reference_pose(road, s);
  const double a = 1.0 - offset.t * r.kappa;  // tangential stretch
  const double b = offset.dt;                 // lateral drift
  OffsetPose out;
  out.t = offset.t;
  out.pose.x = r.x - offset.t * std::sin(r.hdg);
  out.pose.y = r.y + offset.t * std::cos(r.hdg);
  out.pose.hdg = r.hdg + std::atan2(b, a);
  out.arc_per_s = std::sqrt(a * a + b * b);
  // P' = a T + b N, P'' = (-2 t' k - t k') T + (k a + t'') N.
  const double cross =
      a * (r.kappa * a + offset.ddt) - b * (-2.0 * offset.dt * r.kappa - offset.t * r.dkappa);
  out.pose.kappa = out.arc_per_s > 0.0 ? cross / std::pow(out.arc_per_s, 3) : 0.0;
  return out;
}

double speed_limit(const Road& road, double s, int id) {
  const LaneSection& section = road.section_at(s);
  if (const Lane* lane = section.find(id)) {
    const LaneSpeed* found = nullptr;
    for (const LaneSpeed& record : lane->speeds) {
      if (record.s_offset <= s - section.s + 1e-12) found = &record;
    }
    if (found != nullptr) return found->max;
  }
  double limit = kUnsetSpeedLimit;
  for (const RoadTypeRecord& type : road.types) {
    if (type.s <= s + 1e-12) limit = type.speed_max;
  }
  return limit;
}

}  // namespace aras::road

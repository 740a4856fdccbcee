// OpenDRIVE XML to Map (pugixml). Every required attribute is checked and every number must be
// finite, so that malformed files fail here with the road and element named, never later.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "aras/road/geometry.hpp"
#include "aras/road/map.hpp"
#include "aras/runtime/files.hpp"
#include "aras/runtime/log.hpp"

namespace aras::road {

namespace {

constexpr double kMaxLength = 1e6;       // longest plausible road or geometry [m]
constexpr double kMinLength = 1e-3;      // shortest road that is one [m]
constexpr double kMaxCoordinate = 1e8;   // farthest plausible map coordinate [m]
constexpr double kMaxCurvature = 10.0;   // a radius of 0.1 m [1/m]
constexpr double kMaxCoefficient = 1e9;  // of any polynomial [m, 1, 1/m, 1/m^2]
constexpr double kMaxLaneWidth = 100.0;  // [m]
// Lane widths and the plan view's coverage of the road may be this far off: exporters round.
constexpr double kTolerance = 0.01;  // [m]
// Each plan-view geometry starts where the previous one ends (evaluated exactly): in s and in
// position within kMaxJoinGap, in heading within kMaxJoinKink. What exporters leave is far below
// (Town07: 1.01 mm and 1e-4 rad; the maliput paramPoly3 road: 0.0086 rad); a geometry cut short, a
// clothoid set to length 0, leaves metres that the road ahead would bridge unseen. Geometries of
// (almost) zero length are no gap: Town07 has 82 under 1 mm between two others, each joined.
constexpr double kMaxJoinGap = 0.05;   // in s and in position [m]
constexpr double kMaxJoinKink = 0.02;  // heading, a turn of 2 m along a 100 m radius [rad]

// A number in an error message: "1e+300", "0.025", "100".
std::string shown(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// Where we are in the file, for messages: "file: road 12: planView geometry 3".
struct Context {
  std::string origin;
  std::string where;
  [[noreturn]] void fail(const std::string& what) const {
    throw MapError(origin + ": " + (where.empty() ? "" : where + ": ") + what);
  }
};

double number(const Context& ctx, const pugi::xml_node& node, const char* name) {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) ctx.fail(std::string(node.name()) + ": missing attribute '" + name + "'");
  const char* text = attribute.value();
  // Decimal only: strtod also reads hexadecimal ("0x64" as 100), "inf" and "nan".
  for (const char* c = text; *c != '\0'; ++c) {
    if (!std::isdigit(static_cast<unsigned char>(*c)) && std::strchr("+-.eE \t", *c) == nullptr) {
      ctx.fail(std::string(node.name()) + ": attribute '" + name + "' = '" + text +
               "' is not a finite decimal number");
    }
  }
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text, &end);
  while (end != nullptr && (*end == ' ' || *end == '\t')) ++end;
  if (end == text || *end != '\0' || !std::isfinite(value)) {
    ctx.fail(std::string(node.name()) + ": attribute '" + name + "' = '" + text +
             "' is not a finite number");
  }
  return value;
}

double number_or(const Context& ctx, const pugi::xml_node& node, const char* name,
                 double fallback) {
  return node.attribute(name) ? number(ctx, node, name) : fallback;
}

int integer(const Context& ctx, const pugi::xml_node& node, const char* name) {
  const double value = number(ctx, node, name);
  if (value != std::floor(value) || std::abs(value) > 1e6) {
    ctx.fail(std::string(node.name()) + ": attribute '" + name + "' is not an integer");
  }
  return static_cast<int>(value);
}

std::string text(const Context& ctx, const pugi::xml_node& node, const char* name) {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) ctx.fail(std::string(node.name()) + ": missing attribute '" + name + "'");
  return attribute.value();
}

Cubic cubic(const Context& ctx, const pugi::xml_node& node, const char* s_name) {
  Cubic c;
  c.s0 = s_name ? number(ctx, node, s_name) : 0.0;
  c.a = number(ctx, node, "a");
  c.b = number(ctx, node, "b");
  c.c = number(ctx, node, "c");
  c.d = number(ctx, node, "d");
  for (const double coefficient : {c.a, c.b, c.c, c.d}) {
    if (std::abs(coefficient) > kMaxCoefficient) {
      ctx.fail(std::string(node.name()) + ": implausible coefficient " + shown(coefficient));
    }
  }
  return c;
}

// Speeds in m/s. "no limit" says that none applies; "undefined" only that the file does not know
// it, which is not the same to a rider.
double speed(const Context& ctx, const pugi::xml_node& node) {
  const std::string max = text(ctx, node, "max");
  if (max == "no limit") return kNoSpeedLimit;
  if (max == "undefined") return kUnsetSpeedLimit;
  const double value = number(ctx, node, "max");
  if (value < 0.0) ctx.fail("speed: negative max");
  const std::string unit = node.attribute("unit").as_string("m/s");
  if (unit == "m/s") return value;
  if (unit == "km/h") return value / 3.6;
  if (unit == "mph") return value * 0.44704;
  ctx.fail("speed: unknown unit '" + unit + "'");
}

ContactPoint contact_point(const Context& ctx, const pugi::xml_node& node) {
  const pugi::xml_attribute attribute = node.attribute("contactPoint");
  if (!attribute) return ContactPoint::kNone;
  const std::string value = attribute.value();
  if (value == "start") return ContactPoint::kStart;
  if (value == "end") return ContactPoint::kEnd;
  ctx.fail(std::string(node.name()) + ": contactPoint '" + value + "' is neither start nor end");
}

RoadLink road_link(const Context& ctx, const pugi::xml_node& node) {
  RoadLink link;
  if (!node) return link;
  const std::string type = text(ctx, node, "elementType");
  if (type == "road") {
    link.element = RoadLink::Element::kRoad;
  } else if (type == "junction") {
    link.element = RoadLink::Element::kJunction;
  } else {
    ctx.fail(std::string(node.name()) + ": unknown elementType '" + type + "'");
  }
  link.id = text(ctx, node, "elementId");
  link.contact = contact_point(ctx, node);
  if (link.element == RoadLink::Element::kRoad && link.contact == ContactPoint::kNone) {
    ctx.fail(std::string(node.name()) + ": road link without contactPoint");
  }
  return link;
}

Geometry geometry(const Context& ctx, const pugi::xml_node& node) {
  Geometry g;
  g.s = number(ctx, node, "s");
  g.x = number(ctx, node, "x");
  g.y = number(ctx, node, "y");
  g.hdg = number(ctx, node, "hdg");
  g.length = number(ctx, node, "length");
  if (g.length < 0.0) ctx.fail("geometry: negative length");
  if (g.length > kMaxLength || std::abs(g.s) > kMaxLength || std::abs(g.x) > kMaxCoordinate ||
      std::abs(g.y) > kMaxCoordinate) {
    ctx.fail("geometry: implausible s, length or position");
  }
  const pugi::xml_node shape = node.first_child();
  if (!shape) ctx.fail("geometry: no shape element");
  const std::string kind = shape.name();
  if (kind == "line") {
    g.type = GeometryType::kLine;
  } else if (kind == "arc") {
    g.type = GeometryType::kArc;
    g.curvature = number(ctx, shape, "curvature");
  } else if (kind == "spiral") {
    g.type = GeometryType::kSpiral;
    g.curv_start = number(ctx, shape, "curvStart");
    g.curv_end = number(ctx, shape, "curvEnd");
  } else if (kind == "poly3") {
    g.type = GeometryType::kPoly3;
    g.poly3 = cubic(ctx, shape, nullptr);
  } else if (kind == "paramPoly3") {
    g.type = GeometryType::kParamPoly3;
    g.u = Cubic{0.0, number(ctx, shape, "aU"), number(ctx, shape, "bU"), number(ctx, shape, "cU"),
                number(ctx, shape, "dU")};
    g.v = Cubic{0.0, number(ctx, shape, "aV"), number(ctx, shape, "bV"), number(ctx, shape, "cV"),
                number(ctx, shape, "dV")};
    const std::string range = shape.attribute("pRange").as_string("normalized");
    if (range == "normalized") {
      g.normalized = true;
    } else if (range == "arcLength") {
      g.normalized = false;
    } else {
      ctx.fail("paramPoly3: unknown pRange '" + range + "'");
    }
  } else {
    ctx.fail("geometry: unknown shape '" + kind + "'");
  }
  for (const double curvature : {g.curvature, g.curv_start, g.curv_end}) {
    if (std::abs(curvature) > kMaxCurvature) {
      ctx.fail(kind + ": curvature " + shown(curvature) + " is tighter than a " +
               shown(1.0 / kMaxCurvature) + " m radius");
    }
  }
  for (const Cubic* c : {&g.u, &g.v}) {
    for (const double coefficient : {c->a, c->b, c->c, c->d}) {
      if (std::abs(coefficient) > kMaxCoefficient)
        ctx.fail(kind + ": implausible coefficient " + shown(coefficient));
    }
  }
  return g;
}

// The plan view's geometry `next` starts where `previous` ends, in s, position and heading.
void check_join(const Context& ctx, const Geometry& previous, const Geometry& next) {
  const double end_s = previous.s + previous.length;
  if (next.s > end_s + kMaxJoinGap) {
    ctx.fail("planView gap of " + shown(next.s - end_s) + " m at s = " + shown(end_s) +
             " m: the next geometry starts at s = " + shown(next.s) + " m");
  }
  if (next.s < end_s - kMaxJoinGap) {
    ctx.fail("planView overlap of " + shown(end_s - next.s) + " m at s = " + shown(next.s) +
             " m: the geometry there starts before the previous one ends at s = " + shown(end_s) +
             " m");
  }
  const Pose end = geometry_pose(previous, previous.length);
  const Pose start = geometry_pose(next, 0.0);
  const double distance = std::hypot(start.x - end.x, start.y - end.y);
  if (distance > kMaxJoinGap) {
    ctx.fail("planView gap of " + shown(distance) + " m at s = " + shown(next.s) +
             " m: the geometry there starts " + shown(distance) +
             " m from where the previous one ends");
  }
  const double kink = std::abs(wrap_angle(start.hdg - end.hdg));
  if (kink > kMaxJoinKink) {
    ctx.fail("planView kink of " + shown(kink) + " rad at s = " + shown(next.s) +
             " m: the geometry there starts in another direction than the previous one ends");
  }
}

// What the road's elements must agree on: the plan view covers [0, length] without gaps, lane
// sections start inside the road, and lane widths are neither negative nor implausible anywhere.
void check_road(const Context& ctx, const Road& r) {
  for (std::size_t i = 0; i < r.plan_view.size(); ++i) {
    if (r.plan_view[i].s > r.length + kTolerance) {
      ctx.fail("planView geometry " + std::to_string(i) + ": starts at s = " +
               shown(r.plan_view[i].s) + ", beyond the road's length " + shown(r.length));
    }
    if (i > 0) check_join(ctx, r.plan_view[i - 1], r.plan_view[i]);
  }
  const Geometry& first = r.plan_view.front();
  const Geometry& last = r.plan_view.back();
  if (std::abs(first.s) > kTolerance || last.s + last.length < r.length - kTolerance) {
    ctx.fail("planView: its geometries cover s = " + shown(first.s) + ".." +
             shown(last.s + last.length) + ", not the road's 0.." + shown(r.length));
  }
  for (std::size_t k = 0; k < r.sections.size(); ++k) {
    const LaneSection& section = r.sections[k];
    const std::string where = "laneSection " + std::to_string(k);
    if (section.s < -kTolerance || section.s > r.length - kMinLength) {
      ctx.fail(where + ": starts at s = " + shown(section.s) + ", outside the road's 0.." +
               shown(r.length));
    }
    const double end = k + 1 < r.sections.size() ? r.sections[k + 1].s : r.length;
    for (const auto* side : {&section.left, &section.right}) {
      for (const Lane& lane : *side) {
        for (std::size_t w = 0; w < lane.widths.size(); ++w) {
          const Cubic& width = lane.widths[w];
          const double from = width.s0;
          const double to = w + 1 < lane.widths.size() ? lane.widths[w + 1].s0 : end - section.s;
          // The cubic between its records, sampled finely enough for a lane's shape.
          for (int i = 0; i <= 16; ++i) {
            const double ds = (to - from) * i / 16.0;
            const double value = width.a + ds * (width.b + ds * (width.c + ds * width.d));
            if (value < -kTolerance || value > kMaxLaneWidth) {
              ctx.fail(where + ": lane " + std::to_string(lane.id) + ": width " + shown(value) +
                       " m at s = " + shown(section.s + from + ds));
            }
          }
        }
      }
    }
  }
}

Lane lane(const Context& ctx, const pugi::xml_node& node) {
  Lane l;
  l.id = integer(ctx, node, "id");
  l.type = node.attribute("type").as_string("none");
  for (const auto& width : node.children("width")) l.widths.push_back(cubic(ctx, width, "sOffset"));
  std::sort(l.widths.begin(), l.widths.end(),
            [](const Cubic& a, const Cubic& b) { return a.s0 < b.s0; });
  for (const auto& record : node.children("speed")) {
    l.speeds.push_back(LaneSpeed{number(ctx, record, "sOffset"), speed(ctx, record)});
  }
  if (const auto link = node.child("link")) {
    if (const auto p = link.child("predecessor")) {
      l.has_predecessor = true;
      l.predecessor = integer(ctx, p, "id");
    }
    if (const auto s = link.child("successor")) {
      l.has_successor = true;
      l.successor = integer(ctx, s, "id");
    }
  }
  return l;
}

Road road(const Context& file, const pugi::xml_node& node) {
  Road r;
  Context ctx = file;
  r.id = text(ctx, node, "id");
  ctx.where = "road " + r.id;
  r.name = node.attribute("name").as_string();
  r.length = number(ctx, node, "length");
  if (r.length <= 0.0) ctx.fail("road: length must be positive");
  if (r.length < kMinLength) ctx.fail("road: length " + shown(r.length) + " m is no road");
  // Beyond this, steps along s no longer change s in double precision.
  if (r.length > kMaxLength) ctx.fail("road: implausible length " + std::to_string(r.length));
  r.junction = node.attribute("junction").as_string("-1");
  const std::string rule = node.attribute("rule").as_string("RHT");
  if (rule != "RHT" && rule != "LHT") ctx.fail("road: unknown rule '" + rule + "'");
  r.left_hand_traffic = rule == "LHT";
  if (const auto link = node.child("link")) {
    r.predecessor = road_link(ctx, link.child("predecessor"));
    r.successor = road_link(ctx, link.child("successor"));
  }
  for (const auto& type : node.children("type")) {
    RoadTypeRecord record;
    record.s = number(ctx, type, "s");
    record.type = type.attribute("type").as_string();
    if (const auto limit = type.child("speed")) record.speed_max = speed(ctx, limit);
    r.types.push_back(record);
  }
  int index = 0;
  for (const auto& g : node.child("planView").children("geometry")) {
    Context gctx = ctx;
    gctx.where += ": planView geometry " + std::to_string(index++);
    r.plan_view.push_back(geometry(gctx, g));
  }
  if (r.plan_view.empty()) ctx.fail("planView: no geometry");
  std::stable_sort(r.plan_view.begin(), r.plan_view.end(),
                   [](const Geometry& a, const Geometry& b) { return a.s < b.s; });

  const auto lanes = node.child("lanes");
  for (const auto& offset : lanes.children("laneOffset")) {
    r.lane_offsets.push_back(cubic(ctx, offset, "s"));
  }
  index = 0;
  for (const auto& section : lanes.children("laneSection")) {
    Context sctx = ctx;
    sctx.where += ": laneSection " + std::to_string(index++);
    LaneSection ls;
    ls.s = number(sctx, section, "s");
    for (const auto& l : section.child("left").children("lane")) {
      ls.left.push_back(lane(sctx, l));
      if (ls.left.back().id <= 0)
        sctx.fail("left lane with id " + std::to_string(ls.left.back().id));
    }
    for (const auto& l : section.child("right").children("lane")) {
      ls.right.push_back(lane(sctx, l));
      if (ls.right.back().id >= 0)
        sctx.fail("right lane with id " + std::to_string(ls.right.back().id));
    }
    auto by_distance = [](const Lane& a, const Lane& b) { return std::abs(a.id) < std::abs(b.id); };
    std::sort(ls.left.begin(), ls.left.end(), by_distance);
    std::sort(ls.right.begin(), ls.right.end(), by_distance);
    for (std::size_t i = 0; i < ls.left.size(); ++i) {
      if (ls.left[i].id != static_cast<int>(i + 1)) sctx.fail("left lane ids are not 1..n");
    }
    for (std::size_t i = 0; i < ls.right.size(); ++i) {
      if (ls.right[i].id != -static_cast<int>(i + 1)) sctx.fail("right lane ids are not -1..-n");
    }
    r.sections.push_back(std::move(ls));
  }
  if (r.sections.empty()) ctx.fail("lanes: no laneSection");
  std::stable_sort(r.sections.begin(), r.sections.end(),
                   [](const LaneSection& a, const LaneSection& b) { return a.s < b.s; });
  check_road(ctx, r);
  return r;
}

Junction junction(const Context& file, const pugi::xml_node& node) {
  Junction j;
  Context ctx = file;
  j.id = text(ctx, node, "id");
  ctx.where = "junction " + j.id;
  j.name = node.attribute("name").as_string();
  for (const auto& c : node.children("connection")) {
    Connection connection;
    connection.id = text(ctx, c, "id");
    connection.incoming_road = text(ctx, c, "incomingRoad");
    connection.connecting_road = text(ctx, c, "connectingRoad");
    connection.contact = contact_point(ctx, c);
    if (connection.contact == ContactPoint::kNone) {
      ctx.fail("connection " + connection.id + ": missing contactPoint");
    }
    for (const auto& link : c.children("laneLink")) {
      connection.lane_links.emplace_back(integer(ctx, link, "from"), integer(ctx, link, "to"));
    }
    j.connections.push_back(std::move(connection));
  }
  return j;
}

// Duplicate ids and a road in a junction that does not exist are errors. A link that leads
// nowhere is left out of the network with a warning, the road ending there: SUMO's netconvert
// links roads to junctions that it does not write.
void check_links(Map& map, const std::string& origin) {
  std::set<std::string> road_ids, junction_ids;
  for (const Road& r : map.roads) {
    if (!road_ids.insert(r.id).second) throw MapError(origin + ": road id " + r.id + " twice");
  }
  for (const Junction& j : map.junctions) {
    if (!junction_ids.insert(j.id).second)
      throw MapError(origin + ": junction id " + j.id + " twice");
  }
  for (Road& r : map.roads) {
    if (r.junction != "-1" && map.find_junction(r.junction) == nullptr) {
      throw MapError(origin + ": road " + r.id + ": junction '" + r.junction + "' does not exist");
    }
    for (RoadLink* link : {&r.predecessor, &r.successor}) {
      if (link->element == RoadLink::Element::kNone) continue;
      const bool to_road = link->element == RoadLink::Element::kRoad;
      if (to_road ? map.find_road(link->id) != nullptr : map.find_junction(link->id) != nullptr) {
        continue;
      }
      runtime::log(runtime::LogLevel::kWarning,
                   origin + ": road " + r.id + ": " +
                       (link == &r.predecessor ? "predecessor" : "successor") +
                       (to_road ? " road '" : " junction '") + link->id +
                       "' does not exist; the link is left out");
      *link = RoadLink{};
    }
  }
  for (Junction& j : map.junctions) {
    std::vector<Connection> kept;
    for (Connection& c : j.connections) {
      const bool incoming_exists = map.find_road(c.incoming_road) != nullptr;
      if (incoming_exists && map.find_road(c.connecting_road) != nullptr) {
        kept.push_back(std::move(c));
        continue;
      }
      runtime::log(runtime::LogLevel::kWarning,
                   origin + ": junction " + j.id + ": connection " + c.id + ": road '" +
                       (incoming_exists ? c.connecting_road : c.incoming_road) +
                       "' does not exist; the connection is left out");
    }
    j.connections = std::move(kept);
  }
}

}  // namespace

const Lane* LaneSection::find(int id) const {
  if (id > 0 && static_cast<std::size_t>(id) <= left.size())
    return &left[static_cast<std::size_t>(id - 1)];
  if (id < 0 && static_cast<std::size_t>(-id) <= right.size())
    return &right[static_cast<std::size_t>(-id - 1)];
  return nullptr;
}

std::size_t Road::section_index(double s) const {
  std::size_t index = 0;
  while (index + 1 < sections.size() && sections[index + 1].s <= s) ++index;
  return index;
}

const LaneSection& Road::section_at(double s) const { return sections[section_index(s)]; }

double Road::section_end(std::size_t index) const {
  return index + 1 < sections.size() ? sections[index + 1].s : length;
}

const Road* Map::find_road(const std::string& id) const {
  for (const Road& r : roads) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

const Junction* Map::find_junction(const std::string& id) const {
  for (const Junction& j : junctions) {
    if (j.id == id) return &j;
  }
  return nullptr;
}

const Road& Map::road(const std::string& id) const {
  const Road* found = find_road(id);
  if (found == nullptr) throw MapError("no road with id '" + id + "'");
  return *found;
}

Map parse_opendrive(const std::string& text_in, const std::string& origin) {
  pugi::xml_document document;
  const pugi::xml_parse_result parsed =
      document.load_buffer(text_in.data(), text_in.size(), pugi::parse_default);
  if (!parsed) {
    throw MapError(origin + ": XML error at byte " + std::to_string(parsed.offset) + ": " +
                   parsed.description());
  }
  const pugi::xml_node root = document.child("OpenDRIVE");
  if (!root) throw MapError(origin + ": no OpenDRIVE element");
  Context ctx{origin, ""};
  Map map;
  const pugi::xml_node header = root.child("header");
  if (!header) ctx.fail("no header");
  map.header.rev_major = header.attribute("revMajor").as_int(1);
  map.header.rev_minor = header.attribute("revMinor").as_int(4);
  map.header.name = header.attribute("name").as_string();
  map.header.geo_reference = header.child("geoReference").text().as_string();
  if (const auto offset = header.child("offset")) {
    ctx.where = "header";
    map.header.offset_x = number_or(ctx, offset, "x", 0.0);
    map.header.offset_y = number_or(ctx, offset, "y", 0.0);
    map.header.offset_z = number_or(ctx, offset, "z", 0.0);
    map.header.offset_hdg = number_or(ctx, offset, "hdg", 0.0);
    ctx.where.clear();
  }
  for (const auto& r : root.children("road")) map.roads.push_back(road(ctx, r));
  for (const auto& j : root.children("junction")) map.junctions.push_back(junction(ctx, j));
  if (map.roads.empty()) ctx.fail("no road");
  check_links(map, origin);
  return map;
}

Map load_opendrive(const std::string& path) {
  std::string text, error;
  if (!runtime::read_user_file(path, text, error)) {
    throw MapError(path + ": " + error + " (an OpenDRIVE file)");
  }
  return parse_opendrive(text, path);
}

}  // namespace aras::road

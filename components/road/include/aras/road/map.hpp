// An ASAM OpenDRIVE (1.4-1.7) road network as plain data: what the parser reads and every road
// query works on. Units SI; angles in radians; s along a road's reference line.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "aras/runtime/user_error.hpp"

namespace aras::road {

// Bad map content or a failed look-up: one line naming the road and element.
class MapError : public aras::runtime::UserError {
 public:
  using UserError::UserError;
};

// a + b ds + c ds^2 + d ds^3 with ds = s - s0 (s0 relative to whatever the owner says).
struct Cubic {
  double s0 = 0.0, a = 0.0, b = 0.0, c = 0.0, d = 0.0;
  double value(double s) const {
    const double x = s - s0;
    return a + x * (b + x * (c + x * d));
  }
  double slope(double s) const {
    const double x = s - s0;
    return b + x * (2.0 * c + 3.0 * x * d);
  }
  double second(double s) const { return 2.0 * c + 6.0 * d * (s - s0); }
};

enum class GeometryType { kLine, kArc, kSpiral, kPoly3, kParamPoly3 };

struct Geometry {
  double s = 0.0, x = 0.0, y = 0.0, hdg = 0.0, length = 0.0;
  GeometryType type = GeometryType::kLine;
  double curvature = 0.0;                   // arc [1/m]
  double curv_start = 0.0, curv_end = 0.0;  // spiral [1/m]
  Cubic poly3;                              // poly3: v(u) in the local frame, s0 = 0
  Cubic u, v;                               // paramPoly3: u(p), v(p), s0 = 0
  bool normalized = true;                   // paramPoly3 pRange: p = ds / length, else p = ds
};

// A speed limit is a value [m/s], or none applies ("no limit": a German motorway), or it is not
// known (no record, or "undefined"): a speed alert may judge the first two, never the third.
constexpr double kNoSpeedLimit = std::numeric_limits<double>::infinity();
constexpr double kUnsetSpeedLimit = std::numeric_limits<double>::quiet_NaN();

struct LaneSpeed {
  double s_offset = 0.0;          // from the lane section start [m]
  double max = kUnsetSpeedLimit;  // [m/s], kNoSpeedLimit for "no limit"
};

struct Lane {
  int id = 0;                 // > 0 left of the reference line, < 0 right
  std::string type;           // "driving", "shoulder", "sidewalk", ...
  std::vector<Cubic> widths;  // s0 = sOffset from the lane section start
  std::vector<LaneSpeed> speeds;
  bool has_predecessor = false, has_successor = false;
  int predecessor = 0, successor = 0;
};

struct LaneSection {
  double s = 0.0;
  std::vector<Lane> left;   // ids 1, 2, ... (sorted by |id|)
  std::vector<Lane> right;  // ids -1, -2, ... (sorted by |id|)
  const Lane* find(int id) const;
};

enum class ContactPoint { kNone, kStart, kEnd };

struct RoadLink {
  enum class Element { kNone, kRoad, kJunction } element = Element::kNone;
  std::string id;
  ContactPoint contact = ContactPoint::kNone;
};

struct RoadTypeRecord {
  double s = 0.0;
  std::string type;
  double speed_max = kUnsetSpeedLimit;  // [m/s], kNoSpeedLimit for "no limit"
};

struct Road {
  std::string id;
  std::string name;
  double length = 0.0;
  std::string junction = "-1";     // id of the junction this road belongs to, "-1" none
  bool left_hand_traffic = false;  // rule="LHT"
  RoadLink predecessor, successor;
  std::vector<Geometry> plan_view;    // sorted by s
  std::vector<Cubic> lane_offsets;    // s0 = record s
  std::vector<LaneSection> sections;  // sorted by s
  std::vector<RoadTypeRecord> types;  // sorted by s

  const LaneSection& section_at(double s) const;
  std::size_t section_index(double s) const;
  double section_end(std::size_t index) const;
};

struct Connection {
  std::string id, incoming_road, connecting_road;
  ContactPoint contact = ContactPoint::kStart;
  std::vector<std::pair<int, int>> lane_links;  // from (incoming) -> to (connecting)
};

struct Junction {
  std::string id, name;
  std::vector<Connection> connections;
};

struct Header {
  int rev_major = 1, rev_minor = 4;
  std::string name;
  std::string geo_reference;  // PROJ string, empty if none
  double offset_x = 0.0, offset_y = 0.0, offset_z = 0.0, offset_hdg = 0.0;
};

struct Map {
  Header header;
  std::vector<Road> roads;
  std::vector<Junction> junctions;

  const Road* find_road(const std::string& id) const;
  const Junction* find_junction(const std::string& id) const;
  const Road& road(const std::string& id) const;  // throws MapError naming the id
};

// Parses OpenDRIVE text; `origin` names it in errors. Throws MapError.
Map parse_opendrive(const std::string& text, const std::string& origin);
Map load_opendrive(const std::string& path);

}  // namespace aras::road

// OpenDRIVE roads written for the simulator's tests: a straight, a clothoid, an arc, a clothoid
// and a straight,
// one 3.5 m driving lane each way, with a geoReference so that GNSS can be emulated on them; and
// scenarios on them.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "aras/ridesim/scenario.hpp"
#include "aras/road/geometry.hpp"
#include "aras/road/map.hpp"

namespace aras::ridesim::test {

// A `straight` metre line, a clothoid of `transition` metres into an arc of `curvature` for
// `arc` metres, a clothoid out, then `exit` metres straight (no clothoids when curvature is 0).
inline std::string straight_arc_road_text(double straight, double curvature, double arc,
                                          double exit, double transition = 30.0) {
  if (curvature == 0.0) transition = 0.0;
  struct Piece {
    road::GeometryType type;
    double length, k0, k1;
  };
  std::vector<Piece> pieces = {{road::GeometryType::kLine, straight, 0.0, 0.0}};
  if (transition > 0.0) pieces.push_back({road::GeometryType::kSpiral, transition, 0.0, curvature});
  pieces.push_back({road::GeometryType::kArc, arc, curvature, curvature});
  if (transition > 0.0) pieces.push_back({road::GeometryType::kSpiral, transition, curvature, 0.0});
  pieces.push_back({road::GeometryType::kLine, exit, 0.0, 0.0});
  std::ostringstream x;
  x.precision(12);
  double total = 0.0;
  for (const Piece& p : pieces) total += p.length;
  x << "<OpenDRIVE><header revMajor=\"1\" revMinor=\"6\" name=\"test\">"
    << "<geoReference><![CDATA[+proj=tmerc +lat_0=45.4 +lon_0=11.9 +ellps=WGS84]]></geoReference>"
    << "</header><road id=\"1\" junction=\"-1\" length=\"" << total << "\">"
    << "<link/><type s=\"0\" type=\"rural\"><speed max=\"90\" unit=\"km/h\"/></type><planView>";
  road::Geometry g;
  for (const Piece& p : pieces) {
    g.type = p.type;
    g.length = p.length;
    g.curvature = p.k0;
    g.curv_start = p.k0;
    g.curv_end = p.k1;
    x << "<geometry s=\"" << g.s << "\" x=\"" << g.x << "\" y=\"" << g.y << "\" hdg=\"" << g.hdg
      << "\" length=\"" << g.length << "\">";
    if (p.type == road::GeometryType::kLine) x << "<line/>";
    if (p.type == road::GeometryType::kArc) x << "<arc curvature=\"" << p.k0 << "\"/>";
    if (p.type == road::GeometryType::kSpiral)
      x << "<spiral curvStart=\"" << p.k0 << "\" curvEnd=\"" << p.k1 << "\"/>";
    x << "</geometry>";
    const road::Pose end = road::geometry_pose(g, p.length);
    g.s += p.length;
    g.x = end.x;
    g.y = end.y;
    g.hdg = end.hdg;
  }
  x << "</planView><lanes><laneSection s=\"0\">"
    << "<left><lane id=\"1\" type=\"driving\"><width sOffset=\"0\" a=\"3.5\" b=\"0\" c=\"0\" "
       "d=\"0\"/></lane></left><center><lane id=\"0\" type=\"none\"/></center>"
    << "<right><lane id=\"-1\" type=\"driving\"><width sOffset=\"0\" a=\"3.5\" b=\"0\" c=\"0\" "
       "d=\"0\"/></lane></right></laneSection></lanes></road></OpenDRIVE>";
  return x.str();
}

inline road::Map straight_arc_road(double straight, double curvature, double arc,
                                   double exit = 300.0) {
  return road::parse_opendrive(straight_arc_road_text(straight, curvature, arc, exit), "test road");
}

// The same road written to a file of the test's temporary directory, for a Scenario to name.
inline std::string write_straight_arc_road(const std::string& name, double straight,
                                           double curvature, double arc, double exit = 300.0) {
  const std::string text = straight_arc_road_text(straight, curvature, arc, exit);
  const std::string path = (std::filesystem::temp_directory_path() / (name + ".xodr")).string();
  std::ofstream(path) << text;
  return path;
}

// A ride on such a road file: the right-hand lane from s = 0 at `speed`, a constant-speed rider,
// the default plant, sensors and seed, ending after `distance` metres.
inline Scenario scenario_on(const std::string& road_file, double speed, double distance) {
  Scenario s;
  s.file = road_file;
  s.name = "test";
  s.road_file = road_file;
  s.start_road = "1";
  s.start_lane = -1;
  s.start_speed = speed;
  s.rider.set_speed = speed;
  s.end.distance = distance;
  return s;
}

}  // namespace aras::ridesim::test

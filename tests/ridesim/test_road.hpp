// OpenDRIVE roads written for the simulator's tests: a straight, then an arc, then a straight,
// one 3.5 m driving lane each way, with a geoReference so that GNSS can be emulated on them.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "aras/road/map.hpp"

namespace aras::ridesim::test {

// A `straight` metre line, an arc of `curvature` for `arc` metres, then `exit` metres straight.
inline road::Map straight_arc_road(double straight, double curvature, double arc,
                                   double exit = 300.0) {
  const double hdg = curvature * arc;
  const double x1 = straight + (curvature == 0.0 ? arc : std::sin(hdg) / curvature);
  const double y1 = curvature == 0.0 ? 0.0 : (1.0 - std::cos(hdg)) / curvature;
  std::ostringstream x;
  x.precision(12);
  x << "<OpenDRIVE><header revMajor=\"1\" revMinor=\"6\" name=\"test\">"
    << "<geoReference><![CDATA[+proj=tmerc +lat_0=45.4 +lon_0=11.9 +ellps=WGS84]]></geoReference>"
    << "</header><road id=\"1\" junction=\"-1\" length=\"" << straight + arc + exit << "\">"
    << "<link/><type s=\"0\" type=\"rural\"><speed max=\"90\" unit=\"km/h\"/></type><planView>"
    << "<geometry s=\"0\" x=\"0\" y=\"0\" hdg=\"0\" length=\"" << straight
    << "\"><line/></geometry>"
    << "<geometry s=\"" << straight << "\" x=\"" << straight << "\" y=\"0\" hdg=\"0\" length=\""
    << arc << "\"><arc curvature=\"" << curvature << "\"/></geometry>"
    << "<geometry s=\"" << straight + arc << "\" x=\"" << x1 << "\" y=\"" << y1 << "\" hdg=\""
    << hdg << "\" length=\"" << exit
    << "\"><line/></geometry></planView><lanes><laneSection s=\"0\">"
    << "<left><lane id=\"1\" type=\"driving\"><width sOffset=\"0\" a=\"3.5\" b=\"0\" c=\"0\" "
       "d=\"0\"/></lane></left><center><lane id=\"0\" type=\"none\"/></center>"
    << "<right><lane id=\"-1\" type=\"driving\"><width sOffset=\"0\" a=\"3.5\" b=\"0\" c=\"0\" "
       "d=\"0\"/></lane></right></laneSection></lanes></road></OpenDRIVE>";
  return road::parse_opendrive(x.str(), "test road");
}

}  // namespace aras::ridesim::test

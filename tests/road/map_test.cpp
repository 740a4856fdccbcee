// Parsing (errors, plan-view joins, units, links), lanes (laneOffset and width polynomials) and the
// road ahead (lane sections, successor roads, junctions on Town07).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "aras/road/geometry.hpp"
#include "aras/road/road_ahead.hpp"

namespace aras::road {
namespace {

const std::string kRoads = ARAS_TEST_ROADS_DIR;

std::string road_xml(const std::string& planview_shape, const std::string& lanes,
                     const std::string& attributes = "length=\"100\" id=\"7\" junction=\"-1\"",
                     const std::string& extra = "") {
  return "<?xml version=\"1.0\"?><OpenDRIVE><header revMajor=\"1\" revMinor=\"6\"/>"
         "<road " +
         attributes + ">" + extra +
         "<planView><geometry s=\"0\" x=\"0\" y=\"0\" "
         "hdg=\"0\" length=\"100\">" +
         planview_shape + "</geometry></planView><lanes>" + lanes + "</lanes></road></OpenDRIVE>";
}

const std::string kOneLane =
    "<laneSection s=\"0\"><right><lane id=\"-1\" type=\"driving\"><width sOffset=\"0\" a=\"3.5\" "
    "b=\"0\" c=\"0\" d=\"0\"/></lane></right></laneSection>";

std::string error_of(const std::string& xml) {
  try {
    parse_opendrive(xml, "test.xodr");
  } catch (const MapError& e) {
    return e.what();
  }
  return "";
}

TEST(Parser, MalformedInputNamesRoadAndElement) {
  EXPECT_EQ(error_of(road_xml("<line/>", kOneLane, "id=\"7\" junction=\"-1\"")),
            "test.xodr: road 7: road: missing attribute 'length'");
  EXPECT_EQ(error_of(road_xml("<clothoid/>", kOneLane)),
            "test.xodr: road 7: planView geometry 0: geometry: unknown shape 'clothoid'");
  EXPECT_EQ(error_of(road_xml("<arc curvature=\"nan\"/>", kOneLane)),
            "test.xodr: road 7: planView geometry 0: arc: attribute 'curvature' = 'nan' is not a "
            "finite decimal number");
  EXPECT_EQ(error_of(road_xml("<line/>", kOneLane, "length=\"-5\" id=\"7\"")),
            "test.xodr: road 7: road: length must be positive");
  EXPECT_NE(error_of("<OpenDRIVE><header/><road"), "");
  EXPECT_EQ(error_of("<?xml version=\"1.0\"?><nothing/>"), "test.xodr: no OpenDRIVE element");
  EXPECT_THROW(load_opendrive("/nonexistent.xodr"), MapError);
}

// Maps that parsed but described no drivable road (sampled as 0, 0 or nan, planned "ok" and
// IMMINENT) are refused with the road and element named.
TEST(Parser, InconsistentRoadsAreRefused) {
  const auto geometry = [](const std::string& attributes) {
    return "<?xml version=\"1.0\"?><OpenDRIVE><header/><road length=\"100\" id=\"7\" "
           "junction=\"-1\"><planView><geometry " +
           attributes + "><line/></geometry></planView><lanes>" + kOneLane +
           "</lanes></road></OpenDRIVE>";
  };
  EXPECT_EQ(error_of(geometry("s=\"0\" x=\"0\" y=\"0\" hdg=\"0\" length=\"0\"")),
            "test.xodr: road 7: planView: its geometries cover s = 0..0, not the road's 0..100");
  EXPECT_EQ(error_of(geometry("s=\"150\" x=\"0\" y=\"0\" hdg=\"0\" length=\"100\"")),
            "test.xodr: road 7: planView geometry 0: starts at s = 150, beyond the road's length "
            "100");
  EXPECT_EQ(error_of(road_xml("<line/>",
                              "<laneSection s=\"0\"><right><lane id=\"-1\" "
                              "type=\"driving\"><width sOffset=\"0\" a=\"3.5\" b=\"0\" "
                              "c=\"0\" d=\"0\"/></lane></right></laneSection>"
                              "<laneSection s=\"120\"><right><lane id=\"-1\" "
                              "type=\"driving\"><width sOffset=\"0\" a=\"3.5\" b=\"0\" "
                              "c=\"0\" d=\"0\"/></lane></right></laneSection>")),
            "test.xodr: road 7: laneSection 1: starts at s = 120, outside the road's 0..100");
  std::string negative = kOneLane;
  negative.replace(negative.find("a=\"3.5\""), 7, "a=\"-3.5\"");
  EXPECT_EQ(error_of(road_xml("<line/>", negative)),
            "test.xodr: road 7: laneSection 0: lane -1: width -3.5 m at s = 0");
  std::string narrowing = kOneLane;
  narrowing.replace(narrowing.find("b=\"0\""), 5, "b=\"-0.05\"");  // 3.5 m to -1.5 m at 100 m
  EXPECT_NE(error_of(road_xml("<line/>", narrowing)).find("lane -1: width -"), std::string::npos);
  std::string wide = kOneLane;
  wide.replace(wide.find("a=\"3.5\""), 7, "a=\"1e300\"");
  EXPECT_NE(error_of(road_xml("<line/>", wide)).find("implausible coefficient"), std::string::npos);
  EXPECT_EQ(error_of(road_xml("<arc curvature=\"1e300\"/>", kOneLane)),
            "test.xodr: road 7: planView geometry 0: arc: curvature 1e+300 is tighter than a 0.1 m "
            "radius");
  EXPECT_EQ(error_of(road_xml("<line/>", kOneLane, "length=\"0x64\" id=\"7\" junction=\"-1\"")),
            "test.xodr: road 7: road: attribute 'length' = '0x64' is not a finite decimal number");
  EXPECT_EQ(error_of(road_xml("<line/>", kOneLane, "length=\"1e-320\" id=\"7\" junction=\"-1\"")),
            "test.xodr: road 7: road: length 9.99989e-321 m is no road");
  EXPECT_EQ(error_of(road_xml("<line/>", kOneLane, "length=\"100\" id=\"7\" junction=\"5\"")),
            "test.xodr: road 7: junction '5' does not exist");
  const std::string one = road_xml("<line/>", kOneLane);
  const std::string road =
      one.substr(one.find("<road "), one.find("</OpenDRIVE>") - one.find("<road "));
  std::string twice = one;
  twice.insert(twice.find("</OpenDRIVE>"), road);
  EXPECT_EQ(error_of(twice), "test.xodr: road id 7 twice");
}

// A <geometry> of `shape` starting at s [m], (x, y) [m] and heading hdg [rad], `length` [m] long.
std::string geometry_xml(double s, double x, double y, double hdg, double length,
                         const std::string& shape = "<line/>") {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<geometry s=\"" << s << "\" x=\"" << x << "\" y=\"" << y << "\" hdg=\"" << hdg
      << "\" length=\"" << length << "\">" << shape << "</geometry>";
  return xml.str();
}

// Road 7, `length` [m] long, of these plan-view geometries.
std::string plan_view_xml(const std::vector<std::string>& geometries, double length = 200.0) {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<?xml version=\"1.0\"?><OpenDRIVE><header/><road length=\"" << length
      << "\" id=\"7\" junction=\"-1\"><planView>";
  for (const std::string& geometry : geometries) xml << geometry;
  xml << "</planView><lanes>" << kOneLane << "</lanes></road></OpenDRIVE>";
  return xml.str();
}

// A plan view that skips road, in s or in space, was accepted and the road ahead bridged it
// unseen; each is one line naming the road and the s.
TEST(Parser, PlanViewGapsAreRefusedNamingRoadAndS) {
  EXPECT_EQ(
      error_of(plan_view_xml({geometry_xml(0, 0, 0, 0, 120), geometry_xml(160, 120, 0, 0, 40)})),
      "test.xodr: road 7: planView gap of 40 m at s = 120 m: the next geometry starts at "
      "s = 160 m");
  EXPECT_EQ(
      error_of(plan_view_xml({geometry_xml(0, 0, 0, 0, 120), geometry_xml(120, 160, 0, 0, 80)})),
      "test.xodr: road 7: planView gap of 40 m at s = 120 m: the geometry there starts 40 m "
      "from where the previous one ends");
  EXPECT_EQ(
      error_of(plan_view_xml({geometry_xml(0, 0, 0, 0, 120), geometry_xml(110, 110, 0, 0, 90)})),
      "test.xodr: road 7: planView overlap of 10 m at s = 110 m: the geometry there starts "
      "before the previous one ends at s = 120 m");
  EXPECT_EQ(
      error_of(
          plan_view_xml({geometry_xml(0, 0, 0, 0, 100), geometry_xml(100, 100, 0, 0.05, 100)})),
      "test.xodr: road 7: planView kink of 0.05 rad at s = 100 m: the geometry there starts in "
      "another direction than the previous one ends");
}

// A line, a 40 m clothoid into an arc: with the clothoid shortened to length 0 the next
// geometry starts 40 m on, in s, or (s renumbered) in space.
TEST(Parser, ZeroLengthGeometryBetweenTwoOthersThatLeavesAGapIsRefused) {
  const std::string clothoid = "<spiral curvStart=\"0\" curvEnd=\"0.02\"/>";
  Geometry spiral;
  spiral.type = GeometryType::kSpiral;
  spiral.x = 120.0;
  spiral.length = 40.0;
  spiral.curv_end = 0.02;
  const Pose end = geometry_pose(spiral, spiral.length);
  const std::string arc = "<arc curvature=\"0.02\"/>";
  const std::string line = geometry_xml(0, 0, 0, 0, 120);
  EXPECT_EQ(error_of(plan_view_xml({line, geometry_xml(120, 120, 0, 0, 40, clothoid),
                                    geometry_xml(160, end.x, end.y, end.hdg, 40, arc)})),
            "")
      << "the road intact";
  EXPECT_EQ(error_of(plan_view_xml({line, geometry_xml(120, 120, 0, 0, 0, clothoid),
                                    geometry_xml(160, end.x, end.y, end.hdg, 40, arc)})),
            "test.xodr: road 7: planView gap of 40 m at s = 120 m: the next geometry starts at "
            "s = 160 m");
  // The clothoid's end, (159.3647, 5.2727) by a midpoint sum, is 39.7163 m from its start.
  EXPECT_EQ(error_of(plan_view_xml({line, geometry_xml(120, 120, 0, 0, 0, clothoid),
                                    geometry_xml(120, end.x, end.y, end.hdg, 40, arc)},
                                   160.0)),
            "test.xodr: road 7: planView gap of 39.7163 m at s = 120 m: the geometry there starts "
            "39.7163 m from where the previous one ends");
}

// Exporters round (centimetres) and split lines into pieces of almost no length (Town07 has 82
// under 1 mm between two others): joins within 5 cm in s and position and 0.02 rad in heading
// are a road, and so is a piece of 1e-10 m that joins its neighbours.
TEST(Parser, PlanViewJoinsWithinTheTolerancesAreAccepted) {
  EXPECT_EQ(error_of(plan_view_xml(
                {geometry_xml(0, 0, 0, 0, 100), geometry_xml(100.04, 100, 0.04, 0.015, 99.96)})),
            "");
  EXPECT_EQ(error_of(plan_view_xml({geometry_xml(0, 0, 0, 0, 10), geometry_xml(10, 10, 0, 0, 1e-10),
                                    geometry_xml(10 + 1e-10, 10 + 1e-10, 0, 0, 190 - 1e-10)})),
            "");
}

// Every map the project ships or tests with passes the parser's checks.
TEST(Parser, ShippedMapsLoad) {
  int maps = 0;
  for (const std::string& directory : {kRoads, std::string(ARAS_MAPS_DIR)}) {
    for (const auto& entry : std::filesystem::directory_iterator(directory)) {
      if (entry.path().extension() != ".xodr") continue;
      EXPECT_NO_THROW(load_opendrive(entry.path().string())) << entry.path();
      ++maps;
    }
  }
  EXPECT_GE(maps, 9);
}

// SUMO's netconvert links roads to junctions it does not write: such a link, and a junction's
// connection to a road that does not exist, is left out with a warning and the map used.
TEST(Parser, LinksThatLeadNowhereAreLeftOutWithAWarning) {
  const std::string links =
      "<link><predecessor elementType=\"junction\" elementId=\"1\"/><successor "
      "elementType=\"road\" elementId=\"99\" contactPoint=\"start\"/></link>";
  std::string xml = road_xml("<line/>", kOneLane, "length=\"100\" id=\"7\" junction=\"-1\"", links);
  xml.insert(xml.find("</OpenDRIVE>"),
             "<junction id=\"5\"><connection id=\"0\" incomingRoad=\"7\" connectingRoad=\"42\" "
             "contactPoint=\"start\"><laneLink from=\"-1\" to=\"-1\"/></connection></junction>");
  testing::internal::CaptureStderr();
  const Map map = parse_opendrive(xml, "test.xodr");
  const std::string warnings = testing::internal::GetCapturedStderr();
  const Road& road = map.roads[0];
  EXPECT_EQ(road.predecessor.element, RoadLink::Element::kNone);
  EXPECT_EQ(road.successor.element, RoadLink::Element::kNone);
  EXPECT_TRUE(map.junctions[0].connections.empty());
  EXPECT_NE(warnings.find(": warning: test.xodr: road 7: predecessor junction '1' does not exist; "
                          "the link is left out\n"),
            std::string::npos)
      << warnings;
  EXPECT_NE(warnings.find(": warning: test.xodr: road 7: successor road '99' does not exist; the "
                          "link is left out\n"),
            std::string::npos)
      << warnings;
  EXPECT_NE(warnings.find(": warning: test.xodr: junction 5: connection 0: road '42' does not "
                          "exist; the connection is left out\n"),
            std::string::npos)
      << warnings;
  EXPECT_EQ(std::count(warnings.begin(), warnings.end(), '\n'), 3) << warnings;
  RoadAheadOptions options;
  options.length = 50.0;
  options.step = 1.0;
  EXPECT_TRUE(road_ahead(map, {&road, -1, 90.0}, options).dead_end) << "the road ends there";
}

TEST(Parser, SpeedUnitsAndRule) {
  const Map town = load_opendrive(kRoads + "/carla_Town07.xodr");  // comment before <?xml
  bool mph = false;
  for (const Road& road : town.roads) {
    for (const RoadTypeRecord& type : road.types) {
      if (std::abs(type.speed_max - 25 * 0.44704) < 1e-9) mph = true;
    }
  }
  EXPECT_TRUE(mph) << "25 mph in m/s";
  const Map map = parse_opendrive(
      road_xml("<line/>", kOneLane, "length=\"100\" id=\"7\" rule=\"LHT\"",
               "<type s=\"0\" type=\"rural\"><speed max=\"90\" unit=\"km/h\"/></type>"
               "<type s=\"50\" type=\"motorway\"><speed max=\"no limit\"/></type>"),
      "t");
  EXPECT_TRUE(map.roads[0].left_hand_traffic);
  EXPECT_DOUBLE_EQ(speed_limit(map.roads[0], 10.0, -1), 25.0);
  EXPECT_TRUE(std::isinf(speed_limit(map.roads[0], 60.0, -1)));
  const Map lht = load_opendrive(kRoads + "/maliput_ParametricCubicCurveComplexRoad.xodr");
  EXPECT_TRUE(lht.roads[0].left_hand_traffic);
}

// "no limit" says that none applies (a German motorway); "undefined", a type without a speed or
// no record at all say only that the map does not know. A speed alert may judge the first, never
// the second, so the parser and the road ahead keep them apart.
TEST(Parser, NoLimitIsNotTheSameAsNotKnown) {
  const Map map = parse_opendrive(
      road_xml("<line/>", kOneLane, "length=\"100\" id=\"7\" junction=\"-1\"",
               "<type s=\"20\" type=\"motorway\"><speed max=\"no limit\"/></type>"
               "<type s=\"40\" type=\"motorway\"><speed max=\"undefined\"/></type>"
               "<type s=\"60\" type=\"rural\"><speed max=\"100\" unit=\"km/h\"/></type>"
               "<type s=\"80\" type=\"town\"/>"),
      "t");
  const Road& road = map.roads[0];
  EXPECT_TRUE(std::isnan(speed_limit(road, 10.0, -1))) << "before the first record";
  EXPECT_EQ(speed_limit(road, 30.0, -1), kNoSpeedLimit);
  EXPECT_TRUE(std::isnan(speed_limit(road, 50.0, -1))) << "undefined";
  EXPECT_DOUBLE_EQ(speed_limit(road, 70.0, -1), 100 / 3.6);
  EXPECT_TRUE(std::isnan(speed_limit(road, 90.0, -1))) << "a type without a speed";

  RoadAheadOptions options;
  options.length = 100.0;
  options.step = 1.0;
  const RoadAhead ahead = road_ahead(map, {&road, -1, 0.0}, options);
  auto limit_at = [&](double distance) {
    for (const AheadSample& sample : ahead.samples) {
      if (std::abs(sample.distance - distance) < 1e-6) return sample.speed_limit;
    }
    ADD_FAILURE() << "no sample at " << distance << " m";
    return 0.0;
  };
  EXPECT_TRUE(std::isnan(limit_at(10.0)));
  EXPECT_EQ(limit_at(30.0), kNoSpeedLimit);
  EXPECT_TRUE(std::isnan(limit_at(50.0)));
  EXPECT_DOUBLE_EQ(limit_at(70.0), 100 / 3.6);
  EXPECT_TRUE(std::isnan(limit_at(90.0)));
}

// laneOffset t = 0.5 + 0.01 s; section 2 starts at s = 40 with widths relative to it (sOffset).
TEST(Lanes, BordersFollowLaneOffsetAndSectionRelativeWidths) {
  const std::string lanes =
      "<laneOffset s=\"0\" a=\"0.5\" b=\"0.01\" c=\"0\" d=\"0\"/>"
      "<laneSection s=\"0\"><right><lane id=\"-1\" type=\"driving\"><width sOffset=\"0\" a=\"3\" "
      "b=\"0\" c=\"0\" d=\"0\"/></lane></right></laneSection>"
      "<laneSection s=\"40\"><left><lane id=\"1\" type=\"driving\"><width sOffset=\"0\" a=\"3\" "
      "b=\"0\" c=\"0\" d=\"0\"/></lane></left><right>"
      "<lane id=\"-1\" type=\"driving\"><width sOffset=\"0\" a=\"3\" b=\"0\" c=\"0\" d=\"0\"/>"
      "<width sOffset=\"20\" a=\"3\" b=\"0.05\" c=\"0\" d=\"0\"/></lane>"
      "<lane id=\"-2\" type=\"shoulder\"><width sOffset=\"0\" a=\"1\" b=\"0\" c=\"0.001\" d=\"0\"/>"
      "</lane></right></laneSection>";
  const Map map = parse_opendrive(road_xml("<line/>", lanes), "t");
  const Road& road = map.roads[0];
  EXPECT_NEAR(lane_border(road, 10.0, 0).t, 0.6, 1e-12);
  EXPECT_NEAR(lane_border(road, 10.0, -1).t, 0.6 - 3.0, 1e-12);
  EXPECT_NEAR(lane_centre(road, 10.0, -1).t, 0.6 - 1.5, 1e-12);
  // s = 70: 30 m into section 2, 10 m into the second width record of lane -1.
  const double offset = 0.5 + 0.7;
  const double w1 = 3.0 + 0.05 * 10.0;
  const double w2 = 1.0 + 0.001 * 30.0 * 30.0;
  EXPECT_NEAR(lane_border(road, 70.0, -1).t, offset - w1, 1e-12);
  EXPECT_NEAR(lane_border(road, 70.0, -2).t, offset - w1 - w2, 1e-12);
  EXPECT_NEAR(lane_border(road, 70.0, -2).dt, 0.01 - 0.05 - 0.002 * 30.0, 1e-12);
  EXPECT_NEAR(lane_border(road, 70.0, 1).t, offset + 3.0, 1e-12);
  EXPECT_EQ(default_lane(road, 70.0), -1) << "the outermost driving lane, not the shoulder";
  EXPECT_THROW(lane_border(road, 10.0, 1), MapError) << "no left lane in section 1";
}

// A lane at constant offset t from an arc of radius R is an arc of radius R - t.
TEST(Lanes, LaneCentreCurvatureOfAnOffsetArc) {
  const Map map = parse_opendrive(road_xml("<arc curvature=\"0.02\"/>", kOneLane), "t");
  const OffsetPose pose = offset_pose(map.roads[0], 30.0, lane_centre(map.roads[0], 30.0, -1));
  EXPECT_NEAR(pose.pose.kappa, 1.0 / (50.0 + 1.75), 1e-12);
  EXPECT_NEAR(pose.arc_per_s, (50.0 + 1.75) / 50.0, 1e-12);
}

TEST(RoadAhead, LengthStepAndDistanceAlongTheLaneCentre) {
  const Map map = parse_opendrive(road_xml("<arc curvature=\"0.02\"/>", kOneLane), "t");
  const Road& road = map.roads[0];
  RoadAheadOptions options;
  options.length = 50.0;
  options.step = 2.0;
  const RoadAhead ahead = road_ahead(map, {&road, -1, 10.0}, options);
  ASSERT_EQ(ahead.samples.size(), 26u);
  EXPECT_DOUBLE_EQ(ahead.samples.back().distance, 50.0);
  // Distance along the lane centre (radius 51.75) is s scaled by 51.75 / 50.
  EXPECT_NEAR(ahead.samples.back().s, 10.0 + 50.0 * 50.0 / 51.75, 1e-3);
  EXPECT_NEAR(ahead.samples[3].kappa, 1.0 / 51.75, 1e-9);
  EXPECT_NEAR(ahead.samples[3].b_left, 1.75, 1e-12);
  EXPECT_NEAR(ahead.samples[3].b_right, -1.75, 1e-12);
  EXPECT_DOUBLE_EQ(ahead.next_curve_start, 0.0);
  EXPECT_TRUE(road_ahead(map, {&road, -1, 90.0}, options).dead_end);
  EXPECT_THROW(road_ahead(map, {&road, -1, 120.0}, options), MapError);
}

// Town07: the road ahead crosses junctions onto connecting roads and on to the next road,
// continuous in space, driven against s where a connection is entered at its end.
TEST(RoadAhead, ChainsThroughTown07Junctions) {
  const Map map = load_opendrive(kRoads + "/carla_Town07.xodr");
  RoadAheadOptions options;
  options.length = 400.0;
  options.step = 1.0;
  int chains_through_junctions = 0;
  for (const Road& road : map.roads) {
    if (road.junction != "-1" || road.successor.element != RoadLink::Element::kJunction) continue;
    int lane = 0;
    try {
      lane = default_lane(road, road.length);
    } catch (const MapError&) {
      continue;
    }
    const RoadAhead ahead = road_ahead(map, {&road, lane, 0.0}, options);
    std::set<std::string> visited;
    bool entered_junction = false;
    for (std::size_t i = 0; i < ahead.samples.size(); ++i) {
      const AheadSample& s = ahead.samples[i];
      visited.insert(s.road->id);
      if (s.road->junction != "-1") entered_junction = true;
      if (i > 0) {
        const AheadSample& p = ahead.samples[i - 1];
        // Consecutive samples 1 m apart along the lane: close in space, heading smooth (the
        // tightest junction turns of Town07 have lane radii near 2 m).
        EXPECT_LT(std::hypot(s.x - p.x, s.y - p.y), 1.05) << "road " << s.road->id;
        EXPECT_LT(std::abs(wrap_angle(s.hdg - p.hdg)), 0.6)
            << "road " << s.road->id;  // radius >= 2 m
      }
    }
    if (entered_junction && visited.size() >= 3) ++chains_through_junctions;
  }
  EXPECT_GE(chains_through_junctions, 10);
}

}  // namespace
}  // namespace aras::road

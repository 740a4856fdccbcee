// Map matching with noisy positions, its continuity between parallel roads, and GNSS to map.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "aras/road/geo_projection.hpp"
#include "aras/road/geometry.hpp"
#include "aras/road/map_matcher.hpp"
#include "aras/road/road_ahead.hpp"

namespace aras::road {
namespace {

const std::string kRoads = ARAS_TEST_ROADS_DIR;

TEST(MapMatching, NoisyDriveAlongAWindingRoadStaysOnItsLane) {
  const Map map = load_opendrive(kRoads + "/esmini_curves.xodr");
  RoadAheadOptions options;
  options.length = 1100.0;
  options.step = 2.0;
  const RoadAhead truth = road_ahead(map, {&map.roads[0], -1, 0.0}, options);
  MapMatcher matcher(map, MatchOptions{});
  std::mt19937 rng(3);
  std::normal_distribution<double> position(0.0, 0.4), heading(0.0, 0.03);
  for (const AheadSample& t : truth.samples) {
    const MapMatch m =
        matcher.match(t.x + position(rng), t.y + position(rng), t.hdg + heading(rng));
    ASSERT_TRUE(m.valid) << "at distance " << t.distance;
    EXPECT_EQ(m.lane, -1);
    EXPECT_NEAR(m.s, t.s, 1.5) << "at distance " << t.distance;
    EXPECT_LT(std::abs(m.n), 1.75);
    EXPECT_LT(std::abs(m.alpha), 0.2);
  }
}

// Road A (two-way, lanes 3.5 m) and, 1.5 m beyond its right border, one-way road B. A rider on
// A's right lane near its edge with 1.2 m of position noise: some fixes fall inside B.
Map parallel_roads() {
  const std::string lane = "<width sOffset=\"0\" a=\"3.5\" b=\"0\" c=\"0\" d=\"0\"/>";
  const std::string xml =
      "<OpenDRIVE><header/>"
      "<road length=\"600\" id=\"A\" junction=\"-1\"><planView><geometry s=\"0\" x=\"0\" y=\"0\" "
      "hdg=\"0\" length=\"600\"><line/></geometry></planView><lanes><laneSection s=\"0\">"
      "<left><lane id=\"1\" type=\"driving\">" +
      lane +
      "</lane></left>"
      "<right><lane id=\"-1\" type=\"driving\">" +
      lane +
      "</lane></right></laneSection></lanes></road>"
      "<road length=\"600\" id=\"B\" junction=\"-1\"><planView><geometry s=\"0\" x=\"0\" y=\"-5\" "
      "hdg=\"0\" length=\"600\"><line/></geometry></planView><lanes><laneSection s=\"0\">"
      "<right><lane id=\"-1\" type=\"driving\">" +
      lane +
      "</lane></right></laneSection></lanes></road>"
      "</OpenDRIVE>";
  return parse_opendrive(xml, "parallel.xodr");
}

TEST(MapMatching, NoiseNeverJumpsToAParallelRoad) {
  const Map map = parallel_roads();
  MapMatcher matcher(map, MatchOptions{});
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.2);
  int fixes_inside_b = 0;
  for (double x = 5.0; x < 595.0; x += 1.0) {
    const double y = -2.6 + noise(rng);
    if (y < -5.0) ++fixes_inside_b;
    const MapMatch m = matcher.match(x, y, 0.0);
    EXPECT_EQ(m.road->id, "A") << "at x = " << x << ", y = " << y;
  }
  EXPECT_GT(fixes_inside_b, 5) << "the test must put fixes on road B";
}

TEST(MapMatching, ARealMoveToTheOtherRoadIsFollowedAndOffMapIsInvalid) {
  const Map map = parallel_roads();
  MapMatcher matcher(map, MatchOptions{});
  for (double x = 5.0; x < 50.0; x += 1.0) EXPECT_EQ(matcher.match(x, -1.75, 0.0).road->id, "A");
  std::string road;
  int steps = 0;
  for (double x = 50.0; x < 60.0; x += 1.0, ++steps) {
    road = matcher.match(x, -6.75, 0.0).road->id;
    if (road == "B") break;
  }
  EXPECT_EQ(road, "B");
  EXPECT_LE(steps, 3);
  const MapMatch far = matcher.match(100.0, 300.0, 0.0);
  EXPECT_FALSE(far.valid) << "300 m from any road";
  const MapMatch wrong_way = MapMatcher(map, MatchOptions{}).match(100.0, -6.75, 3.1);
  EXPECT_FALSE(wrong_way.valid) << "against the one-way lane";
}

TEST(GeoProjection, Town07OriginAndScale) {
  const Map map = load_opendrive(kRoads + "/carla_Town07.xodr");
  const GeoProjection projection(map.header);
  double x, y;
  ASSERT_TRUE(projection.to_map(49.0, 8.0, x, y));
  EXPECT_NEAR(x, 0.0, 1e-6);
  EXPECT_NEAR(y, 0.0, 1e-6);
  ASSERT_TRUE(projection.to_map(49.001, 8.0, x, y));
  EXPECT_NEAR(y, 111.2, 0.2) << "a thousandth of a degree of latitude";
  EXPECT_NEAR(x, 0.0, 1e-3);
  ASSERT_TRUE(projection.to_map(49.0, 8.001, x, y));
  EXPECT_NEAR(x, 111.32 * std::cos(49.0 * 3.14159265358979 / 180.0), 0.2);
  EXPECT_NEAR(projection.heading_from_course(0.0), 3.14159265358979 / 2, 1e-12) << "north is +y";
}

TEST(GeoProjection, GeodeticIsTheInverseOfTheMapProjection) {
  Map map = load_opendrive(kRoads + "/carla_Town07.xodr");
  map.header.offset_x = 120.0;  // an offset header moves and turns the map frame in the projection
  map.header.offset_y = -40.0;
  map.header.offset_hdg = 0.3;
  const GeoProjection projection(map.header);
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {350.0, -120.0}, {-800.0, 2500.0}}) {
    double latitude = 0.0, longitude = 0.0, back_x = 0.0, back_y = 0.0;
    ASSERT_TRUE(projection.to_geodetic(x, y, latitude, longitude));
    ASSERT_TRUE(projection.to_map(latitude, longitude, back_x, back_y));
    EXPECT_NEAR(back_x, x, 1e-6);
    EXPECT_NEAR(back_y, y, 1e-6);
  }
  for (const double heading : {-3.0, -0.5, 0.0, 1.0, 3.1}) {
    const double course = projection.course_from_heading(heading);
    EXPECT_GE(course, 0.0);
    EXPECT_LT(course, 2.0 * 3.14159265358979);
    EXPECT_NEAR(
        std::remainder(projection.heading_from_course(course) - heading, 2.0 * 3.14159265358979),
        0.0, 1e-12);
  }
}

TEST(GeoProjection, NoGeoReferenceIsAClearError) {
  const Map map = load_opendrive(kRoads + "/esmini_curves.xodr");
  try {
    GeoProjection projection(map.header);
    FAIL() << "expected MapError";
  } catch (const MapError& e) {
    EXPECT_STREQ(e.what(),
                 "the map has no geoReference: latitude/longitude cannot be placed on it");
  }
  Header bad;
  bad.geo_reference = "+proj=nonsense";
  EXPECT_THROW(GeoProjection{bad}, MapError);
}

}  // namespace
}  // namespace aras::road

// Reference-line geometry against closed forms and against numerical integration of the
// heading; heading and curvature against finite differences; continuity on every shared road.
#include "aras/road/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "aras/road/fresnel.hpp"

namespace aras::road {
namespace {

const std::string kRoads = ARAS_TEST_ROADS_DIR;

// x, y by Simpson integration of the exact heading of a spiral, as an independent reference.
void integrate_spiral(const Geometry& g, double ds, double& x, double& y) {
  const double rate = (g.curv_end - g.curv_start) / g.length;
  const int n = 20000;
  const double h = ds / n;
  x = g.x;
  y = g.y;
  for (int i = 0; i <= n; ++i) {
    const double t = i * h;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double heading = g.hdg + g.curv_start * t + 0.5 * rate * t * t;
    x += w * h / 3.0 * std::cos(heading);
    y += w * h / 3.0 * std::sin(heading);
  }
}

Geometry spiral(double k0, double k1, double length) {
  Geometry g;
  g.type = GeometryType::kSpiral;
  g.x = 10.0, g.y = -5.0, g.hdg = 0.7, g.length = length;
  g.curv_start = k0, g.curv_end = k1;
  return g;
}

TEST(Fresnel, KnownValuesAndOddSymmetry) {
  double c, s;
  fresnel(1.0, c, s);
  EXPECT_NEAR(c, 0.7798934003768228, 1e-14);
  EXPECT_NEAR(s, 0.4382591473903548, 1e-14);
  fresnel(-2.0, c, s);
  EXPECT_NEAR(c, -0.4882534060753408, 1e-14);
  EXPECT_NEAR(s, -0.3434156783636982, 1e-14);
  fresnel(1e4, c, s);
  EXPECT_NEAR(c, 0.5, 1e-4);
  EXPECT_NEAR(s, 0.5, 1e-4);
}

TEST(Geometry, LineAndArcClosedForms) {
  Geometry line;
  line.x = 1.0, line.y = 2.0, line.hdg = 0.5, line.length = 30.0;
  const Pose p = geometry_pose(line, 20.0);
  EXPECT_NEAR(p.x, 1.0 + 20.0 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 20.0 * std::sin(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(p.kappa, 0.0);

  Geometry arc = line;
  arc.type = GeometryType::kArc;
  arc.curvature = -0.02;  // right turn, radius 50 m
  const double radius = 1.0 / arc.curvature;
  const double cx = arc.x - radius * std::sin(arc.hdg);
  const double cy = arc.y + radius * std::cos(arc.hdg);
  for (const double ds : {0.0, 7.0, 25.0, 30.0}) {
    const Pose q = geometry_pose(arc, ds);
    EXPECT_NEAR(std::hypot(q.x - cx, q.y - cy), std::abs(radius), 1e-9);
    EXPECT_NEAR(q.hdg, arc.hdg + arc.curvature * ds, 1e-12);
  }
}

TEST(Geometry, SpiralsMatchIntegratedHeading) {
  // From zero, non-zero start, curvature crossing zero, curvStart = curvEnd, and very gentle.
  for (const Geometry& g :
       {spiral(0.0, 0.02, 80.0), spiral(0.025, 0.0125, 100.0), spiral(-0.01, 0.02, 60.0),
        spiral(0.01, 0.01, 50.0), spiral(0.007, 0.0070001, 200.0)}) {
    for (const double ds : {0.0, 13.0, g.length / 2, g.length}) {
      double x, y;
      integrate_spiral(g, ds, x, y);
      const Pose p = geometry_pose(g, ds);
      EXPECT_NEAR(p.x, x, 1e-6) << g.curv_start << " -> " << g.curv_end << " at " << ds;
      EXPECT_NEAR(p.y, y, 1e-6) << g.curv_start << " -> " << g.curv_end << " at " << ds;
      EXPECT_NEAR(p.kappa, g.curv_start + (g.curv_end - g.curv_start) * ds / g.length, 1e-15);
    }
  }
}

TEST(Geometry, ParamPoly3RangesDescribeTheSameCurve) {
  Geometry normalized;
  normalized.type = GeometryType::kParamPoly3;
  normalized.hdg = 0.3, normalized.length = 40.0, normalized.normalized = true;
  normalized.u = Cubic{0.0, 0.0, 40.0, 2.0, -1.0};
  normalized.v = Cubic{0.0, 0.0, 0.0, 6.0, -2.0};
  Geometry arc_length = normalized;
  arc_length.normalized = false;  // same curve with p in [0, 40]: coefficients scaled
  arc_length.u = Cubic{0.0, 0.0, 1.0, 2.0 / 1600.0, -1.0 / 64000.0};
  arc_length.v = Cubic{0.0, 0.0, 0.0, 6.0 / 1600.0, -2.0 / 64000.0};
  for (const double ds : {0.0, 10.0, 33.0, 40.0}) {
    const Pose a = geometry_pose(normalized, ds);
    const Pose b = geometry_pose(arc_length, ds);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_NEAR(a.hdg, b.hdg, 1e-12);
    EXPECT_NEAR(a.kappa, b.kappa, 1e-12);
  }
}

TEST(Geometry, Poly3IsParameterisedByArcLength) {
  Geometry g;
  g.type = GeometryType::kPoly3;
  g.x = 3.0, g.hdg = -0.2, g.length = 50.0;
  g.poly3 = Cubic{0.0, 0.5, 0.1, 0.004, -0.00005};
  double arc = 0.0;
  Pose previous = geometry_pose(g, 0.0);
  EXPECT_NEAR(previous.x, 3.0 - 0.5 * std::sin(-0.2), 1e-12) << "a shifts the start sideways";
  for (int i = 1; i <= 5000; ++i) {
    const Pose p = geometry_pose(g, i * 0.01);
    arc += std::hypot(p.x - previous.x, p.y - previous.y);
    previous = p;
  }
  EXPECT_NEAR(arc, 50.0, 1e-6);
}

// Heading is the direction of motion, curvature the rate of heading: finite differences of the
// exact evaluation, for every geometry type.
TEST(Geometry, HeadingAndCurvatureMatchFiniteDifferences) {
  std::vector<Geometry> all = {spiral(-0.01, 0.02, 60.0)};
  Geometry arc;
  arc.type = GeometryType::kArc, arc.curvature = 0.03, arc.length = 40.0;
  all.push_back(arc);
  Geometry poly3;
  poly3.type = GeometryType::kPoly3, poly3.length = 50.0;
  poly3.poly3 = Cubic{0.0, 0.0, 0.1, 0.004, -0.00005};
  all.push_back(poly3);
  Geometry param;
  param.type = GeometryType::kParamPoly3, param.length = 40.0;
  param.u = Cubic{0.0, 0.0, 40.0, 2.0, -1.0};
  param.v = Cubic{0.0, 0.0, 0.0, 6.0, -2.0};
  all.push_back(param);
  const double h = 1e-4;
  for (const Geometry& g : all) {
    for (const double ds : {5.0, 17.0, 31.0}) {
      const Pose a = geometry_pose(g, ds - h), b = geometry_pose(g, ds + h);
      const Pose p = geometry_pose(g, ds);
      const double chord = std::hypot(b.x - a.x, b.y - a.y);
      EXPECT_NEAR(std::atan2(b.y - a.y, b.x - a.x), wrap_angle(p.hdg), 1e-7);
      EXPECT_NEAR((b.hdg - a.hdg) / chord, p.kappa, 1e-6);
      if (g.type != GeometryType::kParamPoly3) {
        EXPECT_NEAR(chord, 2 * h, 1e-9) << "s is arc length";
        EXPECT_NEAR((b.kappa - a.kappa) / (2 * h), p.dkappa, 1e-6);
      }
    }
  }
}

// C0/C1 continuity across geometry boundaries of every road of every shared map, within what
// the files themselves store.
TEST(Geometry, SharedRoadsAreContinuousAcrossGeometries) {
  for (const std::string file :
       {"carla_Town07.xodr", "esmini_curves.xodr", "esmini_tunnels.xodr",
        "maliput_ParametricCubicCurveComplexRoad.xodr", "maliput_SpiralRoad.xodr"}) {
    const Map map = load_opendrive(kRoads + "/" + file);
    for (const Road& road : map.roads) {
      for (std::size_t i = 0; i + 1 < road.plan_view.size(); ++i) {
        const Geometry& g = road.plan_view[i];
        const Pose end = geometry_pose(g, g.length);
        const Pose next = geometry_pose(road.plan_view[i + 1], 0.0);
        EXPECT_LT(std::hypot(end.x - next.x, end.y - next.y), 2e-3)
            << file << " road " << road.id << " geometry " << i;
        EXPECT_LT(std::abs(wrap_angle(end.hdg - next.hdg)), 1e-2)
            << file << " road " << road.id << " geometry " << i;
      }
    }
  }
}

}  // namespace
}  // namespace aras::road

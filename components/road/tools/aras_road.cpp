// aras-road: inspect an OpenDRIVE map.
//   aras-road info --xodr FILE
//   aras-road sample --xodr FILE [--road ID] --step M [--lane ID]
//   aras-road ahead --xodr FILE --road ID --s S [--lane ID] --length L --step M
// CSV on stdout, SI units, nan where a value is undefined. Bad arguments or a bad map: one line,
// exit 2.
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "aras/road/geometry.hpp"
#include "aras/road/map.hpp"
#include "aras/road/road_ahead.hpp"
#include "aras/runtime/cli.hpp"

namespace {

using namespace aras::road;

constexpr const char* kUsage =
    "usage: aras-road info --xodr FILE\n"
    "       aras-road sample --xodr FILE [--road ID] --step M [--lane ID]\n"
    "       aras-road ahead --xodr FILE --road ID --s S [--lane ID] --length L --step M";

constexpr double kMaxLength = 100'000.0;    // the longest road ahead asked for [m]
constexpr double kMinStep = 0.01;           // the finest spacing [m]
constexpr double kMaxSamples = 10'000'000;  // per road sampled [-]

struct Arguments {
  std::string command;
  std::string xodr;
  std::optional<std::string> road;
  std::optional<int> lane;
  double s = 0.0, step = 0.0, length = 0.0;  // [m]
};

void print_number(double value, bool last = false) {
  if (std::isnan(value)) {
    std::printf("nan");
  } else if (std::isinf(value)) {
    std::printf(value > 0 ? "inf" : "-inf");
  } else {
    std::printf("%.10g", value);
  }
  std::printf(last ? "\n" : ",");
}

double max_curvature(const Geometry& g) {
  switch (g.type) {
    case GeometryType::kLine:
      return 0.0;
    case GeometryType::kArc:
      return std::abs(g.curvature);
    case GeometryType::kSpiral:
      return std::max(std::abs(g.curv_start), std::abs(g.curv_end));
    default: {
      double k = 0.0;
      for (int i = 0; i <= 200; ++i)
        k = std::max(k, std::abs(geometry_pose(g, g.length * i / 200.0).kappa));
      return k;
    }
  }
}

int run_info(const Map& map, const std::string& file) {
  std::map<std::string, int> geometry_counts;
  double total = 0.0;
  double max_kappa = 0.0;
  std::string tightest;
  std::set<double> limits;
  const char* names[] = {"line", "arc", "spiral", "poly3", "paramPoly3"};
  for (const Road& road : map.roads) {
    total += road.length;
    for (const Geometry& g : road.plan_view) {
      ++geometry_counts[names[static_cast<int>(g.type)]];
      const double k = max_curvature(g);
      if (k > max_kappa) {
        max_kappa = k;
        tightest = "road " + road.id + " at s = " + std::to_string(g.s);
      }
    }
    for (const RoadTypeRecord& type : road.types) limits.insert(type.speed_max);
    for (const LaneSection& section : road.sections) {
      for (const auto* side : {&section.left, &section.right}) {
        for (const Lane& lane : *side) {
          for (const LaneSpeed& speed : lane.speeds) limits.insert(speed.max);
        }
      }
    }
  }
  std::printf("file: %s\n", file.c_str());
  std::printf("OpenDRIVE %d.%d, name \"%s\"%s\n", map.header.rev_major, map.header.rev_minor,
              map.header.name.c_str(), map.header.geo_reference.empty() ? ", no geoReference" : "");
  std::printf("roads: %zu, total length %.3f m\n", map.roads.size(), total);
  std::printf("junctions: %zu\n", map.junctions.size());
  std::printf("geometries:");
  for (const char* name : names) std::printf(" %s %d", name, geometry_counts[name]);
  std::printf("\n");
  if (max_kappa > 0.0) {
    std::printf("min radius: %.3f m (%s)\n", 1.0 / max_kappa, tightest.c_str());
  } else {
    std::printf("min radius: inf (straight roads only)\n");
  }
  std::printf("speed limits:");
  if (limits.empty()) std::printf(" none");
  for (const double limit : limits) {
    if (std::isnan(limit)) continue;
    if (std::isinf(limit)) {
      std::printf(" no-limit");
    } else {
      std::printf(" %.3f m/s (%.0f km/h)", limit, limit * 3.6);
    }
  }
  std::printf("\n");
  for (const Road& road : map.roads) {
    std::printf("road %s: length %.3f m, %zu geometries, %zu lane sections, junction %s\n",
                road.id.c_str(), road.length, road.plan_view.size(), road.sections.size(),
                road.junction.c_str());
  }
  return 0;
}

void sample_road(const Road& road, double step, const std::optional<int>& lane) {
  if (road.length / step > kMaxSamples) {
    throw aras::runtime::UserError(
        "--step: road " + road.id + " of " + std::to_string(road.length) + " m would be over " +
        std::to_string(static_cast<long long>(kMaxSamples)) + " samples; use a larger step");
  }
  std::vector<double> stations;
  for (int i = 0; i * step < road.length - 1e-9; ++i) stations.push_back(i * step);
  stations.push_back(road.length);
  for (const double s : stations) {
    double x, y, hdg, kappa, left, right;
    const double limit = lane ? speed_limit(road, s, *lane) : speed_limit(road, s, 0);
    if (lane) {
      if (road.section_at(s).find(*lane) == nullptr) {
        std::printf("%s,", road.id.c_str());
        print_number(s);
        for (int i = 0; i < 6; ++i) print_number(std::nan(""));
        print_number(limit, true);
        continue;
      }
      const Offset centre = lane_centre(road, s, *lane);
      const OffsetPose pose = offset_pose(road, s, centre);
      const LaneBorders borders = lane_borders(road, s, *lane);
      x = pose.pose.x, y = pose.pose.y, hdg = pose.pose.hdg, kappa = pose.pose.kappa;
      left = borders.left - centre.t;
      right = borders.right - centre.t;
    } else {
      const Pose pose = reference_pose(road, s);
      const LaneSection& section = road.section_at(s);
      x = pose.x, y = pose.y, hdg = pose.hdg, kappa = pose.kappa;
      left = section.left.empty() ? 0.0
                                  : lane_border(road, s, static_cast<int>(section.left.size())).t;
      right = section.right.empty()
                  ? 0.0
                  : lane_border(road, s, -static_cast<int>(section.right.size())).t;
    }
    std::printf("%s,", road.id.c_str());
    print_number(s);
    print_number(x);
    print_number(y);
    print_number(wrap_angle(hdg));
    print_number(kappa);
    print_number(left);
    print_number(right);
    print_number(limit, true);
  }
}

int run(const Arguments& args) {
  const Map map = load_opendrive(args.xodr);
  if (args.road && map.find_road(*args.road) == nullptr) {
    throw aras::runtime::UserError("--road: no road '" + *args.road + "' in " + args.xodr);
  }
  if (args.command == "info") return run_info(map, args.xodr);
  if (args.command == "sample") {
    std::printf("road_id,s,x,y,hdg,kappa,b_left,b_right,speed_limit\n");
    for (const Road& road : map.roads) {
      if (!args.road || road.id == *args.road) sample_road(road, args.step, args.lane);
    }
    return 0;
  }
  const Road& road = map.road(*args.road);
  if (args.s < 0.0 || args.s > road.length) {
    throw aras::runtime::UserError("--s: " + std::to_string(args.s) + " is off road " + road.id +
                                   " (0.." + std::to_string(road.length) + ")");
  }
  LanePosition start{&road, args.lane ? *args.lane : default_lane(road, args.s), args.s};
  RoadAheadOptions options;
  options.length = args.length;
  options.step = args.step;
  const RoadAhead ahead = road_ahead(map, start, options);
  std::printf("distance,road_id,lane_id,s,kappa,b_left,b_right,speed_limit\n");
  for (const AheadSample& sample : ahead.samples) {
    print_number(sample.distance);
    std::printf("%s,%d,", sample.road->id.c_str(), sample.lane);
    print_number(sample.s);
    print_number(sample.kappa);
    print_number(sample.b_left);
    print_number(sample.b_right);
    print_number(sample.speed_limit, true);
  }
  std::printf("# next_curve_start=");
  print_number(ahead.next_curve_start >= 0.0 ? ahead.next_curve_start : std::nan(""), true);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto app = aras::runtime::make_cli("aras-road", kUsage);
  Arguments args;
  CLI::App* info =
      app->add_subcommand("info", "roads, lengths, geometries, junctions, speed limits");
  CLI::App* sample = app->add_subcommand("sample", "CSV along the reference line or a lane");
  CLI::App* ahead = app->add_subcommand("ahead", "CSV along the driven lane ahead");
  for (CLI::App* command : {info, sample, ahead}) {
    command->add_option("--xodr", args.xodr, "OpenDRIVE file")->type_name("FILE")->required();
  }
  sample->add_option("--road", args.road, "only this road (default: every road)")->type_name("ID");
  ahead->add_option("--road", args.road, "the road to start on")->type_name("ID")->required();
  ahead->add_option("--s", args.s, "where to start on it [m]")
      ->type_name("S")
      ->required()
      ->check(aras::runtime::any_number());
  // Bounded, so that one argument cannot ask for unbounded work or memory.
  ahead->add_option("--length", args.length, "how far ahead [m]")
      ->type_name("L")
      ->required()
      ->check(aras::runtime::number_in(1e-3, kMaxLength));
  for (CLI::App* command : {sample, ahead}) {
    command->add_option("--step", args.step, "sample spacing [m]")
        ->type_name("M")
        ->required()
        ->check(aras::runtime::number_in(kMinStep, 1000.0));
  }
  sample->add_option("--lane", args.lane, "a lane's centre line (default: the reference line)");
  ahead->add_option("--lane", args.lane, "the driven lane (default: the right-hand driving lane)");
  for (CLI::App* command : {sample, ahead}) {
    command->get_option("--lane")
        ->type_name("ID")
        ->check(aras::runtime::integer_in(-1000, 1000))
        ->check([](const std::string& text) {
          return std::stoi(text) == 0 ? std::string("0 is not a lane id") : std::string();
        });
  }
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    args.command = app->get_subcommands().front()->get_name();
    return run(args);
  });
}

// libFuzzer target: any byte sequence through the OpenDRIVE parser and, when it parses, through
// the geometry, lane and road-ahead evaluation. Bad input may only raise MapError: no crash,
// no hang, no undefined behaviour (built with address and undefined-behaviour sanitizers).
#include <cstddef>
#include <cstdint>
#include <string>

#include "aras/road/geometry.hpp"
#include "aras/road/map.hpp"
#include "aras/road/road_ahead.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aras::road::Map map = aras::road::parse_opendrive(text, "fuzz");
    aras::road::RoadAheadOptions options;
    options.length = 60.0;
    options.step = 2.0;
    for (const aras::road::Road& road : map.roads) {
      for (const double s : {0.0, 0.5 * road.length, road.length}) {
        (void)aras::road::reference_pose(road, s);
        try {
          const int lane = aras::road::default_lane(road, s);
          (void)aras::road::speed_limit(road, s, lane);
          (void)aras::road::road_ahead(map, {&road, lane, s}, options);
        } catch (const aras::road::MapError&) {
        }
      }
    }
  } catch (const aras::road::MapError&) {
  }
  return 0;
}

// WGS84 latitude/longitude to a map's frame: the file's geoReference (a PROJ string) gives the
// projected frame, and the header's offset (x, y, hdg) places the map frame in it:
// projected = R(hdg) map + (x, y).
#pragma once

#include <string>

#include "aras/road/map.hpp"

struct pj_ctx;
struct PJconsts;

namespace aras::road {

class GeoProjection {
 public:
  // Throws MapError if the map has no geoReference or PROJ rejects it. A string without
  // "+proj=" (RoadRunner/CARLA write "+lat_0=.. +lon_0=..") is taken as transverse Mercator.
  explicit GeoProjection(const Header& header);
  ~GeoProjection();
  GeoProjection(const GeoProjection&) = delete;
  GeoProjection& operator=(const GeoProjection&) = delete;

  // [deg] -> map frame [m]; false if PROJ cannot transform the point.
  bool to_map(double latitude_deg, double longitude_deg, double& x, double& y) const;
  // The inverse: map frame [m] -> [deg] (the ride simulator's emulated receiver).
  bool to_geodetic(double x, double y, double& latitude_deg, double& longitude_deg) const;
  // Course over ground (clockwise from true north) [rad] -> map heading (counter-clockwise from
  // map x) [rad], neglecting the grid convergence of the projection near its origin.
  double heading_from_course(double course) const;
  // Its inverse, in [0, 2 pi) [rad].
  double course_from_heading(double heading) const;

  const std::string& definition() const { return definition_; }

 private:
  pj_ctx* context_ = nullptr;
  PJconsts* transform_ = nullptr;
  std::string definition_;
  double offset_x_, offset_y_, offset_hdg_;
};

}  // namespace aras::road

#include "aras/road/geo_projection.hpp"

#include <proj.h>

#include <cmath>

namespace aras::road {

GeoProjection::GeoProjection(const Header& header)
    : offset_x_(header.offset_x), offset_y_(header.offset_y), offset_hdg_(header.offset_hdg) {
  if (header.geo_reference.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw MapError("the map has no geoReference: latitude/longitude cannot be placed on it");
  }
  definition_ = header.geo_reference;
  if (definition_.find("+proj=") == std::string::npos) definition_ = "+proj=tmerc " + definition_;
  if (definition_.find("+type=crs") == std::string::npos) definition_ += " +type=crs";
  context_ = proj_context_create();
  proj_log_level(context_, PJ_LOG_NONE);
  PJ* raw = proj_create_crs_to_crs(context_, "+proj=longlat +datum=WGS84 +type=crs",
                                   definition_.c_str(), nullptr);
  if (raw != nullptr) {
    transform_ = proj_normalize_for_visualization(context_, raw);  // lon, lat order
    proj_destroy(raw);
  }
  if (transform_ == nullptr) {
    proj_context_destroy(context_);
    throw MapError("geoReference '" + header.geo_reference + "' is not a usable PROJ string");
  }
}

GeoProjection::~GeoProjection() {
  proj_destroy(transform_);
  proj_context_destroy(context_);
}

bool GeoProjection::to_map(double latitude_deg, double longitude_deg, double& x, double& y) const {
  const PJ_COORD projected =
      proj_trans(transform_, PJ_FWD, proj_coord(longitude_deg, latitude_deg, 0.0, 0.0));
  if (!std::isfinite(projected.xy.x) || !std::isfinite(projected.xy.y)) return false;
  const double dx = projected.xy.x - offset_x_;
  const double dy = projected.xy.y - offset_y_;
  x = std::cos(offset_hdg_) * dx + std::sin(offset_hdg_) * dy;
  y = -std::sin(offset_hdg_) * dx + std::cos(offset_hdg_) * dy;
  return true;
}

bool GeoProjection::to_geodetic(double x, double y, double& latitude_deg,
                                double& longitude_deg) const {
  const double px = std::cos(offset_hdg_) * x - std::sin(offset_hdg_) * y + offset_x_;
  const double py = std::sin(offset_hdg_) * x + std::cos(offset_hdg_) * y + offset_y_;
  const PJ_COORD geodetic = proj_trans(transform_, PJ_INV, proj_coord(px, py, 0.0, 0.0));
  if (!std::isfinite(geodetic.lp.lam) || !std::isfinite(geodetic.lp.phi)) return false;
  longitude_deg = geodetic.lp.lam;  // normalized for visualization: degrees, lon first
  latitude_deg = geodetic.lp.phi;
  return true;
}

double GeoProjection::course_from_heading(double heading) const {
  const double two_pi = 2.0 * 3.14159265358979323846;
  const double course = std::fmod(0.5 * 3.14159265358979323846 - heading - offset_hdg_, two_pi);
  return course < 0.0 ? course + two_pi : course;
}

double GeoProjection::heading_from_course(double course) const {
  return 0.5 * 3.14159265358979323846 - course - offset_hdg_;
}

}  // namespace aras::road

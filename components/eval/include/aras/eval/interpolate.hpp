// interpolate() of evaluation.hpp: a template, so it lives in a header.
#pragma once

#include <algorithm>
#include <vector>

namespace aras::eval {

template <class Sample>
bool interpolate(const std::vector<Sample>& series, double Sample::*field, double time,
                 double& out) {
  if (series.empty() || time < series.front().time || time > series.back().time) return false;
  const auto after = std::lower_bound(series.begin(), series.end(), time,
                                      [](const Sample& s, double t) { return s.time < t; });
  if (after == series.begin()) {
    out = (*after).*field;
    return true;
  }
  const Sample& b = *after;
  const Sample& a = *(after - 1);
  const double span = b.time - a.time;
  const double w = span > 0.0 ? (time - a.time) / span : 1.0;
  out = a.*field + w * (b.*field - a.*field);
  return true;
}

}  // namespace aras::eval

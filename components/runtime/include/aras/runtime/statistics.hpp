#pragma once

#include <vector>

namespace aras::runtime {

// The p-quantile (0..1, nearest rank) of `values`; 0 for none. Used for solve-time figures.
double percentile(std::vector<double> values, double p);

}  // namespace aras::runtime

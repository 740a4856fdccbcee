#include "aras/road/fresnel.hpp"

#include <cmath>
#include <complex>

namespace aras::road {

namespace {

constexpr double kPi = 3.14159265358979323846;

void fresnel_series(double x, double& c, double& s) {
  // C = sum (-1)^n (pi/2)^(2n) x^(4n+1) / ((2n)! (4n+1)), S likewise with odd powers.
  const double half_pi_x2 = 0.5 * kPi * x * x;
  double term = x;  // (pi/2 x^2)^k x / k!, k = 0, 1, 2, ...
  c = 0.0;
  s = 0.0;
  for (int k = 0; k < 60; ++k) {
    const double contribution = term / (2 * k + 1);
    switch (k % 4) {
      case 0:
        c += contribution;
        break;
      case 1:
        s += contribution;
        break;
      case 2:
        c -= contribution;
        break;
      case 3:
        s -= contribution;
        break;
    }
    if (std::abs(contribution) < 1e-17 * (std::abs(c) + std::abs(s))) break;
    term *= half_pi_x2 / (k + 1);
  }
}

// erfc(z) for Re z > 0 by the continued fraction
// erfc z = exp(-z^2)/sqrt(pi) * 1/(z + (1/2)/(z + 1/(z + (3/2)/(z + ...)))), modified Lentz.
std::complex<double> erfc_continued_fraction(std::complex<double> z) {
  const double tiny = 1e-300;
  std::complex<double> f = z;
  std::complex<double> c = f;
  std::complex<double> d = 0.0;
  for (int n = 1; n < 500; ++n) {
    const double a = 0.5 * n;
    d = z + a * d;
    if (std::abs(d) < tiny) d = tiny;
    c = z + a / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const std::complex<double> delta = c * d;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(-z * z) / (std::sqrt(kPi) * f);
}

}  // namespace

void fresnel(double x, double& c, double& s) {
  const double ax = std::abs(x);
  if (ax < 1.5) {
    fresnel_series(ax, c, s);
  } else {
    // C + iS = (1 + i)/2 * (1 - erfc(z)), z = sqrt(pi)/2 (1 - i) x.
    const std::complex<double> z = 0.5 * std::sqrt(kPi) * std::complex<double>(1.0, -1.0) * ax;
    const std::complex<double> cs =
        std::complex<double>(0.5, 0.5) * (1.0 - erfc_continued_fraction(z));
    c = cs.real();
    s = cs.imag();
  }
  if (x < 0.0) {
    c = -c;
    s = -s;
  }
}

}  // namespace aras::road

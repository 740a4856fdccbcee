#pragma once

namespace aras::road {

// Fresnel integrals C(x) = int_0^x cos(pi t^2 / 2) dt and S(x) = int_0^x sin(pi t^2 / 2) dt to
// about 1e-15: power series for |x| < 1.5, the continued fraction of erfc beyond.
void fresnel(double x, double& c, double& s);

}  // namespace aras::road

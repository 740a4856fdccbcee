// A number carrying its gradient with respect to N variables and its Hessian with respect to
// the first H of them (second-order forward mode, the Hessian stored as its packed upper
// triangle): exact second derivatives in one pass. H < N is for a function in which the last
// N - H variables enter only linearly and never multiplied by another variable: their rows of
// the Hessian are zero, and carrying them would cost (N + H + 1) (N - H) / 2 doubles an
// operation for nothing. Only the operations the stage and the vehicle model use are defined:
// + - * / with numbers and with doubles, sin, cos, comparisons.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace aras::cw::detail {

template <int N, int H = N>
struct SecondOrder {
  static_assert(H >= 1 && H <= N);
  static constexpr int kPacked = H * (H + 1) / 2;
  using Gradient = Eigen::Array<double, N, 1>;
  using Packed = Eigen::Array<double, kPacked, 1>;

  double value = 0.0;
  Gradient gradient = Gradient::Zero();
  Packed hessian = Packed::Zero();  // (i, j), i <= j < H, row after row

  SecondOrder() = default;
  SecondOrder(double v) : value(v) {}  // NOLINT: a constant, as the stage's templates write them

  // The variable `index` of N, at `v`.
  static SecondOrder variable(double v, int index) {
    SecondOrder x(v);
    x.gradient(index) = 1.0;
    return x;
  }

  // hessian += scale * (a b^T + b a^T), packed.
  void add_symmetric_product(const Gradient& a, const Gradient& b, double scale) {
    int k = 0;
    for (int i = 0; i < H; ++i) {
      for (int j = i; j < H; ++j) hessian(k++) += scale * (a(i) * b(j) + b(i) * a(j));
    }
  }

  // f(this) from f, f' and f'' at value.
  SecondOrder chain(double f, double d1, double d2) const {
    SecondOrder r(f);
    r.gradient = d1 * gradient;
    r.hessian = d1 * hessian;
    r.add_symmetric_product(gradient, gradient, 0.5 * d2);
    return r;
  }

  SecondOrder& operator+=(const SecondOrder& b) {
    value += b.value;
    gradient += b.gradient;
    hessian += b.hessian;
    return *this;
  }
  SecondOrder& operator-=(const SecondOrder& b) {
    value -= b.value;
    gradient -= b.gradient;
    hessian -= b.hessian;
    return *this;
  }
  SecondOrder& operator*=(const SecondOrder& b) { return *this = *this * b; }
};

template <int N, int H>
SecondOrder<N, H> operator-(const SecondOrder<N, H>& a) {
  SecondOrder<N, H> r(-a.value);
  r.gradient = -a.gradient;
  r.hessian = -a.hessian;
  return r;
}

template <int N, int H>
SecondOrder<N, H> operator+(SecondOrder<N, H> a, const SecondOrder<N, H>& b) {
  return a += b;
}
template <int N, int H>
SecondOrder<N, H> operator-(SecondOrder<N, H> a, const SecondOrder<N, H>& b) {
  return a -= b;
}
template <int N, int H>
SecondOrder<N, H> operator*(const SecondOrder<N, H>& a, const SecondOrder<N, H>& b) {
  SecondOrder<N, H> r(a.value * b.value);
  r.gradient = a.value * b.gradient + b.value * a.gradient;
  r.hessian = a.value * b.hessian + b.value * a.hessian;
  r.add_symmetric_product(a.gradient, b.gradient, 1.0);
  return r;
}
template <int N, int H>
SecondOrder<N, H> operator/(const SecondOrder<N, H>& a, const SecondOrder<N, H>& b) {
  const double inverse = 1.0 / b.value;
  return a * b.chain(inverse, -inverse * inverse, 2.0 * inverse * inverse * inverse);
}

template <int N, int H>
SecondOrder<N, H> operator+(SecondOrder<N, H> a, double b) {
  a.value += b;
  return a;
}
template <int N, int H>
SecondOrder<N, H> operator+(double a, SecondOrder<N, H> b) {
  b.value += a;
  return b;
}
template <int N, int H>
SecondOrder<N, H> operator-(SecondOrder<N, H> a, double b) {
  a.value -= b;
  return a;
}
template <int N, int H>
SecondOrder<N, H> operator-(double a, const SecondOrder<N, H>& b) {
  SecondOrder<N, H> r = -b;
  r.value += a;
  return r;
}
template <int N, int H>
SecondOrder<N, H> operator*(SecondOrder<N, H> a, double b) {
  a.value *= b;
  a.gradient *= b;
  a.hessian *= b;
  return a;
}
template <int N, int H>
SecondOrder<N, H> operator*(double a, SecondOrder<N, H> b) {
  return b * a;
}
template <int N, int H>
SecondOrder<N, H> operator/(SecondOrder<N, H> a, double b) {
  return a * (1.0 / b);
}
template <int N, int H>
SecondOrder<N, H> operator/(double a, const SecondOrder<N, H>& b) {
  const double inverse = 1.0 / b.value;
  return b.chain(a * inverse, -a * inverse * inverse, 2.0 * a * inverse * inverse * inverse);
}

template <int N, int H>
SecondOrder<N, H> sin(const SecondOrder<N, H>& a) {
  const double s = std::sin(a.value);
  return a.chain(s, std::cos(a.value), -s);
}
template <int N, int H>
SecondOrder<N, H> cos(const SecondOrder<N, H>& a) {
  const double c = std::cos(a.value);
  return a.chain(c, -std::sin(a.value), -c);
}

template <int N, int H>
bool operator>(const SecondOrder<N, H>& a, double b) {
  return a.value > b;
}
template <int N, int H>
bool operator<(const SecondOrder<N, H>& a, double b) {
  return a.value < b;
}

}  // namespace aras::cw::detail

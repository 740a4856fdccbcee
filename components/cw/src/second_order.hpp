// A number carrying its gradient and Hessian with respect to N variables (second-order forward
// mode, the Hessian stored as its packed upper triangle): the stage's exact Hessian in one pass,
// 1.7 times cheaper than Eigen's nested AutoDiffScalar (about 20 against 35 us a node), which
// builds the Hessian through N first-order numbers of N derivatives each. Only the operations the
// stage and the vehicle model use are defined: + - * / with numbers and with doubles, sin, cos,
// comparisons.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace aras::cw::detail {

template <int N>
struct SecondOrder {
  static constexpr int kPacked = N * (N + 1) / 2;
  using Gradient = Eigen::Array<double, N, 1>;
  using Packed = Eigen::Array<double, kPacked, 1>;

  double value = 0.0;
  Gradient gradient = Gradient::Zero();
  Packed hessian = Packed::Zero();  // (i, j), i <= j, row after row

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
    for (int i = 0; i < N; ++i) {
      for (int j = i; j < N; ++j) hessian(k++) += scale * (a(i) * b(j) + b(i) * a(j));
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

template <int N>
SecondOrder<N> operator-(const SecondOrder<N>& a) {
  SecondOrder<N> r(-a.value);
  r.gradient = -a.gradient;
  r.hessian = -a.hessian;
  return r;
}

template <int N>
SecondOrder<N> operator+(SecondOrder<N> a, const SecondOrder<N>& b) {
  return a += b;
}
template <int N>
SecondOrder<N> operator-(SecondOrder<N> a, const SecondOrder<N>& b) {
  return a -= b;
}
template <int N>
SecondOrder<N> operator*(const SecondOrder<N>& a, const SecondOrder<N>& b) {
  SecondOrder<N> r(a.value * b.value);
  r.gradient = a.value * b.gradient + b.value * a.gradient;
  r.hessian = a.value * b.hessian + b.value * a.hessian;
  r.add_symmetric_product(a.gradient, b.gradient, 1.0);
  return r;
}
template <int N>
SecondOrder<N> operator/(const SecondOrder<N>& a, const SecondOrder<N>& b) {
  const double inverse = 1.0 / b.value;
  return a * b.chain(inverse, -inverse * inverse, 2.0 * inverse * inverse * inverse);
}

template <int N>
SecondOrder<N> operator+(SecondOrder<N> a, double b) {
  a.value += b;
  return a;
}
template <int N>
SecondOrder<N> operator+(double a, SecondOrder<N> b) {
  b.value += a;
  return b;
}
template <int N>
SecondOrder<N> operator-(SecondOrder<N> a, double b) {
  a.value -= b;
  return a;
}
template <int N>
SecondOrder<N> operator-(double a, const SecondOrder<N>& b) {
  SecondOrder<N> r = -b;
  r.value += a;
  return r;
}
template <int N>
SecondOrder<N> operator*(SecondOrder<N> a, double b) {
  a.value *= b;
  a.gradient *= b;
  a.hessian *= b;
  return a;
}
template <int N>
SecondOrder<N> operator*(double a, SecondOrder<N> b) {
  return b * a;
}
template <int N>
SecondOrder<N> operator/(SecondOrder<N> a, double b) {
  return a * (1.0 / b);
}
template <int N>
SecondOrder<N> operator/(double a, const SecondOrder<N>& b) {
  const double inverse = 1.0 / b.value;
  return b.chain(a * inverse, -a * inverse * inverse, 2.0 * a * inverse * inverse * inverse);
}

template <int N>
SecondOrder<N> sin(const SecondOrder<N>& a) {
  const double s = std::sin(a.value);
  return a.chain(s, std::cos(a.value), -s);
}
template <int N>
SecondOrder<N> cos(const SecondOrder<N>& a) {
  const double c = std::cos(a.value);
  return a.chain(c, -std::sin(a.value), -c);
}

template <int N>
bool operator>(const SecondOrder<N>& a, double b) {
  return a.value > b;
}
template <int N>
bool operator<(const SecondOrder<N>& a, double b) {
  return a.value < b;
}

}  // namespace aras::cw::detail

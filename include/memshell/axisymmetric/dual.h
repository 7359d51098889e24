#pragma once
// Forward-mode dual numbers with a fixed number of derivative directions, for the exact
// Jacobians of the axisymmetric shape equations and boundary conditions.
//
// Why hand-written: the right-hand side is written once as a template and evaluated both
// in double (residuals) and in Dual<N> (Jacobian columns), so the Jacobian cannot drift
// from the equations when a term is added. The physics stage has its own dual type, but the
// axisymmetric stage sits directly on core and may not include physics; the few operations
// the shape equations need (+ - * /, sin, cos, tanh, sqrt) fit in this header, which is
// less than a new dependency on a general automatic-differentiation library would cost.

#include <Eigen/Core>
#include <cmath>

namespace memshell::axisymmetric {

/// a + sum_k d_k eps_k with eps_j eps_k = 0: value and N directional derivatives.
template <int N>
struct Dual {
  double v = 0.0;
  Eigen::Matrix<double, N, 1> d = Eigen::Matrix<double, N, 1>::Zero();

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants mix with duals implicitly
  Dual(double value, int k) : v(value) { d[k] = 1.0; }  ///< the k-th independent variable
};

template <int N>
Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> c;
  c.v = a.v + b.v;
  c.d = a.d + b.d;
  return c;
}
template <int N>
Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> c;
  c.v = a.v - b.v;
  c.d = a.d - b.d;
  return c;
}
template <int N>
Dual<N> operator-(const Dual<N>& a) {
  Dual<N> c;
  c.v = -a.v;
  c.d = -a.d;
  return c;
}
template <int N>
Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> c;
  c.v = a.v * b.v;
  c.d = a.d * b.v + b.d * a.v;
  return c;
}
template <int N>
Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> c;
  c.v = a.v / b.v;
  c.d = (a.d - c.v * b.d) / b.v;
  return c;
}
template <int N>
Dual<N> operator+(const Dual<N>& a, double b) {
  Dual<N> c = a;
  c.v += b;
  return c;
}
template <int N>
Dual<N> operator+(double b, const Dual<N>& a) {
  return a + b;
}
template <int N>
Dual<N> operator-(const Dual<N>& a, double b) {
  Dual<N> c = a;
  c.v -= b;
  return c;
}
template <int N>
Dual<N> operator-(double b, const Dual<N>& a) {
  return -a + b;
}
template <int N>
Dual<N> operator*(const Dual<N>& a, double b) {
  Dual<N> c;
  c.v = a.v * b;
  c.d = a.d * b;
  return c;
}
template <int N>
Dual<N> operator*(double b, const Dual<N>& a) {
  return a * b;
}
template <int N>
Dual<N> operator/(const Dual<N>& a, double b) {
  return a * (1.0 / b);
}
template <int N>
Dual<N> operator/(double a, const Dual<N>& b) {
  return Dual<N>(a) / b;
}

template <int N>
Dual<N> sin(const Dual<N>& a) {
  Dual<N> c;
  c.v = std::sin(a.v);
  c.d = std::cos(a.v) * a.d;
  return c;
}
template <int N>
Dual<N> cos(const Dual<N>& a) {
  Dual<N> c;
  c.v = std::cos(a.v);
  c.d = -std::sin(a.v) * a.d;
  return c;
}
template <int N>
Dual<N> tanh(const Dual<N>& a) {
  Dual<N> c;
  c.v = std::tanh(a.v);
  c.d = (1.0 - c.v * c.v) * a.d;
  return c;
}
template <int N>
Dual<N> sqrt(const Dual<N>& a) {
  Dual<N> c;
  c.v = std::sqrt(a.v);
  c.d = a.d / (2.0 * c.v);
  return c;
}

/// The value of a double or a dual, for code templated on the scalar.
inline double value_of(double a) { return a; }
template <int N>
double value_of(const Dual<N>& a) {
  return a.v;
}

}  // namespace memshell::axisymmetric

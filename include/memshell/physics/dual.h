#pragma once
// Forward-mode dual numbers of first and second order over the 18 numbers of a surface
// jet (x, a_1, a_2, a_11, a_12, a_22; see discretisation/surface_point.h). A pointwise
// density written once as a template over the scalar gives its exact value, gradient and
// Hessian with respect to the jet; pointwise_term.h turns these into element gradients and
// Hessians by the chain rule through the (linear) basis. This is what makes Newton's
// tangent exact for every term (docs/design.md, Solvers).
//
// Why a hand-written type instead of Eigen's AutoDiffScalar: a Hessian needs nested
// AutoDiffScalar<Matrix<AutoDiffScalar<...>>>, whose inner derivative vectors are dynamic
// (heap allocation in every operation, against the rule that kernels allocate nothing) or, when fixed-size, compute
// all 18 x 18 second derivatives without using the symmetry of the product rule. Here every
// operation is a fixed-size rank-1/rank-2 update (h = a.v b.h + b.v a.h + a.g b.g^T +
// b.g a.g^T) of the packed upper triangle only, there is no allocation, gradient-only
// evaluations (Order 1) skip the Hessian storage entirely, and a density that reads only
// part of the jet is differentiated with respect to that part only (N, Offset below).

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

namespace memshell::physics {

/// Number of jet components: x, a1, a2, a11, a12, a22, three coordinates each. Variable
/// index of coordinate c of component k (k in the basis column order) is 3 k + c.
inline constexpr int jet_size = 18;

namespace detail {
struct NoHessian {};

/// A symmetric N x N matrix stored as its packed upper triangle, row by row
/// (entry (i, j), j >= i, at i N - i (i - 1) / 2 + j - i): N (N + 1) / 2 numbers, so every
/// product-rule update touches each distinct second derivative once (about half the work
/// and memory traffic of the dense square).
template <int N>
struct PackedSymmetric {
  static constexpr int packed_size = N * (N + 1) / 2;
  static constexpr int index(int i, int j) { return i * N - i * (i - 1) / 2 + (j - i); }
  Eigen::Matrix<double, packed_size, 1> u;

  /// Entry (i, j) of the symmetric matrix (either triangle).
  double operator()(int i, int j) const { return i <= j ? u[index(i, j)] : u[index(j, i)]; }
  /// The full matrix, mirrored once (for the chain rule).
  Eigen::Matrix<double, N, N> full() const {
    Eigen::Matrix<double, N, N> F;
    int k = 0;
    for (int i = 0; i < N; ++i)
      for (int j = i; j < N; ++j, ++k) F(i, j) = F(j, i) = u[k];
    return F;
  }
  PackedSymmetric& operator+=(const PackedSymmetric& b) {
    u += b.u;
    return *this;
  }
  PackedSymmetric& operator-=(const PackedSymmetric& b) {
    u -= b.u;
    return *this;
  }
  PackedSymmetric& operator*=(double c) {
    u *= c;
    return *this;
  }
};
}  // namespace detail

/// A value with its exact gradient (Order >= 1) and Hessian (Order == 2) with respect to
/// N active variables: jet variables Offset .. Offset + N - 1 (default: all jet_size of
/// them). A density that provably does not depend on the other jet variables (e.g. bending
/// reads only a1 .. a22, tension only a1, a2) is evaluated with the smaller Dual, whose
/// structurally zero derivative parts are never formed (pointwise_term.h, JetUse).
/// variable(x, i) takes the jet index i; an index outside the active range gives a constant.
template <int Order, int N = jet_size, int Offset = 0>
class Dual {
  static_assert(Order == 1 || Order == 2, "Dual: Order is 1 or 2");
  static_assert(N >= 1 && Offset >= 0 && Offset + N <= jet_size, "Dual: active range");

 public:
  static constexpr int active_count = N;
  static constexpr int active_offset = Offset;
  static constexpr int order = Order;
  using Gradient = Eigen::Matrix<double, N, 1>;
  using Hessian = detail::PackedSymmetric<N>;
  static constexpr bool has_hessian = Order == 2;

  double v;
  Gradient g;  ///< g[l] = df / d(jet variable Offset + l)
  [[no_unique_address]] std::conditional_t<has_hessian, Hessian, detail::NoHessian> h;

  Dual() : Dual(0.0) {}
  /// A constant (implicit, so that templated densities can write S(2) or mix doubles).
  Dual(double c) : v(c), g(Gradient::Zero()) {  // NOLINT(google-explicit-constructor)
    if constexpr (has_hessian) h.u.setZero();
  }
  /// The jet variable number i (0 <= i < jet_size) with value x; a constant when i is
  /// outside the active range.
  static Dual variable(double x, int i) {
    Dual d(x);
    if (i >= Offset && i < Offset + N) d.g[i - Offset] = 1.0;
    return d;
  }

  Dual& operator+=(const Dual& b) {
    v += b.v;
    g += b.g;
    if constexpr (has_hessian) h += b.h;
    return *this;
  }
  Dual& operator-=(const Dual& b) {
    v -= b.v;
    g -= b.g;
    if constexpr (has_hessian) h -= b.h;
    return *this;
  }
  Dual& operator*=(const Dual& b) { return *this = *this * b; }
  Dual& operator/=(const Dual& b) { return *this = *this / b; }
  Dual& operator+=(double c) {
    v += c;
    return *this;
  }
  Dual& operator-=(double c) {
    v -= c;
    return *this;
  }
  Dual& operator*=(double c) {
    v *= c;
    g *= c;
    if constexpr (has_hessian) h *= c;
    return *this;
  }
  Dual& operator/=(double c) { return *this *= 1.0 / c; }

  friend Dual operator+(Dual a, const Dual& b) { return a += b; }
  friend Dual operator-(Dual a, const Dual& b) { return a -= b; }
  friend Dual operator+(Dual a, double c) { return a += c; }
  friend Dual operator+(double c, Dual a) { return a += c; }
  friend Dual operator-(Dual a, double c) { return a -= c; }
  friend Dual operator-(double c, const Dual& a) { return -a + c; }
  friend Dual operator*(Dual a, double c) { return a *= c; }
  friend Dual operator*(double c, Dual a) { return a *= c; }
  friend Dual operator/(Dual a, double c) { return a /= c; }
  friend Dual operator/(double c, const Dual& a) { return c * inverse(a); }
  friend Dual operator-(Dual a) { return a *= -1.0; }

  /// Product rule; second order: h = a.v b.h + b.v a.h + a.g b.g^T + b.g a.g^T, formed on
  /// the upper triangle only, in one pass without temporaries.
  friend Dual operator*(const Dual& a, const Dual& b) {
    Dual r(uninitialised);
    r.v = a.v * b.v;
    r.g = a.v * b.g + b.v * a.g;
    if constexpr (has_hessian) {
      const double av = a.v, bv = b.v;
      const double* ah = a.h.u.data();
      const double* bh = b.h.u.data();
      double* rh = r.h.u.data();
      int k = 0;
      for (int i = 0; i < N; ++i) {
        const double agi = a.g[i], bgi = b.g[i];
        for (int j = i; j < N; ++j, ++k)
          rh[k] = av * bh[k] + bv * ah[k] + (agi * b.g[j] + bgi * a.g[j]);
      }
    }
    return r;
  }
  friend Dual operator/(const Dual& a, const Dual& b) { return a * inverse(b); }

  /// Chain rule for a scalar function f with f(v) = f0, f'(v) = f1, f''(v) = f2.
  static Dual compose(const Dual& a, double f0, double f1, double f2) {
    Dual r(uninitialised);
    r.v = f0;
    r.g = f1 * a.g;
    if constexpr (has_hessian) {
      const double* ah = a.h.u.data();
      double* rh = r.h.u.data();
      int k = 0;
      for (int i = 0; i < N; ++i) {
        const double gi = f2 * a.g[i];
        for (int j = i; j < N; ++j, ++k) rh[k] = f1 * ah[k] + gi * a.g[j];
      }
    }
    return r;
  }
  friend Dual inverse(const Dual& a) {
    const double i = 1.0 / a.v;
    return compose(a, i, -i * i, 2.0 * i * i * i);
  }
  friend Dual sqrt(const Dual& a) {
    const double s = std::sqrt(a.v);
    return compose(a, s, 0.5 / s, -0.25 / (s * a.v));
  }
  friend Dual log(const Dual& a) { return compose(a, std::log(a.v), 1.0 / a.v, -1.0 / (a.v * a.v)); }
  friend Dual square(const Dual& a) { return compose(a, a.v * a.v, 2.0 * a.v, 2.0); }

  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }

 private:
  // Results of products and compositions are written in full: skip zeroing them first.
  struct Uninitialised {};
  static constexpr Uninitialised uninitialised{};
  explicit Dual(Uninitialised) {}
};

/// Value of a scalar, for code templated over double and Dual.
inline double value_of(double s) { return s; }
template <int Order, int N, int Offset>
double value_of(const Dual<Order, N, Offset>& s) {
  return s.v;
}
inline double square(double s) { return s * s; }

}  // namespace memshell::physics

namespace Eigen {
/// Lets Eigen vectors and matrices hold Dual numbers (dot, cross, products).
template <int Order, int N, int Offset>
struct NumTraits<memshell::physics::Dual<Order, N, Offset>>
    : GenericNumTraits<memshell::physics::Dual<Order, N, Offset>> {
  using Real = memshell::physics::Dual<Order, N, Offset>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = Order == 2 ? N * (N + 1) / 2 + N : N + 1,
    AddCost = Order == 2 ? N * (N + 1) / 2 + N : N + 1,
    MulCost = Order == 2 ? 4 * (N * (N + 1) / 2) : 2 * N
  };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};
}  // namespace Eigen

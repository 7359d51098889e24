#include "memshell/axisymmetric/shape_equations.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "memshell/axisymmetric/dual.h"
#include "memshell/core/error.h"

namespace memshell::axisymmetric {

namespace {

constexpr double kPi = std::numbers::pi;

using std::cos;
using std::sin;
using std::sqrt;
using std::tanh;

// The coat's value and extent, with the load parameter mu in place of the ramped one.
template <class T>
struct Coat {
  T value;  ///< coat_H0
  T area;   ///< coat_area
};

template <class T>
Coat<T> coat_of(const ScaledProblem& sp, const T& mu) {
  const SpontaneousCurvature& h = sp.p.H0;
  return {sp.load == Load::coat_H0 ? mu : T(h.coat_H0),
          sp.load == Load::coat_area ? mu : T(h.coat_area)};
}

template <class T>
T coat_H0(const SpontaneousCurvature& h, const Coat<T>& coat, const T& a, T& dH0) {
  if (h.coat_area <= 0.0) {
    dH0 = T(0.0);
    return T(h.H0);
  }
  T th, dth;  // tanh of the blending coordinate and its derivative in a
  if (h.profile == SpontaneousCurvature::Profile::area) {
    th = tanh((a - coat.area) / h.coat_width);
    dth = (1.0 - th * th) / h.coat_width;
  } else {
    // rho = sqrt(a / pi + delta^2): the radius of the flat disk of area a, kept
    // differentiable at the pole (a = 0) by delta = 1e-3 of the width; it moves the coat's
    // edge by delta^2 / (2 rho_c), below 1e-6 of the width. Negative a (a Newton iterate
    // before convergence) is read as the pole.
    const double delta = 1e-3 * h.coat_width;
    const T a_pos = value_of(a) > 0.0 ? a : T(0.0);
    const T rho = sqrt(a_pos / kPi + delta * delta);
    th = tanh((rho - sqrt(coat.area / kPi)) / h.coat_width);
    dth = (1.0 - th * th) / h.coat_width / (2.0 * kPi * rho);
  }
  dH0 = -(coat.value - h.H0) * 0.5 * dth;
  return h.H0 + (coat.value - h.H0) * 0.5 * (1.0 - th);
}

/// dy/ds (not yet times L) of the shape equations; `pole` uses the limits at r = 0.
template <class T>
void shape_rhs(const ScaledProblem& sp, const T* y, const T& mu, bool pole, T* f) {
  const Problem& P = sp.p;
  const T p = sp.load == Load::pressure ? mu : T(P.pressure);
  const T& psi = y[kPsi];
  const T& r = y[kR];
  const T& Q = y[kQ];
  const T& lr = y[kLr];
  const T& lz = y[kLz];
  T dH0;
  const T H0 = coat_H0(P.H0, coat_of(sp, mu), y[kArea], dH0);
  const T s = sin(psi), c = cos(psi);
  T sin_over_r, lz_term;
  if (pole) {
    // sin(psi)/r -> psi' and psi' = 2Q + 2H0 - psi' at the pole; lz = 0 there.
    sin_over_r = Q + H0;
    lz_term = T(0.0);
  } else {
    sin_over_r = s / r;
    lz_term = lz * c / r;
  }
  f[kPsi] = 2.0 * Q + 2.0 * H0 - sin_over_r;
  f[kR] = c;
  f[kZ] = s;
  f[kQ] = lr * sin_over_r - lz_term - 0.5 * p * r * c;
  f[kLr] = Q * Q - Q * sin_over_r + P.tension - p * r * s - 2.0 * kPi * y[kEta];
  f[kLz] = T(0.0);
  f[kArea] = 2.0 * kPi * r;
  f[kEta] = -2.0 * r * Q * dH0;
  f[kBend] = 2.0 * kPi * r * Q * Q;
  f[kVol] = kPi * r * r * s;
}

template <class T>
T hamiltonian_t(const ScaledProblem& sp, const T* y, const T& mu) {
  const Problem& P = sp.p;
  const T p = sp.load == Load::pressure ? mu : T(P.pressure);
  T dH0;
  const T H0 = coat_H0(P.H0, coat_of(sp, mu), y[kArea], dH0);
  const T s = sin(y[kPsi]), c = cos(y[kPsi]);
  const T& r = y[kR];
  const T& Q = y[kQ];
  return r * Q * Q + 2.0 * r * Q * H0 - Q * s + y[kLr] * c + y[kLz] * s - P.tension * r +
         0.5 * p * r * r * s + 2.0 * kPi * y[kEta] * r;
}

/// The three rows of one end; sign = -1 at s = 0, +1 at s = L (boundary-term orientation).
template <class T>
void end_rows(const ScaledProblem& sp, const End& e, bool inner, const T* y, const T& mu, T* g) {
  const double sign = inner ? -1.0 : 1.0;
  auto loaded = [&](Load l, std::optional<double> v) -> std::optional<T> {
    if (sp.load == l) return mu;
    if (v) return T(*v);
    return std::nullopt;
  };
  const std::optional<T> z0 = loaded(inner ? Load::inner_height : Load::outer_height, e.z);
  const std::optional<T> psi0 = loaded(inner ? Load::inner_angle : Load::outer_angle, e.psi);
  const T Fz = (inner && sp.load == Load::inner_force) ? mu : T(e.axial_force);
  if (e.kind == End::Kind::pole) {
    g[0] = y[kR];
    g[1] = y[kPsi] - *psi0;
    g[2] = z0 ? y[kZ] - *z0 : y[kLz];
    return;
  }
  g[0] = e.r ? y[kR] - *e.r
             : y[kLr] - sign * (e.radial_force / (2.0 * kPi) + e.frame_tension * y[kR]);
  g[1] = z0 ? y[kZ] - *z0 : y[kLz] - sign * Fz / (2.0 * kPi);
  g[2] = psi0 ? y[kPsi] - *psi0 : y[kR] * y[kQ] + sp.p.kG * sin(y[kPsi]);
}

template <class T>
void shape_bc(const ScaledProblem& sp, const T* ya, const T* yb, const T& mu, T* g) {
  g[0] = ya[kArea];
  g[1] = ya[kBend];
  g[2] = ya[kVol];
  g[3] = hamiltonian_t(sp, ya, mu);
  end_rows(sp, sp.p.inner, true, ya, mu, g + 4);
  // a is free at s = L (eta = 0), or held by the global area constraint, whose multiplier
  // is then eta(L).
  g[7] = sp.p.area ? yb[kArea] - *sp.p.area : yb[kEta];
  end_rows(sp, sp.p.outer, false, yb, mu, g + 8);
}

constexpr int kBcRows = 11;

}  // namespace

void spontaneous_curvature(const SpontaneousCurvature& h, double a, double& H0, double& dH0) {
  H0 = coat_H0(h, Coat<double>{h.coat_H0, h.coat_area}, a, dH0);
}

SpontaneousCurvature loaded_coat(const ScaledProblem& sp, double mu) {
  SpontaneousCurvature h = sp.p.H0;
  const Coat<double> c = coat_of(sp, mu);
  h.coat_H0 = c.value;
  h.coat_area = c.area;
  return h;
}

double hamiltonian(const ScaledProblem& sp, const Eigen::VectorXd& y, double mu) {
  return hamiltonian_t(sp, y.data(), mu);
}

BvpSystem make_shape_system(const ScaledProblem& sp) {
  BvpSystem sys;
  sys.n = kStateSize;
  sys.n_params = 2;
  const bool inner_pole = sp.p.inner.kind == End::Kind::pole;
  const bool outer_pole = sp.p.outer.kind == End::Kind::pole;
  sys.rhs = [sp, inner_pole, outer_pole](double, const Eigen::VectorXd& y, const Eigen::VectorXd& p,
                                         Where where, Eigen::VectorXd& f, Eigen::MatrixXd& fy,
                                         Eigen::MatrixXd& fp) {
    constexpr int N = kStateSize + 1;  // y and mu (L enters as a factor)
    using D = Dual<N>;
    D yd[kStateSize], fd[kStateSize];
    for (int k = 0; k < kStateSize; ++k) yd[k] = D(y[k], k);
    const D mu(p[1], kStateSize);
    const bool pole =
        (where == Where::left_end && inner_pole) || (where == Where::right_end && outer_pole);
    shape_rhs(sp, yd, mu, pole, fd);
    const double L = p[0];
    f.resize(kStateSize);
    fy.resize(kStateSize, kStateSize);
    fp.resize(kStateSize, 2);
    for (int k = 0; k < kStateSize; ++k) {
      f[k] = L * fd[k].v;
      fy.row(k) = L * fd[k].d.head<kStateSize>().transpose();
      fp(k, 0) = fd[k].v;
      fp(k, 1) = L * fd[k].d[kStateSize];
    }
  };
  sys.bc = [sp](const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, const Eigen::VectorXd& p,
                Eigen::VectorXd& g, Eigen::MatrixXd& ga, Eigen::MatrixXd& gb, Eigen::MatrixXd& gp) {
    constexpr int N = 2 * kStateSize + 1;
    using D = Dual<N>;
    D a[kStateSize], b[kStateSize], gd[kBcRows];
    for (int k = 0; k < kStateSize; ++k) {
      a[k] = D(ya[k], k);
      b[k] = D(yb[k], kStateSize + k);
    }
    const D mu(p[1], 2 * kStateSize);
    shape_bc(sp, a, b, mu, gd);
    g.resize(kBcRows);
    ga.resize(kBcRows, kStateSize);
    gb.resize(kBcRows, kStateSize);
    gp.setZero(kBcRows, 2);
    for (int i = 0; i < kBcRows; ++i) {
      g[i] = gd[i].v;
      ga.row(i) = gd[i].d.head<kStateSize>().transpose();
      gb.row(i) = gd[i].d.segment<kStateSize>(kStateSize).transpose();
      gp(i, 1) = gd[i].d[2 * kStateSize];
    }
  };
  return sys;
}

ScaledProblem scale_problem(const Problem& problem, Load load) {
  validate_problem(problem);
  ScaledProblem sp;
  sp.load = load;
  sp.kB = problem.kB;
  double ell = 0.0;
  if (problem.tension > 0.0) {
    ell = std::sqrt(problem.kB / problem.tension);
  } else {
    for (const End* e : {&problem.inner, &problem.outer})
      if (e->kind == End::Kind::rim) ell = std::max(ell, e->r.value_or(e->guess_r));
    if (ell == 0.0) ell = problem.guess_radius > 0.0 ? problem.guess_radius : 1.0;
  }
  sp.length = ell;
  const double kB = problem.kB;
  Problem& q = sp.p;
  q = problem;
  q.kB = 1.0;
  q.kG = problem.kG / kB;
  q.tension = problem.tension * ell * ell / kB;
  q.pressure = problem.pressure * ell * ell * ell / kB;
  q.H0.H0 = problem.H0.H0 * ell;
  q.H0.coat_H0 = problem.H0.coat_H0 * ell;
  q.H0.coat_area = problem.H0.coat_area / (ell * ell);
  q.H0.coat_width = problem.H0.coat_width /
                    (problem.H0.profile == SpontaneousCurvature::Profile::area ? ell * ell : ell);
  if (problem.area) q.area = *problem.area / (ell * ell);
  q.guess_radius = problem.guess_radius / ell;
  for (End* e : {&q.inner, &q.outer}) {
    if (e->r) *e->r /= ell;
    e->guess_r /= ell;
    if (e->z) *e->z /= ell;
    e->radial_force *= ell / kB;
    e->axial_force *= ell / kB;
    e->frame_tension *= ell * ell / kB;
  }
  return sp;
}

double to_scaled_load(const ScaledProblem& sp, double v) {
  switch (sp.load) {
    case Load::inner_height:
    case Load::outer_height:
      return v / sp.length;
    case Load::inner_angle:
    case Load::outer_angle:
      return v;
    case Load::inner_force:
      return v * sp.length / sp.kB;
    case Load::pressure:
      return v * std::pow(sp.length, 3) / sp.kB;
    case Load::coat_H0:
      return v * sp.length;
    case Load::coat_area:
      return v / (sp.length * sp.length);
  }
  return v;
}

double to_physical_load(const ScaledProblem& sp, double v) {
  switch (sp.load) {
    case Load::inner_height:
    case Load::outer_height:
      return v * sp.length;
    case Load::inner_angle:
    case Load::outer_angle:
      return v;
    case Load::inner_force:
      return v * sp.kB / sp.length;
    case Load::pressure:
      return v * sp.kB / std::pow(sp.length, 3);
    case Load::coat_H0:
      return v / sp.length;
    case Load::coat_area:
      return v * sp.length * sp.length;
  }
  return v;
}

double load_value(const Problem& p, Load load) {
  switch (load) {
    case Load::inner_height:
      return p.inner.z.value_or(0.0);
    case Load::outer_height:
      return p.outer.z.value_or(0.0);
    case Load::inner_angle:
      return p.inner.psi.value_or(0.0);
    case Load::outer_angle:
      return p.outer.psi.value_or(0.0);
    case Load::inner_force:
      return p.inner.axial_force;
    case Load::pressure:
      return p.pressure;
    case Load::coat_H0:
      return p.H0.coat_H0;
    case Load::coat_area:
      return p.H0.coat_area;
  }
  return 0.0;
}

Problem with_load(const Problem& p, Load load, double v) {
  Problem q = p;
  switch (load) {
    case Load::inner_height:
      q.inner.z = v;
      break;
    case Load::outer_height:
      q.outer.z = v;
      break;
    case Load::inner_angle:
      q.inner.psi = v;
      break;
    case Load::outer_angle:
      q.outer.psi = v;
      break;
    case Load::inner_force:
      q.inner.axial_force = v;
      break;
    case Load::pressure:
      q.pressure = v;
      break;
    case Load::coat_H0:
      q.H0.coat_H0 = v;
      break;
    case Load::coat_area:
      q.H0.coat_area = v;
      break;
  }
  return q;
}

}  // namespace memshell::axisymmetric

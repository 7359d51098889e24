#include "memshell/axisymmetric/solve.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "memshell/axisymmetric/mesh_refinement.h"

namespace memshell::axisymmetric {

namespace {

constexpr double kPi = std::numbers::pi;

/// Physical value = scaled value * factor (component k of the state).
Eigen::VectorXd state_factors(const ScaledProblem& sp) {
  const double l = sp.length, e = sp.kB;
  Eigen::VectorXd f(kStateSize);
  f << 1.0, l, l, e / l, e / l, e / l, l * l, e / (l * l), e, l * l * l;
  return f;
}

/// Fills the quadratures a, Eb, V of a guess by the trapezoidal rule in t.
void integrate_quadratures(BvpSolution& g) {
  const double L = g.p[0];
  g.Y(kArea, 0) = g.Y(kBend, 0) = g.Y(kVol, 0) = 0.0;
  for (int i = 1; i < g.nodes(); ++i) {
    const double h = L * (g.t[i] - g.t[i - 1]);
    auto rate = [&](int j, int k) {
      const double r = g.Y(kR, j), Q = g.Y(kQ, j);
      if (k == kArea) return 2.0 * kPi * r;
      if (k == kBend) return 2.0 * kPi * r * Q * Q;
      return kPi * r * r * std::sin(g.Y(kPsi, j));
    };
    for (int k : {kArea, kBend, kVol})
      g.Y(k, i) = g.Y(k, i - 1) + 0.5 * h * (rate(i - 1, k) + rate(i, k));
  }
}

}  // namespace

ExtraRows fix_load_row(double value) {
  return [value](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& drdx) {
    r.resize(1);
    r[0] = x[x.size() - 1] - value;
    drdx.setZero(1, x.size());
    drdx(0, x.size() - 1) = 1.0;
  };
}

BvpSolution initial_guess(const ScaledProblem& sp, int nodes) {
  const Problem& P = sp.p;
  BvpSolution g;
  g.t = Eigen::VectorXd::LinSpaced(nodes, 0.0, 1.0);
  g.Y.setZero(kStateSize, nodes);
  g.p.resize(2);
  g.p[1] = load_value(P, sp.load);  // sp.p is scaled already
  const bool ip = P.inner.kind == End::Kind::pole, op = P.outer.kind == End::Kind::pole;
  double H0, dH0;
  if (ip && op) {
    const double R = P.guess_radius > 0.0 ? P.guess_radius : 2.0 * P.tension / P.pressure;
    const double z0 = P.inner.z.value_or(0.0);
    g.p[0] = kPi * R;
    for (int i = 0; i < nodes; ++i) {
      const double psi = kPi * g.t[i];
      g.Y(kPsi, i) = psi;
      g.Y(kR, i) = R * std::sin(psi);
      g.Y(kZ, i) = z0 + R * (1.0 - std::cos(psi));
      g.Y(kArea, i) = 2.0 * kPi * R * R * (1.0 - std::cos(psi));
      spontaneous_curvature(P.H0, g.Y(kArea, i), H0, dH0);
      g.Y(kQ, i) = 1.0 / R - H0;
      g.Y(kLr, i) = 0.5 * P.pressure * R * std::sin(psi) * std::cos(psi);
    }
  } else {
    // A straight meridian between the two ends (a flat disk or annulus when both heights are
    // equal), tension in equilibrium: lr = gamma r / cos psi makes Hm = 0 with Q = H - H0.
    const double r0 = ip ? 0.0 : P.inner.r.value_or(P.inner.guess_r);
    const double r1 = op ? 0.0 : P.outer.r.value_or(P.outer.guess_r);
    const double z0 = P.inner.z.value_or(0.0), z1 = P.outer.z.value_or(z0);
    const double dr = r1 - r0, dz = z1 - z0;
    const double psi = std::atan2(dz, dr);
    g.p[0] = std::hypot(dr, dz);
    for (int i = 0; i < nodes; ++i) {
      const double r = r0 + g.t[i] * dr;
      g.Y(kPsi, i) = psi;
      g.Y(kR, i) = r;
      g.Y(kZ, i) = z0 + g.t[i] * dz;
      g.Y(kArea, i) = 2.0 * kPi * g.p[0] * (r0 * g.t[i] + 0.5 * dr * g.t[i] * g.t[i]);
      spontaneous_curvature(P.H0, g.Y(kArea, i), H0, dH0);
      g.Y(kQ, i) = (r > 0.0 ? 0.5 * std::sin(psi) / r : 0.0) - H0;
      g.Y(kLr, i) = std::abs(std::cos(psi)) > 0.1 ? P.tension * r / std::cos(psi) : 0.0;
    }
  }
  integrate_quadratures(g);
  return g;
}

BvpSolution to_scaled(const ScaledProblem& sp, const Solution& s) {
  BvpSolution b;
  const Eigen::VectorXd f = state_factors(sp);
  b.t = s.s / s.arc_length;
  b.Y = f.cwiseInverse().asDiagonal() * s.state;
  b.p.resize(2);
  b.p[0] = s.arc_length / sp.length;
  b.p[1] = 0.0;
  return b;
}

Solution to_physical(const ScaledProblem& sp, const BvpSolution& b) {
  Solution s;
  const Eigen::VectorXd f = state_factors(sp);
  s.arc_length = b.p[0] * sp.length;
  s.s = b.t * s.arc_length;
  s.state = f.asDiagonal() * b.Y;
  s.nodes = b.nodes();
  s.psi = s.state.row(kPsi).transpose();
  s.r = s.state.row(kR).transpose();
  s.z = s.state.row(kZ).transpose();
  s.H.resize(s.nodes);
  double H0, dH0, hm = 0.0;
  const SpontaneousCurvature coat = loaded_coat(sp, b.p[1]);
  for (int i = 0; i < s.nodes; ++i) {
    spontaneous_curvature(coat, b.Y(kArea, i), H0, dH0);
    s.H[i] = (b.Y(kQ, i) + H0) / sp.length;
    hm = std::max(hm, std::abs(hamiltonian(sp, b.Y.col(i), b.p[1])));
  }
  s.hamiltonian = hm;
  const int N = s.nodes - 1;
  s.area = s.state(kArea, N);
  s.volume = s.state(kVol, N);
  s.axial_force = -2.0 * kPi * s.state(kLz, 0);
  const double p =
      (sp.load == Load::pressure ? b.p[1] : sp.p.pressure) * sp.kB / std::pow(sp.length, 3);
  s.bending_energy = s.state(kBend, N);
  s.gaussian_energy = 2.0 * kPi * sp.p.kG * sp.kB * (std::cos(s.psi[0]) - std::cos(s.psi[N]));
  const double gamma = sp.p.tension * sp.kB / (sp.length * sp.length);
  s.tension_energy = gamma * s.area;
  s.tension = gamma - 2.0 * kPi * s.state(kEta, N);
  s.frame_work = 0.0;
  for (const auto& [e, i] : {std::pair{&sp.p.inner, 0}, std::pair{&sp.p.outer, N}})
    s.frame_work -= e->frame_tension * sp.kB / (sp.length * sp.length) * kPi * s.r[i] * s.r[i];
  s.pressure_work = -p * s.volume;
  s.total_energy = s.bending_energy + s.gaussian_energy + s.tension_energy + s.pressure_work;
  return s;
}

namespace {

Solution solve_from(const ScaledProblem& sp, BvpSolution guess, const SolveOptions& opt) {
  const BvpSystem sys = make_shape_system(sp);
  const double mu = guess.p[1];
  AdaptiveOptions ao;
  ao.tolerance = opt.tolerance;
  ao.max_nodes = opt.max_nodes;
  ao.newton = opt.newton;
  const AdaptiveReport rep = solve_adaptive(sys, fix_load_row(mu), ao, guess);
  Solution s = to_physical(sp, guess);
  s.converged = rep.converged;
  s.max_error = rep.max_error;
  s.newton_iterations = rep.newton_iterations;
  s.refinements = rep.refinements;
  if (!rep.converged) {
    s.reason = rep.max_error > opt.tolerance && rep.residual < 1e-6
                   ? "mesh refinement stopped above the tolerance (error " +
                         std::to_string(rep.max_error) + ")"
                   : "Newton did not converge (residual " + std::to_string(rep.residual) + ")";
  }
  return s;
}

}  // namespace

Solution solve_axisymmetric(const Problem& problem, const SolveOptions& opt) {
  const ScaledProblem sp = scale_problem(problem, Load::pressure);
  return solve_from(sp, initial_guess(sp, std::max(opt.initial_nodes, 3)), opt);
}

Solution solve_axisymmetric(const Problem& problem, const Solution& start,
                            const SolveOptions& opt) {
  const ScaledProblem sp = scale_problem(problem, Load::pressure);
  BvpSolution g = to_scaled(sp, start);
  g.p[1] = sp.p.pressure;
  return solve_from(sp, g, opt);
}

double radius_at_height(const Solution& s, double z) {
  for (int i = 0; i + 1 < s.nodes; ++i) {
    const double a = s.z[i] - z, b = s.z[i + 1] - z;
    if (a == 0.0) return s.r[i];
    if ((a < 0.0) != (b < 0.0)) {
      const double w = a / (a - b);
      return (1.0 - w) * s.r[i] + w * s.r[i + 1];
    }
  }
  return std::nan("");
}

}  // namespace memshell::axisymmetric

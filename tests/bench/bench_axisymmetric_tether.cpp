// The axisymmetric tether force-extension curve, timed: the 3D tube-pulling case's geometry
// (kB = 20 pN nm (kB = 2 kappa), gamma = 0.1 pN/nm, clamped rim at 30 nm, a rigid patch of
// radius 5 nm = 0.71 R0 pulled to 70 nm = 9.9 R0) by pseudo-arc-length continuation in the
// tip height, about 40 points, at three collocation tolerances. Besides the time it reports
// what docs/tutorials/tether.md compares with the 3D runs: the force maximum (located
// between the points by locate_force_maximum), the undershoot, the force at 9.9 R0 and the
// tube radius over the band [3 R0, L - 3 R0].
//   build/release/tests/bench/bench_axisymmetric_tether --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "memshell/axisymmetric/continuation.h"
#include "memshell/axisymmetric/measures.h"

namespace {

using namespace memshell::axisymmetric;

constexpr double kB = 20.0, kGamma = 0.1;
const double f0 = 2.0 * std::numbers::pi * std::sqrt(kB * kGamma);
const double R0 = 0.5 * std::sqrt(kB / kGamma);

/// hinged: the patch edge holds position only (slope free, zero moment) instead of clamped.
Problem tether(double patch, bool hinged) {
  Problem p;
  p.kB = kB;
  p.tension = kGamma;
  p.inner.r = patch;
  if (!hinged) p.inner.psi = 0.0;
  p.inner.z = 0.0;
  p.outer.r = 30.0;
  p.outer.z = 0.0;
  p.outer.psi = 0.0;
  return p;
}

ContinuationOptions curve_options(double tol) {
  ContinuationOptions o;
  o.start = 0.0;
  o.stop = 70.0;
  o.step = 0.22;  // scaled arc length: about 40 points to 9.9 R0
  o.adaptive_step = false;
  o.keep_solutions = true;
  o.solve.tolerance = tol;
  return o;
}

void BM_TetherCurve(benchmark::State& state) {
  const double tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  const double patch = 0.1 * static_cast<double>(state.range(1));
  const bool hinged = state.range(2) != 0;
  Curve c;
  for (auto _ : state) {
    c = trace_load(tether(patch, hinged), Load::inner_height, curve_options(tol));
    benchmark::DoNotOptimize(c.points.data());
  }
  SolveOptions so;
  so.tolerance = tol;
  const ForceMaximum m = locate_force_maximum(tether(patch, hinged), c, so);
  double under = 1e300, under_at = 0.0;
  for (const CurvePoint& q : c.points)
    if (q.inner_height > m.height && q.axial_force < under) {
      under = q.axial_force;
      under_at = q.inner_height;
    }
  const Solution& s = c.last;
  state.counters["patch_R0"] = patch / R0;
  state.counters["hinged"] = hinged ? 1.0 : 0.0;
  state.counters["points"] = static_cast<double>(c.points.size());
  state.counters["reached"] = c.reached_stop ? 1.0 : 0.0;
  state.counters["peak_f0"] = m.converged ? m.force / f0 : std::nan("");
  state.counters["peak_at_R0"] = m.height / R0;
  state.counters["undershoot_f0"] = under / f0;
  state.counters["end_f0"] = s.axial_force / f0;
  state.counters["end_L_R0"] = s.z[0] / R0;
  state.counters["band_R_R0"] = mean_radius(s, 3.0 * R0, s.z[0] - 3.0 * R0) / R0;
  state.counters["nodes"] = s.nodes;
  // The counters table rounds to six digits; the self-convergence needs more.
  std::fprintf(
      stderr,
      "tol %.0e patch %.2f R0 %s: peak %.7f f0 at %.5f R0 (%d solves), lowest sampled after it "
      "%.5f f0 at %.2f R0, at %.2f R0: %.8f f0, band radius %.6f R0, %zu points, %d nodes\n",
      tol, patch / R0, hinged ? "hinged" : "clamped", m.force / f0, m.height / R0, m.solves,
      under / f0, under_at / R0, s.z[0] / R0, s.axial_force / f0,
      mean_radius(s, 3.0 * R0, s.z[0] - 3.0 * R0) / R0, c.points.size(), s.nodes);
}
// {tolerance exponent, patch radius in 0.1 nm, hinged}: the 3D case's 5 nm patch at three
// tolerances; the 3 nm (0.42 R0) patch of the first 3D trial; the 5 nm patch hinged.
BENCHMARK(BM_TetherCurve)
    ->Args({4, 50, 0})
    ->Args({5, 50, 0})
    ->Args({6, 50, 0})
    ->Args({6, 30, 0})
    ->Args({6, 50, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

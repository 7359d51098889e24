// The Piezo1 footprint in 1D: the annulus of the 3D case (kB = 30 pN nm (kB = 2 kappa),
// dome edge a = 11 nm held at z = 0 and turned to 70 degrees, outer rim R = 200 nm free in z
// with free slope: the roller), by pseudo-arc-length continuation in the rim angle, at the
// paper's four tensions and three collocation tolerances. Prints u(a) = z(a) - z(R) and the
// footprint radius (u = 0.1 u(a)), the numbers docs/tutorials/piezo.md reports in 3D.
//   build/release/tests/bench/bench_axisymmetric_piezo --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "memshell/axisymmetric/continuation.h"
#include "memshell/axisymmetric/measures.h"

namespace {

using namespace memshell::axisymmetric;

void BM_PiezoFootprint(benchmark::State& state) {
  const double gamma = std::array<double, 4>{1.0, 0.1, 0.05, 0.01}[state.range(0)];
  const double tol = std::pow(10.0, -static_cast<double>(state.range(1)));
  const double phi = static_cast<double>(state.range(2)) * std::numbers::pi / 180.0;
  Problem p;
  p.kB = 30.0;
  p.tension = gamma;
  p.inner.r = 11.0;
  p.inner.z = 0.0;
  p.inner.psi = 0.0;
  p.outer.r = 200.0;
  ContinuationOptions o;
  o.start = 0.0;
  o.stop = -phi;  // psi = -phi: the membrane falls away from the dome
  o.solve.tolerance = tol;
  Curve c;
  for (auto _ : state) {
    c = trace_load(p, Load::inner_angle, o);
    benchmark::DoNotOptimize(c.points.data());
  }
  const Solution& s = c.last;
  const double u = s.z[0] - s.z[s.nodes - 1];
  state.counters["u_a"] = u;
  state.counters["footprint"] = footprint_radius(s, 0.1);
  state.counters["points"] = static_cast<double>(c.points.size());
  state.counters["nodes"] = s.nodes;
  std::fprintf(stderr,
               "gamma %.2f phi %.0f deg tol %.0e: u(a) = %.6f nm, footprint %.5f nm, %zu points, "
               "%d nodes%s\n",
               gamma, phi * 180.0 / std::numbers::pi, tol, u, footprint_radius(s, 0.1),
               c.points.size(), s.nodes, c.reached_stop ? "" : " (stopped early)");
}
// {tension index, tolerance exponent, angle in degrees}
BENCHMARK(BM_PiezoFootprint)
    ->ArgsProduct({{0, 1, 2, 3}, {4, 5, 6}, {70}})
    ->ArgsProduct({{0, 1, 2, 3}, {6}, {5}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

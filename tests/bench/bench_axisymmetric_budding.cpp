// Coat-driven budding, case (ii) in 1D (cases/budding_h0.toml: disk R = 400 nm, kB = 320 pN nm
// (kB = 2 kappa), gamma = 0.002 pN/nm, the rim sliding in under the frame tension, the disk's
// area held, a coat of radius 80 nm with a tanh edge of width w): the symmetric branch followed
// by pseudo-arc-length continuation in the coat's H0: w = 10 nm (the case file) at three
// collocation tolerances, w = 20 nm (the 3D tests' coarse meshes) at one, to where its neck
// pinches off. Prints the limit points of H0 (folds) and the narrowest neck with the H0 where it
// occurs (a parabola through the three narrowest sampled points).
//   build/release/tests/bench/bench_axisymmetric_budding --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "memshell/axisymmetric/continuation.h"

namespace {

using namespace memshell::axisymmetric;
constexpr double kPi = std::numbers::pi;

Problem budding(double width) {
  Problem p;
  p.kB = 320.0;
  p.H0.coat_area = kPi * 80.0 * 80.0;
  p.H0.coat_width = width;
  p.H0.profile = SpontaneousCurvature::Profile::radius;
  p.inner.kind = End::Kind::pole;
  p.inner.psi = 0.0;
  p.outer.guess_r = 400.0;
  p.outer.z = 0.0;
  p.outer.psi = 0.0;
  p.outer.frame_tension = 0.002;
  p.area = kPi * 400.0 * 400.0;
  return p;
}

// The neck: the narrowest circle beyond the bud's widest one (walking out from the pole);
// infinite while the bud has no equator (r rises monotonically).
double neck_radius(const Solution& s) {
  int k = 1;
  while (k + 1 < s.nodes && s.r[k + 1] >= s.r[k]) ++k;
  if (k + 1 >= s.nodes) return INFINITY;
  double neck = INFINITY;
  for (int j = k; j < s.nodes; ++j) neck = std::min(neck, s.r[j]);
  return neck;
}

void BM_BuddingBranch(benchmark::State& state) {
  const double width = static_cast<double>(state.range(0));
  const double tol = std::pow(10.0, -static_cast<double>(state.range(1)));
  const double stop = 1e-4 * static_cast<double>(state.range(2));
  ContinuationOptions o;
  o.start = 0.0;
  o.stop = -stop;  // the 1D normal: H0 changes sign
  o.solve.tolerance = tol;
  o.max_step = 2.0;
  o.max_points = 600;
  o.keep_solutions = true;
  Curve c;
  for (auto _ : state) {
    c = trace_load(budding(width), Load::coat_H0, o);
    benchmark::DoNotOptimize(c.points.data());
  }
  std::vector<double> neck;
  for (const auto& s : c.solutions) neck.push_back(neck_radius(s));
  const auto i = static_cast<std::size_t>(std::min_element(neck.begin(), neck.end()) - neck.begin());
  double h_min = -c.points[i].load, n_min = neck[i];
  if (i > 0 && i + 1 < neck.size()) {  // vertex of the parabola through the three points
    const double x0 = -c.points[i - 1].load, x1 = h_min, x2 = -c.points[i + 1].load;
    const double y0 = neck[i - 1], y1 = n_min, y2 = neck[i + 1];
    const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    const double b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    if (a > 0.0) {
      h_min = -b / (2.0 * a);
      n_min = y1 - a * (x1 - h_min) * (x1 - h_min);
    }
  }
  state.counters["limit_points"] = static_cast<double>(c.limit_points.size());
  state.counters["neck_min"] = n_min;
  state.counters["H0_at_neck_min"] = h_min;
  state.counters["points"] = static_cast<double>(c.points.size());
  std::fprintf(stderr, "w %.0f nm tol %.0e: %zu points to H0 = %.5f%s, %zu limit point(s)", width,
               tol, c.points.size(), -c.points.back().load, c.reached_stop ? "" : " (stopped)",
               c.limit_points.size());
  for (int k : c.limit_points)
    std::fprintf(stderr, " [H0 %.6f, bud %.3f nm]", -c.points[k].load, c.solutions[k].z[0]);
  std::fprintf(stderr, "; narrowest neck %.4f nm at H0 = %.6f (bud %.3f nm)%s\n", n_min, h_min,
               c.solutions[i].z[0], c.reason.empty() ? "" : (", " + c.reason).c_str());
}
// {coat edge width (nm), tolerance exponent, last H0 in 1e-4 /nm}
BENCHMARK(BM_BuddingBranch)
    ->ArgsProduct({{10}, {4, 5, 6}, {320}})
    ->ArgsProduct({{20}, {4}, {400}})  // to the pinch-off near 0.0398: 600 points, minutes
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
BENCHMARK_MAIN();

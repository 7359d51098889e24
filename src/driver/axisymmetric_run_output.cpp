#include "memshell/driver/axisymmetric_run_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "memshell/axisymmetric/measures.h"
#include "memshell/axisymmetric/shape_equations.h"
#include "memshell/output/vtk_writer.h"

namespace memshell::driver {

using scene::AxisymmetricCase;
using scene::AxisymmetricMeasure;

namespace {

namespace ax = axisymmetric;

constexpr int kSegments = 48;         // around the axis in the written surface
constexpr int kMeridianPoints = 161;  // at most, sampled from the collocation mesh

double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

// The 3D coat_area measure, int (H0 - H0_out)/(H0_in - H0_out) dA over the current surface:
// the coat moves with the area coordinate, so this is the same integral over a in [0, A]
// (Simpson's rule on 4096 intervals: the tanh edge is resolved to well below 1e-8).
double coat_area(const ax::SpontaneousCurvature& h, double area) {
  if (h.coat_H0 == h.H0 || h.coat_area <= 0.0) return 0.0;
  constexpr int n = 4096;
  double sum = 0.0, H0, dH0;
  for (int i = 0; i <= n; ++i) {
    ax::spontaneous_curvature(h, area * i / n, H0, dH0);
    sum += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * (H0 - h.H0) / (h.coat_H0 - h.H0);
  }
  return sum * area / (3.0 * n);
}

// The 1D mean curvature has the meridian's normal, -z on a flat disk; the cases' normal is +z.
double case_H(const ax::Solution& s, Eigen::Index i) { return -s.H[i]; }

double measure_value(const AxisymmetricMeasure& m, const ax::Problem& p, const ax::Solution& s) {
  using K = AxisymmetricMeasure::Kind;
  const Eigen::Index last = s.z.size() - 1;
  switch (m.kind) {
    case K::inner_height:
      return s.z[0];
    case K::outer_height:
      return s.z[last];
    case K::inner_force:
      return s.axial_force + 0.0;  // (+ 0.0: no "-0" in the files)
    case K::outer_force:
      return 0.0 - s.axial_force;
    case K::tube_radius: {
      // The band of the 3D measure: from above_base over the base plane z = 0 to below_tip
      // under the highest point; an empty band gives 0, as there.
      const double lo = m.above_base, hi = s.z.maxCoeff() - m.below_tip;
      return hi > lo ? finite_or_zero(ax::mean_radius(s, lo, hi)) : 0.0;
    }
    case K::footprint:
      return finite_or_zero(ax::footprint_radius(s, m.fraction));
    case K::zero:
      return 0.0;
    case K::area:
      return s.area + std::numbers::pi * m.cap_radius * m.cap_radius;
    case K::coat_area:
      return coat_area(p.H0, s.area);
    case K::max_H:
      return 0.0 - s.H.minCoeff();  // (0.0 -: no "-0" in the files)
    case K::min_H:
      return 0.0 - s.H.maxCoeff();
  }
  return 0.0;
}

}  // namespace

output::StepRecord axisymmetric_step_record(const AxisymmetricCase& a, int step, double parameter,
                                            double load, const ax::Solution& s) {
  output::StepRecord r;
  r.step = step;
  r.parameter = parameter;
  // The displaced patch is part of the membrane in the 3D case: flat, so it adds its area,
  // its tension energy and kB H0^2 per area to the meridian's.
  const double cap = std::numbers::pi * a.cap_radius * a.cap_radius;
  const double cap_bending = a.problem.kB * a.problem.H0.H0 * a.problem.H0.H0 * cap;
  r.energy.bending = s.bending_energy + cap_bending;
  r.energy.gaussian = s.gaussian_energy;
  // A sliding rim's frame tension does the work -gamma pi r^2 (the 3D frame_tension term).
  r.energy.tension = s.tension_energy + a.problem.tension * cap + s.frame_work;
  r.energy.constraint = 0.0;
  r.energy.total = s.total_energy + cap_bending + a.problem.tension * cap + s.frame_work;
  r.area = s.area + cap;
  r.residual = s.max_error;
  r.newton_iterations = s.newton_iterations;
  const ax::Problem p = ax::with_load(a.problem, a.load, load);
  for (const auto& m : a.measures) r.measures.emplace_back(m.name, measure_value(m, p, s));
  return r;
}

// The meridian revolved about z: kMeridianPoints rings (or the mesh's own points if fewer)
// of kSegments points, with H and the meridian's tangent angle psi as point fields.
void write_axisymmetric_surface(const std::filesystem::path& file, const ax::Solution& s,
                                bool cap) {
  const Eigen::Index n = s.r.size();
  std::vector<Eigen::Index> rows;
  const Eigen::Index m = std::min<Eigen::Index>(n, kMeridianPoints);
  for (Eigen::Index i = 0; i < m; ++i) rows.push_back(m == 1 ? 0 : (i * (n - 1)) / (m - 1));
  const Eigen::Index ring_points = static_cast<Eigen::Index>(rows.size()) * kSegments;
  Eigen::MatrixX3d points(ring_points + (cap ? 1 : 0), 3);
  output::VtkField H{"H", 1, {}}, psi{"psi", 1, {}};
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int j = 0; j < kSegments; ++j) {
      const double t = 2.0 * std::numbers::pi * j / kSegments;
      const Eigen::Index p = static_cast<Eigen::Index>(i) * kSegments + j;
      points.row(p) << s.r[rows[i]] * std::cos(t), s.r[rows[i]] * std::sin(t), s.z[rows[i]];
      H.values.push_back(case_H(s, rows[i]));
      psi.values.push_back(s.psi[rows[i]]);
    }
  std::vector<std::array<int, 3>> triangles;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i)
    for (int j = 0; j < kSegments; ++j) {
      const int a = static_cast<int>(i) * kSegments + j;
      const int b = static_cast<int>(i) * kSegments + (j + 1) % kSegments;
      // Counter-clockwise seen from +z: the normal of the flat disk is +z, as in the cases.
      triangles.push_back({a, a + kSegments, b});
      triangles.push_back({b, a + kSegments, b + kSegments});
    }
  if (cap) {  // the flat patch inside the inner rim, a fan about its centre
    const int c = static_cast<int>(ring_points);
    points.row(c) << 0.0, 0.0, s.z[0];
    H.values.push_back(case_H(s, 0));
    psi.values.push_back(0.0);
    for (int j = 0; j < kSegments; ++j) triangles.push_back({c, j, (j + 1) % kSegments});
  }
  output::write_vtp(file, points, triangles, {H, psi});
}

}  // namespace memshell::driver

// [[measure]] type = "coat_area": the area of the spontaneous-curvature coat on the CURRENT
// surface (nm^2). The H0 field lives on the reference (material) quadrature points, and
// nothing in an open patch with a reservoir tension holds the local area (no J = 1
// constraint), so the coat can stretch or shrink as the membrane flows; this measures how
// much (docs/cases/budding.md). Indicator (H0 - min)/(max - min) over the quadrature points:
// 1 inside a disk_tanh coat far from its edge, 0 far outside.
#include <algorithm>

#include "memshell/core/error.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest&) {
  const std::vector<double>& h0 = in.H0();
  if (h0.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(h0.begin(), h0.end());
  if (!(*hi > *lo)) return 0.0;
  const double a = *lo, span = *hi - *lo;
  const auto& surf = in.surface();
  double area = 0.0;
  std::size_t k = 0;
  for (const auto& e : surf.elements()) {
    const Eigen::MatrixX3d pts = surf.element_points(e);
    for (int q = 0; q < e.quadrature_count(); ++q, ++k) {
      const auto sp = discretisation::surface_point(discretisation::make_jet<double>(pts, e.at(q)));
      area += (h0[k] - a) / span * sp.area_element * e.weights[q];
    }
  }
  MEMSHELL_ASSERT(k == h0.size(), "coat_area: one H0 per surface quadrature point");
  return area;
}

}  // namespace

MeasureKind coat_area_measure() {
  return {.type = "coat_area",
          .help = "area of the spontaneous-curvature coat in the current configuration, "
                  "∫ (H0 − H0_min)/(H0_max − H0_min) dA over the quadrature points, nm²; 0 "
                  "for a constant H0",
          .evaluate = evaluate};
}

}  // namespace memshell::measures

// [[measure]] type = "delta_h_median": the budding study's symmetry-breaking indicator
// (delta_h_median.h) on the input vertices' limit points, heights = the displacement
// `component` (default z).
#include "memshell/measures/delta_h_median.h"
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest& r) {
  const Eigen::VectorXd& H = in.vertex_mean_curvature();
  Eigen::VectorXd u(in.limit_positions().rows());
  for (Eigen::Index i = 0; i < u.size(); ++i)
    u[i] = vertex_displacement(in, static_cast<int>(i), r.component);
  return delta_h_median(in.mesh(), u, H).value;
}

}  // namespace

MeasureKind delta_h_median_measure() {
  return {.type = "delta_h_median",
          .help = "the paper's symmetry-breaking indicator Δh_med: range of H on 20 cuts at "
                  "heights of the displacement `component`, median; 0 when axisymmetric",
          .uses_component = true,
          .evaluate = evaluate};
}

}  // namespace memshell::measures

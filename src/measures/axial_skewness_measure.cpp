// [[measure]] type = "axial_skewness": <s^3> / <s^2>^(3/2) of the limit points' coordinate s
// along the long axis of their gyration tensor (oriented so that its largest component is
// positive): 0 for an up-down symmetric (prolate) shape, nonzero for a pear (the
// prolate-pear order parameter, docs/stability.md).
#include <cmath>

#include <Eigen/Eigenvalues>

#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest&) {
  const Gyration g = gyration(in.limit_positions());
  Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(g.tensor).eigenvectors().col(2);
  Eigen::Index imax = 0;
  e.cwiseAbs().maxCoeff(&imax);
  if (e[imax] < 0.0) e = -e;
  const Eigen::VectorXd sv = g.centred * e;
  const double m2 = sv.array().square().mean(), m3 = sv.array().cube().mean();
  return m2 > 0.0 ? m3 / std::pow(m2, 1.5) : 0.0;
}

}  // namespace

MeasureKind axial_skewness_measure() {
  return {.type = "axial_skewness",
          .help = "skewness <s³>/<s²>^{3/2} of the limit vertices along the long principal "
                  "axis: 0 when up-down symmetric, nonzero for a pear",
          .evaluate = evaluate};
}

}  // namespace memshell::measures

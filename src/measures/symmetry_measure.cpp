// [[measure]] type = "symmetry": 1 - (smallest / largest eigenvalue of the gyration tensor
// of the limit points): 0 for a sphere, > 0 for prolate or oblate shapes.
#include <Eigen/Eigenvalues>

#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest&) {
  const Eigen::MatrixX3d& limit = in.limit_positions();
  const Eigen::RowVector3d c = limit.colwise().mean();
  const Eigen::MatrixX3d d = limit.rowwise() - c;
  const Eigen::Matrix3d G = d.transpose() * d / static_cast<double>(d.rows());
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(G).eigenvalues();
  return ev[2] > 0.0 ? 1.0 - ev[0] / ev[2] : 0.0;
}

}  // namespace

MeasureKind symmetry_measure() {
  return {.type = "symmetry",
          .help = "deviation from axisymmetry: 1 − smallest/largest eigenvalue of the "
                  "gyration tensor of the limit points, 0 for a sphere",
          .evaluate = evaluate};
}

}  // namespace memshell::measures

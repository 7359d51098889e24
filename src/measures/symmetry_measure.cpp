// [[measure]] type = "symmetry": 1 - (smallest / largest eigenvalue of the gyration tensor
// of the limit points): 0 for a sphere, > 0 for prolate or oblate shapes.
#include <Eigen/Eigenvalues>

#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest&) {
  const Eigen::Matrix3d G = gyration(in.limit_positions()).tensor;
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

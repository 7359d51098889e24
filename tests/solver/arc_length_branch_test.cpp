// Branch switching in pseudo-arc-length continuation (ArcLengthContinuation::switch_branch)
// on a column that buckles sideways: a pitchfork whose critical point is known in closed
// form, so the switch can be started exactly there and every point of the new branch checked
// against the column's own equilibrium equations (not the assembler's).
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "assembly/toy_terms.h"
#include "memshell/solver/arc_length.h"

namespace memshell::solver {
namespace {

using assembly::Assembler;
using assembly::FixedDof;
using assembly::State;
using discretisation::ControlId;

// Base A = (0, 0, 0), top C = (0, 0, 1) free in x and z (y held), side anchors
// D1 = (-1, 0, 1) and D2 = (1, 0, 1). Two spring triangles (A, C, D1) and (A, D2, C)
// (toy SpringTerm, rest lengths those of the start: |AC| = |CD| = 1; A-C is in both, so the
// column is a spring of stiffness 2k), a dead load p pushing C down. The mirror x -> -x is a
// symmetry, so x_C = 0 is an equilibrium path; on it, at height w, with l = |CD| =
// sqrt(1 + (1 - w)^2):
//     p(w) = 2k (1 - w) (1 + (l - 1)/l)                      (vertical equilibrium)
//     E_xx(w) = 2k (w - 1)/w + 2k [1/l^2 + (l - 1)/l (1 - 1/l^2)]
// (Hessian block of a spring: k [u u^T + (l - L)/l (I - u u^T)]). The column is stable
// while E_xx > 0 and buckles sideways where E_xx(w*) = 0: a pitchfork at p* = p(w*)
// (E_xz = 0 on the path by the mirror symmetry).
struct Column {
  static constexpr double k = 1.0;
  Eigen::MatrixX3d x0 = Eigen::MatrixX3d::Zero(4, 3);
  toy::SpringTerm springs{k, 1.0};
  toy::LoadTerm load{Eigen::Vector3d::Zero()};
  std::unique_ptr<Assembler> assembler;
  Column() {
    x0 << 0.0, 0.0, 0.0,  // A
        0.0, 0.0, 1.0,    // C
        -1.0, 0.0, 1.0,   // D1
        1.0, 0.0, 1.0;    // D2
    std::vector<FixedDof> fixed;
    for (int v : {0, 2, 3})
      for (int c = 0; c < 3; ++c) fixed.push_back({ControlId(v), c, x0(v, c)});
    fixed.push_back({ControlId(1), 1, 0.0});
    assembler = std::make_unique<Assembler>(
        4,
        std::vector<discretisation::ElementBasis>{toy::linear_triangle(0, 1, 2, 0),
                                                  toy::linear_triangle(0, 3, 1, 1)},
        std::vector<discretisation::ElementBasis>{},
        std::vector<assembly::TermBinding>{{&springs, std::nullopt}, {&load, std::nullopt}},
        fixed);
  }
  // LoadTerm lumps f/3 on each control point of each element: C is in both, so f = -1.5 p z
  // puts -p z on C.
  SetParameter setter() {
    return [this](double p, State&) { load.set_force(Eigen::Vector3d(0.0, 0.0, -1.5 * p)); };
  }
  static double side(double w) { return std::sqrt(1.0 + (1.0 - w) * (1.0 - w)); }
  static double path_load(double w) {
    const double l = side(w);
    return 2.0 * k * (1.0 - w) * (1.0 + (l - 1.0) / l);
  }
  static double lateral_stiffness(double w) {
    const double l = side(w);
    return 2.0 * k * (w - 1.0) / w + 2.0 * k * (1.0 / (l * l) + (l - 1.0) / l * (1.0 - 1.0 / (l * l)));
  }
  /// w* by bisection on E_xx (positive at w = 1, negative as w -> 0).
  static double critical_height() {
    double lo = 0.05, hi = 1.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (lateral_stiffness(mid) > 0.0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  }
  /// The gradient of the column's energy at C = (x, 0, z) under load p, from the springs
  /// directly: sum over springs of k (l - 1) u (A-C twice) plus (0, 0, p).
  static Eigen::Vector2d gradient(double x, double z, double p) {
    const Eigen::Vector3d c(x, 0.0, z);
    Eigen::Vector3d g(0.0, 0.0, p);
    for (const auto& [end, times] : {std::pair{Eigen::Vector3d(0, 0, 0), 2.0},
                                     std::pair{Eigen::Vector3d(-1, 0, 1), 1.0},
                                     std::pair{Eigen::Vector3d(1, 0, 1), 1.0}}) {
      const Eigen::Vector3d d = c - end;
      const double l = d.norm();
      g += times * k * (l - 1.0) * d / l;
    }
    return {g.x(), g.z()};
  }
};

ArcLengthOptions column_options() {
  ArcLengthOptions o;
  o.start = 0.0;
  o.end = 2.0 * Column::path_load(Column::critical_height());
  o.initial_step = 0.05;
  o.max_step = 0.05;
  o.min_step = 1e-6;
  return o;
}

TEST(ArcLengthSwitch, ColumnLeavesTheExactCriticalPointOntoTheBuckledBranch) {
  Column t;
  const double w_star = Column::critical_height(), p_star = Column::path_load(w_star);
  ASSERT_GT(w_star, 0.1);
  ASSERT_LT(w_star, 0.99);
  NewtonSolver newton(*t.assembler);
  ArcLengthContinuation arc(newton, column_options(), t.setter());
  State s = t.assembler->make_state(t.x0);
  ArcLengthPoint pt;
  ASSERT_TRUE(arc.start(s, pt)) << arc.message();

  // The symmetric path up to the crossing: exact, x = 0, stable below p*, one negative above.
  int crossing = -1;
  for (int i = 0; i < 200 && crossing < 0; ++i) {
    ASSERT_TRUE(arc.next(s, pt)) << arc.message();
    EXPECT_EQ(s.x(1, 0), 0.0) << "point " << i;
    EXPECT_NEAR(pt.parameter, Column::path_load(s.x(1, 2)), 1e-9) << "point " << i;
    if (pt.parameter > p_star) {
      EXPECT_EQ(pt.newton.inertia.negative, 1) << "point " << i;
      crossing = i;
    } else {
      EXPECT_EQ(pt.newton.inertia.negative, 0) << "point " << i;
    }
  }
  ASSERT_GE(crossing, 0);

  // Switch at the exact critical point along the buckling mode e_x.
  State critical = s;
  critical.x.row(1) << 0.0, 0.0, w_star;
  Eigen::MatrixX3d ex = Eigen::MatrixX3d::Zero(4, 3);
  ex(1, 0) = 1.0;
  const Eigen::VectorXd mode = t.assembler->gather_free(ex);
  arc.switch_branch(critical, p_star, mode, Eigen::VectorXd(), 0.02);
  s = critical;
  double previous_x = 0.0;
  std::vector<double> p_branch, x_branch;
  for (int i = 0; i < 12; ++i) {
    ASSERT_TRUE(arc.next(s, pt)) << "branch point " << i << ": " << arc.message();
    const double x = s.x(1, 0), z = s.x(1, 2);
    // An equilibrium of the column, off the symmetric path, moving away from it.
    EXPECT_LT(Column::gradient(x, z, pt.parameter).norm(), 1e-9) << "branch point " << i;
    EXPECT_GT(x, previous_x) << "branch point " << i;
    previous_x = x;
    p_branch.push_back(pt.parameter);
    x_branch.push_back(x);
    // Subcritical (the load falls as the column buckles): one unstable mode on the branch.
    EXPECT_EQ(pt.newton.inertia.negative, 1) << "branch point " << i;
  }
  EXPECT_GT(previous_x, 0.1);
  // It leaves from p*: the pitchfork law p* - p = c x^2 near the critical point (measured
  // c = 2.04 at x = 0.010, 0.025, 0.047), the same c to 2 % over the first three points.
  std::vector<double> c;
  for (int i = 0; i < 3; ++i) c.push_back((p_star - p_branch[i]) / (x_branch[i] * x_branch[i]));
  EXPECT_GT(c[0], 0.0);
  for (int i = 1; i < 3; ++i) EXPECT_NEAR(c[i], c[0], 0.02 * c[0]) << "point " << i;
}

TEST(ArcLengthSwitch, RejectsAModeThatIsNotAFreeDofVector) {
  Column t;
  NewtonSolver newton(*t.assembler);
  ArcLengthContinuation arc(newton, column_options(), t.setter());
  State s = t.assembler->make_state(t.x0);
  ArcLengthPoint pt;
  ASSERT_TRUE(arc.start(s, pt));
  EXPECT_THROW(arc.switch_branch(s, 0.0, Eigen::VectorXd::Zero(2), Eigen::VectorXd(), 0.1),
               std::invalid_argument);
  EXPECT_THROW(arc.switch_branch(s, 0.0, Eigen::VectorXd::Ones(5), Eigen::VectorXd(), 0.1),
               std::invalid_argument);
}

}  // namespace
}  // namespace memshell::solver

// Element kernels of the pointwise physics terms: energy, gradient and Hessian of one Loop
// element (regular patch, 12 controls, and a valence-5 patch, 11 controls; the default
// 6-point triangle rule), for bending, tension, shear stabilisation and volume. These are
// what one Newton assembly spends almost all its time in (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include <Eigen/Dense>

#include "memshell/discretisation/element_basis.h"
#include "memshell/discretisation/loop_basis.h"
#include "memshell/discretisation/quadrature.h"
#include "memshell/physics/bending.h"
#include "memshell/physics/shear_stabilisation.h"
#include "memshell/physics/tension.h"
#include "memshell/physics/volume.h"

#include "physics/loop_patch.h"

namespace {

using namespace memshell;

std::unique_ptr<physics::Term> make_term(int which) {
  switch (which) {
    case 0:
      return std::make_unique<physics::BendingTerm>(physics::QuadratureField(2.0),
                                                    physics::QuadratureField(0.3));
    case 1:
      return std::make_unique<physics::TensionTerm>(0.5);
    case 2:
      return std::make_unique<physics::ShearStabilisationTerm>(0.1);
    default:
      return std::make_unique<physics::VolumeTerm>();
  }
}

enum Kind { energy = 0, gradient = 1, hessian = 2 };

/// range(0): term (0 bending, 1 tension, 2 shear stabilisation, 3 volume);
/// range(1): valence (6 regular, 5); range(2): 0 energy, 1 gradient, 2 Hessian.
void BM_ElementKernel(benchmark::State& state) {
  const auto term = make_term(static_cast<int>(state.range(0)));
  const int valence = static_cast<int>(state.range(1));
  const auto kind = static_cast<Kind>(state.range(2));
  const auto basis = physics::testing::loop_patch_basis(valence);
  const Eigen::MatrixX3d X = physics::testing::loop_patch_points(valence);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  Eigen::MatrixX3d x = X;
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += u(rng);
  const physics::ElementState e{basis, x, X, 0};
  const Eigen::Index m = 3 * x.rows();
  Eigen::VectorXd g(m);
  Eigen::MatrixXd h(m, m);
  for (auto _ : state) {
    switch (kind) {
      case energy:
        benchmark::DoNotOptimize(term->energy(e));
        break;
      case gradient:
        term->gradient(e, g);
        benchmark::DoNotOptimize(g.data());
        break;
      case hessian:
        term->hessian(e, h);
        benchmark::DoNotOptimize(h.data());
        break;
    }
    benchmark::ClobberMemory();
  }
  state.SetLabel(term->name() + (valence == 6 ? " regular " : " valence-5 ") +
                 (kind == energy     ? "energy"
                  : kind == gradient ? "gradient"
                                     : "hessian"));
}

BENCHMARK(BM_ElementKernel)
    ->ArgsProduct({{0, 1, 2, 3}, {6, 5}, {0, 1, 2}})
    ->ArgNames({"term", "valence", "kind"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

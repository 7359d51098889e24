// Terms on whole Loop surfaces built by the discretisation from generated meshes: FD tests
// on real regular / irregular elements and real rim edges, and the physical invariants
// (Gauss-Bonnet, sphere bending energy 4 pi kB, rim length).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "memshell/discretisation/loop_surface.h"
#include "memshell/mesh/generators.h"
#include "memshell/physics/area.h"
#include "memshell/physics/bending.h"
#include "memshell/physics/gaussian.h"
#include "memshell/physics/position_penalty.h"
#include "memshell/physics/slope_penalty.h"
#include "memshell/physics/volume.h"
#include "rim_length.h"
#include "synthetic_element.h"

namespace memshell::physics {
namespace {

constexpr double pi = std::numbers::pi;

/// Sum of a term's energy over a domain, and its assembled gradient (n_control x 3).
double total(const Term& t, const discretisation::LoopSurface& s,
             const std::vector<discretisation::ElementBasis>& elements,
             Eigen::MatrixX3d* gradient = nullptr, double* gradient_scale = nullptr) {
  double E = 0;
  if (gradient) gradient->setZero(static_cast<Eigen::Index>(s.control_count()), 3);
  if (gradient_scale) *gradient_scale = 0;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const Eigen::MatrixX3d x = s.element_points(elements[e]);
    const ElementState st{elements[e], x, x, static_cast<int>(e)};
    E += t.energy(st);
    if (gradient) {
      Eigen::VectorXd g(3 * x.rows());
      t.gradient(st, g);
      for (Eigen::Index i = 0; i < x.rows(); ++i)
        gradient->row(static_cast<Eigen::Index>(elements[e].controls[i].index())) +=
            g.segment<3>(3 * i).transpose();
      *gradient_scale = std::max(*gradient_scale, g.lpNorm<Eigen::Infinity>());
    }
  }
  return E;
}

TEST(LoopSurfaceTerms, SphereInvariantsAndRealElementDerivatives) {
  const double R = 10.0;
  const discretisation::LoopSurface s(mesh::icosphere(R, 2));
  ASSERT_TRUE(s.closed());
  const auto& el = s.elements();
  const double kB = 2.0, kG = -1.5;
  Eigen::MatrixX3d gG;
  double scale = 0;
  const double EG = total(GaussianTerm(kG), s, el, &gG, &scale);
  const double EB = total(BendingTerm(QuadratureField(kB)), s, el);
  const double A = total(AreaTerm(), s, el), V = total(VolumeTerm(), s, el);
  std::printf("icosphere level 2, R = %g: int K da / 4pi = %.8f, bending / 4pi kB = %.6f, "
              "A / 4piR^2 = %.6f, V / (4/3 pi R^3) = %.6f, |grad E_G| / |element grad| = %.2e\n",
              R, EG / (4 * pi * kG), EB / (4 * pi * kB), A / (4 * pi * R * R),
              V / (4.0 / 3 * pi * R * R * R), gG.lpNorm<Eigen::Infinity>() / scale);
  // Gauss-Bonnet on the closed Loop surface holds up to quadrature error only (the Loop
  // surface's curvature is not smooth at the extraordinary vertices), and so the assembled
  // Gaussian force cancels element by element up to that error: both shrink with the rule.
  EXPECT_NEAR(EG / (4 * pi * kG), 1.0, 1e-3);
  double previous_gb = 1, previous_force = 1;
  for (int points : {6, 12, 16}) {
    discretisation::LoopSurfaceOptions o;
    o.quadrature = points;
    const discretisation::LoopSurface sq(mesh::icosphere(R, 2), o);
    Eigen::MatrixX3d gq;
    double sc = 0;
    const double gb = std::abs(total(GaussianTerm(kG), sq, sq.elements(), &gq, &sc) / (4 * pi * kG) - 1);
    const double force = gq.lpNorm<Eigen::Infinity>() / sc;
    std::printf("  %2d-point rule: |int K da / 4pi - 1| = %.2e, |grad E_G| / |element grad| = %.2e\n",
                points, gb, force);
    EXPECT_LT(gb, previous_gb);
    EXPECT_LT(force, previous_force);
    previous_gb = gb;
    previous_force = force;
  }
  EXPECT_NEAR(EB / (4 * pi * kB), 1.0, 0.05);
  EXPECT_NEAR(A / (4 * pi * R * R), 1.0, 0.02);
  EXPECT_NEAR(V / (4.0 / 3 * pi * R * R * R), 1.0, 0.03);

  // FD on one regular (12 controls) and one irregular (valence 5: 11 controls) element.
  std::mt19937 rng(81);
  std::uniform_real_distribution<double> u(-1, 1);
  bool regular = false, irregular = false;
  for (std::size_t e = 0; e < el.size() && !(regular && irregular); ++e) {
    const std::size_t n = el[e].controls.size();
    if ((n == 12 && regular) || (n != 12 && irregular)) continue;
    (n == 12 ? regular : irregular) = true;
    const Eigen::MatrixX3d X = s.element_points(el[e]);
    Eigen::MatrixX3d x = X;
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += 0.5 * u(rng);
    const std::vector<double> zeros(static_cast<std::size_t>(el[e].quadrature_count()), 0.0);
    std::vector<std::vector<double>> h0(el.size(), zeros);
    for (int q = 0; q < el[e].quadrature_count(); ++q) h0[e][q] = 0.1 * (q + 1);
    const BendingTerm bend(QuadratureField(kB), QuadratureField::from_values(h0));
    {
      const auto err = testing::fd_check(bend, el[e], X, x, 1e-6 * R, static_cast<int>(e));
      std::printf("[fd] sphere element %zu (%zu controls) %-12s gradient %.2e  hessian %.2e\n", e,
                  n, "bending+H0", err.gradient, err.hessian);
      MEMSHELL_EXPECT_FD_OK(err);
    }
    const GaussianTerm gauss(kG);
    const auto err = testing::fd_check(gauss, el[e], X, x, 1e-6 * R, static_cast<int>(e));
    std::printf("[fd] sphere element %zu (%zu controls) %-12s gradient %.2e  hessian %.2e\n", e, n,
                "gaussian", err.gradient, err.hessian);
    MEMSHELL_EXPECT_FD_OK(err);
  }
  EXPECT_TRUE(regular && irregular);
}

TEST(LoopSurfaceTerms, DiskRimTerms) {
  const double R = 5.0;
  const discretisation::LoopSurface s(mesh::disk(R, 1.0));
  ASSERT_FALSE(s.closed());
  const auto& rim = s.boundary_edges();
  ASSERT_FALSE(rim.empty());
  const double L = total(testing::RimLength(), s, rim);
  std::printf("disk R = %g: rim length / 2piR = %.6f over %zu edges\n", R, L / (2 * pi * R), rim.size());
  EXPECT_NEAR(L / (2 * pi * R), 1.0, 0.02);
  // a flat disk with n = e satisfies the phi = 0 slope condition exactly
  EXPECT_NEAR(total(SlopePenaltyTerm(10.0, SlopeTarget::angle, Eigen::Vector3d::UnitZ(), 0.0), s, rim),
              0.0, 1e-20);
  std::mt19937 rng(82);
  std::uniform_real_distribution<double> u(-1, 1);
  const testing::RimLength lt;
  const SlopePenaltyTerm sp(10.0, SlopeTarget::angle, Eigen::Vector3d::UnitZ(), 0.3);
  const SlopePenaltyTerm clamp(10.0, SlopeTarget::reference_normal);
  const PositionPenaltyTerm pin(QuadratureField(100.0), Domain::boundary);
  for (std::size_t e : {std::size_t{0}, rim.size() / 2}) {
    const Eigen::MatrixX3d X = s.element_points(rim[e]);
    Eigen::MatrixX3d x = X;
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += 0.2 * u(rng);
    for (const Term* t : {static_cast<const Term*>(&lt), static_cast<const Term*>(&sp),
                          static_cast<const Term*>(&clamp), static_cast<const Term*>(&pin)}) {
      const auto err = testing::fd_check(*t, rim[e], X, x, 1e-6 * R, static_cast<int>(e));
      std::printf("[fd] disk rim edge %zu (%zu controls) %-16s gradient %.2e  hessian %.2e\n", e,
                  rim[e].controls.size(), t->name().c_str(), err.gradient, err.hessian);
      MEMSHELL_EXPECT_FD_OK(err);
    }
  }
}

}  // namespace
}  // namespace memshell::physics

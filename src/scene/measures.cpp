#include "memshell/scene/measures.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Eigenvalues>

#include "memshell/assembly/gather_controls.h"
#include "memshell/core/error.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/measures/delta_h_median.h"
#include "memshell/measures/neck_shape.h"
#include "memshell/scene/region_selector.h"
#include "memshell/scene/rim_measures.h"
#include "memshell/scene/select_controls.h"
#include "memshell/measures/tube_radius.h"

namespace memshell::scene {

std::vector<Measure> supported_measures(const Case& c, const Log& log) {
  std::vector<Measure> out;
  (void)log;  // every measure type is implemented
  for (const auto& m : c.measures) out.push_back(m);
  return out;
}

namespace {

// Adds the gradient of one binding (term over its elements) into g (all dofs).
void add_term_gradient(const Scene& scene, const assembly::State& s, const physics::Term& term,
                       const std::optional<std::vector<int>>& subset, double factor,
                       Eigen::VectorXd& g) {
  const auto& elems = scene.assembler().domain_elements(term.domain());
  std::vector<int> list;
  if (subset) {
    list = *subset;
  } else {
    list.resize(elems.size());
    for (std::size_t i = 0; i < elems.size(); ++i) list[i] = static_cast<int>(i);
  }
  Eigen::MatrixX3d x, X;
  Eigen::VectorXd ge;
  for (int ei : list) {
    const auto& e = elems[ei];
    const int n = static_cast<int>(e.controls.size());
    assembly::gather_controls(e, s, x, X);
    ge.resize(3 * n);
    const physics::ElementState es{e, x, X, ei};
    term.gradient(es, ge);
    for (int a = 0; a < n; ++a)
      g.segment<3>(3 * e.controls[a].value) += factor * ge.segment<3>(3 * a);
  }
}

}  // namespace

Eigen::VectorXd full_gradient(const Scene& scene, const assembly::State& s,
                              const std::vector<const physics::Term*>* only) {
  const auto& A = scene.assembler();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(A.dof_count());
  for (const auto& b : A.terms()) {
    if (only && std::find(only->begin(), only->end(), b.term) == only->end()) continue;
    add_term_gradient(scene, s, *b.term, b.elements, 1.0, g);
  }
  if (!only) {
    for (int k = 0; k < A.constraint_count(); ++k) {
      const double lambda = k < s.multipliers.size() ? s.multipliers[k] : 0.0;
      if (lambda == 0.0) continue;
      add_term_gradient(scene, s, *A.constraints()[k].quantity, A.constraints()[k].elements, lambda,
                        g);
    }
  }
  return g;
}

Eigen::Vector3d reaction_force(const Scene& scene, const assembly::State& s,
                               const RegionSelector& where) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  // Rims held by penalties: the support force on the membrane is -dE_pen/dx summed.
  std::set<int> vertices;
  for (auto v : select_controls(scene.mesh(), scene.loops(), scene.surface().control_mesh(),
                                scene.initial_state().X, where))
    vertices.insert(v.value);
  if (where.selects_loop()) {
    const int loop = select_loop(scene.mesh(), scene.loops(), where);
    for (const auto& rim : scene.rims()) {
      if (rim.loop != loop) continue;
      const Eigen::VectorXd g = full_gradient(scene, s, &rim.terms);
      for (Eigen::Index i = 0; i < g.size() / 3; ++i) r -= g.segment<3>(3 * i);
    }
  }
  // Fixed dofs of the region's control points: the support balances the internal force,
  // R = dL/dx there.
  bool any_fixed = false;
  for (const auto& f : scene.fixed_dofs()) any_fixed |= vertices.count(f.control.value) > 0;
  if (any_fixed) {
    const Eigen::VectorXd g = full_gradient(scene, s);
    for (const auto& f : scene.fixed_dofs())
      if (vertices.count(f.control.value))
        r[f.component] += g[assembly::dof_index(f.control, f.component)];
  }
  return r;
}

namespace {

// The coat's area on the CURRENT surface: the H0 field lives on the reference (material)
// quadrature points, and nothing in an open patch with a reservoir tension holds the local
// area (no J = 1 constraint), so the coat can stretch or shrink as the membrane flows; this
// measures how much (docs/cases/budding.md). Indicator (H0 - min)/(max - min) over the
// quadrature points: 1 inside a disk_tanh coat far from its edge, 0 far outside.
double coat_area(const Scene& scene) {
  const std::vector<double>& h0 = scene.current_parameters().H0;
  if (h0.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(h0.begin(), h0.end());
  if (!(*hi > *lo)) return 0.0;
  const double a = *lo, span = *hi - *lo;
  const auto& surf = scene.surface();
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

double component(const Eigen::Vector3d& v, Measure::Component c, const Eigen::Vector3d& normal) {
  switch (c) {
    case Measure::Component::x:
      return v.x();
    case Measure::Component::y:
      return v.y();
    case Measure::Component::z:
      return v.z();
    case Measure::Component::normal:
      return v.dot(normal);
    case Measure::Component::magnitude:
      return v.norm();
  }
  return 0.0;
}

}  // namespace

std::vector<std::pair<std::string, double>> compute_measures(const Scene& scene,
                                                             const assembly::State& s,
                                                             const std::vector<Measure>& ms) {
  std::vector<std::pair<std::string, double>> out;
  if (ms.empty()) return out;
  const auto& surf = scene.surface();
  const Eigen::MatrixX3d limit = surf.limit_positions();
  Eigen::VectorXd H, K;
  bool have_curvature = false;
  for (const auto& m : ms) {
    double value = 0.0;
    using T = Measure::Type;
    switch (m.type) {
      case T::displacement: {
        const auto v = select_vertices(scene.mesh(), scene.loops(), m.where);
        const int i = v.front().value;
        const Eigen::Vector3d u =
            (limit.row(i) - scene.reference_limit_positions().row(i)).transpose();
        value = component(u, m.component, scene.reference_limit_normals().row(i).transpose());
        break;
      }
      case T::max_H:
      case T::min_H: {
        if (!have_curvature) surf.vertex_curvatures(H, K), have_curvature = true;
        value = m.type == T::max_H ? H.maxCoeff() : H.minCoeff();
        break;
      }
      case T::area:
        value = discretisation::surface_area(surf);
        break;
      case T::volume:
        value = surf.closed() ? discretisation::enclosed_volume(surf) : 0.0;
        break;
      case T::reaction_force: {
        const Eigen::Vector3d r = reaction_force(scene, s, m.where);
        // "normal" for a region has no single normal: use z.
        value = component(r, m.component, Eigen::Vector3d::UnitZ());
        break;
      }
      case T::symmetry: {
        const Eigen::RowVector3d c = limit.colwise().mean();
        const Eigen::MatrixX3d d = limit.rowwise() - c;
        const Eigen::Matrix3d G = d.transpose() * d / static_cast<double>(d.rows());
        const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(G).eigenvalues();
        value = ev[2] > 0.0 ? 1.0 - ev[0] / ev[2] : 0.0;
        break;
      }
      case T::axial_skewness: {
        // Up-down asymmetry along the long axis (the prolate-pear order parameter): the
        // gyration tensor's top eigenvector, sign fixed by its largest component.
        const Eigen::RowVector3d c = limit.colwise().mean();
        const Eigen::MatrixX3d d = limit.rowwise() - c;
        const Eigen::Matrix3d G = d.transpose() * d / static_cast<double>(d.rows());
        Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(G).eigenvectors().col(2);
        Eigen::Index imax = 0;
        e.cwiseAbs().maxCoeff(&imax);
        if (e[imax] < 0.0) e = -e;
        const Eigen::VectorXd sv = d * e;
        const double m2 = sv.array().square().mean(), m3 = sv.array().cube().mean();
        value = m2 > 0.0 ? m3 / std::pow(m2, 1.5) : 0.0;
        break;
      }
      case T::tube_radius: {
        // Axis: the selector's cylinder (points within its radius), or z through the origin
        // (tube_radius.h).
        const bool cyl = m.where.kind == RegionSelector::Kind::cylinder;
        value = cyl ? measures::tube_radius(surf, m.where.point, m.where.axis, m.above_base, m.below_tip,
                                  m.where.radius)
                          .radius
                    : measures::tube_radius(surf, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(),
                                  m.above_base, m.below_tip)
                          .radius;
        break;
      }
      case T::neck_axis_ratio:
      case T::neck_offset:
      case T::neck_ring_radius: {
        // The band of tube_radius (same keys), as the slab of the neck_shape moments.
        const bool cyl = m.where.kind == RegionSelector::Kind::cylinder;
        const Eigen::Vector3d p0 = cyl ? m.where.point : Eigen::Vector3d::Zero();
        const Eigen::Vector3d ax = cyl ? m.where.axis : Eigen::Vector3d::UnitZ();
        const measures::TubeRadius t = measures::tube_radius(surf, p0, ax, m.above_base, m.below_tip);
        if (t.band_high > t.band_low) {
          const measures::NeckShape n = measures::neck_shape(surf, p0, ax, 0.5 * (t.band_low + t.band_high),
                                         0.5 * (t.band_high - t.band_low));
          value = m.type == T::neck_axis_ratio ? n.axis_ratio
                  : m.type == T::neck_offset   ? n.offset
                                               : n.centred_radius;
        } else {
          value = m.type == T::neck_axis_ratio ? 1.0 : 0.0;  // an empty band
        }
        break;
      }
      case T::footprint_radius:
        value = footprint_radius_measure(scene, m);
        break;
      case T::rim_asymmetry:
        value = rim_asymmetry_measure(scene, m);
        break;
      case T::delta_h_median: {
        if (!have_curvature) surf.vertex_curvatures(H, K), have_curvature = true;
        Eigen::VectorXd u(limit.rows());
        for (Eigen::Index i = 0; i < limit.rows(); ++i)
          u[i] = component((limit.row(i) - scene.reference_limit_positions().row(i)).transpose(),
                           m.component, scene.reference_limit_normals().row(i).transpose());
        value = measures::delta_h_median(scene.mesh(), u, H).value;
        break;
      }
      case T::coat_area:
        value = coat_area(scene);
        break;
    }
    if (!std::isfinite(value))
      throw Error("measure '" + m.name + "' is not finite (" + std::to_string(value) + ")");
    out.emplace_back(m.name, value);
  }
  return out;
}

}  // namespace memshell::scene

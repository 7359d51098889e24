#include "memshell/scene/local_area_terms.h"

#include <algorithm>
#include <string>

#include "memshell/core/error.h"
#include "memshell/physics/local_area.h"
#include "memshell/physics/weak_local_area.h"

namespace memshell::scene {

namespace {

// Default local area modulus K_a = max(1e4 kB / h^2, 100 gamma) (scene.h).
constexpr double kLocalAreaFactor = 1e4;

/// The weak form's term on the node patches and its lumped masses m_a.
void add_weak(const SceneContext& ctx, double Ka, LocalAreaTerms& r, TermSet& terms) {
  const Case& c = ctx.c;
  const bool subgrid = subgrid_local_area(c);
  const auto where = subgrid || c.constraints.local_area_mesh == Constraints::LocalAreaMesh::input
                         ? discretisation::MultiplierMesh::input
                         : discretisation::MultiplierMesh::control;
  const auto& s = ctx.surface;
  try {
    r.patches = std::make_shared<const discretisation::NodePatches>(
        discretisation::build_node_patches(s.control_mesh(), s.patches(), s.elements(), where));
  } catch (const InputError& e) {
    // The subgrid pair has no local_area_mesh key: its only setting is mesh.refine.
    const char* key = subgrid ? "mesh.refine" : "constraints.local_area_mesh";
    throw InputError(e.what(), c.file, key, c.line(key));
  }
  auto t = std::make_unique<physics::WeakLocalAreaTerm>(Ka, r.patches);
  r.weak = t.get();
  r.node_mass.assign(static_cast<std::size_t>(r.patches->size()), 0.0);
  Eigen::MatrixX3d Xa;
  for (int a = 0; a < r.patches->size(); ++a) {
    const auto& p = r.patches->patches[static_cast<std::size_t>(a)];
    Xa.resize(static_cast<Eigen::Index>(p.controls.size()), 3);
    for (std::size_t i = 0; i < p.controls.size(); ++i) Xa.row(i) = ctx.X0.row(p.controls[i].value);
    discretisation::ElementBasis item;
    item.controls = p.controls;
    double g = 0.0;
    t->constraint(physics::ElementState{item, Xa, Xa, a}, g, r.node_mass[a], nullptr, nullptr);
  }
  terms.add(std::move(t));
}

}  // namespace

bool subgrid_local_area(const Case& c) {
  return c.constraints.area == Constraints::Area::local &&
         c.constraints.local_area_form == Constraints::LocalAreaForm::subgrid;
}

LocalAreaTerms add_local_area_terms(const SceneContext& ctx, TermSet& terms) {
  const Case& c = ctx.c;
  LocalAreaTerms r;
  if (c.constraints.area != Constraints::Area::local) return r;
  const double gamma_max = max_tension(ctx.all);
  const double Ka =
      c.constraints.area_modulus
          ? *c.constraints.area_modulus
          : std::max(kLocalAreaFactor * c.material.kB / (ctx.h * ctx.h), 100.0 * gamma_max);
  const auto& counts = ctx.qp.counts;
  if (c.constraints.local_area_form != Constraints::LocalAreaForm::pointwise)
    add_weak(ctx, Ka, r, terms);
  else
    r.pointwise = terms.add(
        std::make_unique<physics::LocalAreaTerm>(Ka, physics::QuadratureField(counts, 0.0)));
  // Start the multiplier (the membrane tension) at the reservoir's tension on the rims:
  // the flat patch is then in equilibrium at once (the frame tension and lambda J cancel
  // point by point; measured: 0 Newton iterations on the budding disk's flat step). From
  // zero, the first solve would have only the penalty K_a g to balance the rim's pull.
  double gamma_rim = 0.0;
  for (const auto& b : c.boundaries) gamma_rim = std::max(gamma_rim, b.tension);
  if (gamma_rim > 0.0) {
    if (r.weak) r.weak->multipliers().setConstant(gamma_rim);
    if (r.pointwise) r.pointwise->multipliers() = physics::QuadratureField(counts, gamma_rim);
  }
  if (!c.constraints.area_modulus)
    ctx.log.info("local area: default K_a = max(1e4 kB/h^2, 100 gamma) = " + std::to_string(Ka) +
                 " pN/nm");
  return r;
}

}  // namespace memshell::scene

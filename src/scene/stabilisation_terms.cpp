#include "memshell/scene/stabilisation_terms.h"

#include <algorithm>
#include <string>

#include "memshell/physics/local_area.h"
#include "memshell/physics/shear_stabilisation.h"
#include "memshell/physics/tangential_projection.h"
#include "memshell/scene/normal_subspace.h"

namespace memshell::scene {

namespace {
// Default stabilisation mu = 1e-3 kB / h^2 (scene.h).
constexpr double kStabilisationFactor = 1e-3;
}  // namespace

StabilisationTerms add_shear_stabilisation(const SceneContext& ctx, TermSet& terms) {
  const Case& c = ctx.c;
  StabilisationTerms r;
  const double h2 = ctx.h * ctx.h;
  // A tension gamma A has an indefinite in-plane Hessian (shear lowers the area at second
  // order), of size gamma: mu below gamma leaves shear modes unstable and Newton needs
  // shifts (measured: the clamped disk of cases/patch_point_force.toml, gamma = 0.01,
  // fails with mu = 0.001 and converges with mu = 0.05). Default:
  // mu = max(1e-3 kB / h^2, 2 gamma_max).
  const double gamma_max = max_tension(ctx.all);
  const bool mu_given = c.material.stabilisation && c.material.stabilisation->mu;
  r.mu = mu_given ? *c.material.stabilisation->mu
                  : std::max(kStabilisationFactor * c.material.kB / h2, 2.0 * gamma_max);
  if (mu_given && r.mu < gamma_max)
    ctx.log.warning(c.file + ": material.stabilisation.mu = " + std::to_string(r.mu) +
                    " is below the tension " + std::to_string(gamma_max) +
                    " pN/nm: in-plane shear modes are then unstable and Newton may stall; use "
                    "mu >= 2 gamma");
  r.follows = !c.material.stabilisation ||
              c.material.stabilisation->reference == Stabilisation::Reference::previous_step;
  auto s = std::make_unique<physics::ShearStabilisationTerm>(
      r.mu, r.follows ? physics::StabilisationMetric::previous_step
                      : physics::StabilisationMetric::reference);
  r.shear = s.get();
  r.shear->set_previous_configuration(ctx.X0);
  if (c.material.stabilisation &&
      c.material.stabilisation->projection == Stabilisation::Projection::tangential) {
    auto p = std::make_unique<physics::TangentialProjection>(std::move(s));
    r.projection = p.get();
    r.projection->set_base(ctx.X0, control_mesh_normals(ctx.surface.control_mesh(), ctx.X0));
    terms.add(std::move(p));
  } else {
    terms.add(std::move(s));
  }
  if (!mu_given)
    ctx.log.info("shear stabilisation: default mu = max(1e-3 kB/h^2, 2 gamma) = " +
                 std::to_string(r.mu) + " pN/nm against the previous step");
  return r;
}

bool add_dilational_stabilisation(const SceneContext& ctx, const StabilisationTerms& shear,
                                  bool has_rims, std::size_t fixed_dofs, TermSet& terms) {
  // Dilational stabilisation (scene.h): where nothing holds the reference configuration
  // (no rim penalty, no displacement load), the reference X follows the converged steps and
  // LocalAreaTerm(Ka = mu, lambda = 0) resists in-plane dilation against it.
  // With local area incompressibility the LocalAreaTerm of local_area_terms.h does that job
  // against the initial configuration, so the state is not re-referenced.
  const bool local_area = ctx.c.constraints.area == Constraints::Area::local;
  if (local_area || !shear.follows || has_rims || fixed_dofs > 6 || !(shear.mu > 0.0)) return false;
  for (const auto& l : ctx.c.loads)
    if (l.type == Load::Type::displacement) return false;
  terms.add(std::make_unique<physics::LocalAreaTerm>(shear.mu));
  return true;
}

}  // namespace memshell::scene

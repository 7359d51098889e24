#include "memshell/scene/membrane_terms.h"

#include "memshell/core/error.h"
#include "memshell/physics/bending.h"
#include "memshell/physics/gaussian.h"
#include "memshell/physics/pressure.h"
#include "memshell/physics/tension.h"

namespace memshell::scene {

MembraneTerms add_membrane_terms(const SceneContext& ctx, TermSet& terms) {
  const Case& c = ctx.c;
  MembraneTerms m;
  bool need_gaussian = false, need_tension = false, need_pressure = false;
  for (const auto& s : ctx.all) {
    need_gaussian |= s.material.kG != 0.0;
    need_tension |= s.constraints.tension != 0.0;
    need_pressure |= total_pressure(s) != 0.0;
    for (const auto& l : s.loads) need_pressure |= l.type == Load::Type::pressure;
    m.has_H0 |= s.material.H0 != 0.0 || s.material.H0_field.has_value();
  }
  if (need_pressure && !ctx.surface.closed())
    throw InputError("a pressure needs a closed surface; use a band_pressure load on open ones",
                     c.file, "constraints.pressure", c.line("constraints.pressure"));
  m.bending = terms.add(std::make_unique<physics::BendingTerm>(
      physics::QuadratureField(c.material.kB), physics::QuadratureField(0.0)));
  if (need_gaussian)
    m.gaussian = terms.add(std::make_unique<physics::GaussianTerm>(c.material.kG));
  if (need_tension)
    m.tension = terms.add(std::make_unique<physics::TensionTerm>(c.constraints.tension));
  if (need_pressure)
    m.pressure = terms.add(std::make_unique<physics::PressureTerm>(total_pressure(c)));
  return m;
}

}  // namespace memshell::scene

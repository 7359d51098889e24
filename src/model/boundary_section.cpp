#include "memshell/model/boundary_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

SectionSchema boundary_schema() {
  SectionSchema s{.path = "boundary",
                  .array = true,
                  .help =
                      "One entry per boundary loop, imposed on the limit surface. Loops "
                      "without an entry are free."};
  s.keys = {
      {.name = "condition",
       .kinds = kind_string,
       .required = true,
       .help = "`clamped`: position and slope fixed; `pinned`: position fixed; `free`; "
               "`slope`: position fixed, the surface meets the plane ⟂ `direction` at "
               "`angle_deg`; `roller`: moves only along `direction`",
       .allowed = {"clamped", "pinned", "free", "slope", "roller"}},
      {.name = "angle_deg",
       .kinds = kind_real,
       .unit = "deg",
       .help = "slope: angle of the surface against the plane ⟂ direction",
       .min = -90.0,
       .max = 90.0},
      {.name = "direction",
       .kinds = kind_vector3,
       .help = "slope: normal of the reference plane; roller: the free direction; with "
               "`slide` or `tension`: the held direction and the normal of the plane the rim "
               "slides in (default z)"},
      {.name = "slide",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "clamped, pinned, slope: hold the rim's position along `direction` only (a "
               "coordinate axis) and let it slide freely in the plane ⟂ direction, the "
               "paper's budding rim; the in-plane rigid motions (two translations, the "
               "rotation about `direction`) are then removed by fixing control points"},
      {.name = "tension",
       .kinds = kind_real,
       .default_value = "0",
       .unit = "pN/nm",
       .help = "The reservoir's pull γ on a sliding (`slide = true`) or free rim: an "
               "in-plane traction γ along the rim's outward conormal per current length, "
               "energy −γ·(area enclosed by the rim, projected on the plane ⟂ direction; one "
               "rim per case, every other rim held). "
               "With `constraints.area = \"local\"` it is how the reservoir feeds membrane "
               "in (docs/tutorials/budding.md)",
       .min = 0.0},
      {.name = "penalty",
       .kinds = kind_real,
       .unit = "pN/nm",
       .help = "Penalty stiffness k of the position (the slope uses k h², h the mean edge "
               "length); default 1e3 kB/h³ (slope 1e3 kB/h)",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "position_penalty",
       .kinds = kind_real,
       .unit = "pN/nm",
       .help = "Penalty stiffness of the position alone, overriding `penalty` for it (the "
               "slope keeps `penalty` h²). A stiff position penalty beside a soft slope "
               "penalty: the slope penalty must stay soft to keep the tangent definite at "
               "steep rims, the position penalty need not, and with `augmented` its Uzawa "
               "updates then converge in a few steps (docs/tutorials/piezo.md); "
               "default: `penalty`, or 1e3 kB/h³",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "enforcement",
       .kinds = kind_string,
       .default_value = "\"penalty\"",
       .help = "`penalty`: the rim's position (and slope) by penalty alone; `augmented`: "
               "augmented Lagrangian, multipliers per rim edge (the slope's conormal mismatch, "
               "the position's components, in the edge mean) added to the penalty and updated "
               "by Uzawa (l ← l + k·mismatch) after each step until the conditions hold to "
               "`tolerance` (at most 30 updates), so that a moderate `penalty` (e.g. 10) "
               "imposes them: docs/tutorials/piezo.md",
       .allowed = {"penalty", "augmented"}},
      {.name = "tolerance",
       .kinds = kind_real,
       .default_value = "1e-4",
       .help = "enforcement = `augmented`: stop the Uzawa updates when the edge means of the "
               "slope mismatch n·unit(τ×n*) (≈ rad) and of |x − x*|/h are at most this on "
               "every rim edge (h the mean edge length)",
       .min = 0.0,
       .min_exclusive = true},
  };
  declare_selector_keys(s.keys);
  s.notes = "The region must be a loop: `loop` (index or name) or `nearest_point`.";
  return s;
}

std::vector<BoundaryCondition> parse_boundaries(const std::vector<Section>& entries, Case& c) {
  std::vector<BoundaryCondition> out;
  using T = BoundaryCondition::Type;
  for (const auto& s : entries) {
    record_lines(s, c);
    BoundaryCondition b;
    b.where = parse_selector(s, false);
    if (!b.where.selects_loop())
      throw InputError(
          "a boundary condition acts on a whole boundary loop: select it with 'loop' (index or "
          "name) or 'nearest_point', not with " +
              b.where.describe(),
          b.where.file, b.where.key, b.where.line);
    const std::string cond = s.string("condition");
    b.condition = enum_of<T>(cond, {{"clamped", T::clamped},
                                    {"pinned", T::pinned},
                                    {"free", T::free},
                                    {"slope", T::slope},
                                    {"roller", T::roller}});
    if (b.condition == T::slope) {
      s.require("angle_deg");
      b.angle_deg = s.real("angle_deg");
    } else {
      s.forbid("angle_deg", "applies only to condition = \"slope\"");
    }
    const bool held = b.condition != T::free && b.condition != T::roller;
    if (s.has("slide")) {
      if (!held) s.fail("slide", "applies only to conditions \"clamped\", \"pinned\" and \"slope\"");
      b.slide = s.boolean("slide");
    }
    if (s.has("tension")) {
      b.tension = s.real("tension");
      if (held && !b.slide && b.tension != 0.0)
        s.fail("tension",
               "a rim held in place does no work against the reservoir's tension; set "
               "slide = true (or use condition = \"free\")");
    }
    if (b.condition == T::slope || b.condition == T::roller || b.slide || b.tension != 0.0) {
      if (s.has("direction")) {
        b.direction = s.vector3("direction");
        if (b.direction.norm() == 0.0) s.fail("direction", "direction must not be zero");
        b.direction.normalize();
      }
    } else {
      s.forbid("direction",
               "applies only to conditions \"slope\" and \"roller\" and to sliding or "
               "tensioned rims");
    }
    if (b.condition == T::free) {
      s.forbid("penalty", "has no meaning for a free edge");
      s.forbid("position_penalty", "has no meaning for a free edge");
      s.forbid("enforcement", "has no meaning for a free edge");
    } else {
      b.penalty = s.optional_real("penalty");
      b.position_penalty = s.optional_real("position_penalty");
      b.augmented = s.string("enforcement") == "augmented";
    }
    if (!b.augmented)
      s.forbid("tolerance", "belongs to enforcement = \"augmented\" (the Uzawa updates)");
    else
      b.tolerance = s.real("tolerance");
    // Two entries naming the same loop the same way contradict each other; loops named
    // differently (index vs name) are compared once the mesh is known.
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto& o = out[i].where;
      const bool same =
          o.kind == b.where.kind &&
          ((o.kind == RegionSelector::Kind::loop_index && o.loop_index == b.where.loop_index) ||
           (o.kind == RegionSelector::Kind::loop_name && o.name == b.where.name) ||
           (o.kind == RegionSelector::Kind::nearest_loop && o.point == b.where.point));
      if (same)
        throw InputError(b.where.describe() + " already has a condition in boundary[" +
                             std::to_string(i) + "]; give one entry per loop",
                         b.where.file, b.where.key, b.where.line);
    }
    out.push_back(b);
  }
  return out;
}

std::string to_string(BoundaryCondition::Type t) {
  switch (t) {
    case BoundaryCondition::Type::clamped:
      return "clamped";
    case BoundaryCondition::Type::pinned:
      return "pinned";
    case BoundaryCondition::Type::free:
      return "free";
    case BoundaryCondition::Type::slope:
      return "slope";
    case BoundaryCondition::Type::roller:
      return "roller";
  }
  return "?";
}

}  // namespace memshell::model

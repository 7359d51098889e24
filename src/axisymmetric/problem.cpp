#include "memshell/axisymmetric/problem.h"

#include <cmath>

#include "memshell/core/error.h"

namespace memshell::axisymmetric {

namespace {

void require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw InputError("axisymmetric problem: " + key + " " + what, "", key);
}

void check_end(const End& e, const std::string& name) {
  if (e.kind == End::Kind::pole) {
    require(!e.r || *e.r == 0.0, name + ".r", "must be unset or 0 at a pole");
    require(e.psi.has_value(), name + ".psi", "must be set at a pole (0 or pi)");
    require(std::abs(std::sin(*e.psi)) < 1e-12, name + ".psi",
            "must be 0 or pi at a pole (the tangent is horizontal on the axis)");
    require(e.axial_force == 0.0, name + ".axial_force",
            "must be 0 at a pole (a point force is singular; pull a rigid patch, a rim, instead)");
  } else {
    require(!e.r || (std::isfinite(*e.r) && *e.r > 0.0), name + ".r",
            "must be positive and finite");
    require(e.r.has_value() || (std::isfinite(e.guess_r) && e.guess_r > 0.0), name + ".guess_r",
            "must be positive on a rim whose radius r is free (the initial guess needs a radius)");
  }
  require(!e.z || std::isfinite(*e.z), name + ".z", "must be finite");
  require(!e.psi || std::isfinite(*e.psi), name + ".psi", "must be finite");
  require(std::isfinite(e.radial_force), name + ".radial_force", "must be finite");
  require(std::isfinite(e.axial_force), name + ".axial_force", "must be finite");
  require(std::isfinite(e.frame_tension) && e.frame_tension >= 0.0, name + ".frame_tension",
          "must be >= 0 (pN/nm)");
  require(e.frame_tension == 0.0 || (e.kind == End::Kind::rim && !e.r), name + ".frame_tension",
          "pulls only a rim whose radius r is free (unset r)");
}

}  // namespace

std::string load_name(Load load) {
  switch (load) {
    case Load::inner_height:
      return "inner.z";
    case Load::inner_force:
      return "inner.axial_force";
    case Load::inner_angle:
      return "inner.psi";
    case Load::outer_height:
      return "outer.z";
    case Load::outer_angle:
      return "outer.psi";
    case Load::pressure:
      return "pressure";
    case Load::coat_H0:
      return "H0.coat_H0";
    case Load::coat_area:
      return "H0.coat_area";
  }
  return "unknown";
}

void validate_problem(const Problem& p) {
  require(std::isfinite(p.kB) && p.kB > 0.0, "kB", "must be positive (kB = 2 kappa, pN nm)");
  require(std::isfinite(p.kG), "kG", "must be finite");
  require(std::isfinite(p.tension) && p.tension >= 0.0, "tension", "must be >= 0 (pN/nm)");
  require(std::isfinite(p.pressure), "pressure", "must be finite");
  require(std::isfinite(p.H0.H0), "H0.H0", "must be finite");
  require(std::isfinite(p.H0.coat_H0), "H0.coat_H0", "must be finite");
  require(std::isfinite(p.H0.coat_area) && p.H0.coat_area >= 0.0, "H0.coat_area", "must be >= 0");
  require(std::isfinite(p.H0.coat_width) && p.H0.coat_width > 0.0, "H0.coat_width", "must be > 0");
  require(!p.area || (std::isfinite(*p.area) && *p.area > 0.0), "area", "must be > 0 (nm^2)");
  check_end(p.inner, "inner");
  check_end(p.outer, "outer");
  const bool ip = p.inner.kind == End::Kind::pole, op = p.outer.kind == End::Kind::pole;
  require(p.inner.z.has_value() || p.outer.z.has_value(), "outer.z",
          "or inner.z must be set (with both heights free the shape is defined only up to a "
          "translation)");
  if (ip && p.inner.z)
    require(!p.outer.z, "inner.z",
            "and outer.z cannot both be set with a pole: that needs a point force at the pole");
  if (op && p.outer.z)
    require(!p.inner.z, "outer.z",
            "and inner.z cannot both be set with a pole: that needs a point force at the pole");
  if (ip && op) {
    require(!p.outer.z, "outer.z",
            "must be unset on a closed surface (set inner.z to fix the translation)");
    const double R = p.guess_radius > 0.0 ? p.guess_radius
                                          : (p.pressure > 0.0 ? 2.0 * p.tension / p.pressure : 0.0);
    require(std::isfinite(R) && R > 0.0, "guess_radius",
            "must be positive for a closed surface (or tension and pressure both > 0)");
    require(std::abs(std::cos(*p.inner.psi) - 1.0) < 1e-12 &&
                std::abs(std::cos(*p.outer.psi) + 1.0) < 1e-12,
            "outer.psi", "must be pi with inner.psi = 0 on a closed surface");
  }
  if (!ip && !op) {
    require(p.outer.r.value_or(p.outer.guess_r) > p.inner.r.value_or(p.inner.guess_r), "outer.r",
            "must exceed inner.r (the meridian runs outwards)");
  }
}

void validate_load(const Problem& p, Load load) {
  switch (load) {
    case Load::inner_height:
      require(p.inner.z.has_value(), "inner.z", "must be set to be ramped");
      break;
    case Load::outer_height:
      require(p.outer.z.has_value(), "outer.z", "must be set to be ramped");
      break;
    case Load::inner_angle:
      require(p.inner.psi.has_value() && p.inner.kind == End::Kind::rim, "inner.psi",
              "must be set on a rim to be ramped");
      break;
    case Load::outer_angle:
      require(p.outer.psi.has_value() && p.outer.kind == End::Kind::rim, "outer.psi",
              "must be set on a rim to be ramped");
      break;
    case Load::inner_force:
      require(!p.inner.z.has_value() && p.inner.kind == End::Kind::rim, "inner.axial_force",
              "acts only on a rim whose height is free (unset inner.z)");
      break;
    case Load::pressure:
      break;
    case Load::coat_H0:
    case Load::coat_area:
      require(p.H0.coat_area > 0.0, "H0.coat_area", "must be > 0 to ramp the coat");
      break;
  }
}

}  // namespace memshell::axisymmetric

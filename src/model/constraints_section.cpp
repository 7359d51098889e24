#include "memshell/model/constraints_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

SectionSchema constraints_schema() {
  SectionSchema s{.path = "constraints",
                  .help =
                      "Area and volume constraints (Lagrange multipliers) and the reservoir "
                      "tension / pressure."};
  s.keys = {
      {.name = "area",
       .kinds = kind_string,
       .default_value = "\"none\"",
       .help = "`global`: total area fixed (multiplier = tension); `local`: incompressible "
               "(multiplier field); `none`",
       .allowed = {"none", "global", "local"}},
      {.name = "volume",
       .kinds = kind_string | kind_real,
       .default_value = "\"none\"",
       .unit = "nm³",
       .help = "Closed surfaces: `fixed` (initial volume), a target volume, or `none`",
       .min = 0.0,
       .min_exclusive = true,
       .allowed = {"none", "fixed"}},
      {.name = "reduced_volume",
       .kinds = kind_real,
       .help = "Closed surfaces: target v = V / (4π/3 R_A³), R_A = √(A/4π); needs an area "
               "constraint",
       .min = 0.0,
       .min_exclusive = true,
       .max = 1.0},
      {.name = "tension",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "pN/nm",
       .help = "Membrane tension γ of the reservoir at the rim (energy γ A)",
       .min = 0.0},
      {.name = "pressure",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "pN/nm²",
       .help = "Pressure difference inside − outside (closed surfaces, energy −p V)"},
      {.name = "area_modulus",
       .kinds = kind_real,
       .unit = "pN/nm",
       .help = "area = `local`: modulus K_a of the augmented Lagrangian ∫[λ(J−1) + K_a/2 "
               "(J−1)²] dA (absent: max(1e4 kB/h², 100 γ), h the mean edge length); larger "
               "values need fewer Uzawa updates: docs/solver.md",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "area_tolerance",
       .kinds = kind_real,
       .default_value = "1e-6",
       .help = "area = `local`: the Uzawa updates λ ← λ + K_a (J−1) after each step stop when "
               "max |J−1| over the quadrature points is at most this (at most 30 updates); "
               "with `local_area_form = \"weak\"` the largest hat-weighted mean |g_a| / m_a",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "local_area_form",
       .kinds = kind_string,
       .default_value = "\"subgrid\"",
       .help = "area = `local`: `weak` holds ∫ N_a (J−1) dA = 0 for the P1 hat N_a of every node "
               "(one multiplier per node, penalty K_a g_a²/(2 m_a)); `subgrid` (the stable "
               "pair) is `weak` with the hats of the input mesh and the displacement on the "
               "control mesh subdivided once (`mesh.refine` >= 1 implied: 4x the dofs); "
               "`pointwise` holds J = 1 at every quadrature point (over-constrained: an "
               "oscillating multiplier and a stiffened shape); `weak` on the unrefined control "
               "mesh can fail Newton at small mu (docs/solver.md)",
       .allowed = {"subgrid", "weak", "pointwise"}},
      {.name = "local_area_mesh",
       .kinds = kind_string,
       .default_value = "\"control\"",
       .help = "area = `local`, weak form: the hats of the control mesh's vertices, or "
               "`input`: of the input mesh's vertices under a once-subdivided control mesh "
               "(`mesh.refine = 1`; a multiplier mesh twice as coarse as the displacement's)",
       .allowed = {"control", "input"}},
  };
  s.notes =
      "`volume` and `reduced_volume` exclude each other; a volume constraint excludes a "
      "`pressure` (the pressure is then its multiplier) and `area = \"global\"` excludes a "
      "`tension` (the tension is then its multiplier). Volume and pressure need a closed "
      "surface. `area = \"local\"` (J = 1 in the weak or pointwise form, against the initial "
      "configuration) reports max |J−1| and the mean multiplier (a tension) per step as "
      "measures `local_area_error` and `local_area_tension`; `area_modulus`, "
      "`area_tolerance`, `local_area_form` and `local_area_mesh` apply to it only.";
  return s;
}

Constraints parse_constraints(const Section& s) {
  Constraints k;
  using A = Constraints::Area;
  k.area =
      enum_of<A>(s.string("area"), {{"none", A::none}, {"global", A::global}, {"local", A::local}});
  if (s.is("volume", kind_string)) {
    k.volume =
        s.string("volume") == "fixed" ? Constraints::Volume::fixed : Constraints::Volume::none;
  } else {
    k.volume = Constraints::Volume::value;
    k.volume_value = s.real("volume");
  }
  k.reduced_volume = s.optional_real("reduced_volume");
  k.tension = s.real("tension");
  k.pressure = s.real("pressure");
  k.area_modulus = s.optional_real("area_modulus");
  k.area_tolerance = s.real("area_tolerance");
  k.local_area_form = enum_of<Constraints::LocalAreaForm>(
      s.string("local_area_form"), {{"subgrid", Constraints::LocalAreaForm::subgrid},
                                    {"weak", Constraints::LocalAreaForm::weak},
                                    {"pointwise", Constraints::LocalAreaForm::pointwise}});
  k.local_area_mesh = enum_of<Constraints::LocalAreaMesh>(
      s.string("local_area_mesh"), {{"control", Constraints::LocalAreaMesh::control},
                                    {"input", Constraints::LocalAreaMesh::input}});
  for (const char* key : {"area_modulus", "area_tolerance", "local_area_form", "local_area_mesh"})
    if (k.area != A::local && s.has(key))
      s.fail(key,
             "area_modulus, area_tolerance, local_area_form and local_area_mesh belong to "
             "area = \"local\" (the augmented Lagrangian of J = 1); remove them or set "
             "area = \"local\"");
  if (k.local_area_form != Constraints::LocalAreaForm::weak && s.has("local_area_mesh"))
    s.fail("local_area_mesh",
           "local_area_mesh belongs to local_area_form = \"weak\" (\"subgrid\" always uses "
           "the input mesh's hats)");
  if (k.reduced_volume && k.volume != Constraints::Volume::none)
    s.fail("reduced_volume", "give either 'volume' or 'reduced_volume', not both");
  if (k.reduced_volume && k.area == A::none)
    s.fail("reduced_volume",
           "a reduced volume is defined relative to the area: set area = \"global\" or \"local\"");
  if ((k.volume != Constraints::Volume::none || k.reduced_volume) && s.has("pressure") &&
      k.pressure != 0.0)
    s.fail("pressure",
           "a volume constraint and a pressure contradict each other (the pressure is the "
           "multiplier of the volume constraint); remove one");
  if (k.area == A::global && s.has("tension") && k.tension != 0.0)
    s.fail("tension",
           "area = \"global\" and a tension contradict each other (the tension is the multiplier "
           "of the area constraint); use area = \"none\" with a reservoir tension, or "
           "area = \"local\" (open surfaces: the tension then acts at the rim, which draws "
           "area in)");
  return k;
}

}  // namespace memshell::model

#include "memshell/model/material_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

SectionSchema material_schema() {
  SectionSchema s{.path = "material",
                  .help =
                      "Helfrich energy per unit current area w = kB (H − H0)² + kG K, with "
                      "H = (c1 + c2)/2. **kB = 2κ**, twice the κ of ½κ(2H − 2H0)²."};
  s.keys = {
      {.name = "kB",
       .kinds = kind_real,
       .required = true,
       .unit = "pN nm",
       .help = "Bending modulus kB = 2κ (κ ≈ 20 k_BT ≈ 82 pN nm at 300 K gives kB ≈ 164)",
       .min = 0.0},
      {.name = "kG",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "pN nm",
       .help = "Gaussian modulus (a constant on closed surfaces: Gauss–Bonnet)"},
      {.name = "H0",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "1/nm",
       .help = "Constant spontaneous mean curvature"},
      {.name = "H0_field",
       .kinds = kind_table,
       .help = "Spontaneous curvature varying over the surface (replaces H0)"},
      {.name = "stabilisation",
       .kinds = kind_table,
       .help = "In-plane regularisation of the tangential modes"},
  };
  s.notes = "Give either `H0` or `[material.H0_field]`, not both.";
  return s;
}

SectionSchema h0_field_schema() {
  SectionSchema s{.path = "material.H0_field",
                  .help =
                      "H0(s) = out + (in − out) · ½ (1 − tanh((s − radius)/width)), s the "
                      "distance of a point from `center` measured by `coordinate` (a coat "
                      "of spontaneous curvature, as the paper's protein patch)."};
  s.keys = {
      {.name = "type",
       .kinds = kind_string,
       .required = true,
       .help = "Profile",
       .allowed = {"disk_tanh"}},
      {.name = "center",
       .kinds = kind_vector3,
       .default_value = "[0.0, 0.0, 0.0]",
       .unit = "nm",
       .help = "Centre of the coat"},
      {.name = "radius",
       .kinds = kind_real,
       .required = true,
       .unit = "nm",
       .help = "Coat radius (for coordinate = area: √(A/π) of the coat area A)",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "width",
       .kinds = kind_real,
       .required = true,
       .unit = "nm",
       .help = "Width of the tanh transition",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "value_inside",
       .kinds = kind_real,
       .required = true,
       .unit = "1/nm",
       .help = "H0 inside the coat"},
      {.name = "value_outside",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "1/nm",
       .help = "H0 outside the coat"},
      {.name = "coordinate",
       .kinds = kind_string,
       .default_value = "\"radius\"",
       .help = "`radius`: distance in the reference configuration; `geodesic`: geodesic "
               "distance on the reference surface; `area`: √(A(s)/π) of the enclosed area",
       .allowed = {"radius", "geodesic", "area"}},
  };
  return s;
}

SectionSchema stabilisation_schema() {
  SectionSchema s{.path = "material.stabilisation",
                  .help =
                      "The Helfrich energy does not resist in-plane motion; a small shear "
                      "term against a reference configuration removes the zero modes."};
  s.keys = {
      {.name = "mu",
       .kinds = kind_real,
       .unit = "pN/nm",
       .help = "Shear modulus of the stabilisation; default max(1e-3 kB/h², 2γ) (h: the mean "
               "edge length; γ: the largest tension of the run)",
       .min = 0.0},
      {.name = "projection",
       .kinds = kind_string,
       .default_value = "\"none\"",
       .help = "`tangential`: the shear term sees only the tangential part of each control "
               "point's motion since the last converged state, so it cannot resist the normal "
               "motion that changes the shape (Sauer et al. 2017's projected scheme): for "
               "shapes at large deformation, but the term then carries a small net force "
               "(reactions differ from the applied load by it; docs/solver.md); `none`: all "
               "motion",
       .allowed = {"none", "tangential"}},
      {.name = "reference",
       .kinds = kind_string,
       .default_value = "\"previous_step\"",
       .help = "`initial`: the start configuration (elastic); `previous_step`: the last converged "
               "step (viscous-like, vanishes at equilibrium)",
       .allowed = {"initial", "previous_step"}},
      {.name = "passes",
       .kinds = kind_integer,
       .help = "previous_step: at most this many Newton solves per continuation step, each "
               "re-referenced to the last (1 = Sauer et al.'s a-st); default 8 on closed "
               "surfaces (the passes converge and remove the bias of large steps), 1 on open "
               "ones (they drift in-plane; refinement pays more): docs/solver.md. Under "
               "continuation.method = \"arc_length\" the reference moves only through converged "
               "passes (1 = it stays the start's), so every point stays on the path",
       .min = 1.0,
       .max = 50.0},
  };
  return s;
}

Material parse_material(const Section& s, Case& c) {
  Material m;
  m.kB = s.real("kB");
  m.kG = s.real("kG");
  m.H0 = s.real("H0");
  const SectionSchema h0s = h0_field_schema();
  const Section f = s.table("H0_field", h0s);
  if (f.present()) {
    record_lines(f, c);
    if (s.has("H0")) s.fail("H0", "give either a constant H0 or [material.H0_field], not both");
    H0Field h;
    f.string("type");
    h.center = f.vector3("center");
    h.radius = f.real("radius");
    h.width = f.real("width");
    h.value_inside = f.real("value_inside");
    h.value_outside = f.real("value_outside");
    using C = H0Field::Coordinate;
    h.coordinate =
        enum_of<C>(f.string("coordinate"),
                   {{"radius", C::radius}, {"geodesic", C::geodesic}, {"area", C::area}});
    m.H0_field = h;
  }
  const SectionSchema sts = stabilisation_schema();
  const Section st = s.table("stabilisation", sts);
  if (st.present()) {
    record_lines(st, c);
    Stabilisation stab;
    if (st.has("mu")) stab.mu = st.real("mu");
    stab.projection = st.string("projection") == "tangential"
                          ? Stabilisation::Projection::tangential
                          : Stabilisation::Projection::none;
    stab.reference = st.string("reference") == "initial" ? Stabilisation::Reference::initial
                                                         : Stabilisation::Reference::previous_step;
    stab.passes = st.has("passes") ? st.integer("passes") : 0;
    m.stabilisation = stab;
  }
  return m;
}

}  // namespace memshell::model

#include "memshell/scene/case_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "memshell/core/error.h"
#include "memshell/mesh/generators.h"

namespace memshell::scene {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// Declarations: one function per section (deal.II's declare_parameters). Each key says
// its type, default (TOML syntax), unit, range and help; docs/case-reference.md is made
// from exactly these.
// ---------------------------------------------------------------------------------------
namespace {

SectionSchema top_schema() {
  SectionSchema s{.path = "", .help = "Sections of a case file"};
  s.keys = {
      {.name = "case", .kinds = kind_table, .help = "Name and description"},
      {.name = "mesh", .kinds = kind_table, .required = true, .help = "The membrane surface"},
      {.name = "material", .kinds = kind_table, .required = true, .help = "Bending moduli, H0"},
      {.name = "constraints", .kinds = kind_table, .help = "Area, volume, tension, pressure"},
      {.name = "boundary", .kinds = kind_table_array, .help = "Conditions on boundary loops"},
      {.name = "load", .kinds = kind_table_array, .help = "Forces, pressures, displacements"},
      {.name = "continuation", .kinds = kind_table, .help = "The ramped parameter"},
      {.name = "solver", .kinds = kind_table, .help = "Newton settings"},
      {.name = "output", .kinds = kind_table, .help = "What is written"},
      {.name = "measure", .kinds = kind_table_array, .help = "Quantities reported per step"},
  };
  return s;
}

SectionSchema case_section_schema() {
  SectionSchema s{.path = "case",
                  .help =
                      "What the case is; the name names the default output "
                      "directory `out/<name>`."};
  s.keys = {
      {.name = "name",
       .kinds = kind_string,
       .help = "Case name (letters, digits, `_`, `-`, `.`); default: the file name without "
               "extension"},
      {.name = "description",
       .kinds = kind_string,
       .default_value = "\"\"",
       .help = "Free text, copied to summary.json"},
  };
  return s;
}

const std::vector<std::string> generator_params = {
    "radius", "level", "edge_length", "edge_length_outer", "regular_rims", "inner", "outer",
    "length", "R", "r", "n_major", "n_minor"};

// Keys a generator takes but does not require.
bool optional_param(const std::string& p) {
  return p == "edge_length_outer" || p == "regular_rims";
}

std::vector<std::string> params_of(MeshSpec::Generator g) {
  using G = MeshSpec::Generator;
  switch (g) {
    case G::icosphere:
      return {"radius", "level"};
    case G::disk:
      return {"radius", "edge_length", "edge_length_outer", "regular_rims"};
    case G::annulus:
      return {"inner", "outer", "edge_length", "edge_length_outer", "regular_rims"};
    case G::tube:
      return {"radius", "length", "edge_length"};
    case G::torus:
      return {"R", "r", "n_major", "n_minor"};
    case G::none:
      break;
  }
  return {};
}

SectionSchema mesh_schema() {
  SectionSchema s{.path = "mesh",
                  .help =
                      "The membrane: a mesh file (STL, OBJ, PLY, OFF; path relative to the "
                      "case file) or a generated surface. Faces are counter-clockwise seen "
                      "from outside (outward normals on closed surfaces, +z on flat "
                      "patches)."};
  const double pos = 0.0;
  s.keys = {
      {.name = "file", .kinds = kind_string, .help = "Mesh file, relative to the case file"},
      {.name = "generator",
       .kinds = kind_string,
       .help = "Generated surface",
       .allowed = {"icosphere", "disk", "annulus", "tube", "torus"}},
      {.name = "radius",
       .kinds = kind_real,
       .unit = "nm",
       .help = "icosphere, disk, tube: radius",
       .min = pos,
       .min_exclusive = true},
      {.name = "level",
       .kinds = kind_integer,
       .help = "icosphere: subdivisions of the icosahedron",
       .min = 0.0,
       .max = 8.0},
      {.name = "edge_length",
       .kinds = kind_real,
       .unit = "nm",
       .help = "disk, annulus, tube: target edge length (graded disk: at the centre; graded "
               "annulus: at the inner rim)",
       .min = pos,
       .min_exclusive = true},
      {.name = "edge_length_outer",
       .kinds = kind_real,
       .unit = "nm",
       .help = "disk, annulus (optional): edge length at the outer rim; the edge length then "
               "grows linearly in the radius from `edge_length` (geometrically ring by ring)",
       .min = pos,
       .min_exclusive = true},
      {.name = "regular_rims",
       .kinds = kind_boolean,
       .help = "disk, annulus (optional, default false): give the ring inside each rim the "
               "rim's point count and never flip a rim-strip edge, so every rim vertex has 3 "
               "faces and the Loop limit rim is smooth (rim length O(h^4) instead of a "
               "tangent kink at each rim vertex with another face count)"},
      {.name = "inner",
       .kinds = kind_real,
       .unit = "nm",
       .help = "annulus: inner radius",
       .min = pos,
       .min_exclusive = true},
      {.name = "outer",
       .kinds = kind_real,
       .unit = "nm",
       .help = "annulus: outer radius",
       .min = pos,
       .min_exclusive = true},
      {.name = "length",
       .kinds = kind_real,
       .unit = "nm",
       .help = "tube: length along z",
       .min = pos,
       .min_exclusive = true},
      {.name = "R",
       .kinds = kind_real,
       .unit = "nm",
       .help = "torus: major radius",
       .min = pos,
       .min_exclusive = true},
      {.name = "r",
       .kinds = kind_real,
       .unit = "nm",
       .help = "torus: minor radius (< R)",
       .min = pos,
       .min_exclusive = true},
      {.name = "n_major",
       .kinds = kind_integer,
       .help = "torus: segments around the major circle",
       .min = 3.0},
      {.name = "n_minor",
       .kinds = kind_integer,
       .help = "torus: segments around the tube",
       .min = 3.0},
      {.name = "scale",
       .kinds = kind_vector3,
       .default_value = "[1.0, 1.0, 1.0]",
       .help = "Scale x, y, z after generating/reading (e.g. an ellipsoid from an icosphere)",
       .min = pos,
       .min_exclusive = true},
      {.name = "fit",
       .kinds = kind_string,
       .default_value = "\"normal\"",
       .help = "`normal`: move control points along the normals until each vertex's limit "
               "point lies in its tangent plane (rims: through the vertices); "
               "`interpolate`: limit points exactly at the vertices (folds on irregular "
               "meshes); `control`: use the vertices as control points",
       .allowed = {"normal", "interpolate", "control"}},
      {.name = "refine",
       .kinds = kind_integer,
       .default_value = "0",
       .help = "Global Loop subdivisions of the control mesh before solving",
       .min = 0.0,
       .max = 6.0},
      // Distortion on purpose (tools/stress, docs/stability.md section 8): the same
      // operations and seeds as the generator specs of `memshell energy` / `mesh info`.
      {.name = "flips",
       .kinds = kind_real,
       .default_value = "0.0",
       .help = "Distort the mesh: try to flip this fraction of the interior edges at random "
               "(safe flips only: valence >= 4, new angles >= 20 deg, no fold), before "
               "`jitter` and `scale`",
       .min = 0.0,
       .max = 1.0},
      {.name = "jitter",
       .kinds = kind_real,
       .default_value = "0.0",
       .help = "Distort the mesh: move every interior vertex in its tangent plane by a random "
               "amount up to this fraction of its shortest edge (< 0.5: no triangle inverts; "
               "icosphere: kept on the sphere), after `flips`, before `scale`",
       .min = 0.0},
      {.name = "seed",
       .kinds = kind_integer,
       .default_value = "1",
       .help = "Random seed of `flips` (seed) and `jitter` (seed + 1)",
       .min = 0.0,
       .max = 2000000000.0},
  };
  s.notes =
      "Give exactly one of `file` and `generator`. Each generator takes exactly its own keys: "
      "icosphere {radius, level}; disk {radius, edge_length [, edge_length_outer, "
      "regular_rims]} (rim loop \"outer\"); annulus {inner, outer, edge_length [, "
      "edge_length_outer, regular_rims]} (loops \"inner\", "
      "\"outer\"); tube {radius, length, "
      "edge_length} (loops \"bottom\", \"top\"); torus {R, r, n_major, n_minor}. "
      "`flips`, `jitter` and `seed` distort any mesh, generated or read (the stress suite's "
      "distorted-mesh rows, docs/stability.md section 8).";
  return s;
}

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
               "in (docs/cases/budding.md)",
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
               "updates then converge in a few steps (docs/cases/piezo_footprint.md); "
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
               "imposes them: docs/cases/piezo_footprint.md",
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

SectionSchema load_schema() {
  SectionSchema s{.path = "load",
                  .array = true,
                  .help = "External loads; each acts on a region (the selector keys below)."};
  s.keys = {
      {.name = "type",
       .kinds = kind_string,
       .required = true,
       .help = "`point_force` (at the vertex nearest `point`, pN); `patch_force` (total force "
               "spread over a region by area, pN); `band_pressure` (normal pressure on a region, "
               "pN/nm²); `pressure` (normal pressure, whole surface by default, pN/nm²); "
               "`displacement` (prescribed, nm)",
       .allowed = {"point_force", "patch_force", "band_pressure", "pressure", "displacement"}},
      {.name = "value",
       .kinds = kind_real,
       .unit = "pN, pN/nm² or nm",
       .help = "Magnitude (a fixed load)"},
      {.name = "ramp",
       .kinds = kind_real_array,
       .unit = "as value",
       .help = "[start, stop]: magnitude ramped linearly over the continuation steps"},
      {.name = "direction",
       .kinds = kind_vector3,
       .help = "point_force, patch_force, displacement: direction (normalised; default z)"},
      {.name = "half_width",
       .kinds = kind_real,
       .unit = "nm",
       .help = "band_pressure: the band |(X − center)·axis| ≤ half_width of the reference "
               "surface (needs `center` and `axis`, no other region keys) with the axis form "
               "of the pressure, −p ∫ ½ (x − c)⊥·n da (band_pressure.h)",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "edge_width",
       .kinds = kind_real,
       .unit = "nm",
       .help = "half_width bands: width of a smooth edge inside the band where the pressure "
               "falls from p to 0 at |(X − center)·axis| = half_width (≤ half_width)",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "profile",
       .kinds = kind_string,
       .default_value = "\"cosine\"",
       .help = "edge_width: shape of the edge, `cosine` (½(1 + cos), C¹) or `tanh` (rescaled to "
               "be exactly 1 and 0 at the ends of the edge)",
       .allowed = {"cosine", "tanh"}},
  };
  declare_selector_keys(s.keys);
  s.notes = "Give exactly one of `value` and `ramp`. `point_force` needs `point`. A "
            "`band_pressure` with `half_width` takes `center` (a point on the axis) and `axis` "
            "together as its band, not as region selectors.";
  return s;
}

SectionSchema continuation_schema() {
  SectionSchema s{.path = "continuation",
                  .help =
                      "The sequence of solved states. Without `parameter`, `steps` load "
                      "steps ramp the loads that have a `ramp` (load factor 1/steps, ..., "
                      "1). With `parameter`, that number of the case is set to each value "
                      "in turn."};
  s.keys = {
      {.name = "parameter",
       .kinds = kind_string,
       .help = "Dotted key of a number in this case, e.g. `constraints.tension`, "
               "`material.H0_field.value_inside`, `load.0.value`"},
      {.name = "values", .kinds = kind_real_array, .help = "Explicit parameter values, in order"},
      {.name = "start", .kinds = kind_real, .help = "First parameter value"},
      {.name = "stop", .kinds = kind_real, .help = "Last parameter value"},
      {.name = "steps",
       .kinds = kind_integer,
       .default_value = "1",
       .help = "Number of increments: with start/stop, steps + 1 values from start to stop",
       .min = 1.0},
      {.name = "adaptive",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "Cut the step back (and grow it again) when Newton fails"},
      {.name = "method",
       .kinds = kind_string,
       .default_value = "\"load\"",
       .help = "`load`: parameter stepping; `arc_length`: pseudo-arc-length through limit points",
       .allowed = {"load", "arc_length"}},
      {.name = "max_cutbacks",
       .kinds = kind_integer,
       .default_value = "8",
       .help = "adaptive: halvings of a step before giving up",
       .min = 0.0},
      {.name = "branch_switch",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "At a bifurcation found by the stability analysis (solver.stability), leave the "
               "branch along the crossing mode. Load stepping: perturb the state along the "
               "unstable mode and re-solve with inertia control (finds a stable state nearby). "
               "Arc length: follow the bifurcating branch from the located critical point, "
               "stable or not (docs/stability.md)"},
      {.name = "branch_amplitude",
       .kinds = kind_real,
       .default_value = "0.1",
       .help = "branch_switch: largest control-point displacement of the perturbation (arc "
               "length: of the first predictor on the new branch), in mean edge lengths",
       .min = 0.0,
       .min_exclusive = true},
  };
  s.notes = "With `parameter`, give `values` or `start` + `stop` (+ `steps`). "
            "`method = \"arc_length\"` needs `parameter` with `start` + `stop` (the path may "
            "turn back in between; `steps` sets the default first step |stop − start|/steps) "
            "and takes its step control from `[continuation.arc_length]`; `adaptive` does not "
            "apply to it.";
  s.keys.push_back({.name = "arc_length",
                    .kinds = kind_table,
                    .help = "method = arc_length: step control of the pseudo-arc-length "
                            "continuation"});
  return s;
}

SectionSchema arc_length_schema() {
  SectionSchema s{.path = "continuation.arc_length",
                  .help =
                      "Pseudo-arc-length continuation (docs/solver.md \"Pseudo-arc-length "
                      "continuation\"): steps are lengths of the path in the scaled metric "
                      "ds² = |du|²/θ² + dp², in the units of the ramped parameter, so that a "
                      "step moves the parameter by about its length where the shape changes "
                      "little and the control points by about θ times it at a limit point. The "
                      "step grows by 1.5 after a step that took at most 4 corrector "
                      "iterations and is halved after a failed one."};
  s.keys = {
      {.name = "initial_step",
       .kinds = kind_real,
       .unit = "parameter units",
       .help = "First step; default |stop − start| / steps",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "min_step",
       .kinds = kind_real,
       .unit = "parameter units",
       .help = "The run stops (exit 3, last converged point kept) when a failing step is cut "
               "below this; default initial_step / 2^max_cutbacks",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "max_step",
       .kinds = kind_real,
       .unit = "parameter units",
       .help = "Largest step; default |stop − start|",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "max_steps",
       .kinds = kind_integer,
       .default_value = "200",
       .help = "Converged points after the start: the run ends there (status converged, "
               "the reason says that `stop` was not reached) if `stop` is not reached before",
       .min = 1.0},
      {.name = "scale",
       .kinds = kind_real,
       .unit = "nm per parameter unit",
       .help = "θ of the metric; default |du/dp| (2-norm over the free dofs) at the start",
       .min = 0.0,
       .min_exclusive = true},
  };
  s.notes = "min_step ≤ initial_step ≤ max_step.";
  return s;
}

SectionSchema solver_schema() {
  SectionSchema s{.path = "solver", .help = "Newton's method with the exact tangent."};
  s.keys = {
      {.name = "tolerance",
       .kinds = kind_real,
       .default_value = "1e-10",
       .help = "Relative residual ‖r‖/‖r₀‖ for convergence",
       .min = 0.0,
       .min_exclusive = true,
       .max = 1.0},
      {.name = "max_iterations",
       .kinds = kind_integer,
       .default_value = "50",
       .help = "Newton iterations per step",
       .min = 1.0},
      {.name = "line_search",
       .kinds = kind_boolean,
       .default_value = "true",
       .help = "Backtracking line search on the energy"},
      {.name = "trust_region",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "Levenberg-Marquardt trust region on the same merit function instead of the "
               "line search: the step of K + tau I, tau adapted by the ratio of actual to "
               "predicted decrease (docs/solver.md \"Trust region\"); for hard starts where "
               "backtracking stalls"},
      {.name = "threads",
       .kinds = kind_integer,
       .default_value = "0",
       .help = "Assembly threads (0 = all cores; `--threads` overrides)",
       .min = 0.0},
      {.name = "stability",
       .kinds = kind_boolean,
       .default_value = "true",
       .help = "Inertia and smallest eigenvalue of the constrained Hessian at each step"},
      {.name = "eigenvalues",
       .kinds = kind_integer,
       .default_value = "3",
       .help = "With `stability`: number of smallest eigenpairs of the constrained Hessian per "
               "step (shift-invert Lanczos; summary.json `smallest_eigenvalues`, history.csv "
               "`min_eigenvalue`); 0 = the negative-eigenvalue count only. docs/stability.md",
       .min = 0.0,
       .max = 50.0},
      {.name = "locate_critical",
       .kinds = kind_boolean,
       .default_value = "true",
       .help = "Where the negative count changes between two steps, re-solve inside the step to "
               "locate the critical point (regula falsi on the crossing eigenvalue) and classify "
               "it (summary.json `critical_points`)"},
      {.name = "inertia_control",
       .kinds = kind_boolean,
       .default_value = "true",
       .help = "Shift the Newton Hessian until the constrained Hessian is positive definite "
               "(minimisation: steps descend); false = plain Newton root finding, which also "
               "converges to unstable equilibria (to follow a symmetric branch past a "
               "bifurcation, docs/stability.md)"},
      {.name = "update",
       .kinds = kind_string,
       .default_value = "\"full\"",
       .help = "`full`: Newton on every free dof; `normal` (closed surfaces, not with "
               "`constraints.area = \"local\"`): each control point moves along its unit normal, "
               "normals frozen per solve and re-computed over passes until a pass starts in "
               "equilibrium to √tolerance (replaces the stabilisation passes; μ may be 0). "
               "docs/solver.md \"Normal-only updates on closed surfaces\"",
       .allowed = {"full", "normal"}},
      {.name = "normals",
       .kinds = kind_string,
       .default_value = "\"limit\"",
       .help = "With `update = \"normal\"`: `limit`: limit-surface normal at the vertex (limit "
               "masks); `control`: area-weighted normal of the control mesh",
       .allowed = {"limit", "control"}},
      {.name = "normal_passes",
       .kinds = kind_integer,
       .default_value = "50",
       .help = "With `update = \"normal\"`: normal passes per Newton solve at most",
       .min = 1.0,
       .max = 1000.0},
  };
  return s;
}

SectionSchema output_schema() {
  SectionSchema s{.path = "output",
                  .help = "Always written: summary.json, history.csv, result.pvd + steps/*.vtp."};
  s.keys = {
      {.name = "directory",
       .kinds = kind_string,
       .help = "Output directory (default `out/<case name>`; `--out` overrides)"},
      {.name = "formats",
       .kinds = kind_string_array,
       .default_value = "[\"obj\"]",
       .help = "Formats of the final deformed mesh",
       .allowed = {"obj", "ply", "stl"}},
      {.name = "every",
       .kinds = kind_integer,
       .default_value = "1",
       .help = "Write steps/*.vtp every N converged steps (the last always)",
       .min = 1.0},
      {.name = "refine",
       .kinds = kind_integer,
       .default_value = "1",
       .help = "Subdivision levels of the written limit-surface mesh",
       .min = 0.0,
       .max = 5.0},
      {.name = "fields",
       .kinds = kind_string_array,
       .default_value = "[\"displacement\", \"H\", \"K\", \"H0\", \"normal\"]",
       .help = "Point data in the .vtp files",
       .allowed = {"displacement", "H", "K", "H0", "normal", "tension", "regions"}},
      {.name = "modes",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "Write the smallest eigenmodes of the constrained Hessian (`solver.eigenvalues` "
               "of them) as point data `mode_0`, `mode_1`, ... (displacement of the limit "
               "surface, largest component 1) in steps/*.vtp"},
  };
  return s;
}

SectionSchema measure_schema() {
  SectionSchema s{.path = "measure",
                  .array = true,
                  .help =
                      "Quantities computed at each converged step: summary.json "
                      "`measures{name}` and a history.csv column `name`."};
  s.keys = {
      {.name = "type",
       .kinds = kind_string,
       .required = true,
       .help = "`reaction_force` (on a loop or point, pN); `displacement` (of a point, nm); "
               "`max_H`, `min_H` (1/nm); `footprint_radius` (radius where u falls to `fraction` "
               "of its rim value, mean over 64 rays, nm); `symmetry` (deviation from "
               "axisymmetry, nm); `area` (nm²); `volume` (nm³); `tube_radius` (mean distance "
               "from `axis` of the limit surface between `above_base` and `below_tip`, nm); "
               "`rim_asymmetry` (non-axisymmetry of u around a rim, see `mode`). "
               "footprint_radius and rim_asymmetry take the rim as `loop` on a flat patch in "
               "z = 0 and measure u = z - (mean z of the outermost other loop); "
               "`delta_h_median` (the paper's symmetry-breaking indicator Δh_med: range of H "
               "on 20 cuts at heights of the displacement `component`, median; 0 when "
               "axisymmetric); `coat_area` (area of the spontaneous-curvature coat in the current "
               "configuration, ∫ (H0 − H0_min)/(H0_max − H0_min) dA over the quadrature points, "
               "nm²; 0 for a constant H0); `neck_axis_ratio` (ratio ≥ 1 of the principal axes "
               "of the tube's cross-section, from its second area moments over the band "
               "between `above_base` and `below_tip` around `axis`; 1 when axisymmetric, a/b "
               "for an elliptic section); `neck_offset` (distance of the centroid of that cross-section "
               "from `axis`, nm: the lateral shift of a buckled neck; 0 when axisymmetric); "
               "`neck_ring_radius` (radius of that cross-section about its own centroid, 2V / "
               "∫ n·ρ̂ dA with ρ̂ from the centroid, nm: the ring radius of a neck that moved "
               "off the axis); `axial_skewness` (skewness <s³>/<s²>^{3/2} of the "
               "limit vertices along the long principal axis: 0 when up-down symmetric, "
               "nonzero for a pear)",
       .allowed = {"reaction_force", "displacement", "max_H", "min_H", "footprint_radius",
                   "symmetry", "area", "volume", "tube_radius", "rim_asymmetry",
                   "delta_h_median", "coat_area", "neck_axis_ratio", "neck_offset",
                   "neck_ring_radius", "axial_skewness"}},
      {.name = "name",
       .kinds = kind_string,
       .help = "Column name (letters, digits, `_`; default: the type)"},
      {.name = "component",
       .kinds = kind_string,
       .default_value = "\"z\"",
       .help = "Component of vector measures",
       .allowed = {"x", "y", "z", "normal", "magnitude"}},
      {.name = "above_base",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "nm",
       .help = "tube_radius: the height band starts this far above the base plane (through "
               "`axis_point`, normal `axis`)",
       .min = 0.0},
      {.name = "below_tip",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "nm",
       .help = "tube_radius: the height band ends this far below the tip",
       .min = 0.0},
      {.name = "fraction",
       .kinds = kind_real,
       .default_value = "0.1",
       .help = "footprint_radius: u has fallen to this fraction of its rim value",
       .min = 0.0,
       .min_exclusive = true,
       .max = 1.0},
      {.name = "offset",
       .kinds = kind_real,
       .default_value = "1.0",
       .unit = "nm",
       .help = "rim_asymmetry: radius of the sampling circle outside the rim",
       .min = 0.0},
      {.name = "mode",
       .kinds = kind_integer,
       .default_value = "0",
       .help = "rim_asymmetry: 0 = (max u - min u) / mean u on the circle; m > 0 = amplitude "
               "of cos(m θ) in u over its mean (3: the Piezo1 trimer)",
       .min = 0.0,
       .max = 12.0},
  };
  declare_selector_keys(s.keys);
  return s;
}

// ---------------------------------------------------------------------------------------
// Parsing: one function per section (deal.II's parse_parameters).
// ---------------------------------------------------------------------------------------

void record_lines(const Section& s, Case& c) {
  for (const auto& k : s.given_keys()) c.lines[s.key_path(k)] = s.line(k);
  if (s.present()) c.lines[s.where()] = s.table_line();
}

template <class E>
E enum_of(const std::string& v, const std::vector<std::pair<const char*, E>>& map) {
  for (const auto& [name, e] : map)
    if (v == name) return e;
  throw Error("internal error: unmapped value '" + v + "'");
}

bool valid_name(const std::string& n, bool allow_dot_dash) {
  if (n.empty()) return false;
  for (char c : n) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
                    (allow_dot_dash && (c == '-' || c == '.'));
    if (!ok) return false;
  }
  return n != "." && n != "..";
}

void parse_case_section(const Section& s, const std::string& file, Case& c) {
  record_lines(s, c);
  c.name = s.has("name") ? s.string("name") : fs::path(file).stem().string();
  if (!valid_name(c.name, true))
    s.fail("name", "case name '" + c.name +
                       "' may contain only letters, digits, '_', '-' and '.' (it names the "
                       "output directory)");
  c.description = s.string("description");
}

MeshSpec parse_mesh(const Section& s, const std::string& file) {
  MeshSpec m;
  using G = MeshSpec::Generator;
  const bool has_file = s.has("file"), has_gen = s.has("generator");
  if (has_file && has_gen) s.fail("generator", "give either 'file' or 'generator', not both");
  if (!has_file && !has_gen)
    throw InputError(
        "no mesh: give 'file' (a mesh file, relative to the case file) or 'generator' "
        "(icosphere, disk, annulus, tube, torus)",
        file, "mesh", s.table_line());
  if (has_file) {
    for (const auto& p : generator_params) s.forbid(p, "applies only to a generated mesh");
    m.file = s.string("file");
    fs::path p(m.file);
    if (p.is_relative()) p = fs::path(file).parent_path() / p;
    m.resolved_file = p.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      s.fail("file", "mesh file '" + m.file + "' not found (looked for '" + m.resolved_file + "')");
  } else {
    const std::string g = s.string("generator");
    m.generator = enum_of<G>(g, {{"icosphere", G::icosphere},
                                 {"disk", G::disk},
                                 {"annulus", G::annulus},
                                 {"tube", G::tube},
                                 {"torus", G::torus}});
    const auto own = params_of(m.generator);
    std::string own_list;
    for (const auto& p : own) own_list += (own_list.empty() ? "" : ", ") + p;
    for (const auto& p : generator_params)
      if (std::find(own.begin(), own.end(), p) == own.end())
        s.forbid(p, "does not apply to generator '" + g + "' (it takes " + own_list + ")");
    for (const auto& p : own)
      if (!optional_param(p)) s.require(p);
    auto real = [&](const char* k) { return s.has(k) ? s.real(k) : 0.0; };
    auto integer = [&](const char* k) { return s.has(k) ? static_cast<int>(s.integer(k)) : 0; };
    m.radius = real("radius");
    m.level = integer("level");
    m.edge_length = real("edge_length");
    m.edge_length_outer = real("edge_length_outer");
    m.regular_rims = s.has("regular_rims") && s.boolean("regular_rims");
    m.inner = real("inner");
    m.outer = real("outer");
    m.length = real("length");
    m.R = real("R");
    m.r = real("r");
    m.n_major = integer("n_major");
    m.n_minor = integer("n_minor");
    if (m.generator == G::annulus && !(m.inner < m.outer))
      s.fail("inner", "annulus needs inner < outer radius");
    if (m.generator == G::torus && !(m.r < m.R)) s.fail("r", "torus needs r < R");
    const double size = m.generator == G::annulus ? m.outer - m.inner
                        : m.generator == G::tube  ? std::min(m.radius, m.length)
                                                  : m.radius;
    if (m.edge_length > 0.0 && m.edge_length > size)
      s.fail("edge_length", "edge_length is larger than the surface it should mesh");
    if (m.edge_length_outer > 0.0 && m.edge_length_outer > size)
      s.fail("edge_length_outer", "edge_length_outer is larger than the surface it should mesh");
    if (m.edge_length_outer > 0.0 &&
        std::abs(m.edge_length_outer - m.edge_length) > mesh::max_edge_length_grading * size)
      s.fail("edge_length_outer",
             "edge length grades too fast: |edge_length_outer - edge_length| must be at most " +
                 std::to_string(mesh::max_edge_length_grading) + " x the meshed width");
  }
  const Eigen::Vector3d scale = s.vector3("scale");
  if ((scale.array() <= 0.0).any()) s.fail("scale", "scale factors must be > 0");
  m.scale = scale;
  const std::string fit = s.string("fit");
  m.fit = fit == "control"       ? MeshSpec::Fit::control
          : fit == "interpolate" ? MeshSpec::Fit::interpolate
                                 : MeshSpec::Fit::normal;
  m.refine = static_cast<int>(s.integer("refine"));
  m.flips = s.real("flips");
  m.jitter = s.real("jitter");
  // The bound keeps every vertex inside its star (mesh/jitter_vertices.cpp); the schema's
  // max is inclusive, so the open end is checked here.
  if (!(m.jitter < 0.5))
    s.fail("jitter", "jitter must be < 0.5 (a larger move can invert a triangle)");
  m.seed = static_cast<int>(s.integer("seed"));
  return m;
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
    stab.passes = st.has("passes") ? static_cast<int>(st.integer("passes")) : 0;
    m.stabilisation = stab;
  }
  return m;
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

/// band_pressure with half_width: the axial band (center, axis, half_width, edge_width,
/// profile); every other region key is refused.
Load::AxisBand parse_axis_band(const Section& s) {
  Load::AxisBand b;
  for (const char* k : {"loop", "nearest_point", "point", "radius", "axis_point", "box_min",
                        "box_max", "group", "plane_normal", "plane_point", "all"})
    s.forbid(k, "does not apply to a band given by 'half_width' (center, axis, half_width)");
  s.require("center");
  s.require("axis");
  b.center = s.vector3("center");
  b.axis = s.vector3("axis");
  if (b.axis.norm() == 0.0) s.fail("axis", "the axis direction must not be zero");
  b.axis.normalize();
  b.half_width = s.real("half_width");
  if (s.has("edge_width")) {
    b.edge_width = s.real("edge_width");
    if (b.edge_width > b.half_width)
      s.fail("edge_width", "edge_width (" + std::to_string(b.edge_width) +
                               " nm) must not exceed half_width (" +
                               std::to_string(b.half_width) + " nm): the edge lies inside the band");
    b.profile = s.has("profile") && s.string("profile") == "tanh" ? Load::AxisBand::Profile::tanh
                                                                  : Load::AxisBand::Profile::cosine;
  } else if (s.has("profile")) {
    s.fail("profile", "'profile' needs 'edge_width' (the sharp band has no edge profile)");
  }
  return b;
}

std::vector<Load> parse_loads(const std::vector<Section>& entries, Case& c) {
  std::vector<Load> out;
  using T = Load::Type;
  using K = RegionSelector::Kind;
  for (const auto& s : entries) {
    record_lines(s, c);
    Load l;
    const std::string type = s.string("type");
    l.type = enum_of<T>(type, {{"point_force", T::point_force},
                               {"patch_force", T::patch_force},
                               {"band_pressure", T::band_pressure},
                               {"pressure", T::pressure},
                               {"displacement", T::displacement}});
    if (s.has("half_width")) {
      if (l.type != T::band_pressure)
        s.fail("half_width", "applies to a band_pressure only, not to a " + type);
      l.band = parse_axis_band(s);
      l.where.kind = K::all;
      l.where.file = s.file();
      l.where.key = s.key_path("half_width");
      l.where.line = s.line("half_width");
    } else {
      for (const char* k : {"edge_width", "profile"})
        if (s.has(k)) s.fail(k, std::string("'") + k + "' needs 'half_width' (an axis band)");
      l.where = parse_selector(s, l.type == T::pressure);
    }
    if (l.type == T::point_force && l.where.kind != K::nearest_vertex)
      throw InputError("a point_force acts at one vertex: give point = [x, y, z] (nm), not " +
                           l.where.describe(),
                       l.where.file, l.where.key, l.where.line);
    if (l.type != T::point_force && l.type != T::displacement && l.where.kind == K::nearest_vertex)
      s.fail("point", "a " + type + " acts on a region, not a single vertex (use point_force)");
    if (s.has("value") == s.has("ramp"))
      throw InputError("give exactly one of 'value' (fixed) and 'ramp' ([start, stop])", s.file(),
                       s.has("value") ? s.key_path("ramp") : s.where(),
                       s.has("value") ? s.line("ramp") : s.table_line());
    if (s.has("value")) {
      l.value = s.real("value");
    } else {
      const auto r = s.reals("ramp");
      if (r.size() != 2) s.fail("ramp", "ramp must be [start, stop]");
      l.ramp = std::make_pair(r[0], r[1]);
      l.value = r[1];
    }
    if (l.type == T::point_force || l.type == T::patch_force || l.type == T::displacement) {
      if (s.has("direction")) {
        l.direction = s.vector3("direction");
        if (l.direction.norm() == 0.0) s.fail("direction", "direction must not be zero");
        l.direction.normalize();
      }
    } else {
      s.forbid("direction", "does not apply to a " + type + " (it acts along the normal)");
    }
    out.push_back(l);
  }
  return out;
}

/// [continuation.arc_length] and the rules of method = "arc_length" (continuation notes).
Continuation::ArcLength parse_arc_length(const Section& s, const Continuation& k, int steps) {
  s.forbid("values", "does not apply to method = \"arc_length\" (the path decides the parameter "
                     "values); give 'start' and 'stop'");
  s.forbid("adaptive", "does not apply to method = \"arc_length\" (always adaptive; see "
                       "[continuation.arc_length])");
  const double span = std::abs(k.values.back() - k.values.front());
  if (!(span > 0.0)) s.fail("stop", "method = \"arc_length\" needs stop != start");
  const SectionSchema schema = arc_length_schema();
  const Section a = s.table("arc_length", schema);
  Continuation::ArcLength out;
  out.initial_step = a.has("initial_step") ? a.real("initial_step") : span / steps;
  out.min_step = a.has("min_step") ? a.real("min_step")
                                   : out.initial_step * std::pow(0.5, k.max_cutbacks);
  out.max_step = a.has("max_step") ? a.real("max_step") : span;
  out.max_steps = static_cast<int>(a.integer("max_steps"));
  out.scale = a.has("scale") ? a.real("scale") : 0.0;
  const std::string at = a.has("initial_step") ? "initial_step" : "min_step";
  if (out.min_step > out.initial_step)
    a.fail(at, "min_step (" + std::to_string(out.min_step) + ") must not exceed initial_step (" +
                   std::to_string(out.initial_step) + ")");
  if (out.initial_step > out.max_step)
    a.fail(a.has("max_step") ? "max_step" : "initial_step",
           "initial_step (" + std::to_string(out.initial_step) + ") must not exceed max_step (" +
               std::to_string(out.max_step) + ")");
  return out;
}

Continuation parse_continuation(const Section& s, const toml::table& table, const Case& c) {
  Continuation k;
  k.adaptive = s.boolean("adaptive");
  k.method = s.string("method") == "arc_length" ? Continuation::Method::arc_length
                                                : Continuation::Method::load;
  k.max_cutbacks = static_cast<int>(s.integer("max_cutbacks"));
  k.branch_switch = s.boolean("branch_switch");
  k.branch_amplitude = s.real("branch_amplitude");
  const int steps = static_cast<int>(s.integer("steps"));
  if (k.method != Continuation::Method::arc_length && s.has("arc_length"))
    s.fail("arc_length", "applies only to method = \"arc_length\"");
  if (!s.has("parameter")) {
    if (k.method == Continuation::Method::arc_length)
      s.fail("method", "\"arc_length\" needs 'parameter' (the dotted key of the number to "
                       "continue in) with 'start' and 'stop'");
    for (const char* key : {"values", "start", "stop"})
      s.forbid(key, "needs 'parameter' (the dotted key of the number to ramp)");
    // Load factor t = i/steps; the unloaded state t = 0 is the initial configuration.
    for (int i = 1; i <= steps; ++i) k.values.push_back(static_cast<double>(i) / steps);
    return k;
  }
  k.parameter = s.string("parameter");
  const toml::node* target = find_key_path(table, k.parameter);
  if (k.parameter.rfind("continuation", 0) == 0)
    s.fail("parameter", "the continuation cannot ramp its own keys");
  if (!target)
    s.fail("parameter", "'" + k.parameter +
                            "' is not a key of this case; name a number that the case sets, "
                            "e.g. constraints.tension or load.0.value");
  if (!target->is_floating_point() && !target->is_integer())
    s.fail("parameter", "'" + k.parameter + "' is not a number");
  if (target->is_integer())
    s.fail("parameter",
           "'" + k.parameter + "' is an integer key; only real-valued keys can be ramped");
  // A ramped load's value is already stepped by its own ramp.
  const auto parts = split_key_path(k.parameter);
  if (parts.size() == 3 && parts[0] == "load" && parts[2] == "value") {
    const std::size_t i = std::stoul(parts[1]);
    if (i < c.loads.size() && c.loads[i].ramp)
      s.fail("parameter", "load[" + parts[1] + "] has a 'ramp'; ramp it either there or here");
  }
  const bool has_values = s.has("values");
  const bool has_range = s.has("start") || s.has("stop");
  if (has_values && has_range)
    s.fail(s.has("start") ? "start" : "stop", "give either 'values' or 'start'/'stop', not both");
  if (has_values) {
    s.forbid("steps", "is implied by 'values'");
    k.values = s.reals("values");
    if (k.values.empty()) s.fail("values", "values must not be empty");
  } else if (has_range) {
    s.require("start");
    s.require("stop");
    const double a = s.real("start"), b = s.real("stop");
    for (int i = 0; i <= steps; ++i) k.values.push_back(a + (b - a) * i / steps);
  } else {
    throw InputError("'parameter' needs 'values' or 'start' + 'stop' (+ 'steps')", s.file(),
                     s.key_path("parameter"), s.line("parameter"));
  }
  if (k.method == Continuation::Method::arc_length)
    k.arc_length = parse_arc_length(s, k, steps);
  return k;
}

SolverSettings parse_solver(const Section& s) {
  SolverSettings k;
  k.tolerance = s.real("tolerance");
  k.max_iterations = static_cast<int>(s.integer("max_iterations"));
  k.line_search = s.boolean("line_search");
  k.trust_region = s.boolean("trust_region");
  if (k.trust_region && s.has("line_search") && !k.line_search)
    s.fail("trust_region", "the trust region is a globalisation: it cannot be combined with "
                           "line_search = false (plain Newton steps)");
  k.threads = static_cast<int>(s.integer("threads"));
  k.stability = s.boolean("stability");
  k.eigenvalues = static_cast<int>(s.integer("eigenvalues"));
  k.locate_critical = s.boolean("locate_critical");
  k.inertia_control = s.boolean("inertia_control");
  k.update = s.string("update") == "normal" ? SolverSettings::Update::normal
                                             : SolverSettings::Update::full;
  k.normals = s.string("normals") == "control" ? SolverSettings::Normals::control
                                                : SolverSettings::Normals::limit;
  k.normal_passes = static_cast<int>(s.integer("normal_passes"));
  return k;
}

OutputSettings parse_output(const Section& s) {
  OutputSettings o;
  if (s.has("directory")) o.directory = s.string("directory");
  o.formats = s.strings("formats");
  o.every = static_cast<int>(s.integer("every"));
  o.refine = static_cast<int>(s.integer("refine"));
  o.fields = s.strings("fields");
  o.modes = s.boolean("modes");
  return o;
}

std::vector<Measure> parse_measures(const std::vector<Section>& entries, Case& c) {
  std::vector<Measure> out;
  using T = Measure::Type;
  using K = RegionSelector::Kind;
  for (const auto& s : entries) {
    record_lines(s, c);
    Measure m;
    const std::string type = s.string("type");
    m.type = enum_of<T>(type, {{"reaction_force", T::reaction_force},
                               {"displacement", T::displacement},
                               {"max_H", T::max_H},
                               {"min_H", T::min_H},
                               {"footprint_radius", T::footprint_radius},
                               {"symmetry", T::symmetry},
                               {"area", T::area},
                               {"volume", T::volume},
                               {"tube_radius", T::tube_radius},
                               {"rim_asymmetry", T::rim_asymmetry},
                               {"delta_h_median", T::delta_h_median},
                               {"coat_area", T::coat_area},
                               {"neck_axis_ratio", T::neck_axis_ratio},
                               {"neck_offset", T::neck_offset},
                               {"neck_ring_radius", T::neck_ring_radius},
                               {"axial_skewness", T::axial_skewness}});
    const bool needs_region = m.type == T::reaction_force || m.type == T::displacement;
    m.where = parse_selector(s, !needs_region);
    if (m.type == T::displacement && m.where.kind != K::nearest_vertex)
      throw InputError("a displacement measure is taken at one vertex: give point = [x, y, z]",
                       m.where.file, m.where.key, m.where.line);
    if ((m.type == T::tube_radius || m.type == T::neck_axis_ratio || m.type == T::neck_offset ||
         m.type == T::neck_ring_radius) &&
        m.where.kind != K::all &&
        m.where.kind != K::cylinder)
      throw InputError("a tube_radius measure takes its axis from axis = [x, y, z] (+ axis_point)",
                       m.where.file, m.where.key, m.where.line);
    m.above_base = s.real("above_base");
    m.below_tip = s.real("below_tip");
    if ((m.type == T::footprint_radius || m.type == T::rim_asymmetry) && !m.where.selects_loop())
      throw InputError("a " + type + " measure needs the rim as loop = \"inner\" (or an index)",
                       c.file, s.key_path("type"), s.line("type"));
    m.fraction = s.real("fraction");
    m.offset = s.real("offset");
    m.mode = static_cast<int>(s.integer("mode"));
    m.name = s.has("name") ? s.string("name") : type;
    if (!valid_name(m.name, false))
      s.fail("name", "measure name '" + m.name + "' may contain only letters, digits and '_'");
    using C = Measure::Component;
    m.component = enum_of<C>(s.string("component"), {{"x", C::x},
                                                     {"y", C::y},
                                                     {"z", C::z},
                                                     {"normal", C::normal},
                                                     {"magnitude", C::magnitude}});
    for (const auto& o : out)
      if (o.name == m.name)
        s.fail(s.has("name") ? "name" : "type",
               "a measure named '" + m.name + "' already exists; give this one a 'name'");
    out.push_back(m);
  }
  return out;
}

}  // namespace

std::vector<SectionSchema> case_schema() {
  return {top_schema(),      case_section_schema(),  mesh_schema(),        material_schema(),
          h0_field_schema(), stabilisation_schema(), constraints_schema(), boundary_schema(),
          load_schema(),     continuation_schema(),  arc_length_schema(),  solver_schema(),
          output_schema(),   measure_schema()};
}

Case parse_case(const toml::table& table, const std::string& file) {
  Case c;
  c.file = file;
  const SectionSchema top_s = top_schema(), case_s = case_section_schema(), mesh_s = mesh_schema(),
                      mat_s = material_schema(), con_s = constraints_schema(),
                      bnd_s = boundary_schema(), load_s = load_schema(),
                      cont_s = continuation_schema(), sol_s = solver_schema(),
                      out_s = output_schema(), meas_s = measure_schema();
  const Section top(&table, top_s, file, "");
  parse_case_section(top.table("case", case_s), file, c);
  top.require("mesh");
  const Section mesh = top.table("mesh", mesh_s);
  record_lines(mesh, c);
  c.mesh = parse_mesh(mesh, file);
  top.require("material");
  const Section mat = top.table("material", mat_s);
  record_lines(mat, c);
  c.material = parse_material(mat, c);
  const Section con = top.table("constraints", con_s);
  record_lines(con, c);
  c.constraints = parse_constraints(con);
  c.boundaries = parse_boundaries(top.table_array("boundary", bnd_s), c);
  c.loads = parse_loads(top.table_array("load", load_s), c);
  const Section cont = top.table("continuation", cont_s);
  record_lines(cont, c);
  if (cont.present()) {
    c.continuation = parse_continuation(cont, table, c);
  } else {
    c.continuation.values = {1.0};
  }
  const Section sol = top.table("solver", sol_s);
  record_lines(sol, c);
  c.solver = parse_solver(sol);
  // The switch leaves along the crossing mode, which only the eigen analysis computes.
  if (c.continuation.branch_switch && !(c.solver.stability && c.solver.eigenvalues >= 1))
    throw InputError("continuation.branch_switch needs the eigen analysis that finds the "
                     "bifurcation and its mode (solver.stability = true, solver.eigenvalues "
                     ">= 1)",
                     file, "continuation.branch_switch", c.line("continuation.branch_switch"));
  const Section out = top.table("output", out_s);
  record_lines(out, c);
  c.output = parse_output(out);
  c.measures = parse_measures(top.table_array("measure", meas_s), c);
  return c;
}

LoadedCase load_case_from_string(const std::string& text, const std::string& file,
                                 const std::vector<std::string>& set_arguments) {
  LoadedCase lc;
  lc.file = file;
  try {
    lc.table = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError("TOML syntax error: " + std::string(e.description()), file, "",
                     static_cast<int>(e.source().begin.line));
  }
  for (const auto& arg : set_arguments) {
    Override o = parse_override(arg);
    apply_override(lc.table, o);
    lc.overrides.push_back(std::move(o));
  }
  lc.model = parse_case(lc.table, file);
  return lc;
}

LoadedCase load_case(const std::string& file, const std::vector<std::string>& set_arguments) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot open case file", file);
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_case_from_string(ss.str(), file, set_arguments);
}

double load_magnitude(const Load& load, double t) {
  if (!load.ramp) return load.value;
  return load.ramp->first + t * (load.ramp->second - load.ramp->first);
}

Case case_at_step(const LoadedCase& loaded, std::size_t step) {
  const auto& k = loaded.model.continuation;
  MEMSHELL_ASSERT(step < k.values.size(), "step " << step << " out of range");
  Case c;
  double t = 1.0;
  if (k.parameter.empty()) {
    c = loaded.model;
    t = k.values.at(step);
  } else {
    toml::table table = loaded.table;
    set_key_path(table, k.parameter, toml::value<double>(k.values.at(step)), loaded.file);
    c = parse_case(table, loaded.file);
    c.continuation = k;  // the schedule itself does not change along the way
    t = k.values.size() == 1 ? 1.0 : static_cast<double>(step) / (k.values.size() - 1);
  }
  for (auto& l : c.loads) l.value = load_magnitude(l, t);
  return c;
}

std::string case_reference_markdown() {
  std::ostringstream os;
  os << "# Case file reference\n\n"
        "<!-- Generated from the key declarations in src/scene/case_file.cpp and\n"
        "     src/scene/region_selector.cpp by memshell::scene::case_reference_markdown().\n"
        "     Do not edit by hand: run `MEMSHELL_UPDATE_DOCS=1 build/<dir>/tests/test_scene\n"
        "     --gtest_filter=CaseReference.*` after changing a key. -->\n\n"
        "A case file is TOML. `memshell run case.toml` reads it, checks every key before any "
        "work starts and reports a mistake with file, line and dotted key (exit code 2): "
        "unknown keys (with the nearest valid key), wrong types, missing required keys, values "
        "out of range, regions that select nothing and contradictory settings.\n\n"
        "Units: lengths nm, forces pN, energies pN nm, tension pN/nm, pressure pN/nm². "
        "H = (c1 + c2)/2 (a sphere of radius R has H = 1/R), w = kB (H − H0)² + kG K with "
        "**kB = 2κ**.\n\n"
        "Any key can be overridden from the command line: `--set solver.tolerance=1e-9`, "
        "`--set mesh.fit=control`, `--set load.0.value=5` (TOML value syntax; a bare word is "
        "a string; array entries by index). Overrides are validated like the file and "
        "recorded in summary.json `overrides`.\n\n"
        "Top-level sections: `[case]`, `[mesh]` (required), `[material]` (required), "
        "`[constraints]`, `[[boundary]]`, `[[load]]`, `[continuation]`, `[solver]`, "
        "`[output]`, `[[measure]]`.\n\n"
        "### Region selectors\n\n"
        "`[[boundary]]`, `[[load]]` and `[[measure]]` entries name their region with exactly "
        "one of: `loop` (boundary loop index or name), `nearest_point` (the loop nearest a "
        "point), `point` (the vertex nearest a point), `center` + `radius` (ball), `axis` + "
        "`radius` [+ `axis_point`] (cylinder), `box_min` + `box_max`, `group` (OBJ "
        "group/material), `plane_normal` [+ `plane_point`] (half space), `all = true`. They "
        "work on imported meshes as on generated ones; a region that selects nothing is an "
        "error.\n\n";
  os << schema_markdown(case_schema());
  return os.str();
}

std::string to_string(MeshSpec::Generator g) {
  switch (g) {
    case MeshSpec::Generator::none:
      return "none";
    case MeshSpec::Generator::icosphere:
      return "icosphere";
    case MeshSpec::Generator::disk:
      return "disk";
    case MeshSpec::Generator::annulus:
      return "annulus";
    case MeshSpec::Generator::tube:
      return "tube";
    case MeshSpec::Generator::torus:
      return "torus";
  }
  return "?";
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

std::string to_string(Load::Type t) {
  switch (t) {
    case Load::Type::point_force:
      return "point_force";
    case Load::Type::patch_force:
      return "patch_force";
    case Load::Type::band_pressure:
      return "band_pressure";
    case Load::Type::pressure:
      return "pressure";
    case Load::Type::displacement:
      return "displacement";
  }
  return "?";
}

std::string to_string(Measure::Type t) {
  switch (t) {
    case Measure::Type::reaction_force:
      return "reaction_force";
    case Measure::Type::displacement:
      return "displacement";
    case Measure::Type::max_H:
      return "max_H";
    case Measure::Type::min_H:
      return "min_H";
    case Measure::Type::footprint_radius:
      return "footprint_radius";
    case Measure::Type::symmetry:
      return "symmetry";
    case Measure::Type::area:
      return "area";
    case Measure::Type::volume:
      return "volume";
    case Measure::Type::tube_radius:
      return "tube_radius";
    case Measure::Type::rim_asymmetry:
      return "rim_asymmetry";
    case Measure::Type::delta_h_median:
      return "delta_h_median";
    case Measure::Type::coat_area:
      return "coat_area";
    case Measure::Type::neck_axis_ratio:
      return "neck_axis_ratio";
    case Measure::Type::neck_offset:
      return "neck_offset";
    case Measure::Type::neck_ring_radius:
      return "neck_ring_radius";
    case Measure::Type::axial_skewness:
      return "axial_skewness";
  }
  return "?";
}

}  // namespace memshell::scene

#pragma once
// The case model: plain, validated structs filled from a case file by parse_case()
// (case_file.h). Every field carries the unit of the case file (nm, pN, pN nm, pN/nm,
// pN/nm^2). Keys and defaults are documented in docs/case-reference.md, generated from
// the same declarations that parse them.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/scene/region_selector.h"

namespace memshell::scene {

/// [mesh]: a file (path relative to the case file) or a generator.
struct MeshSpec {
  enum class Generator { none, icosphere, disk, annulus, tube, torus };
  std::string file;           ///< as written in the case file ("" with a generator)
  std::string resolved_file;  ///< file resolved against the case file's directory
  Generator generator = Generator::none;
  double radius = 0.0;                              ///< nm: icosphere, disk, tube
  int level = 0;                                    ///< icosphere subdivision level
  double edge_length = 0.0;                         ///< nm: disk, annulus, tube target edge length
  double edge_length_outer = 0.0;  ///< nm: disk, annulus edge length at the outer rim (0: uniform)
  bool regular_rims = false;       ///< disk, annulus: 3 faces per rim vertex (mesh/generators.h)
  double inner = 0.0;                               ///< nm: annulus inner radius
  double outer = 0.0;                               ///< nm: annulus outer radius
  double length = 0.0;                              ///< nm: tube length
  double R = 0.0;                                   ///< nm: torus major radius
  double r = 0.0;                                   ///< nm: torus minor radius
  int n_major = 0;                                  ///< torus segments around the major circle
  int n_minor = 0;                                  ///< torus segments around the tube
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< per-axis scaling (ellipsoids)
  enum class Fit { normal, interpolate, control };
  /// normal: limit points moved along the normals into the vertices' tangent planes (rims
  /// interpolated); interpolate: limit points at the vertices; control: vertices are the
  /// control points (discretisation/loop_surface.h).
  Fit fit = Fit::normal;
  int refine = 0;              ///< global Loop subdivision levels of the control mesh
  /// Deliberate distortion (tools/stress, mesh/generators.h): the fraction of interior
  /// edges to try flipping (valence spread), then a random in-plane vertex move of up to
  /// `jitter` times the shortest incident edge (icosphere: kept on the sphere).
  double flips = 0.0;
  double jitter = 0.0;
  int seed = 1;  ///< seed of flips (seed) and jitter (seed + 1), as the generator specs
};

/// [material.H0_field]: spontaneous curvature varying over the surface,
/// H0(s) = out + (in - out) * ½(1 - tanh((s - radius)/width)), s a distance from center.
struct H0Field {
  enum class Coordinate { radius, geodesic, area };
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< nm
  double radius = 0.0;         ///< nm (for coordinate = area: sqrt(A/pi) of the coat)
  double width = 0.0;          ///< nm
  double value_inside = 0.0;   ///< 1/nm
  double value_outside = 0.0;  ///< 1/nm
  Coordinate coordinate = Coordinate::radius;
};

/// [material.stabilisation]: in-plane shear/viscous regularisation (paper: the
/// in-plane modes are otherwise singular).
struct Stabilisation {
  enum class Reference { initial, previous_step };
  /// What the shear term sees: all motion, or the tangential part of each control point's
  /// motion since the last converged state (physics/tangential_projection.h).
  enum class Projection { none, tangential };
  std::optional<double> mu;  ///< pN/nm; unset: the default of scene.h
  Reference reference = Reference::previous_step;
  Projection projection = Projection::none;
  /// previous_step: at most this many Newton solves per continuation step, each
  /// re-referenced to the last; 0 = the default (8 closed, 1 open; docs/solver.md).
  int passes = 0;
};

/// [material]
struct Material {
  double kB = 0.0;  ///< bending modulus, pN nm; kB = 2κ (w = kB (H − H0)² + kG K)
  double kG = 0.0;  ///< Gaussian modulus, pN nm
  double H0 = 0.0;  ///< constant spontaneous mean curvature, 1/nm
  std::optional<H0Field> H0_field;
  std::optional<Stabilisation> stabilisation;
};

/// [constraints]
struct Constraints {
  enum class Area { none, global, local };
  enum class Volume { none, fixed, value };
  Area area = Area::none;
  Volume volume = Volume::none;
  double volume_value = 0.0;  ///< nm^3, for Volume::value
  /// Reduced volume v = V / (4π/3 R_A³), R_A = sqrt(A/4π); the target volume follows
  /// from the (constrained) area. Implies a volume constraint.
  std::optional<double> reduced_volume;
  double tension = 0.0;   ///< pN/nm, γ ≥ 0 (reservoir tension at the rim / area penalty)
  double pressure = 0.0;  ///< pN/nm², inside minus outside (closed surfaces)
  /// area = local: modulus K_a of the augmented Lagrangian (pN/nm); absent = the scene's
  /// default (scene.h).
  std::optional<double> area_modulus;
  /// area = local: the Uzawa updates stop when max |J - 1| over the quadrature points is
  /// at most this.
  double area_tolerance = 1e-6;
  /// area = local: how J = 1 is held (docs/solver.md "Local area incompressibility"):
  /// weak = one constraint per node, int N_a (J - 1) dA = 0 (physics/weak_local_area.h);
  /// subgrid (default, the stable pair) = weak with the hats of the input mesh and the
  /// displacement on the control mesh subdivided at least once (mesh.refine >= 1 implied);
  /// pointwise = at every quadrature point (physics/local_area.h; over-constrained).
  enum class LocalAreaForm { subgrid, weak, pointwise };
  LocalAreaForm local_area_form = LocalAreaForm::subgrid;
  /// area = local, weak form: where the multiplier hats live (discretisation/node_patches.h):
  /// the control mesh, or the input mesh under a once-subdivided control mesh (subgrid).
  enum class LocalAreaMesh { control, input };
  LocalAreaMesh local_area_mesh = LocalAreaMesh::control;
};

/// [[boundary]]: a condition on one boundary loop, imposed on the limit surface.
struct BoundaryCondition {
  enum class Type { clamped, pinned, free, slope, roller };
  RegionSelector where;
  Type condition = Type::clamped;
  double angle_deg = 0.0;  ///< slope: angle between the surface and the plane ⟂ direction
  Eigen::Vector3d direction =
      Eigen::Vector3d::UnitZ();   ///< slope: reference normal; roller: the free direction
  std::optional<double> penalty;  ///< pN/nm (0/absent = the solver's default enforcement)
  /// pN/nm: the position's penalty alone, overriding `penalty` for it (the slope keeps
  /// penalty h²). A soft slope penalty keeps the tangent definite (piezo_footprint.md 5b);
  /// the position penalty does not need to be soft, and a stiff one lets the position's
  /// Uzawa updates converge in a few steps.
  std::optional<double> position_penalty;
  /// enforcement = "augmented": multipliers per rim edge for the position and slope
  /// conditions, updated by Uzawa between Newton solves (slope_penalty.h).
  bool augmented = false;
  /// augmented: the Uzawa updates stop when the edge means of the slope mismatch
  /// n . unit(tau x n*) and of |x_c − x*_c| / h (h the mean edge length) are at most this.
  double tolerance = 1e-4;
  /// clamped, pinned, slope: hold the rim's position along `direction` only and let it slide
  /// in the plane ⟂ direction (the paper's budding rim, Fig. 1c); the in-plane rigid motions
  /// are then removed by fixing control points (Scene::choose_in_plane_rigid_dofs).
  bool slide = false;
  /// The reservoir's pull on a sliding or free rim (pN/nm): energy −γ · (the area the rim
  /// encloses, projected on the plane ⟂ direction), physics/frame_tension.h.
  double tension = 0.0;
};

/// [[load]]
struct Load {
  enum class Type { point_force, patch_force, band_pressure, pressure, displacement };
  Type type = Type::point_force;
  RegionSelector where;
  /// Magnitude: pN (point_force, patch_force total), pN/nm² (pressures), nm (displacement).
  double value = 0.0;
  /// ramp = [start, stop]: the magnitude goes linearly over the continuation steps.
  std::optional<std::pair<double, double>> ramp;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit; forces and displacement
  /// band_pressure with `half_width`: the band |(X - center) . axis| <= half_width on the
  /// reference surface, the axis form of the pressure (band_pressure.h) and an optional
  /// smooth edge of width edge_width inside the band (where is then Kind::all).
  struct AxisBand {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< nm, on the axis
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit
    double half_width = 0.0;                           ///< nm
    double edge_width = 0.0;                           ///< nm, 0 = sharp edge
    enum class Profile { step, cosine, tanh };
    Profile profile = Profile::step;
  };
  std::optional<AxisBand> band;
};

/// [continuation]: which number is ramped and how.
struct Continuation {
  enum class Method { load, arc_length };
  std::string parameter;  ///< dotted case key ("constraints.tension", "load[0].value"), "" = load
                          ///< factor only
  std::vector<double> values;  ///< the parameter values, in order (steps values if parameter is "")
  bool adaptive = false;
  Method method = Method::load;
  int max_cutbacks = 8;
  /// At a detected bifurcation, perturb along the critical mode and re-solve with inertia
  /// control (docs/stability.md); amplitude = branch_amplitude * mean edge length.
  bool branch_switch = false;
  double branch_amplitude = 0.1;
  /// method = arc_length: [continuation.arc_length] (solver/arc_length.h). Steps are scaled
  /// arc lengths in parameter units; the path runs from values.front() to values.back().
  struct ArcLength {
    double initial_step = 0.0;  ///< first step (parameter units)
    double min_step = 0.0;      ///< give up below this step
    double max_step = 0.0;      ///< largest step; 0 = |stop - start|
    int max_steps = 200;        ///< converged points before the run stops
    double scale = 0.0;         ///< theta (nm per parameter unit); 0 = |du/dp| at the start
  } arc_length;
};

/// [solver]
struct SolverSettings {
  double tolerance = 1e-10;  ///< relative residual
  int max_iterations = 50;
  bool line_search = true;
  bool trust_region = false;  ///< Levenberg-Marquardt trust region instead (newton.h)
  int threads = 0;        ///< 0 = all cores
  bool stability = true;  ///< inertia / smallest eigenvalues at converged steps
  /// Smallest eigenpairs of the constrained Hessian per step (with stability; 0 = inertia only).
  int eigenvalues = 3;
  /// Re-solve inside a step where the inertia changes to locate the critical point.
  bool locate_critical = true;
  /// Newton's inertia control (minimisation); false = plain root finding, which follows
  /// unstable branches (e.g. a symmetric state past its bifurcation).
  bool inertia_control = true;
  /// Newton update: full (every free dof) or normal (closed surfaces: each control point
  /// along its unit normal, re-chosen per pass; docs/solver.md "Normal-only updates on
  /// closed surfaces").
  enum class Update { full, normal };
  Update update = Update::full;
  /// update = normal: the normals, limit-surface (limit masks) or area-weighted control mesh.
  enum class Normals { limit, control };
  Normals normals = Normals::limit;
  /// update = normal: passes per solve at most.
  int normal_passes = 50;
};

/// [output]
struct OutputSettings {
  std::string directory;             ///< "" = out/<case name>
  std::vector<std::string> formats;  ///< final mesh: obj, ply, stl
  int every = 1;   ///< write steps/*.vtp every N converged steps (the last one always)
  int refine = 1;  ///< subdivision levels of the written limit-surface mesh
  std::vector<std::string> fields;
  bool modes = false;  ///< the smallest eigenmodes as point data mode_0, mode_1, ... in steps/*.vtp
};

/// [[measure]]: a quantity reported per step (summary.json measures, history.csv column).
struct Measure {
  enum class Type {
    reaction_force,
    displacement,
    max_H,
    min_H,
    footprint_radius,
    symmetry,
    area,
    volume,
    tube_radius,
    rim_asymmetry,
    delta_h_median,
    coat_area,
    neck_axis_ratio,
    neck_offset,
    neck_ring_radius,
    axial_skewness
  };
  Type type = Type::displacement;
  std::string name;  ///< column name (default: the type)
  RegionSelector where;
  enum class Component { x, y, z, normal, magnitude };
  Component component = Component::z;
  /// tube_radius (tube_radius.h): the height band starts above_base above the base plane
  /// and ends below_tip below the tip (nm); the axis is the selector's `axis`/`axis_point`.
  double above_base = 0.0;
  double below_tip = 0.0;
  /// footprint_radius (rim_measures.h): u has fallen to this fraction of its rim value.
  double fraction = 0.1;
  /// rim_asymmetry (rim_measures.h): sampling circle this far outside the rim (nm), and the
  /// Fourier mode reported (0: (max - min) / mean).
  double offset = 1.0;
  int mode = 0;
};

struct Case {
  std::string name;
  std::string description;
  std::string file;  ///< case file path as given
  MeshSpec mesh;
  Material material;
  Constraints constraints;
  std::vector<BoundaryCondition> boundaries;
  std::vector<Load> loads;
  Continuation continuation;
  SolverSettings solver;
  OutputSettings output;
  std::vector<Measure> measures;
  /// Line of every key given in the file, by dotted path ("constraints.volume"), for
  /// errors found later (e.g. once the mesh is known).
  std::map<std::string, int> lines;
  int line(const std::string& dotted_key) const {
    auto it = lines.find(dotted_key);
    return it == lines.end() ? 0 : it->second;
  }
};

std::string to_string(MeshSpec::Generator g);
std::string to_string(BoundaryCondition::Type t);
std::string to_string(Load::Type t);
std::string to_string(Measure::Type t);

}  // namespace memshell::scene

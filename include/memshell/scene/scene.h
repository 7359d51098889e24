#pragma once
// The scene: everything a case file asks for, built once per mesh and then only re-tuned
// along a continuation (docs/design.md "Architecture": case file -> Scene -> ... -> Solver).
//
// What a Scene holds (only the terms the case needs, by unique_ptr):
//  - the LoopSurface of the case mesh (fit per mesh.fit, mesh.refine global subdivisions);
//  - the physics terms: bending kB (H - H0)^2 (kB = 2 kappa) always; Gaussian kG K if kG != 0
//    in any step; tension gamma A if gamma != 0 in any step; pressure if p != 0; the loads;
//    the rim penalties of the [[boundary]] entries; shear stabilisation always (the Helfrich
//    energy has no in-plane stiffness); their names are active_terms();
//  - term bindings (penalties and loads limited to their elements), fixed dofs and the
//    global constraints (area -> tension multiplier, volume -> pressure multiplier), and the
//    Assembler built from them.
//
// Decisions (documented here because they shape every run):
//  * Rigid-body modes. If nothing anchors the surface (closed surfaces; open ones without a
//    clamped/pinned/slope/roller rim or a displacement load) six control-point dofs are fixed
//    by a 3-2-1 choice: vertex a (x, y, z), b far from a (the two components most
//    perpendicular to b - a), c far from the line ab (the component along (b - a) x (c - a)).
//    The energy and the constraints are invariant under rigid motions of the control points
//    (Loop basis functions reproduce affine maps), so at equilibrium the reactions at these
//    dofs vanish and the shape is not biased (tests/scene/run_case_test.cpp checks it).
//  * Rims are imposed on the LIMIT surface by penalties integrated along boundary_edges():
//    clamped = PositionPenalty (all components) + SlopePenalty (reference normal); pinned =
//    PositionPenalty; slope = PositionPenalty + SlopePenalty(angle about direction); roller =
//    PositionPenalty with the free (axis) direction unmasked. Why penalties and not fixed
//    control points: fixing the rim and ghost control points does not fix the limit curve
//    (the limit mask at a rim vertex reaches into the interior ring). Defaults scale with kB
//    and the mean edge length h: k_pos = 1e3 kB / h^3 (pN/nm^2), k_slope = 1e3 kB / h (pN); a
//    case's `penalty` replaces k_pos (k_slope = penalty h^2). The violation is O(f h^3/(1e3
//    kB)) per unit rim force; the tests measure it (rim displacement < 1e-3 h).
//  * Shear stabilisation: mu from [material.stabilisation] or the default
//    max(1e-3 kB / h^2, 2 gamma) (a tension makes in-plane shear unstable at order gamma);
//    reference "previous_step" (default) measures shear against the last converged state
//    (set_reference_configuration after each converged step), "initial" against the start.
//    The shear-only energy leaves the conformal in-plane modes free (on a sphere the three
//    non-rotational Moebius modes: measured smallest reduced-Hessian eigenvalues ~1e-6 of
//    the largest, and Newton stalls at a relative residual ~1e-5). So where nothing else
//    uses the reference configuration (no rim penalty, no displacement load: closed
//    vesicles), a dilational part is added, LocalAreaTerm(Ka = mu, lambda = 0) =
//    int mu/2 (J - 1)^2 dA, and the state's reference X follows the converged steps
//    (rereferences_state(); loads per reference area then refer to the last step's area).
//  * Point forces are spread over the faces around the nearest vertex (SurfaceForce with
//    weight 1/A_patch); patch forces over the selected faces. Displacement loads fix the
//    three components of the selected vertices' control points at X + u d (the region
//    translates rigidly by u d).
//  * Local area incompressibility (constraints.area = "local"): LocalAreaTerm on every
//    surface element, int [lambda (J - 1) + K_a/2 (J - 1)^2] dA with a per-quadrature-point
//    multiplier field lambda (pN/nm, the local tension) that a run's relaxation passes
//    update between Newton solves (Uzawa, LocalAreaField::update) until
//    max |J - 1| <= constraints.area_tolerance.
//    J is measured against the initial configuration: the dilational part above is then not
//    added and the state is never re-referenced (the shear stabilisation keeps its own
//    previous-step reference). K_a default max(1e4 kB / h^2, 100 gamma): Uzawa contracts
//    max |J - 1| per update by a factor that falls as K_a grows against the bending and
//    tension stiffness (docs/solver.md "Local area incompressibility": on a level-2 sphere
//    with H0, 1e3 kB / h^2 leaves max |J - 1| = 5e-5 after 30 updates, 1e4 kB / h^2 reaches
//    5e-7 in 7; 10 kB / h^2 makes Newton stall on the soft in-plane modes).
//    With constraints.local_area_form = "weak" the WeakLocalAreaTerm on the node patches
//    (discretisation/node_patches.h, passed to the Assembler as node-patch work items)
//    replaces it: one multiplier per node (hats of the control mesh, or of the input mesh
//    under mesh.refine = 1: the stable subgrid pair), same K_a default, Uzawa
//    lambda_a <- lambda_a + K_a g_a / m_a (docs/solver.md, measured table).
//  * Reduced volume v: target V = v (4 pi / 3) R_A^3, R_A = sqrt(A / 4 pi), A = the area
//    target (the initial area).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/assembler.h"
#include "memshell/assembly/state.h"
#include "memshell/core/log.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/node_patches.h"
#include "memshell/mesh/triangle_mesh.h"
#include "memshell/physics/quadrature_field.h"
#include "memshell/physics/term.h"
#include "memshell/scene/case.h"
#include "memshell/scene/load_terms.h"
#include "memshell/scene/local_area_field.h"
#include "memshell/scene/local_area_terms.h"
#include "memshell/scene/membrane_terms.h"
#include "memshell/scene/rim_field.h"
#include "memshell/scene/rim_terms.h"
#include "memshell/scene/scene_context.h"
#include "memshell/scene/scene_parameters.h"
#include "memshell/scene/stabilisation_terms.h"
#include "memshell/scene/term_set.h"

namespace memshell::physics {
class BendingTerm;
class TensionTerm;
class FrameTensionTerm;
class PressureTerm;
class ShearStabilisationTerm;
class TangentialProjection;
class SurfaceForceTerm;
class BandPressureTerm;
class SlopePenaltyTerm;
class PositionPenaltyTerm;
class LocalAreaTerm;
class WeakLocalAreaTerm;
class QuadratureField;
}  // namespace memshell::physics

namespace memshell::scene {

class CoatCoordinate;

class Scene {
 public:
  /// Builds the scene. Call validate_case_mesh first (selectors, closedness).
  /// @param[in] c      the case (its first continuation step, case_at_step(loaded, 0))
  /// @param[in] mesh   the control mesh of the case (build_case_mesh), nm
  /// @param[in] steps  the case at every continuation step: a term is built if any step
  ///                   needs it (e.g. a tension ramped up from 0)
  /// @param[in] log    warnings (unsupported options, default choices)
  /// @throws InputError for options the scene does not support (names the key)
  Scene(const Case& c, const mesh::TriangleMesh& mesh, const std::vector<Case>& steps,
        const Log& log);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const mesh::TriangleMesh& mesh() const { return mesh_; }
  const std::vector<std::vector<mesh::VertexId>>& loops() const { return loops_; }
  const discretisation::LoopSurface& surface() const { return *surface_; }
  /// The surface with its control points set to x (for limit-surface measures/output).
  const discretisation::LoopSurface& surface_at(const Eigen::MatrixX3d& x);
  const assembly::Assembler& assembler() const { return *assembler_; }
  /// Names of the physics terms built (summary.json active_terms), in assembly order.
  const std::vector<std::string>& active_terms() const { return active_terms_; }
  const std::vector<RimBinding>& rims() const { return rim_terms_.rims; }
  /// Mean edge length of the case mesh (nm): the length scale of the defaults.
  double edge_length() const { return h_; }
  double stabilisation_modulus() const { return stabilisation_.mu; }
  /// The fixed dofs (3-2-1 choice and displacement loads), in assembler order.
  const std::vector<assembly::FixedDof>& fixed_dofs() const { return fixed_; }
  /// Index of the area / volume constraint in the assembler (-1 if none).
  int area_constraint() const { return area_constraint_; }
  int volume_constraint() const { return volume_constraint_; }

  /// Initial state: x = X = fitted control points, multipliers zero.
  assembly::State initial_state() const;
  /// Reference limit positions at the input vertices (n_in x 3, nm) and their normals.
  const Eigen::MatrixX3d& reference_limit_positions() const { return ref_limit_; }
  const Eigen::MatrixX3d& reference_limit_normals() const { return ref_normals_; }
  /// Initial area and (closed surfaces) volume of the limit surface.
  double initial_area() const { return area0_; }
  double initial_volume() const { return volume0_; }

  /// The continuation numbers of case c (c must have the structure of the built case).
  SceneParameters parameters(const Case& c) const;
  /// Hand every entry of p to its terms (continuation_parameters.h: kB, kG, H0, tension,
  /// pressure, loads, constraint targets, angles, rim tensions) without rebuilding anything
  /// (the sparsity pattern and the terms stay).
  void apply(const SceneParameters& p);
  /// Shorthand: apply(parameters(c)).
  void apply_case(const Case& c);
  const SceneParameters& current_parameters() const { return current_; }

  /// After a converged state x: the previous-step stabilisation measures shear against x
  /// from now on (not the "initial" reference), and the tangential projection of the
  /// stabilisation takes x and its control-mesh normals as its base.
  void set_reference_configuration(const Eigen::MatrixX3d& x);
  bool stabilisation_follows_steps() const { return stabilisation_.follows; }
  /// True if State::X must be set to the converged x after each step (dilational part).
  bool rereferences_state() const { return rereference_state_; }

  /// The multiplier fields (augmented_field.h) that a run's relaxation passes update: the
  /// local area's (constraints.area = "local", local_area_field.h) and the augmented rims'
  /// (boundary.N.enforcement = "augmented", rim_field.h); nullptr / empty without them.
  bool has_local_area() const { return local_area_field_ != nullptr; }
  /// The in-plane scheme: solver.update as given, or for "auto" the mesh gauge on a closed
  /// surface without local area under load stepping (the cases it is built and measured
  /// for: docs/solver.md "The mesh gauge") and the shear stabilisation elsewhere.
  model::SolverSettings::Update update() const { return update_; }
  /// The weak (per node) form of the local area constraint.
  bool has_weak_local_area() const { return local_area_field_ && local_area_field_->weak(); }
  LocalAreaField* local_area_field() { return local_area_field_.get(); }
  const LocalAreaField* local_area_field() const { return local_area_field_.get(); }
  bool has_rim_multipliers() const { return rim_field_ != nullptr; }
  RimField* rim_field() { return rim_field_.get(); }
  const RimField* rim_field() const { return rim_field_.get(); }
  using RimConditionError = scene::RimConditionError;
  /// Both, in that order (the ones the case has).
  std::vector<AugmentedField*> augmented_fields();

  /// H0 (1/nm) of the last applied case's field (or constant) at reference points (output:
  /// display vertices), with the field's coordinate (coat_coordinate.h).
  std::vector<double> H0_at(const std::vector<Eigen::Vector3d>& reference_points) const;
  bool has_H0() const { return membrane_.has_H0; }

 private:
  std::vector<double> H0_values(const Case& c) const;
  /// The Loop surface of the case mesh, its reference geometry and quadrature points, and
  /// the coat's coordinate.
  void build_surface(const Case& c, const Log& log);
  /// The global area and volume constraints (constraints.area = "global", volume).
  void add_global_constraints(const Case& c);

  Case case_;
  Case current_case_;  // last case given to apply_case (for H0_at)
  mesh::TriangleMesh mesh_;
  std::vector<std::vector<mesh::VertexId>> loops_;
  std::unique_ptr<discretisation::LoopSurface> surface_;
  TermSet terms_;
  std::vector<assembly::FixedDof> fixed_;
  std::vector<assembly::GlobalConstraint> constraints_;
  std::unique_ptr<assembly::Assembler> assembler_;
  std::vector<std::string> active_terms_;

  // The sections' terms, with typed handles to those whose numbers a continuation changes.
  MembraneTerms membrane_;
  StabilisationTerms stabilisation_;
  RimTerms rim_terms_;
  LoadTerms load_terms_;
  FrameTension frame_tension_;
  LocalAreaTerms local_area_;
  std::unique_ptr<LocalAreaField> local_area_field_;
  std::unique_ptr<RimField> rim_field_;
  std::unique_ptr<physics::Term> area_quantity_, volume_quantity_;

  Eigen::MatrixX3d X0_;                   // initial control points
  ReferenceQuadrature qp_;                // of the reference limit surface
  std::unique_ptr<CoatCoordinate> coat_;  // s of the H0 field at the qps (if it has a field)
  Eigen::MatrixX3d ref_limit_, ref_normals_;
  double h_ = 1.0;
  model::SolverSettings::Update update_ = model::SolverSettings::Update::full;
  double area0_ = 0.0, volume0_ = 0.0;
  bool rereference_state_ = false;
  int area_constraint_ = -1, volume_constraint_ = -1;
  SceneParameters current_;
};

}  // namespace memshell::scene

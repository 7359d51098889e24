#include "memshell/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "memshell/core/error.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/physics/area.h"
#include "memshell/physics/band_pressure.h"
#include "memshell/physics/bending.h"
#include "memshell/physics/frame_tension.h"
#include "memshell/physics/local_area.h"
#include "memshell/physics/position_penalty.h"
#include "memshell/physics/pressure.h"
#include "memshell/physics/shear_stabilisation.h"
#include "memshell/physics/slope_penalty.h"
#include "memshell/physics/surface_force.h"
#include "memshell/physics/tangential_projection.h"
#include "memshell/physics/tension.h"
#include "memshell/physics/volume.h"
#include "memshell/physics/weak_local_area.h"
#include "memshell/scene/coat_coordinate.h"
#include "memshell/scene/continuation_parameters.h"
#include "memshell/scene/normal_subspace.h"
#include "memshell/scene/rigid_modes.h"

namespace memshell::scene {

namespace {

constexpr double kPi = std::numbers::pi;

double mean_edge_length(const mesh::TriangleMesh& m) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      sum += (m.positions[f[k]] - m.positions[f[(k + 1) % 3]]).norm();
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : 1.0;
}

/// The in-plane scheme (Scene::update): "auto" is the mesh gauge where it applies.
SolverSettings::Update resolve_update(const Case& c, bool closed) {
  if (c.solver.update != SolverSettings::Update::automatic) return c.solver.update;
  const bool gauge_applies = closed && c.constraints.area != model::Constraints::Area::local &&
                             c.continuation.method != model::Continuation::Method::arc_length;
  return gauge_applies ? SolverSettings::Update::gauge : SolverSettings::Update::full;
}

}  // namespace

Scene::~Scene() = default;

Scene::Scene(const Case& c, const mesh::TriangleMesh& input, const std::vector<Case>& steps,
             const Log& log)
    : case_(c), mesh_(input) {
  std::vector<Case> all = steps;
  if (all.empty()) all.push_back(c);
  {
    const mesh::Connectivity conn(mesh_);
    loops_ = conn.boundary_loops();
  }
  h_ = mean_edge_length(mesh_);
  build_surface(c, log);
  const SceneContext ctx{c, all, mesh_, loops_, *surface_, X0_, qp_, h_, log};

  // The terms, section by section, in assembly order.
  membrane_ = add_membrane_terms(ctx, terms_);
  update_ = resolve_update(c, surface_->closed());
  // With the mesh gauge (assembly/mesh_gauge.h) it places the control points instead: no
  // stabilisation term, nothing to re-reference.
  if (update_ != SolverSettings::Update::gauge)
    stabilisation_ = add_shear_stabilisation(ctx, terms_);
  rim_terms_ = add_rim_terms(ctx, terms_);
  load_terms_ = add_load_terms(ctx, fixed_, terms_);
  frame_tension_ = add_frame_tension(ctx, rim_terms_.rims, terms_);
  if (!rim_terms_.anchored && !load_terms_.anchored) {
    auto rigid =
        rim_terms_.slide_axis >= 0
            ? in_plane_rigid_dofs(mesh_, surface_->control_mesh(), X0_, rim_terms_.slide_axis, log)
            : rigid_body_dofs(mesh_, surface_->control_mesh(), X0_, log);
    fixed_.insert(fixed_.end(), rigid.begin(), rigid.end());
  }
  rereference_state_ = add_dilational_stabilisation(ctx, stabilisation_, !rim_terms_.rims.empty(),
                                                    fixed_.size(), terms_);
  local_area_ = add_local_area_terms(ctx, terms_);
  add_global_constraints(c);

  active_terms_ = terms_.names();
  for (const auto& k : constraints_) active_terms_.push_back(k.name + "_constraint");
  assembler_ = std::make_unique<assembly::Assembler>(
      static_cast<int>(surface_->control_count()), surface_->elements(), surface_->boundary_edges(),
      terms_.bindings(), fixed_, constraints_,
      local_area_.patches ? local_area_.patches->assembly_items()
                          : std::vector<discretisation::ElementBasis>{});
  if (local_area_.pointwise || local_area_.weak)
    local_area_field_ = std::make_unique<LocalAreaField>(local_area_, qp_, *assembler_);
  if (!rim_terms_.augmented.empty())
    rim_field_ = std::make_unique<RimField>(rim_terms_.augmented, h_, *assembler_);
  current_case_ = c;
  apply_case(c);
}

std::vector<AugmentedField*> Scene::augmented_fields() {
  std::vector<AugmentedField*> f;
  if (local_area_field_) f.push_back(local_area_field_.get());
  if (rim_field_) f.push_back(rim_field_.get());
  return f;
}

void Scene::build_surface(const Case& c, const Log& log) {
  discretisation::LoopSurfaceOptions so;
  so.fit = c.mesh.fit == MeshSpec::Fit::control       ? discretisation::FitMode::control
           : c.mesh.fit == MeshSpec::Fit::interpolate ? discretisation::FitMode::interpolate
                                                      : discretisation::FitMode::normal_interpolate;
  // The subgrid local-area pair needs the displacement one level finer than the hats.
  so.control.min_subdivision_steps =
      subgrid_local_area(c) ? std::max(c.mesh.refine, 1) : c.mesh.refine;
  surface_ = std::make_unique<discretisation::LoopSurface>(mesh_, so);
  X0_ = surface_->control_points();
  ref_limit_ = surface_->limit_positions();
  ref_normals_ = surface_->limit_normals();
  area0_ = discretisation::surface_area(*surface_);
  volume0_ = surface_->closed() ? discretisation::enclosed_volume(*surface_) : 0.0;
  if (const std::string w = discretisation::fit_quality_warning(*surface_); !w.empty())
    log.warning(c.file + ": mesh.fit: " + w);
  // Reference quadrature points (for fields and patch weights).
  qp_ = reference_quadrature(*surface_);
  // The coat's coordinate at the reference quadrature points, once (coat_coordinate.h);
  // geodesic and area coordinates measure on the reference limit surface's display mesh
  // (2 x 2 sub-triangles per face: the polyhedral geodesic error is O(h^2 / 4)).
  if (c.material.H0_field) {
    const mesh::TriangleMesh display =
        c.material.H0_field->coordinate == H0Field::Coordinate::radius
            ? mesh::TriangleMesh{}
            : surface_->limit_mesh(2).mesh;
    coat_ = std::make_unique<CoatCoordinate>(*c.material.H0_field, display, qp_.points);
  }
}

void Scene::add_global_constraints(const Case& c) {
  area_quantity_ = std::make_unique<physics::AreaTerm>();
  volume_quantity_ = std::make_unique<physics::VolumeTerm>();
  if (c.constraints.area == Constraints::Area::global) {
    area_constraint_ = static_cast<int>(constraints_.size());
    constraints_.push_back({"area", area_quantity_.get(), area0_, {}});
  }
  if (c.constraints.volume != Constraints::Volume::none || c.constraints.reduced_volume) {
    if (!surface_->closed())
      throw InputError("a volume constraint needs a closed surface", c.file, "constraints.volume",
                       c.line("constraints.volume"));
    volume_constraint_ = static_cast<int>(constraints_.size());
    constraints_.push_back({"volume", volume_quantity_.get(), volume0_, {}});
  }
}

const discretisation::LoopSurface& Scene::surface_at(const Eigen::MatrixX3d& x) {
  surface_->set_control_points(x);
  return *surface_;
}

assembly::State Scene::initial_state() const {
  assembly::State s = assembler_->make_state(X0_);
  s.X = X0_;
  s.multipliers = Eigen::VectorXd::Zero(assembler_->constraint_count());
  return s;
}

std::vector<double> Scene::H0_at(const std::vector<Eigen::Vector3d>& points) const {
  const Material& m = current_case_.material;
  if (!m.H0_field) return std::vector<double>(points.size(), m.H0);
  std::vector<double> s = coat_->at(points);
  for (double& v : s) v = coat_profile(*m.H0_field, v);
  return s;
}

std::vector<double> Scene::H0_values(const Case& c) const {
  if (!c.material.H0_field) return std::vector<double>(qp_.points.size(), c.material.H0);
  if (!coat_ || !coat_->matches(*c.material.H0_field))
    throw InputError(
        "material.H0_field: the coat's centre and coordinate must be the same in "
        "every step (its radius, width and values may change)",
        c.file, "material.H0_field.center");
  std::vector<double> v = coat_->at_quadrature_points();
  for (double& x : v) x = coat_profile(*c.material.H0_field, x);
  return v;
}

SceneParameters Scene::parameters(const Case& c) const {
  const ParameterSources sources{
      .H0 = H0_values(c), .initial_area = area0_, .initial_volume = volume0_};
  SceneParameters p;
  for (const auto& entry : continuation_parameters()) p.values.push_back(entry.read(c, sources));
  if (c.loads.size() != case_.loads.size() || c.boundaries.size() != case_.boundaries.size())
    throw InputError("a continuation step changes the number of loads or boundaries", c.file);
  return p;
}

void Scene::apply_case(const Case& c) {
  apply(parameters(c));
  current_case_ = c;
}

void Scene::apply(const SceneParameters& p) {
  const auto entries = continuation_parameters();
  MEMSHELL_ASSERT(p.values.size() == entries.size(), "parameters of another list");
  ParameterTargets t{.built = case_,
                     .qp = qp_,
                     .membrane = membrane_,
                     .frame_tension = frame_tension_,
                     .rims = rim_terms_,
                     .loads = load_terms_,
                     .assembler = *assembler_,
                     .fixed = fixed_,
                     .X0 = X0_,
                     .area_constraint = area_constraint_,
                     .volume_constraint = volume_constraint_};
  for (std::size_t k = 0; k < entries.size(); ++k) entries[k].apply(p.values[k], t);
  current_ = p;
}

void Scene::set_reference_configuration(const Eigen::MatrixX3d& x) {
  if (stabilisation_.follows && stabilisation_.shear)
    stabilisation_.shear->set_previous_configuration(x);
  if (stabilisation_.projection)
    stabilisation_.projection->set_base(x, control_mesh_normals(surface_->control_mesh(), x));
}

}  // namespace memshell::scene

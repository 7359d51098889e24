#include "memshell/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "memshell/assembly/gather_controls.h"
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
  current_case_ = c;
  apply_case(c);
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
  SceneParameters p;
  p.kB = c.material.kB;
  p.H0 = H0_values(c);
  p.tension = c.constraints.tension;
  p.pressure = total_pressure(c);
  for (const auto& l : c.loads) p.load_values.push_back(l.value);
  p.area_target = area0_;
  if (c.constraints.reduced_volume) {
    const double RA = std::sqrt(p.area_target / (4.0 * kPi));
    p.volume_target = *c.constraints.reduced_volume * 4.0 * kPi / 3.0 * RA * RA * RA;
  } else if (c.constraints.volume == Constraints::Volume::value) {
    p.volume_target = c.constraints.volume_value;
  } else {
    p.volume_target = volume0_;
  }
  for (const auto& b : c.boundaries) {
    p.slope_angles.push_back(b.angle_deg * kPi / 180.0);
    p.rim_tensions.push_back(b.tension);
  }
  if (p.load_values.size() != case_.loads.size() ||
      p.slope_angles.size() != case_.boundaries.size())
    throw InputError("a continuation step changes the number of loads or boundaries", c.file);
  return p;
}

void Scene::apply_case(const Case& c) {
  apply(parameters(c));
  current_case_ = c;
}

void Scene::apply(const SceneParameters& p) {
  membrane_.bending->modulus() = physics::QuadratureField(p.kB);
  bool constant_H0 = true;
  for (double v : p.H0) constant_H0 &= v == (p.H0.empty() ? 0.0 : p.H0.front());
  if (constant_H0) {
    membrane_.bending->spontaneous_curvature() =
        physics::QuadratureField(p.H0.empty() ? 0.0 : p.H0[0]);
  } else {
    std::vector<std::vector<double>> v(qp_.counts.size());
    std::size_t off = 0;
    for (std::size_t e = 0; e < qp_.counts.size(); ++e) {
      v[e].assign(p.H0.begin() + off, p.H0.begin() + off + qp_.counts[e]);
      off += qp_.counts[e];
    }
    membrane_.bending->spontaneous_curvature() = physics::QuadratureField::from_values(v);
  }
  if (membrane_.tension) membrane_.tension->set_tension(p.tension);
  if (frame_tension_.term)
    frame_tension_.term->set_tension(
        p.rim_tensions[static_cast<std::size_t>(frame_tension_.boundary)]);
  if (membrane_.pressure) membrane_.pressure->set_pressure(p.pressure);
  for (const auto& lh : load_terms_.loads) {
    const Load& l = case_.loads[lh.load];
    const double value = p.load_values[lh.load];
    if (lh.force) lh.force->set_force(value * l.direction.normalized());
    if (lh.band) {
      physics::QuadratureField& f = lh.band->pressure();
      for (int e : lh.band_elements)
        for (int q = 0; q < qp_.counts[e]; ++q)
          f.at(e, q) = lh.band_profile.empty() ? value : value * lh.band_profile[e][q];
    }
    for (int fi : lh.fixed) {
      const auto& fd = fixed_[fi];
      const double target =
          X0_(fd.control.value, fd.component) + value * l.direction.normalized()[fd.component];
      assembler_->set_fixed_value(fd.control, fd.component, target);
    }
  }
  for (auto& [bi, term] : rim_terms_.slopes) term->set_angle(p.slope_angles[bi]);
  if (area_constraint_ >= 0) assembler_->set_constraint_target(area_constraint_, p.area_target);
  if (volume_constraint_ >= 0)
    assembler_->set_constraint_target(volume_constraint_, p.volume_target);
  current_ = p;
}

void Scene::set_reference_configuration(const Eigen::MatrixX3d& x) {
  if (stabilisation_.follows && stabilisation_.shear)
    stabilisation_.shear->set_previous_configuration(x);
  if (stabilisation_.projection)
    stabilisation_.projection->set_base(x, control_mesh_normals(surface_->control_mesh(), x));
}

namespace {
// Calls f(element index, ElementState) for every surface element at state s.
template <class F>
void for_each_surface_element(const assembly::Assembler& A, const assembly::State& s, F&& f) {
  const auto& elems = A.surface_elements();
  Eigen::MatrixX3d x, X;
  for (std::size_t ei = 0; ei < elems.size(); ++ei) {
    const auto& e = elems[ei];
    assembly::gather_controls(e, s, x, X);
    f(static_cast<int>(ei), physics::ElementState{e, x, X, static_cast<int>(ei)});
  }
}
}  // namespace

double Scene::local_area_modulus() const {
  return local_area_.pointwise ? local_area_.pointwise->modulus()
         : local_area_.weak    ? local_area_.weak->modulus()
                               : 0.0;
}

namespace {
// Calls f(patch index, ElementState) for every node patch of the weak local area term.
template <class F>
void for_each_node_patch(const assembly::Assembler& A, const assembly::State& s, F&& f) {
  const auto& items = A.node_patches();
  Eigen::MatrixX3d x, X;
  for (std::size_t a = 0; a < items.size(); ++a) {
    assembly::gather_controls(items[a], s, x, X);
    f(static_cast<int>(a), physics::ElementState{items[a], x, X, static_cast<int>(a)});
  }
}
}  // namespace

namespace {
// Calls f(edge index, ElementState) for the given boundary edges at state s.
template <class F>
void for_each_boundary_edge(const assembly::Assembler& A, const assembly::State& s,
                            const std::vector<int>& edges, F&& f) {
  const auto& elems = A.boundary_elements();
  Eigen::MatrixX3d x, X;
  for (int ei : edges) {
    const auto& e = elems[static_cast<std::size_t>(ei)];
    assembly::gather_controls(e, s, x, X);
    f(ei, physics::ElementState{e, x, X, ei});
  }
}
}  // namespace

Scene::RimConditionError Scene::rim_condition_error(const assembly::State& s) const {
  RimConditionError r;
  for (const auto& a : rim_terms_.augmented) {
    double slope = 0.0, position = 0.0;
    for_each_boundary_edge(*assembler_, s, a.edges, [&](int, const physics::ElementState& es) {
      if (a.slope) {
        slope = std::max(slope, std::abs(a.slope->edge_mismatch(es)));
        r.slope_pointwise = std::max(r.slope_pointwise, a.slope->point_mismatch(es));
      }
      if (a.position) position = std::max(position, a.position->condition_error(es));
    });
    r.slope = std::max(r.slope, slope);
    r.position = std::max(r.position, position);
    r.met = r.met && slope <= a.tolerance && position <= a.tolerance * h_;
  }
  return r;
}

void Scene::update_rim_multipliers(const assembly::State& s) {
  for (auto& a : rim_terms_.augmented)
    for_each_boundary_edge(*assembler_, s, a.edges, [&](int, const physics::ElementState& es) {
      if (a.slope) a.slope->update_multipliers(es);
      if (a.position) a.position->update_multipliers(es);
    });
}

std::vector<physics::QuadratureField> Scene::rim_multipliers() const {
  std::vector<physics::QuadratureField> l;
  for (const auto& a : rim_terms_.augmented) {
    l.push_back(a.position ? a.position->multipliers() : physics::QuadratureField(0.0));
    l.push_back(a.slope ? a.slope->multipliers() : physics::QuadratureField(0.0));
  }
  return l;
}

void Scene::set_rim_multipliers(const std::vector<physics::QuadratureField>& l) {
  if (l.size() != 2 * rim_terms_.augmented.size())
    throw Error("rim multipliers: " + std::to_string(l.size()) + " fields for " +
                std::to_string(rim_terms_.augmented.size()) + " augmented rims");
  for (std::size_t i = 0; i < rim_terms_.augmented.size(); ++i) {
    if (rim_terms_.augmented[i].position)
      rim_terms_.augmented[i].position->set_multipliers(l[2 * i]);
    if (rim_terms_.augmented[i].slope) rim_terms_.augmented[i].slope->set_multipliers(l[2 * i + 1]);
  }
}

std::vector<double> Scene::rim_multiplier_values() const {
  std::vector<double> v;
  for (const auto& f : rim_multipliers())
    for (int e = 0; e < f.element_count(); ++e)
      for (int q = 0; q < f.point_count(e); ++q) v.push_back(f(e, q));
  return v;
}

void Scene::set_rim_multiplier_values(const std::vector<double>& values) {
  std::vector<physics::QuadratureField> l = rim_multipliers();
  std::size_t k = 0;
  for (auto& f : l)
    for (int e = 0; e < f.element_count(); ++e)
      for (int q = 0; q < f.point_count(e); ++q) {
        if (k >= values.size()) break;
        f.at(e, q) = values[k++];
      }
  const std::size_t expected = rim_multiplier_values().size();
  if (values.size() != expected)
    throw Error("rim multipliers: " + std::to_string(values.size()) + " values for " +
                std::to_string(expected) + " rim quadrature values");
  set_rim_multipliers(l);
}

double Scene::max_slope_multiplier() const {
  double m = 0.0;
  for (const auto& a : rim_terms_.augmented) {
    if (!a.slope) continue;
    const auto& l = a.slope->multipliers();
    for (int e : a.edges)
      for (int q = 0; q < l.point_count(e); ++q) m = std::max(m, std::abs(l(e, q)));
  }
  return m;
}

double Scene::local_area_error(const assembly::State& s) const {
  double worst = 0.0;
  if (local_area_.weak) {
    for_each_node_patch(*assembler_, s, [&](int, const physics::ElementState& es) {
      double g = 0.0, m = 0.0;
      local_area_.weak->constraint(es, g, m, nullptr, nullptr);
      worst = std::max(worst, std::abs(g) / m);
    });
    return worst;
  }
  if (!local_area_.pointwise) return 0.0;
  Eigen::VectorXd J;
  for_each_surface_element(*assembler_, s, [&](int, const physics::ElementState& es) {
    physics::LocalAreaTerm::area_ratios(es, J);
    worst = std::max(worst, (J.array() - 1.0).abs().maxCoeff());
  });
  return worst;
}

double Scene::update_local_area(const assembly::State& s) {
  double worst = 0.0;
  if (local_area_.weak) {
    for_each_node_patch(*assembler_, s, [&](int, const physics::ElementState& es) {
      worst = std::max(worst, local_area_.weak->update_multiplier(es));
    });
    return worst;
  }
  if (!local_area_.pointwise) return 0.0;
  for_each_surface_element(*assembler_, s, [&](int, const physics::ElementState& es) {
    worst = std::max(worst, local_area_.pointwise->update_multipliers(es));
  });
  return worst;
}

namespace {
// The multiplier values and their reference-area weights (quadrature points w dA, or the
// lumped node masses m_a of the weak form).
void multiplier_samples(const physics::LocalAreaTerm* pointwise,
                        const physics::WeakLocalAreaTerm* weak, const std::vector<int>& qp_counts,
                        const std::vector<double>& qp_area, const std::vector<double>& node_mass,
                        std::vector<double>& value, std::vector<double>& weight) {
  value.clear();
  weight.clear();
  if (weak) {
    value.assign(weak->multipliers().data(),
                 weak->multipliers().data() + weak->multipliers().size());
    weight = node_mass;
    return;
  }
  if (!pointwise) return;
  std::size_t k = 0;
  for (std::size_t e = 0; e < qp_counts.size(); ++e)
    for (int q = 0; q < qp_counts[e]; ++q, ++k) {
      value.push_back(pointwise->multipliers()(static_cast<int>(e), q));
      weight.push_back(qp_area[k]);
    }
}
}  // namespace

double Scene::mean_local_multiplier() const {
  std::vector<double> v, w;
  multiplier_samples(local_area_.pointwise, local_area_.weak, qp_.counts, qp_.area,
                     local_area_.node_mass, v, w);
  double sum = 0.0, area = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    sum += w[k] * v[k];
    area += w[k];
  }
  return area > 0.0 ? sum / area : 0.0;
}

double Scene::local_multiplier_spread() const {
  std::vector<double> v, w;
  multiplier_samples(local_area_.pointwise, local_area_.weak, qp_.counts, qp_.area,
                     local_area_.node_mass, v, w);
  if (v.empty()) return 0.0;
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}

double Scene::local_multiplier_rms_deviation() const {
  std::vector<double> v, w;
  multiplier_samples(local_area_.pointwise, local_area_.weak, qp_.counts, qp_.area,
                     local_area_.node_mass, v, w);
  const double mean = mean_local_multiplier();
  double sum = 0.0, area = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    sum += w[k] * (v[k] - mean) * (v[k] - mean);
    area += w[k];
  }
  return area > 0.0 ? std::sqrt(sum / area) : 0.0;
}

const physics::QuadratureField& Scene::local_multipliers() const {
  if (!local_area_.pointwise) throw Error("the scene has no pointwise local area term");
  return local_area_.pointwise->multipliers();
}

void Scene::set_local_multipliers(const physics::QuadratureField& lambda) {
  if (!local_area_.pointwise) throw Error("the scene has no pointwise local area term");
  bool fits = lambda.element_count() == static_cast<int>(qp_.counts.size());
  for (std::size_t e = 0; fits && e < qp_.counts.size(); ++e)
    fits = lambda.point_count(static_cast<int>(e)) == qp_.counts[e];
  if (!fits)
    throw Error("local area multipliers: the field does not fit the surface's " +
                std::to_string(qp_.counts.size()) + " elements and their quadrature points");
  local_area_.pointwise->multipliers() = lambda;
}

std::vector<double> Scene::local_multiplier_values() const {
  std::vector<double> v, w;
  multiplier_samples(local_area_.pointwise, local_area_.weak, qp_.counts, qp_.area,
                     local_area_.node_mass, v, w);
  return v;
}

void Scene::set_local_multiplier_values(const std::vector<double>& values) {
  if (!has_local_area()) throw Error("the scene has no local area term");
  if (local_area_.weak) {
    if (values.size() != static_cast<std::size_t>(local_area_.weak->multipliers().size()))
      throw Error("local area multipliers: " + std::to_string(values.size()) + " values for " +
                  std::to_string(local_area_.weak->multipliers().size()) + " nodes");
    for (std::size_t a = 0; a < values.size(); ++a)
      local_area_.weak->multipliers()[static_cast<Eigen::Index>(a)] = values[a];
    return;
  }
  if (values.size() != qp_.area.size())
    throw Error("local area multipliers: " + std::to_string(values.size()) + " values for " +
                std::to_string(qp_.area.size()) + " quadrature points");
  std::size_t k = 0;
  for (std::size_t e = 0; e < qp_.counts.size(); ++e)
    for (int q = 0; q < qp_.counts[e]; ++q)
      local_area_.pointwise->multipliers().at(static_cast<int>(e), q) = values[k++];
}

}  // namespace memshell::scene

#include "memshell/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "memshell/assembly/gather_controls.h"
#include "memshell/core/error.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/physics/area.h"
#include "memshell/physics/band_pressure.h"
#include "memshell/physics/bending.h"
#include "memshell/physics/gaussian.h"
#include "memshell/physics/local_area.h"
#include "memshell/physics/weak_local_area.h"
#include "memshell/physics/position_penalty.h"
#include "memshell/physics/pressure.h"
#include "memshell/physics/frame_tension.h"
#include "memshell/physics/shear_stabilisation.h"
#include "memshell/physics/slope_penalty.h"
#include "memshell/physics/surface_force.h"
#include "memshell/physics/tangential_projection.h"
#include "memshell/physics/tension.h"
#include "memshell/physics/volume.h"
#include "memshell/scene/coat_coordinate.h"
#include "memshell/scene/normal_subspace.h"
#include "memshell/scene/region_selector.h"
#include "memshell/scene/select_controls.h"

namespace memshell::scene {

namespace {

constexpr double kPi = std::numbers::pi;

// Default penalty factors (scene.h): k_pos = 1e3 kB / h^3, k_slope = 1e3 kB / h.
constexpr double kPositionPenaltyFactor = 1e3;
constexpr double kSlopePenaltyFactor = 1e3;
// Default stabilisation mu = 1e-3 kB / h^2 (scene.h).
constexpr double kStabilisationFactor = 1e-3;
// Default local area modulus K_a = max(1e4 kB / h^2, 100 gamma) (scene.h).
constexpr double kLocalAreaFactor = 1e4;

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

double total_pressure(const Case& c) {
  double p = c.constraints.pressure;
  for (const auto& l : c.loads)
    if (l.type == Load::Type::pressure) p += l.value;
  return p;
}

/// Whether the rim holds every rigid motion of the patch (a sliding rim holds only the
/// motion along its direction and the tilts).
bool anchors_position(const BoundaryCondition& b) {
  return b.condition != BoundaryCondition::Type::free && !b.slide;
}

/// The coordinate axis a unit vector lies on, or -1.
int coordinate_axis(const Eigen::Vector3d& d) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(d[k]) - 1.0) < 1e-12) return k;
  return -1;
}

/// The largest reservoir tension of any step, on the membrane or on a rim (pN/nm): the scale
/// of the indefinite in-plane stress that the stabilisation and the area modulus must exceed.
double max_tension(const std::vector<Case>& all) {
  double gamma = 0.0;
  for (const auto& s : all) {
    gamma = std::max(gamma, std::abs(s.constraints.tension));
    for (const auto& b : s.boundaries) gamma = std::max(gamma, std::abs(b.tension));
  }
  return gamma;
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
  const double kB = c.material.kB;

  // --- Discretisation -------------------------------------------------------------------
  discretisation::LoopSurfaceOptions so;
  so.fit = c.mesh.fit == MeshSpec::Fit::control       ? discretisation::FitMode::control
           : c.mesh.fit == MeshSpec::Fit::interpolate ? discretisation::FitMode::interpolate
                                                      : discretisation::FitMode::normal_interpolate;
  // The subgrid local-area pair needs the displacement one level finer than the hats.
  const bool subgrid_area = c.constraints.area == Constraints::Area::local &&
                            c.constraints.local_area_form == Constraints::LocalAreaForm::subgrid;
  so.control.min_subdivision_steps = subgrid_area ? std::max(c.mesh.refine, 1) : c.mesh.refine;
  surface_ = std::make_unique<discretisation::LoopSurface>(mesh_, so);
  X0_ = surface_->control_points();
  ref_limit_ = surface_->limit_positions();
  ref_normals_ = surface_->limit_normals();
  area0_ = discretisation::surface_area(*surface_);
  volume0_ = surface_->closed() ? discretisation::enclosed_volume(*surface_) : 0.0;
  if (const std::string w = discretisation::fit_quality_warning(*surface_); !w.empty())
    log.warning(c.file + ": mesh.fit: " + w);

  // Reference quadrature points (for fields and patch weights).
  const auto& elements = surface_->elements();
  std::vector<double> qp_area;  // w * dA, flat
  for (const auto& e : elements) {
    const Eigen::MatrixX3d Xe = surface_->element_points(e);
    qp_counts_.push_back(e.quadrature_count());
    for (int q = 0; q < e.quadrature_count(); ++q) {
      const auto jet = discretisation::make_jet<double>(Xe, e.at(q));
      const auto sp = discretisation::surface_point(jet);
      qp_ref_.push_back(sp.x);
      qp_area.push_back(e.weights[q] * sp.area_element);
    }
  }
  qp_area_ = qp_area;
  // The coat's coordinate at the reference quadrature points, once (coat_coordinate.h);
  // geodesic and area coordinates measure on the reference limit surface's display mesh
  // (2 x 2 sub-triangles per face: the polyhedral geodesic error is O(h^2 / 4)).
  if (c.material.H0_field) {
    const mesh::TriangleMesh display =
        c.material.H0_field->coordinate == H0Field::Coordinate::radius
            ? mesh::TriangleMesh{}
            : surface_->limit_mesh(2).mesh;
    coat_ = std::make_unique<CoatCoordinate>(*c.material.H0_field, display, qp_ref_);
  }
  // Input face of every surface element.
  std::vector<mesh::FaceId> element_face(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i)
    element_face[i] = surface_->control_mesh().source_face[elements[i].face];

  // Which terms the case needs, over all steps.
  bool need_gaussian = false, need_tension = false, need_pressure = false;
  for (const auto& s : all) {
    need_gaussian |= s.material.kG != 0.0;
    need_tension |= s.constraints.tension != 0.0;
    need_pressure |= total_pressure(s) != 0.0;
    for (const auto& l : s.loads) need_pressure |= l.type == Load::Type::pressure;
    has_H0_ |= s.material.H0 != 0.0 || s.material.H0_field.has_value();
  }
  if (need_pressure && !surface_->closed())
    throw InputError("a pressure needs a closed surface; use a band_pressure load on open ones",
                     c.file, "constraints.pressure", c.line("constraints.pressure"));

  auto bind = [&](std::unique_ptr<physics::Term> t, std::optional<std::vector<int>> elems = {}) {
    bindings_.push_back({t.get(), std::move(elems)});
    terms_.push_back(std::move(t));
    return terms_.back().get();
  };

  // --- Membrane terms -------------------------------------------------------------------
  {
    auto b = std::make_unique<physics::BendingTerm>(physics::QuadratureField(kB),
                                                    physics::QuadratureField(0.0));
    bending_ = b.get();
    bind(std::move(b));
  }
  if (need_gaussian) bind(std::make_unique<physics::GaussianTerm>(c.material.kG));
  if (need_tension) {
    auto t = std::make_unique<physics::TensionTerm>(c.constraints.tension);
    tension_ = t.get();
    bind(std::move(t));
  }
  if (need_pressure) {
    auto p = std::make_unique<physics::PressureTerm>(total_pressure(c));
    pressure_ = p.get();
    bind(std::move(p));
  }
  update_ = resolve_update(c, surface_->closed());
  if (update_ == SolverSettings::Update::gauge) {
    // The mesh gauge (assembly/mesh_gauge.h) places the control points instead: no
    // stabilisation term, nothing to re-reference.
    mu_ = 0.0;
    stab_follows_ = false;
  } else {
    const double h2 = h_ * h_;
    // A tension gamma A has an indefinite in-plane Hessian (shear lowers the area at second
    // order), of size gamma: mu below gamma leaves shear modes unstable and Newton needs
    // shifts (measured: the clamped disk of cases/patch_point_force.toml, gamma = 0.01,
    // fails with mu = 0.001 and converges with mu = 0.05). Default:
    // mu = max(1e-3 kB / h^2, 2 gamma_max).
    const double gamma_max = max_tension(all);
    const bool mu_given = c.material.stabilisation && c.material.stabilisation->mu;
    mu_ = mu_given ? *c.material.stabilisation->mu
                   : std::max(kStabilisationFactor * kB / h2, 2.0 * gamma_max);
    if (mu_given && mu_ < gamma_max)
      log.warning(c.file + ": material.stabilisation.mu = " + std::to_string(mu_) +
                  " is below the tension " + std::to_string(gamma_max) +
                  " pN/nm: in-plane shear modes are then unstable and Newton may stall; use mu "
                  ">= 2 gamma");
    stab_follows_ = !c.material.stabilisation ||
                    c.material.stabilisation->reference == Stabilisation::Reference::previous_step;
    auto s = std::make_unique<physics::ShearStabilisationTerm>(
        mu_, stab_follows_ ? physics::StabilisationMetric::previous_step
                           : physics::StabilisationMetric::reference);
    stabilisation_ = s.get();
    stabilisation_->set_previous_configuration(X0_);
    if (c.material.stabilisation &&
        c.material.stabilisation->projection == Stabilisation::Projection::tangential) {
      auto p = std::make_unique<physics::TangentialProjection>(std::move(s));
      projection_ = p.get();
      projection_->set_base(X0_, control_mesh_normals(surface_->control_mesh(), X0_));
      bind(std::move(p));
    } else {
      bind(std::move(s));
    }
    if (!mu_given)
      log.info("shear stabilisation: default mu = max(1e-3 kB/h^2, 2 gamma) = " +
               std::to_string(mu_) + " pN/nm against the previous step");
  }

  // --- Rims (penalties on the limit surface) ---------------------------------------------
  const auto& bedges = surface_->boundary_edges();
  std::vector<int> edge_loop(bedges.size(), -1);
  if (!bedges.empty()) {
    // Assign each boundary edge to the loop of the nearest rim vertex (loops are apart).
    std::vector<std::pair<Eigen::Vector3d, int>> rim;
    for (std::size_t l = 0; l < loops_.size(); ++l)
      for (auto v : loops_[l]) rim.emplace_back(mesh_.positions[v], static_cast<int>(l));
    for (std::size_t i = 0; i < bedges.size(); ++i) {
      const auto& e = bedges[i];
      const Eigen::MatrixX3d Xe = surface_->element_points(e);
      const auto jet = discretisation::make_jet<double>(Xe, e.at(e.quadrature_count() / 2));
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [p, l] : rim) {
        const double d = (p - jet.x).squaredNorm();
        if (d < best) best = d, edge_loop[i] = l;
      }
    }
  }
  const double k_pos_default = kPositionPenaltyFactor * kB / (h_ * h_ * h_);
  const double k_slope_default = kSlopePenaltyFactor * kB / h_;
  bool anchored = false;
  int slide_axis = -1;  // the direction a sliding rim holds, if any
  for (std::size_t bi = 0; bi < c.boundaries.size(); ++bi) {
    const auto& bc = c.boundaries[bi];
    RimBinding rb;
    rb.boundary = static_cast<int>(bi);
    rb.loop = select_loop(mesh_, loops_, bc.where);
    for (std::size_t i = 0; i < bedges.size(); ++i)
      if (edge_loop[i] == rb.loop) rb.edges.push_back(static_cast<int>(i));
    using T = BoundaryCondition::Type;
    const double k_pos = bc.position_penalty ? *bc.position_penalty
                         : bc.penalty && *bc.penalty > 0.0 ? *bc.penalty
                                                           : k_pos_default;
    const double k_slope =
        bc.penalty && *bc.penalty > 0.0 ? *bc.penalty * h_ * h_ : k_slope_default;
    // Augmented rims: multiplier fields on every boundary edge, three values per quadrature
    // point for the position and one for the slope (the edges of other rims keep zeros and
    // are never integrated by this rim's terms).
    AugmentedRim aug;
    std::vector<int> rim_counts, slope_counts;
    if (bc.augmented)
      for (const auto& e : bedges) {
        rim_counts.push_back(3 * e.quadrature_count());
        slope_counts.push_back(e.quadrature_count());
      }
    if (bc.condition != T::free) {
      Eigen::Vector3d mask = Eigen::Vector3d::Ones();
      const std::string dir_key = "boundary[" + std::to_string(bi) + "].direction";
      if (bc.condition == T::roller || bc.slide) {
        // The penalty's mask works on coordinate components.
        const int axis = coordinate_axis(bc.direction.normalized());
        if (axis < 0)
          throw InputError(bc.slide ? "a sliding rim needs its held direction along x, y or z"
                                    : "a roller needs its free direction along x, y or z",
                           c.file, dir_key, c.line(dir_key));
        if (bc.slide) {
          mask = Eigen::Vector3d::Zero();
          mask[axis] = 1.0;
          if (slide_axis >= 0 && slide_axis != axis)
            throw InputError("sliding rims must all hold the same direction", c.file, dir_key,
                             c.line(dir_key));
          slide_axis = axis;
        } else {
          mask[axis] = 0.0;
        }
      }
      auto p = std::make_unique<physics::PositionPenaltyTerm>(
          physics::QuadratureField(k_pos), physics::Domain::boundary, mask);
      if (bc.augmented) {
        p->set_multipliers(physics::QuadratureField(rim_counts, 0.0));
        aug.position = p.get();
      }
      rb.terms.push_back(bind(std::move(p), rb.edges));
      anchored |= anchors_position(bc);
    }
    std::unique_ptr<physics::SlopePenaltyTerm> s;
    if (bc.condition == T::clamped) {
      s = std::make_unique<physics::SlopePenaltyTerm>(k_slope,
                                                      physics::SlopeTarget::reference_normal);
    } else if (bc.condition == T::slope) {
      s = std::make_unique<physics::SlopePenaltyTerm>(
          k_slope, physics::SlopeTarget::angle, bc.direction, bc.angle_deg * kPi / 180.0);
      slopes_.emplace_back(static_cast<int>(bi), s.get());
    }
    if (s) {
      if (bc.augmented) {
        s->set_multipliers(physics::QuadratureField(slope_counts, 0.0));
        aug.slope = s.get();
      }
      rb.terms.push_back(bind(std::move(s), rb.edges));
    }
    if (bc.augmented && (aug.position || aug.slope)) {
      aug.edges = rb.edges;
      aug.tolerance = bc.tolerance;
      augmented_.push_back(aug);
    }
    rims_.push_back(std::move(rb));
  }

  // --- Loads ----------------------------------------------------------------------------
  for (std::size_t li = 0; li < c.loads.size(); ++li) {
    const auto& l = c.loads[li];
    LoadHandle lh;
    lh.load = static_cast<int>(li);
    using T = Load::Type;
    if (l.type == T::point_force || l.type == T::patch_force || l.type == T::band_pressure) {
      std::set<int> faces;
      if (l.type == T::point_force) {
        const auto v = select_vertices(mesh_, loops_, l.where);
        const mesh::Connectivity conn(mesh_);
        for (auto vv : v)
          for (auto f : conn.faces_around(vv)) faces.insert(f.value);
      } else {
        for (auto f : select_faces(mesh_, loops_, l.where)) faces.insert(f.value);
      }
      std::vector<int> elems;
      for (std::size_t i = 0; i < elements.size(); ++i)
        if (element_face[i].valid() && faces.count(element_face[i].value))
          elems.push_back(static_cast<int>(i));
      if (l.type == T::band_pressure) {
        Eigen::Vector3d centre = l.where.point, axis = Eigen::Vector3d::Zero();
        if (l.where.kind == RegionSelector::Kind::cylinder) axis = l.where.axis;
        if (l.band) {
          // Axial band (case.h Load::AxisBand): the profile at the reference quadrature
          // points, the elements where it is not zero, and the axis form of the term.
          const auto& b = *l.band;
          using P = Load::AxisBand::Profile;
          const physics::BandProfile prof = b.profile == P::cosine ? physics::BandProfile::cosine
                                            : b.profile == P::tanh ? physics::BandProfile::tanh
                                                                   : physics::BandProfile::step;
          centre = b.center;
          axis = b.axis;
          elems.clear();
          lh.band_profile.assign(elements.size(), {});
          std::size_t k = 0;
          for (std::size_t i = 0; i < elements.size(); ++i) {
            std::vector<double> w(static_cast<std::size_t>(qp_counts_[i]));
            bool any = false;
            for (auto& wq : w) {
              wq = physics::band_profile((qp_ref_[k++] - centre).dot(axis), b.half_width,
                                         b.edge_width, prof);
              any |= wq > 0.0;
            }
            if (any) {
              elems.push_back(static_cast<int>(i));
              lh.band_profile[i] = std::move(w);
            }
          }
          if (elems.empty())
            throw InputError("the band |(X - center).axis| <= half_width contains no surface "
                             "quadrature point",
                             c.file, l.where.key, l.where.line);
        }
        lh.band_elements = elems;
        auto b = std::make_unique<physics::BandPressureTerm>(
            physics::QuadratureField(qp_counts_, 0.0), centre, axis);
        lh.band = b.get();
        bind(std::move(b), elems);
      } else {
        double patch_area = 0.0;
        std::vector<std::vector<double>> w(elements.size());
        std::size_t off = 0;
        std::vector<std::size_t> offsets;
        for (std::size_t i = 0; i < elements.size(); ++i) {
          offsets.push_back(off);
          off += static_cast<std::size_t>(qp_counts_[i]);
        }
        for (int e : elems)
          for (int q = 0; q < qp_counts_[e]; ++q) patch_area += qp_area[offsets[e] + q];
        for (std::size_t i = 0; i < elements.size(); ++i) w[i].assign(qp_counts_[i], 0.0);
        for (int e : elems) w[e].assign(qp_counts_[e], 1.0 / patch_area);
        auto f = std::make_unique<physics::SurfaceForceTerm>(
            l.value * l.direction.normalized(), physics::QuadratureField::from_values(w));
        lh.force = f.get();
        bind(std::move(f), elems);
      }
    } else if (l.type == T::displacement) {
      // Geometric regions take every control point inside, so the patch moves rigidly also
      // after a global refinement of the control mesh (select_controls.h).
      for (auto v : select_controls(mesh_, loops_, surface_->control_mesh(), X0_, l.where)) {
        for (int k = 0; k < 3; ++k) {
          lh.fixed.push_back(static_cast<int>(fixed_.size()));
          fixed_.push_back({v, k, X0_(v.value, k)});
        }
      }
      anchored = true;
    }
    loads_.push_back(std::move(lh));
  }

  if (const int t = frame_tension_rim(c, all); t >= 0) {
    const auto& tb = c.boundaries[static_cast<std::size_t>(t)];
    auto f = std::make_unique<physics::FrameTensionTerm>(tb.tension, tb.direction);
    frame_tension_ = f.get();
    frame_tension_boundary_ = t;
    bind(std::move(f));
  }

  if (!anchored) {
    if (slide_axis >= 0)
      choose_in_plane_rigid_dofs(slide_axis, log);
    else
      choose_rigid_body_dofs(log);
  }

  // Dilational stabilisation (scene.h): where nothing holds the reference configuration
  // (no rim penalty, no displacement load), the reference X follows the converged steps and
  // LocalAreaTerm(Ka = mu, lambda = 0) resists in-plane dilation against it.
  // With local area incompressibility the LocalAreaTerm below does that job against the
  // initial configuration, so the state is not re-referenced.
  const bool local_area = c.constraints.area == Constraints::Area::local;
  if (!local_area && stab_follows_ && rims_.empty() && fixed_.size() <= 6 && mu_ > 0.0) {
    bool displacement = false;
    for (const auto& l : c.loads) displacement |= l.type == Load::Type::displacement;
    if (!displacement) {
      bind(std::make_unique<physics::LocalAreaTerm>(mu_));
      rereference_state_ = true;
    }
  }

  // --- Local area incompressibility (scene.h) --------------------------------------------
  if (local_area) {
    const double gamma_max = max_tension(all);
    const double Ka = c.constraints.area_modulus
                          ? *c.constraints.area_modulus
                          : std::max(kLocalAreaFactor * kB / (h_ * h_), 100.0 * gamma_max);
    if (c.constraints.local_area_form != Constraints::LocalAreaForm::pointwise) {
      const auto where = subgrid_area || c.constraints.local_area_mesh ==
                                             Constraints::LocalAreaMesh::input
                             ? discretisation::MultiplierMesh::input
                             : discretisation::MultiplierMesh::control;
      try {
        node_patches_ = std::make_shared<const discretisation::NodePatches>(
            discretisation::build_node_patches(surface_->control_mesh(), surface_->patches(),
                                               surface_->elements(), where));
      } catch (const InputError& e) {
        // The subgrid pair has no local_area_mesh key: its only setting is mesh.refine.
        const char* key = subgrid_area ? "mesh.refine" : "constraints.local_area_mesh";
        throw InputError(e.what(), c.file, key, c.line(key));
      }
      auto t = std::make_unique<physics::WeakLocalAreaTerm>(Ka, node_patches_);
      weak_area_ = t.get();
      node_mass_.assign(static_cast<std::size_t>(node_patches_->size()), 0.0);
      Eigen::MatrixX3d Xa;
      for (int a = 0; a < node_patches_->size(); ++a) {
        const auto& p = node_patches_->patches[static_cast<std::size_t>(a)];
        Xa.resize(static_cast<Eigen::Index>(p.controls.size()), 3);
        for (std::size_t i = 0; i < p.controls.size(); ++i) Xa.row(i) = X0_.row(p.controls[i].value);
        discretisation::ElementBasis item;
        item.controls = p.controls;
        double g = 0.0;
        t->constraint(physics::ElementState{item, Xa, Xa, a}, g, node_mass_[a], nullptr, nullptr);
      }
      bind(std::move(t));
    } else {
      auto t = std::make_unique<physics::LocalAreaTerm>(
          Ka, physics::QuadratureField(qp_counts_, 0.0));
      local_area_ = t.get();
      bind(std::move(t));
    }
    // Start the multiplier (the membrane tension) at the reservoir's tension on the rims:
    // the flat patch is then in equilibrium at once (the frame tension and lambda J cancel
    // point by point; measured: 0 Newton iterations on the budding disk's flat step). From
    // zero, the first solve would have only the penalty K_a g to balance the rim's pull.
    double gamma_rim = 0.0;
    for (const auto& b : c.boundaries) gamma_rim = std::max(gamma_rim, b.tension);
    if (gamma_rim > 0.0) {
      if (weak_area_) weak_area_->multipliers().setConstant(gamma_rim);
      if (local_area_) local_area_->multipliers() = physics::QuadratureField(qp_counts_, gamma_rim);
    }
    if (!c.constraints.area_modulus)
      log.info("local area: default K_a = max(1e4 kB/h^2, 100 gamma) = " + std::to_string(Ka) +
               " pN/nm");
  }

  // --- Global constraints ---------------------------------------------------------------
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

  for (const auto& b : bindings_) {
    const std::string n = b.term->name();
    if (std::find(active_terms_.begin(), active_terms_.end(), n) == active_terms_.end())
      active_terms_.push_back(n);
  }
  for (const auto& k : constraints_) active_terms_.push_back(k.name + "_constraint");

  assembler_ = std::make_unique<assembly::Assembler>(
      static_cast<int>(surface_->control_count()), surface_->elements(), surface_->boundary_edges(),
      bindings_, fixed_, constraints_,
      node_patches_ ? node_patches_->assembly_items() : std::vector<discretisation::ElementBasis>{});
  current_case_ = c;
  apply_case(c);
}

void Scene::choose_rigid_body_dofs(const Log& log) {
  // 3-2-1 (scene.h): a, then b farthest from a, then c farthest from the line ab.
  const auto& ghost = surface_->control_mesh().ghost;
  const int n = static_cast<int>(mesh_.vertex_count());
  std::vector<int> cand;
  for (int i = 0; i < n; ++i)
    if (!ghost[mesh::VertexId(i)]) cand.push_back(i);
  if (cand.size() < 3)
    throw MeshError("too few vertices to fix the rigid-body modes", mesh_.source);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : cand) centroid += X0_.row(i).transpose();
  centroid /= static_cast<double>(cand.size());
  auto pos = [&](int i) -> Eigen::Vector3d { return X0_.row(i).transpose(); };
  int a = cand[0];
  for (int i : cand)
    if ((pos(i) - centroid).norm() > (pos(a) - centroid).norm()) a = i;
  int b = cand[0];
  for (int i : cand)
    if ((pos(i) - pos(a)).norm() > (pos(b) - pos(a)).norm()) b = i;
  const Eigen::Vector3d d = (pos(b) - pos(a)).normalized();
  int c = cand[0];
  double best = -1.0;
  for (int i : cand) {
    const double dist = (pos(i) - pos(a)).cross(d).norm();
    if (dist > best) best = dist, c = i;
  }
  // b: fix the two components other than the one most parallel to d.
  int free_b = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d[k]) > std::abs(d[free_b])) free_b = k;
  // c: the component most along the normal of the plane abc (rotation about ab).
  const Eigen::Vector3d nrm = d.cross(pos(c) - pos(a));
  int fix_c = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(nrm[k]) > std::abs(nrm[fix_c])) fix_c = k;
  auto fix = [&](int v, int k) { fixed_.push_back({discretisation::ControlId(v), k, X0_(v, k)}); };
  for (int k = 0; k < 3; ++k) fix(a, k);
  for (int k = 0; k < 3; ++k)
    if (k != free_b) fix(b, k);
  fix(c, fix_c);
  std::ostringstream os;
  os << "rigid-body modes removed by fixing control points " << a << " (xyz), " << b
     << " (2 components), " << c << " (1 component)";
  log.info(os.str());
}

int Scene::frame_tension_rim(const Case& c, const std::vector<Case>& steps) const {
  // The rim tension acts through the projected area of the whole surface (frame_tension.h),
  // so it pulls every rim that can move: allow it only where the tensioned rim is the one
  // rim that is not held in place.
  // A rim whose tension is ramped up from 0 counts: the term must exist from the first step.
  auto has_tension = [&](std::size_t bi) {
    for (const auto& s : steps)
      if (bi < s.boundaries.size() && s.boundaries[bi].tension != 0.0) return true;
    return c.boundaries[bi].tension != 0.0;
  };
  int tensioned = -1;
  for (std::size_t bi = 0; bi < c.boundaries.size(); ++bi)
    if (has_tension(bi)) {
      const std::string key = "boundary[" + std::to_string(bi) + "].tension";
      if (tensioned >= 0)
        throw InputError("only one rim may carry the reservoir's tension (boundary[" +
                             std::to_string(tensioned) + "] has one too)",
                         c.file, key, c.line(key));
      tensioned = static_cast<int>(bi);
    }
  if (tensioned < 0) return -1;
  const std::string key = "boundary[" + std::to_string(tensioned) + "].tension";
  using T = BoundaryCondition::Type;
  for (int l = 0; l < static_cast<int>(loops_.size()); ++l) {
    if (l == rims_[static_cast<std::size_t>(tensioned)].loop) continue;
    bool held = false;
    for (const auto& rb : rims_)
      if (rb.loop == l) {
        const auto& b = c.boundaries[static_cast<std::size_t>(rb.boundary)];
        held = b.condition != T::free && b.condition != T::roller && !b.slide;
      }
    if (!held)
      throw InputError("the reservoir's tension acts on the projected area of the whole patch, "
                       "so every other rim must be held in place (boundary loop " +
                           std::to_string(l) + " is not)",
                       c.file, key, c.line(key));
  }
  return tensioned;
}

void Scene::choose_in_plane_rigid_dofs(int axis, const Log& log) {
  // A rim that slides in the plane ⟂ axis leaves the two in-plane translations and the
  // rotation about the axis free (the tilts and the motion along the axis it holds). Fix
  // the in-plane components of the control point nearest the centroid, a, and the
  // component of the point farthest from a, b, that lies most across ab (the paper's
  // "Dirichlet conditions to eliminate rigid body motions", Fig. 1c). Every term is
  // invariant under these motions, so the fixed values select a frame, not a shape.
  const auto& ghost = surface_->control_mesh().ghost;
  const int n = static_cast<int>(mesh_.vertex_count());
  auto pos = [&](int i) -> Eigen::Vector3d {
    Eigen::Vector3d p = X0_.row(i).transpose();
    p[axis] = 0.0;
    return p;
  };
  std::vector<int> cand;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i)
    if (!ghost[mesh::VertexId(i)]) cand.push_back(i), centroid += pos(i);
  if (cand.size() < 2)
    throw MeshError("too few vertices to fix the in-plane rigid-body modes", mesh_.source);
  centroid /= static_cast<double>(cand.size());
  int a = cand[0], b = cand[0];
  for (int i : cand)
    if ((pos(i) - centroid).norm() < (pos(a) - centroid).norm()) a = i;
  for (int i : cand)
    if ((pos(i) - pos(a)).norm() > (pos(b) - pos(a)).norm()) b = i;
  const Eigen::Vector3d d = pos(b) - pos(a);
  int across = -1;
  for (int k = 0; k < 3; ++k)
    if (k != axis && (across < 0 || std::abs(d[k]) < std::abs(d[across]))) across = k;
  auto fix = [&](int v, int k) { fixed_.push_back({discretisation::ControlId(v), k, X0_(v, k)}); };
  for (int k = 0; k < 3; ++k)
    if (k != axis) fix(a, k);
  fix(b, across);
  std::ostringstream os;
  os << "sliding rim: in-plane rigid-body modes removed by fixing control points " << a
     << " (2 in-plane components) and " << b << " (" << "xyz"[across] << ")";
  log.info(os.str());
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
  if (!c.material.H0_field) return std::vector<double>(qp_ref_.size(), c.material.H0);
  if (!coat_ || !coat_->matches(*c.material.H0_field))
    throw InputError("material.H0_field: the coat's centre and coordinate must be the same in "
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
  bending_->modulus() = physics::QuadratureField(p.kB);
  bool constant_H0 = true;
  for (double v : p.H0) constant_H0 &= v == (p.H0.empty() ? 0.0 : p.H0.front());
  if (constant_H0) {
    bending_->spontaneous_curvature() = physics::QuadratureField(p.H0.empty() ? 0.0 : p.H0[0]);
  } else {
    std::vector<std::vector<double>> v(qp_counts_.size());
    std::size_t off = 0;
    for (std::size_t e = 0; e < qp_counts_.size(); ++e) {
      v[e].assign(p.H0.begin() + off, p.H0.begin() + off + qp_counts_[e]);
      off += qp_counts_[e];
    }
    bending_->spontaneous_curvature() = physics::QuadratureField::from_values(v);
  }
  if (tension_) tension_->set_tension(p.tension);
  if (frame_tension_)
    frame_tension_->set_tension(p.rim_tensions[static_cast<std::size_t>(frame_tension_boundary_)]);
  if (pressure_) pressure_->set_pressure(p.pressure);
  for (const auto& lh : loads_) {
    const Load& l = case_.loads[lh.load];
    const double value = p.load_values[lh.load];
    if (lh.force) lh.force->set_force(value * l.direction.normalized());
    if (lh.band) {
      physics::QuadratureField& f = lh.band->pressure();
      for (int e : lh.band_elements)
        for (int q = 0; q < qp_counts_[e]; ++q)
          f.at(e, q) = lh.band_profile.empty() ? value : value * lh.band_profile[e][q];
    }
    for (int fi : lh.fixed) {
      const auto& fd = fixed_[fi];
      const double target =
          X0_(fd.control.value, fd.component) + value * l.direction.normalized()[fd.component];
      assembler_->set_fixed_value(fd.control, fd.component, target);
    }
  }
  for (auto& [bi, term] : slopes_) term->set_angle(p.slope_angles[bi]);
  if (area_constraint_ >= 0) assembler_->set_constraint_target(area_constraint_, p.area_target);
  if (volume_constraint_ >= 0)
    assembler_->set_constraint_target(volume_constraint_, p.volume_target);
  current_ = p;
}

void Scene::set_reference_configuration(const Eigen::MatrixX3d& x) {
  if (stab_follows_ && stabilisation_) stabilisation_->set_previous_configuration(x);
  if (projection_) projection_->set_base(x, control_mesh_normals(surface_->control_mesh(), x));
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
  return local_area_ ? local_area_->modulus() : weak_area_ ? weak_area_->modulus() : 0.0;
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
  for (const auto& a : augmented_) {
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
  for (auto& a : augmented_)
    for_each_boundary_edge(*assembler_, s, a.edges, [&](int, const physics::ElementState& es) {
      if (a.slope) a.slope->update_multipliers(es);
      if (a.position) a.position->update_multipliers(es);
    });
}

std::vector<physics::QuadratureField> Scene::rim_multipliers() const {
  std::vector<physics::QuadratureField> l;
  for (const auto& a : augmented_) {
    l.push_back(a.position ? a.position->multipliers() : physics::QuadratureField(0.0));
    l.push_back(a.slope ? a.slope->multipliers() : physics::QuadratureField(0.0));
  }
  return l;
}

void Scene::set_rim_multipliers(const std::vector<physics::QuadratureField>& l) {
  if (l.size() != 2 * augmented_.size())
    throw Error("rim multipliers: " + std::to_string(l.size()) + " fields for " +
                std::to_string(augmented_.size()) + " augmented rims");
  for (std::size_t i = 0; i < augmented_.size(); ++i) {
    if (augmented_[i].position) augmented_[i].position->set_multipliers(l[2 * i]);
    if (augmented_[i].slope) augmented_[i].slope->set_multipliers(l[2 * i + 1]);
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
  for (const auto& a : augmented_) {
    if (!a.slope) continue;
    const auto& l = a.slope->multipliers();
    for (int e : a.edges)
      for (int q = 0; q < l.point_count(e); ++q) m = std::max(m, std::abs(l(e, q)));
  }
  return m;
}


double Scene::local_area_error(const assembly::State& s) const {
  double worst = 0.0;
  if (weak_area_) {
    for_each_node_patch(*assembler_, s, [&](int, const physics::ElementState& es) {
      double g = 0.0, m = 0.0;
      weak_area_->constraint(es, g, m, nullptr, nullptr);
      worst = std::max(worst, std::abs(g) / m);
    });
    return worst;
  }
  if (!local_area_) return 0.0;
  Eigen::VectorXd J;
  for_each_surface_element(*assembler_, s, [&](int, const physics::ElementState& es) {
    physics::LocalAreaTerm::area_ratios(es, J);
    worst = std::max(worst, (J.array() - 1.0).abs().maxCoeff());
  });
  return worst;
}

double Scene::update_local_area(const assembly::State& s) {
  double worst = 0.0;
  if (weak_area_) {
    for_each_node_patch(*assembler_, s, [&](int, const physics::ElementState& es) {
      worst = std::max(worst, weak_area_->update_multiplier(es));
    });
    return worst;
  }
  if (!local_area_) return 0.0;
  for_each_surface_element(*assembler_, s, [&](int, const physics::ElementState& es) {
    worst = std::max(worst, local_area_->update_multipliers(es));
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
    value.assign(weak->multipliers().data(), weak->multipliers().data() + weak->multipliers().size());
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
  multiplier_samples(local_area_, weak_area_, qp_counts_, qp_area_, node_mass_, v, w);
  double sum = 0.0, area = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    sum += w[k] * v[k];
    area += w[k];
  }
  return area > 0.0 ? sum / area : 0.0;
}

double Scene::local_multiplier_spread() const {
  std::vector<double> v, w;
  multiplier_samples(local_area_, weak_area_, qp_counts_, qp_area_, node_mass_, v, w);
  if (v.empty()) return 0.0;
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}

double Scene::local_multiplier_rms_deviation() const {
  std::vector<double> v, w;
  multiplier_samples(local_area_, weak_area_, qp_counts_, qp_area_, node_mass_, v, w);
  const double mean = mean_local_multiplier();
  double sum = 0.0, area = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    sum += w[k] * (v[k] - mean) * (v[k] - mean);
    area += w[k];
  }
  return area > 0.0 ? std::sqrt(sum / area) : 0.0;
}

const physics::QuadratureField& Scene::local_multipliers() const {
  if (!local_area_) throw Error("the scene has no pointwise local area term");
  return local_area_->multipliers();
}

void Scene::set_local_multipliers(const physics::QuadratureField& lambda) {
  if (!local_area_) throw Error("the scene has no pointwise local area term");
  bool fits = lambda.element_count() == static_cast<int>(qp_counts_.size());
  for (std::size_t e = 0; fits && e < qp_counts_.size(); ++e)
    fits = lambda.point_count(static_cast<int>(e)) == qp_counts_[e];
  if (!fits)
    throw Error("local area multipliers: the field does not fit the surface's " +
                std::to_string(qp_counts_.size()) + " elements and their quadrature points");
  local_area_->multipliers() = lambda;
}

std::vector<double> Scene::local_multiplier_values() const {
  std::vector<double> v, w;
  multiplier_samples(local_area_, weak_area_, qp_counts_, qp_area_, node_mass_, v, w);
  return v;
}

void Scene::set_local_multiplier_values(const std::vector<double>& values) {
  if (!has_local_area()) throw Error("the scene has no local area term");
  if (weak_area_) {
    if (values.size() != static_cast<std::size_t>(weak_area_->multipliers().size()))
      throw Error("local area multipliers: " + std::to_string(values.size()) + " values for " +
                  std::to_string(weak_area_->multipliers().size()) + " nodes");
    for (std::size_t a = 0; a < values.size(); ++a)
      weak_area_->multipliers()[static_cast<Eigen::Index>(a)] = values[a];
    return;
  }
  if (values.size() != qp_area_.size())
    throw Error("local area multipliers: " + std::to_string(values.size()) + " values for " +
                std::to_string(qp_area_.size()) + " quadrature points");
  std::size_t k = 0;
  for (std::size_t e = 0; e < qp_counts_.size(); ++e)
    for (int q = 0; q < qp_counts_[e]; ++q) local_area_->multipliers().at(static_cast<int>(e), q) = values[k++];
}

}  // namespace memshell::scene

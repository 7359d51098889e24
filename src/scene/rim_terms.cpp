#include "memshell/scene/rim_terms.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "memshell/core/error.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/physics/frame_tension.h"
#include "memshell/physics/position_penalty.h"
#include "memshell/physics/slope_penalty.h"
#include "memshell/scene/region_selector.h"

namespace memshell::scene {

namespace {

constexpr double kPi = std::numbers::pi;

// Default penalty factors (scene.h): k_pos = 1e3 kB / h^3, k_slope = 1e3 kB / h.
constexpr double kPositionPenaltyFactor = 1e3;
constexpr double kSlopePenaltyFactor = 1e3;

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

/// The boundary loop of every boundary edge: the loop of the nearest rim vertex to the
/// edge's middle quadrature point (loops are apart).
std::vector<int> edge_loops(const SceneContext& ctx) {
  const auto& bedges = ctx.surface.boundary_edges();
  std::vector<int> edge_loop(bedges.size(), -1);
  if (bedges.empty()) return edge_loop;
  std::vector<std::pair<Eigen::Vector3d, int>> rim;
  for (std::size_t l = 0; l < ctx.loops.size(); ++l)
    for (auto v : ctx.loops[l]) rim.emplace_back(ctx.mesh.positions[v], static_cast<int>(l));
  for (std::size_t i = 0; i < bedges.size(); ++i) {
    const auto& e = bedges[i];
    const Eigen::MatrixX3d Xe = ctx.surface.element_points(e);
    const auto jet = discretisation::make_jet<double>(Xe, e.at(e.quadrature_count() / 2));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [p, l] : rim) {
      const double d = (p - jet.x).squaredNorm();
      if (d < best) best = d, edge_loop[i] = l;
    }
  }
  return edge_loop;
}

/// The position penalty's mask: all components, or the roller's free axis left out, or the
/// sliding rim's held axis alone (it must be the same on every sliding rim).
Eigen::Vector3d position_mask(const SceneContext& ctx, std::size_t bi, int& slide_axis) {
  const Case& c = ctx.c;
  const auto& bc = c.boundaries[bi];
  Eigen::Vector3d mask = Eigen::Vector3d::Ones();
  if (bc.condition != BoundaryCondition::Type::roller && !bc.slide) return mask;
  const std::string dir_key = "boundary[" + std::to_string(bi) + "].direction";
  // The penalty's mask works on coordinate components.
  const int axis = coordinate_axis(bc.direction.normalized());
  if (axis < 0)
    throw InputError(bc.slide ? "a sliding rim needs its held direction along x, y or z"
                              : "a roller needs its free direction along x, y or z",
                     c.file, dir_key, c.line(dir_key));
  if (!bc.slide) {
    mask[axis] = 0.0;
    return mask;
  }
  mask = Eigen::Vector3d::Zero();
  mask[axis] = 1.0;
  if (slide_axis >= 0 && slide_axis != axis)
    throw InputError("sliding rims must all hold the same direction", c.file, dir_key,
                     c.line(dir_key));
  slide_axis = axis;
  return mask;
}

/// One [[boundary]] entry's penalties on the edges of its loop.
void add_rim(const SceneContext& ctx, std::size_t bi, const std::vector<int>& edge_loop,
             RimTerms& r, TermSet& terms) {
  const Case& c = ctx.c;
  const auto& bc = c.boundaries[bi];
  const auto& bedges = ctx.surface.boundary_edges();
  const double h = ctx.h, kB = c.material.kB;
  RimBinding rb;
  rb.boundary = static_cast<int>(bi);
  rb.loop = select_loop(ctx.mesh, ctx.loops, bc.where);
  for (std::size_t i = 0; i < bedges.size(); ++i)
    if (edge_loop[i] == rb.loop) rb.edges.push_back(static_cast<int>(i));
  using T = BoundaryCondition::Type;
  const double k_pos = bc.position_penalty ? *bc.position_penalty
                       : bc.penalty && *bc.penalty > 0.0
                           ? *bc.penalty
                           : kPositionPenaltyFactor * kB / (h * h * h);
  const double k_slope =
      bc.penalty && *bc.penalty > 0.0 ? *bc.penalty * h * h : kSlopePenaltyFactor * kB / h;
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
    const Eigen::Vector3d mask = position_mask(ctx, bi, r.slide_axis);
    auto p = std::make_unique<physics::PositionPenaltyTerm>(physics::QuadratureField(k_pos),
                                                            physics::Domain::boundary, mask);
    if (bc.augmented) {
      p->set_multipliers(physics::QuadratureField(rim_counts, 0.0));
      aug.position = p.get();
    }
    rb.terms.push_back(terms.add(std::move(p), rb.edges));
    r.anchored |= anchors_position(bc);
  }
  std::unique_ptr<physics::SlopePenaltyTerm> s;
  if (bc.condition == T::clamped) {
    s = std::make_unique<physics::SlopePenaltyTerm>(k_slope,
                                                    physics::SlopeTarget::reference_normal);
  } else if (bc.condition == T::slope) {
    s = std::make_unique<physics::SlopePenaltyTerm>(k_slope, physics::SlopeTarget::angle,
                                                    bc.direction, bc.angle_deg * kPi / 180.0);
    r.slopes.emplace_back(static_cast<int>(bi), s.get());
  }
  if (s) {
    if (bc.augmented) {
      s->set_multipliers(physics::QuadratureField(slope_counts, 0.0));
      aug.slope = s.get();
    }
    rb.terms.push_back(terms.add(std::move(s), rb.edges));
  }
  if (bc.augmented && (aug.position || aug.slope)) {
    aug.edges = rb.edges;
    aug.tolerance = bc.tolerance;
    r.augmented.push_back(aug);
  }
  r.rims.push_back(std::move(rb));
}

/// The boundary entry that carries the reservoir's tension in any step (-1: none).
int frame_tension_rim(const SceneContext& ctx, const std::vector<RimBinding>& rims) {
  const Case& c = ctx.c;
  // The rim tension acts through the projected area of the whole surface (frame_tension.h),
  // so it pulls every rim that can move: allow it only where the tensioned rim is the one
  // rim that is not held in place.
  // A rim whose tension is ramped up from 0 counts: the term must exist from the first step.
  auto has_tension = [&](std::size_t bi) {
    for (const auto& s : ctx.all)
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
  for (int l = 0; l < static_cast<int>(ctx.loops.size()); ++l) {
    if (l == rims[static_cast<std::size_t>(tensioned)].loop) continue;
    bool held = false;
    for (const auto& rb : rims)
      if (rb.loop == l) {
        const auto& b = c.boundaries[static_cast<std::size_t>(rb.boundary)];
        held = b.condition != T::free && b.condition != T::roller && !b.slide;
      }
    if (!held)
      throw InputError(
          "the reservoir's tension acts on the projected area of the whole patch, "
          "so every other rim must be held in place (boundary loop " +
              std::to_string(l) + " is not)",
          c.file, key, c.line(key));
  }
  return tensioned;
}

}  // namespace

RimTerms add_rim_terms(const SceneContext& ctx, TermSet& terms) {
  RimTerms r;
  const std::vector<int> edge_loop = edge_loops(ctx);
  for (std::size_t bi = 0; bi < ctx.c.boundaries.size(); ++bi)
    add_rim(ctx, bi, edge_loop, r, terms);
  return r;
}

FrameTension add_frame_tension(const SceneContext& ctx, const std::vector<RimBinding>& rims,
                               TermSet& terms) {
  FrameTension f;
  f.boundary = frame_tension_rim(ctx, rims);
  if (f.boundary < 0) return f;
  const auto& tb = ctx.c.boundaries[static_cast<std::size_t>(f.boundary)];
  f.term = terms.add(std::make_unique<physics::FrameTensionTerm>(tb.tension, tb.direction));
  return f;
}

}  // namespace memshell::scene

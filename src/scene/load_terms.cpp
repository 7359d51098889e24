#include "memshell/scene/load_terms.h"

#include <set>

#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/physics/band_pressure.h"
#include "memshell/physics/surface_force.h"
#include "memshell/scene/region_selector.h"
#include "memshell/scene/select_controls.h"

namespace memshell::scene {

namespace {

/// The surface elements whose input face the load's region selects (the faces around the
/// selected vertices for a point force).
std::vector<int> load_elements(const SceneContext& ctx, const Load& l) {
  std::set<int> faces;
  if (l.type == Load::Type::point_force) {
    const auto v = select_vertices(ctx.mesh, ctx.loops, l.where);
    const mesh::Connectivity conn(ctx.mesh);
    for (auto vv : v)
      for (auto f : conn.faces_around(vv)) faces.insert(f.value);
  } else {
    for (auto f : select_faces(ctx.mesh, ctx.loops, l.where)) faces.insert(f.value);
  }
  std::vector<int> elems;
  const auto& element_face = ctx.qp.element_face;
  for (std::size_t i = 0; i < element_face.size(); ++i)
    if (element_face[i].valid() && faces.count(element_face[i].value))
      elems.push_back(static_cast<int>(i));
  return elems;
}

/// Axial band (case.h Load::AxisBand): the profile at the reference quadrature points, and
/// the elements where it is not zero.
std::vector<int> band_elements(const SceneContext& ctx, const Load& l, LoadHandle& lh) {
  const auto& b = *l.band;
  using P = Load::AxisBand::Profile;
  const physics::BandProfile prof = b.profile == P::cosine ? physics::BandProfile::cosine
                                    : b.profile == P::tanh ? physics::BandProfile::tanh
                                                           : physics::BandProfile::step;
  const auto& counts = ctx.qp.counts;
  std::vector<int> elems;
  lh.band_profile.assign(counts.size(), {});
  std::size_t k = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    std::vector<double> w(static_cast<std::size_t>(counts[i]));
    bool any = false;
    for (auto& wq : w) {
      wq = physics::band_profile((ctx.qp.points[k++] - b.center).dot(b.axis), b.half_width,
                                 b.edge_width, prof);
      any |= wq > 0.0;
    }
    if (any) {
      elems.push_back(static_cast<int>(i));
      lh.band_profile[i] = std::move(w);
    }
  }
  if (elems.empty())
    throw InputError(
        "the band |(X - center).axis| <= half_width contains no surface "
        "quadrature point",
        ctx.c.file, l.where.key, l.where.line);
  return elems;
}

void add_band_pressure(const SceneContext& ctx, const Load& l, std::vector<int> elems,
                       LoadHandle& lh, TermSet& terms) {
  Eigen::Vector3d centre = l.where.point, axis = Eigen::Vector3d::Zero();
  if (l.where.kind == RegionSelector::Kind::cylinder) axis = l.where.axis;
  if (l.band) {
    centre = l.band->center;
    axis = l.band->axis;
    elems = band_elements(ctx, l, lh);
  }
  lh.band_elements = elems;
  lh.band = terms.add(std::make_unique<physics::BandPressureTerm>(
                          physics::QuadratureField(ctx.qp.counts, 0.0), centre, axis),
                      elems);
}

/// A force spread uniformly (weight 1 / A_patch of the reference) over the elements.
void add_surface_force(const SceneContext& ctx, const Load& l, const std::vector<int>& elems,
                       LoadHandle& lh, TermSet& terms) {
  const auto& counts = ctx.qp.counts;
  double patch_area = 0.0;
  std::vector<std::vector<double>> w(counts.size());
  std::size_t off = 0;
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    offsets.push_back(off);
    off += static_cast<std::size_t>(counts[i]);
  }
  for (int e : elems)
    for (int q = 0; q < counts[e]; ++q) patch_area += ctx.qp.area[offsets[e] + q];
  for (std::size_t i = 0; i < counts.size(); ++i) w[i].assign(counts[i], 0.0);
  for (int e : elems) w[e].assign(counts[e], 1.0 / patch_area);
  lh.force =
      terms.add(std::make_unique<physics::SurfaceForceTerm>(
                    l.value * l.direction.normalized(), physics::QuadratureField::from_values(w)),
                elems);
}

}  // namespace

LoadTerms add_load_terms(const SceneContext& ctx, std::vector<assembly::FixedDof>& fixed,
                         TermSet& terms) {
  LoadTerms r;
  for (std::size_t li = 0; li < ctx.c.loads.size(); ++li) {
    const auto& l = ctx.c.loads[li];
    LoadHandle lh;
    lh.load = static_cast<int>(li);
    using T = Load::Type;
    if (l.type == T::point_force || l.type == T::patch_force || l.type == T::band_pressure) {
      std::vector<int> elems = load_elements(ctx, l);
      if (l.type == T::band_pressure)
        add_band_pressure(ctx, l, std::move(elems), lh, terms);
      else
        add_surface_force(ctx, l, elems, lh, terms);
    } else if (l.type == T::displacement) {
      // Geometric regions take every control point inside, so the patch moves rigidly also
      // after a global refinement of the control mesh (select_controls.h).
      for (auto v :
           select_controls(ctx.mesh, ctx.loops, ctx.surface.control_mesh(), ctx.X0, l.where)) {
        for (int k = 0; k < 3; ++k) {
          lh.fixed.push_back(static_cast<int>(fixed.size()));
          fixed.push_back({v, k, ctx.X0(v.value, k)});
        }
      }
      r.anchored = true;
    }
    r.loads.push_back(std::move(lh));
  }
  return r;
}

}  // namespace memshell::scene

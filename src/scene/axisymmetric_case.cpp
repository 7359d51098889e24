#include "memshell/scene/axisymmetric_case.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "memshell/axisymmetric/shape_equations.h"
#include "memshell/core/error.h"

namespace memshell::scene {

namespace {

using axisymmetric::End;
using AM = AxisymmetricMeasure;

std::string indexed(const std::string& section, std::size_t i, const std::string& key) {
  return section + "[" + std::to_string(i) + "]." + key;
}

// The case file's line of a key given as "load[0].center" (stored as "load.0.center").
int line_of(const Case& c, const std::string& key) {
  std::string dotted = key;
  for (auto& ch : dotted)
    if (ch == '[' || ch == ']') ch = '.';
  std::string clean;
  for (char ch : dotted)
    if (!(ch == '.' && !clean.empty() && clean.back() == '.')) clean += ch;
  const int line = c.line(clean);
  return line > 0 ? line : c.line(key);
}

[[noreturn]] void refuse(const LoadedCase& loaded, const std::string& key, const std::string& why) {
  throw InputError("not axisymmetric: " + why + " (--axisymmetric, docs/axisymmetric.md)",
                   loaded.file, key, line_of(loaded.model, key));
}

bool on_axis(const Eigen::Vector3d& direction) {
  return std::abs(direction.x()) < 1e-12 && std::abs(direction.y()) < 1e-12 &&
         std::abs(direction.z()) > 0.0;
}

bool centred(const Eigen::Vector3d& x) { return std::abs(x.x()) < 1e-9 && std::abs(x.y()) < 1e-9; }

struct Geometry {
  bool annulus = false;
  double inner = 0.0;  ///< annulus inner radius, or the displaced patch's radius on a disk
  double outer = 0.0;
  std::optional<std::size_t> displacement;  ///< index of the displacement load
  double direction_z = 1.0;                 ///< its direction's sign along z
};

void map_mesh(const LoadedCase& loaded, Geometry& g) {
  const MeshSpec& m = loaded.model.mesh;
  if (m.generator == MeshSpec::Generator::disk) {
    g.outer = m.radius;
  } else if (m.generator == MeshSpec::Generator::annulus) {
    g.annulus = true;
    g.inner = m.inner;
    g.outer = m.outer;
  } else {
    refuse(loaded, m.generator == MeshSpec::Generator::none ? "mesh.file" : "mesh.generator",
           "the mesh must be a generated disk or annulus about the z axis");
  }
  if (m.scale != Eigen::Vector3d::Ones())
    refuse(loaded, "mesh.scale", "a scaled disk is not circular");
  if (m.jitter != 0.0) refuse(loaded, "mesh.jitter", "jittered vertices break the symmetry");
}

// At most one load, a rigid displacement along z of the control points within a centred
// sphere or cylinder: on a disk it becomes a clamped flat inner rim at the patch's radius
// (the 3D patch moves rigidly, so its edge keeps position and slope).
void map_loads(const LoadedCase& loaded, Geometry& g) {
  const Case& c = loaded.model;
  for (std::size_t i = 0; i < c.loads.size(); ++i) {
    const Load& l = c.loads[i];
    if (l.type != Load::Type::displacement)
      refuse(loaded, indexed("load", i, "type"),
             "a " + to_string(l.type) +
                 " load has no rim counterpart in the 1D solver (a displacement of a centred "
                 "patch is supported)");
    if (g.displacement) refuse(loaded, indexed("load", i, "type"), "only one load is supported");
    if (g.annulus)
      refuse(loaded, indexed("load", i, "type"), "a displaced patch needs a disk mesh");
    if (l.ramp) refuse(loaded, indexed("load", i, "ramp"), "ramp it by the continuation instead");
    if (!on_axis(l.direction))
      refuse(loaded, indexed("load", i, "direction"), "the displacement must be along z");
    const RegionSelector& w = l.where;
    double radius = 0.0;
    if (w.kind == RegionSelector::Kind::sphere) {
      if (!centred(w.point))
        refuse(loaded, indexed("load", i, "center"), "the patch is off-centre");
      radius = w.radius * w.radius > w.point.z() * w.point.z()
                   ? std::sqrt(w.radius * w.radius - w.point.z() * w.point.z())
                   : 0.0;
    } else if (w.kind == RegionSelector::Kind::cylinder) {
      if (!centred(w.point) || !on_axis(w.axis))
        refuse(loaded, w.key.empty() ? indexed("load", i, "axis") : w.key,
               "the cylinder is not the z axis");
      radius = w.radius;
    } else {
      refuse(loaded, indexed("load", i, "radius"),
             "the displaced region must be a centred sphere or cylinder (" + w.describe() + ")");
    }
    if (!(radius > 0.0 && radius < g.outer))
      refuse(loaded, indexed("load", i, "radius"), "the patch must lie strictly inside the disk");
    g.inner = radius;
    g.displacement = i;
    g.direction_z = l.direction.z() > 0.0 ? 1.0 : -1.0;
  }
}

// Which rim a boundary selects: true = inner, false = outer.
bool selects_inner(const LoadedCase& loaded, const Geometry& g, std::size_t i) {
  const RegionSelector& w = loaded.model.boundaries[i].where;
  const std::string key = w.key.empty() ? indexed("boundary", i, "loop") : w.key;
  if (w.kind == RegionSelector::Kind::loop_name) {
    if (w.name == "outer") return false;
    if (w.name == "inner" && g.annulus) return true;
  } else if (w.kind == RegionSelector::Kind::loop_index && !g.annulus && w.loop_index == 0) {
    return false;
  } else if (w.kind == RegionSelector::Kind::nearest_loop) {
    const double rho = std::hypot(w.point.x(), w.point.y());
    return g.annulus && std::abs(rho - g.inner) < std::abs(rho - g.outer);
  }
  refuse(loaded, key, "a boundary must be a whole rim of the mesh (" + w.describe() + ")");
}

void map_boundary(const LoadedCase& loaded, std::size_t i, bool inner, End& e) {
  const BoundaryCondition& b = loaded.model.boundaries[i];
  using T = BoundaryCondition::Type;
  if (b.slide && inner)
    refuse(loaded, indexed("boundary", i, "slide"), "only the outer rim may slide");
  if (b.slide && (b.condition == T::roller || b.condition == T::free || !on_axis(b.direction)))
    refuse(loaded, indexed("boundary", i, "slide"),
           "a sliding rim must hold its height along z (slope, clamped or pinned)");
  if (b.tension != 0.0 && !b.slide)
    refuse(loaded, indexed("boundary", i, "tension"),
           "a rim traction acts only on a sliding rim in the 1D solver");
  e.z = 0.0;
  switch (b.condition) {
    case T::clamped:
      e.psi = 0.0;
      break;
    case T::pinned:
      break;
    case T::slope:
      if (!on_axis(b.direction) || b.direction.z() < 0.0)
        refuse(loaded, indexed("boundary", i, "direction"),
               "the reference normal of a slope must be +z");
      if (!inner && b.angle_deg != 0.0)
        refuse(loaded, indexed("boundary", i, "angle_deg"),
               "a tilted slope is supported on the inner rim only");
      // The surface rises towards the inner rim: the meridian, running outwards, falls.
      e.psi = -b.angle_deg * std::numbers::pi / 180.0;
      break;
    case T::roller:
      if (!on_axis(b.direction))
        refuse(loaded, indexed("boundary", i, "direction"), "a roller must move along z");
      e.z.reset();  // free height, no axial force on the rim
      break;
    case T::free:
      refuse(loaded, indexed("boundary", i, "condition"),
             "a free rim under tension has no equilibrium radius in the 1D solver");
  }
  if (b.slide) {  // the rim slides in its plane, pulled out by the reservoir's frame tension
    e.guess_r = e.r.value_or(0.0);
    e.r.reset();
    e.frame_tension = b.tension;
  }
}

void map_rims(const LoadedCase& loaded, const Geometry& g, axisymmetric::Problem& p,
              std::optional<std::size_t>& inner_boundary) {
  const Case& c = loaded.model;
  p.outer.kind = End::Kind::rim;
  p.outer.r = g.outer;
  p.inner.kind = g.inner > 0.0 ? End::Kind::rim : End::Kind::pole;
  if (g.inner > 0.0) p.inner.r = g.inner;
  if (g.displacement) {  // the rigid patch: its edge held flat at the prescribed height
    p.inner.z = 0.0;
    p.inner.psi = 0.0;
  } else if (!g.annulus) {  // a pole
    p.inner.psi = 0.0;
  }
  bool have_outer = false, have_inner = !g.annulus;
  for (std::size_t i = 0; i < c.boundaries.size(); ++i) {
    const bool inner = selects_inner(loaded, g, i);
    map_boundary(loaded, i, inner, inner ? p.inner : p.outer);
    (inner ? have_inner : have_outer) = true;
    if (inner) inner_boundary = i;
  }
  if (!have_outer)
    refuse(loaded, "boundary", "the outer rim has no condition (a free rim is not supported)");
  if (!have_inner)
    refuse(loaded, "boundary", "the inner rim has no condition (a free rim is not supported)");
}

// The coat of material.H0_field on the flat reference disk: every coordinate (radius,
// geodesic, area) is the distance from the centre there, i.e. sqrt(a / pi) of the enclosed
// area, which is Profile::radius. The 1D normal is -z on a flat meridian running outwards,
// the cases' +z, so every spontaneous curvature changes sign.
void map_coat(const LoadedCase& loaded, axisymmetric::Problem& p) {
  const Material& m = loaded.model.material;
  p.H0.H0 = -m.H0;
  if (!m.H0_field) return;
  const H0Field& f = *m.H0_field;
  if (m.H0 != 0.0)
    refuse(loaded, "material.H0", "give the background as material.H0_field.value_outside");
  if (f.center.norm() > 1e-9)
    refuse(loaded, "material.H0_field.center", "the coat must be centred on the axis");
  if (!(f.width > 0.0))
    refuse(loaded, "material.H0_field.width", "the 1D solver needs a smooth coat edge (> 0)");
  p.H0.profile = axisymmetric::SpontaneousCurvature::Profile::radius;
  p.H0.H0 = -f.value_outside;
  p.H0.coat_H0 = -f.value_inside;
  p.H0.coat_area = std::numbers::pi * f.radius * f.radius;
  p.H0.coat_width = f.width;
}

void map_physics(const LoadedCase& loaded, const Geometry& g, axisymmetric::Problem& p) {
  const Case& c = loaded.model;
  p.kB = c.material.kB;
  p.kG = c.material.kG;
  map_coat(loaded, p);
  const Constraints& k = c.constraints;
  if (k.area == Constraints::Area::global && c.material.H0_field)
    refuse(loaded, "constraints.area",
           "a global area constraint lets the 3D coat stretch, the 1D coat keeps its area "
           "(use \"local\")");
  if (k.area != Constraints::Area::none) {
    if (p.outer.r || (p.inner.kind == End::Kind::rim && !p.inner.r))
      refuse(loaded, "constraints.area",
             "the 1D solver holds the area only with the outer rim sliding (boundary slide)");
    p.area = std::numbers::pi * (g.outer * g.outer - g.inner * g.inner);
  } else if (!p.outer.r) {
    refuse(loaded, "constraints.area",
           "a sliding rim needs the membrane's area held (\"local\") in the 1D solver");
  }
  if (k.volume != Constraints::Volume::none || k.reduced_volume)
    refuse(loaded, "constraints.volume", "the 1D solver has no volume constraint");
  if (k.pressure != 0.0)
    refuse(loaded, "constraints.pressure", "a pressure on an open surface is not mapped");
  p.tension = k.tension;
}

void map_continuation(const LoadedCase& loaded, const Geometry& g,
                      std::optional<std::size_t> inner_boundary, AxisymmetricCase& a) {
  const Continuation& k = loaded.model.continuation;
  a.arc_length = k.method == Continuation::Method::arc_length;
  a.arc = k.arc_length;
  a.parameter_key = k.parameter;
  a.direction_z = g.direction_z;
  if (k.branch_switch)
    refuse(loaded, "continuation.branch_switch", "the 1D solver follows the symmetric branch");
  std::string dotted = k.parameter;
  for (auto& ch : dotted)
    if (ch == '[' || ch == ']') ch = '.';
  if (!dotted.empty() && dotted.back() == '.') dotted.pop_back();
  const auto is = [&](const std::string& section, std::size_t i, const std::string& key) {
    return dotted == section + "." + std::to_string(i) + "." + key ||
           dotted == section + "." + std::to_string(i) + ".." + key;
  };
  a.parameters = k.values;
  if (g.displacement && is("load", *g.displacement, "value")) {
    a.load = axisymmetric::Load::inner_height;
    for (double v : k.values) a.loads.push_back(g.direction_z * v);
  } else if (loaded.model.material.H0_field && dotted == "material.H0_field.value_inside") {
    a.load = axisymmetric::Load::coat_H0;
    for (double v : k.values) a.loads.push_back(-v);
  } else if (loaded.model.material.H0_field && dotted == "material.H0_field.radius") {
    a.load = axisymmetric::Load::coat_area;
    for (double v : k.values) a.loads.push_back(std::numbers::pi * v * v);
  } else if (inner_boundary && is("boundary", *inner_boundary, "angle_deg") &&
             loaded.model.boundaries[*inner_boundary].condition == BoundaryCondition::Type::slope) {
    a.load = axisymmetric::Load::inner_angle;
    for (double v : k.values) a.loads.push_back(-v * std::numbers::pi / 180.0);
  } else {
    refuse(loaded, "continuation.parameter",
           "'" + k.parameter +
               "' is not a mapped load (the displaced patch's value, the inner slope's "
               "angle_deg, the coat's value_inside or radius)");
  }
  a.problem = axisymmetric::with_load(a.problem, a.load, a.loads.front());
}

void map_measures(const LoadedCase& loaded, const Geometry& g, AxisymmetricCase& a) {
  for (const Measure& m : loaded.model.measures) {
    // The band and the fraction of the types that declare them (0 for the others, unread).
    auto value = [&m](const char* key) { return m.values.count(key) ? m.value(key) : 0.0; };
    AM am{.name = m.name,
          .above_base = value("above_base"),
          .below_tip = value("below_tip"),
          .fraction = value("fraction")};
    const RegionSelector& w = m.where;
    const bool z =
        m.component == Measure::Component::z || m.component == Measure::Component::normal;
    const double rho = std::hypot(w.point.x(), w.point.y());
    bool mapped = true;
    if (m.type == "displacement" && z && w.kind == RegionSelector::Kind::nearest_vertex) {
      // Material points are tracked only where the 1D problem pins them: the patch (or the
      // pole) and the rims.
      // A point beyond a rim selects the rim vertex nearest to it, as in 3D (the Piezo case's
      // point at R = 200 nm with --set mesh.outer=50).
      if (rho <= g.inner + 1e-9 || (g.annulus && rho < g.inner + 1e-6 * g.outer))
        am.kind = AM::Kind::inner_height;
      else if (rho > g.outer - 1e-6 * g.outer)
        am.kind = AM::Kind::outer_height;
      else
        mapped = false;
    } else if (m.type == "reaction_force" && m.component == Measure::Component::z) {
      if (w.selects_loop() && w.kind == RegionSelector::Kind::loop_name && w.name == "outer")
        am.kind = AM::Kind::outer_force;
      else if (g.displacement && !w.selects_loop() && centred(w.point))
        am.kind = AM::Kind::inner_force;
      else
        mapped = false;
    } else if (m.type == "tube_radius" &&
               (w.kind == RegionSelector::Kind::all || (w.kind == RegionSelector::Kind::cylinder &&
                                                        centred(w.point) && on_axis(w.axis)))) {
      am.kind = AM::Kind::tube_radius;
    } else if (m.type == "footprint_radius" && g.annulus) {
      am.kind = AM::Kind::footprint;
    } else if (m.type == "rim_asymmetry" || m.type == "neck_offset" ||
               m.type == "delta_h_median") {
      am.kind = AM::Kind::zero;
    } else if (m.type == "coat_area") {
      am.kind = AM::Kind::coat_area;
    } else if (m.type == "area") {
      am.kind = AM::Kind::area;
    } else if (m.type == "max_H" || m.type == "min_H") {
      am.kind = m.type == "max_H" ? AM::Kind::max_H : AM::Kind::min_H;
    } else {
      mapped = false;
    }
    if (mapped)
      a.measures.push_back(am);
    else
      a.skipped_measures.push_back(m.name);
  }
}

}  // namespace

double AxisymmetricCase::parameter_of(double value) const {
  switch (load) {
    case axisymmetric::Load::inner_height:
      return direction_z * value;
    case axisymmetric::Load::coat_H0:
      return -value;
    case axisymmetric::Load::coat_area:
      return std::sqrt(std::max(0.0, value) / std::numbers::pi);
    case axisymmetric::Load::inner_angle:
      return -value * 180.0 / std::numbers::pi;
    default:
      return value;
  }
}

AxisymmetricCase axisymmetric_case(const LoadedCase& loaded) {
  const Case& c = loaded.model;
  AxisymmetricCase a;
  a.name = c.name;
  a.description = c.description;
  a.file = loaded.file;
  a.every = std::max(1, c.output.every);
  for (const auto& o : loaded.overrides) a.overrides.emplace_back(o.key, o.value);
  Geometry g;
  map_mesh(loaded, g);
  map_loads(loaded, g);
  std::optional<std::size_t> inner_boundary;
  map_rims(loaded, g, a.problem, inner_boundary);
  map_physics(loaded, g, a.problem);
  map_continuation(loaded, g, inner_boundary, a);
  if (g.displacement) a.cap_radius = g.inner;
  a.pinch_radius = 1e-4 * g.outer;
  for (auto& m : a.measures) m.cap_radius = a.cap_radius;
  map_measures(loaded, g, a);
  try {
    axisymmetric::validate_problem(a.problem);
    axisymmetric::validate_load(a.problem, a.load);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (the case read as an axisymmetric problem)",
                     loaded.file, e.key());
  }
  return a;
}

}  // namespace memshell::scene

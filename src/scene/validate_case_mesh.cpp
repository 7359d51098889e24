#include "memshell/scene/validate_case_mesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "memshell/core/error.h"
#include "memshell/scene/region_selector.h"

namespace memshell::scene {

namespace {

/// Largest ratio of the tension energy gamma A to the bending scale kB accepted. Beyond it the
/// Hessian's tension part swamps the bending part by more than double precision resolves
/// (the eigen solver and the factorisation then fail with library errors); 1e12 leaves four
/// digits of the bending part at 1e-16 relative precision.
constexpr double max_tension_to_bending = 1e12;

/// Tension and pressure far outside what the bending stiffness can balance on this mesh.
void check_energy_scales(const Case& c, const mesh::TriangleMesh& mesh) {
  double area = 0;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.positions[f[0]];
    area += 0.5 * (mesh.positions[f[1]] - a).cross(mesh.positions[f[2]] - a).norm();
  }
  const double bending = std::max(c.material.kB, 1e-300);
  auto check = [&](double energy, const std::string& key, const char* what) {
    // Without bending (kB = 0) only an overflowing scale is refused.
    const double limit = c.material.kB > 0 ? max_tension_to_bending * bending : 1e150;
    if (std::isfinite(energy) && std::abs(energy) <= limit) return;
    std::ostringstream os;
    os << what << " over the mesh's area (" << area << " nm^2) is " << std::abs(energy)
       << " pN nm, more than " << max_tension_to_bending
       << " x the bending modulus kB = 2 kappa = " << c.material.kB
       << " pN nm: beyond what double precision resolves in one Hessian";
    throw InputError(os.str(), c.file, key, c.line(key));
  };
  // A ramped tension or pressure is checked at its largest value, naming the ramp's end.
  auto largest = [&](const std::string& key, double value) {
    if (c.continuation.parameter != key) return std::pair<double, std::string>{value, key};
    double m = std::abs(value);
    for (double v : c.continuation.values) m = std::isnan(v) ? v : std::max(m, std::abs(v));
    return std::pair<double, std::string>{m, m == std::abs(value) ? key : "continuation.stop"};
  };
  const auto [tension, tension_key] = largest("constraints.tension", c.constraints.tension);
  check(tension * area, tension_key, "the tension energy gamma A");
  const double size = std::sqrt(area);
  const auto [pressure, pressure_key] = largest("constraints.pressure", c.constraints.pressure);
  check(pressure * area * size, pressure_key, "the pressure energy p A^(3/2)");
}

}  // namespace

std::vector<std::string> validate_case_mesh(const Case& c, const mesh::TriangleMesh& mesh,
                                            const std::vector<std::vector<mesh::VertexId>>& loops) {
  std::vector<std::string> warnings;
  const bool closed = loops.empty();
  const auto& k = c.constraints;
  check_energy_scales(c, mesh);
  if (!closed) {
    for (std::size_t i = 0; i < c.loads.size(); ++i) {
      if (c.loads[i].type != Load::Type::pressure) continue;
      const std::string key = "load[" + std::to_string(i) + "].type";
      throw InputError("a pressure load needs a closed surface, but the mesh has " +
                           std::to_string(loops.size()) +
                           " boundary loop(s); use type = \"band_pressure\" on an open one",
                       c.file, key, c.line(key));
    }
    const char* key = k.volume != Constraints::Volume::none ? "constraints.volume"
                      : k.reduced_volume                    ? "constraints.reduced_volume"
                      : k.pressure != 0.0                   ? "constraints.pressure"
                                                            : nullptr;
    if (key)
      throw InputError(
          std::string(key == std::string("constraints.pressure") ? "a pressure"
                                                                 : "a volume constraint") +
              " needs a closed surface, but the mesh has " + std::to_string(loops.size()) +
              " boundary loop(s)",
          c.file, key, c.line(key));
  }
  // One condition per loop, however the entries name it (index, name, nearest point).
  std::vector<int> owner(loops.size(), -1);
  bool fixed_rim = false;
  for (std::size_t i = 0; i < c.boundaries.size(); ++i) {
    const auto& b = c.boundaries[i];
    const int loop = select_loop(mesh, loops, b.where);
    if (owner[static_cast<std::size_t>(loop)] >= 0)
      throw InputError("boundary loop " + std::to_string(loop) + " (" + b.where.describe() +
                           ") already has a condition in boundary[" +
                           std::to_string(owner[static_cast<std::size_t>(loop)]) +
                           "]; give one entry per loop",
                       b.where.file, b.where.key, b.where.line);
    owner[static_cast<std::size_t>(loop)] = static_cast<int>(i);
    fixed_rim = fixed_rim || b.condition != BoundaryCondition::Type::free;
  }
  bool displaced = false;
  for (const auto& l : c.loads) {
    switch (l.type) {
      case Load::Type::point_force:
      case Load::Type::displacement:
        select_vertices(mesh, loops, l.where);
        break;
      case Load::Type::patch_force:
      case Load::Type::band_pressure:
      case Load::Type::pressure:
        select_faces(mesh, loops, l.where);
        break;
    }
    displaced = displaced || l.type == Load::Type::displacement;
  }
  for (const auto& m : c.measures) select_vertices(mesh, loops, m.where);
  if (!closed && !fixed_rim && !displaced)
    warnings.push_back(c.file +
                       ": no boundary loop is clamped, pinned, sloped or on rollers and "
                       "no displacement is prescribed: rigid-body motions are unconstrained");
  return warnings;
}

}  // namespace memshell::scene

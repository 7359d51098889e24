#include "memshell/scene/resource_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_map>
#include <vector>

#include "memshell/core/error.h"

namespace memshell::scene {

namespace {
/// Scalar nonzeros per control point in the Hessian's upper triangle: 37 coupled points x 9
/// entries, halved, plus the diagonal blocks (docs/performance.md, "One Newton iteration": 164 .. 168).
constexpr double nonzeros_per_control_point = 168.0;
}  // namespace

std::string ResourceEstimate::describe() const {
  char buf[200];
  if (hessian_nonzeros > 0)
    std::snprintf(buf, sizeof buf,
                  "%.3g control points, %.3g Hessian nonzeros, predicted peak memory %s",
                  control_points, hessian_nonzeros, format_bytes(peak_bytes).c_str());
  else if (faces > 0)
    std::snprintf(buf, sizeof buf, "%.3g faces, predicted peak memory %s", faces,
                  format_bytes(peak_bytes).c_str());
  else
    std::snprintf(buf, sizeof buf, "reading the file: predicted peak memory %s",
                  format_bytes(peak_bytes).c_str());
  return buf;
}

MeshSize mesh_size(const mesh::TriangleMesh& m) {
  MeshSize s;
  s.vertices = static_cast<double>(m.vertex_count());
  s.faces = static_cast<double>(m.face_count());
  std::unordered_map<std::uint64_t, int> edge_uses;
  edge_uses.reserve(3 * m.face_count());
  std::vector<int> incident(m.vertex_count(), 0);
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = f[k].index(), b = f[(k + 1) % 3].index();
      ++edge_uses[std::min(a, b) << 32 | std::max(a, b)];
      ++incident[f[k].index()];
    }
  for (const auto& [edge, uses] : edge_uses) s.boundary_edges += uses == 1 ? 1 : 0;
  s.adjacent_extraordinary = s.boundary_edges > 0;
  for (const auto& f : m.faces) {
    int irregular = 0;
    for (int k = 0; k < 3; ++k) irregular += incident[f[k].index()] != 6 ? 1 : 0;
    if (irregular >= 2) {
      s.adjacent_extraordinary = true;
      break;
    }
  }
  return s;
}

ResourceEstimate estimate_run(const MeshSize& mesh, int refine, double steps) {
  // Ghost layer: one point per boundary edge, two triangles per boundary edge.
  double v = mesh.vertices + mesh.boundary_edges;
  double f = mesh.faces + 2.0 * mesh.boundary_edges;
  double e = (3.0 * f + mesh.boundary_edges) / 2.0;
  const int subdivisions = std::max(refine, mesh.adjacent_extraordinary ? 1 : 0);
  for (int k = 0; k < subdivisions; ++k) {
    v += e;
    e = 2.0 * e + 3.0 * f;
    f *= 4.0;
  }
  ResourceEstimate r;
  r.faces = f;
  r.control_points = v;
  r.hessian_nonzeros = nonzeros_per_control_point * v;
  r.steps = std::max(steps, 1.0);
  // Per control point: the factor's fill grows like log n (nested dissection), closed
  // surfaces carry the dense rows of their global constraints through the KKT solves.
  const double per_point = (mesh.boundary_edges > 0 ? bytes_per_control_point_open
                                                    : bytes_per_control_point_closed) *
                           (1.0 + 0.15 * std::log2(std::max(v, 1000.0) / 1000.0));
  r.peak_bytes = base_bytes + per_point * v + bytes_per_step * r.steps;
  return r;
}

ResourceEstimate estimate_mesh(double faces) {
  ResourceEstimate r;
  r.faces = faces;
  r.control_points = faces / 2.0;
  r.peak_bytes = base_bytes + bytes_per_mesh_face * faces;
  return r;
}

ResourceEstimate estimate_import(double file_bytes) {
  ResourceEstimate r;
  r.peak_bytes = base_bytes + import_bytes_per_file_byte * std::max(file_bytes, 0.0);
  return r;
}

ResourceEstimate estimate_remesh(double area, double edge_length) {
  ResourceEstimate r;
  const double h = edge_length;
  r.faces = (h > 0 && std::isfinite(h)) ? std::max(area, 0.0) / (std::sqrt(3.0) / 4.0 * h * h)
                                        : HUGE_VAL;
  r.control_points = r.faces / 2.0;
  r.peak_bytes = base_bytes + bytes_per_remeshed_face * r.faces;
  return r;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 0;
  return static_cast<double>(pages) * static_cast<double>(page);
}

double memory_budget(double max_memory_bytes) {
  if (max_memory_bytes > 0) return max_memory_bytes;
  const double physical = physical_memory_bytes();
  return physical > 0 ? 0.8 * physical : HUGE_VAL;
}

void require_within_budget(const ResourceEstimate& e, double max_memory_bytes,
                           const std::string& file, const std::string& key, int line) {
  const double budget = memory_budget(max_memory_bytes);
  if (e.peak_bytes <= budget) return;
  throw InputError(e.describe() + ", more than the memory budget of " + format_bytes(budget) +
                       (max_memory_bytes > 0 ? " (--max-memory)"
                                             : " (80 % of the physical memory; --max-memory sets it)"),
                   file, key, line);
}

std::string format_bytes(double bytes) {
  static const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  double v = bytes;
  while (v >= 1024.0 && u < 4) {
    v /= 1024.0;
    ++u;
  }
  char buf[64];
  if (!std::isfinite(v))
    std::snprintf(buf, sizeof buf, "more than any machine holds");
  else
    std::snprintf(buf, sizeof buf, v < 10 ? "%.2g %s" : (v < 1e4 ? "%.0f %s" : "%.2g %s"), v, units[u]);
  return buf;
}

double parse_memory_size(const std::string& text, const std::string& flag) {
  auto fail = [&]() -> double {
    throw InputError("needs a memory size such as 8G, 512M or 2.5e9 (bytes), got '" + text + "'",
                     "", flag);
  };
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return fail();
  }
  std::string suffix = text.substr(used);
  for (char& c : suffix) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  double unit = 1;
  if (!suffix.empty()) {
    const std::string prefixes = "KMGT";
    const auto p = prefixes.find(suffix[0]);
    if (p == std::string::npos) {
      if (suffix != "B") return fail();
    } else {
      unit = std::pow(1024.0, static_cast<double>(p + 1));
      const std::string rest = suffix.substr(1);
      if (!rest.empty() && rest != "B" && rest != "IB") return fail();
    }
  }
  if (!std::isfinite(v) || !(v > 0)) return fail();
  return v * unit;
}

}  // namespace memshell::scene

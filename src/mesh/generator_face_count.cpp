#include "memshell/mesh/generator_face_count.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace memshell::mesh {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double inf = std::numeric_limits<double>::infinity();

/// The finer of the uniform and the rim edge length (a graded mesh has fewer faces than a
/// uniform one at its finest edge, so this bounds the count from above).
double finest(double h, double h_outer) { return h_outer > 0 ? std::min(h, h_outer) : h; }
}  // namespace

double icosphere_face_count(int level) { return 20.0 * std::pow(4.0, std::max(level, 0)); }

double cube_sphere_face_count(int n) { return 12.0 * double(n) * double(n); }

double torus_face_count(int n_major, int n_minor) { return 2.0 * double(n_major) * double(n_minor); }

double triangulated_face_count(double area, double h) {
  if (!(h > 0) || !std::isfinite(h) || !std::isfinite(area)) return inf;
  return std::max(area, 0.0) / (std::sqrt(3.0) / 4.0 * h * h);
}

double disk_face_count(double R, double h, double h_outer) {
  return triangulated_face_count(pi * R * R, finest(h, h_outer));
}

double annulus_face_count(double r, double R, double h, double h_outer) {
  return triangulated_face_count(pi * (R * R - r * r), finest(h, h_outer));
}

double tube_face_count(double R, double L, double h) {
  return triangulated_face_count(2.0 * pi * R * L, h);
}

}  // namespace memshell::mesh

#include "memshell/mesh/generator_face_count.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace memshell::mesh {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double inf = std::numeric_limits<double>::infinity();

}  // namespace

double icosphere_face_count(int level) { return 20.0 * std::pow(4.0, std::max(level, 0)); }

double cube_sphere_face_count(int n) { return 12.0 * double(n) * double(n); }

double torus_face_count(int n_major, int n_minor) { return 2.0 * double(n_major) * double(n_minor); }

double triangulated_face_count(double area, double h) {
  if (!(h > 0) || !std::isfinite(h) || !std::isfinite(area)) return inf;
  return std::max(area, 0.0) / (std::sqrt(3.0) / 4.0 * h * h);
}

namespace {
/// Faces of a disk or annulus triangulated with an edge length growing linearly in the radius,
/// from h at r0 (centre or inner rim) to h_outer at R (generators.cpp), or uniform h when
/// h_outer <= 0: the area element 2 pi r dr over the equilateral triangle's area at h(r),
/// integrated by the midpoint rule (the integrand is smooth; 256 intervals are exact to
/// far below the estimate's own accuracy).
double graded_face_count(double r0, double R, double h, double h_outer) {
  if (!(h_outer > 0)) return triangulated_face_count(pi * (R * R - r0 * r0), h);
  if (!(h > 0) || !std::isfinite(h) || !std::isfinite(h_outer) || !std::isfinite(R) ||
      !std::isfinite(r0))
    return inf;
  constexpr int n = 256;
  const double dr = (R - r0) / n;
  double faces = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = r0 + (k + 0.5) * dr;
    const double hr = h + (h_outer - h) * (r - r0) / (R - r0);
    faces += 2.0 * pi * r * dr / (std::sqrt(3.0) / 4.0 * hr * hr);
  }
  return std::max(faces, 0.0);
}
}  // namespace

double disk_face_count(double R, double h, double h_outer) {
  return graded_face_count(0.0, R, h, h_outer);
}

double annulus_face_count(double r, double R, double h, double h_outer) {
  return graded_face_count(r, R, h, h_outer);
}

double tube_face_count(double R, double L, double h) {
  return triangulated_face_count(2.0 * pi * R * L, h);
}

}  // namespace memshell::mesh

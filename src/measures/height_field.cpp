#include "memshell/measures/height_field.h"

#include <algorithm>
#include <cmath>

namespace memshell::measures {

HeightField::HeightField(const mesh::TriangleMesh& m) {
  if (m.face_count() == 0) return;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  double area = 0.0;
  for (const auto& f : m.faces) {
    Tri t;
    t.a = m.positions[f[0]].head<2>();
    t.b = m.positions[f[1]].head<2>();
    t.c = m.positions[f[2]].head<2>();
    t.z = {m.positions[f[0]].z(), m.positions[f[1]].z(), m.positions[f[2]].z()};
    const Eigen::Vector2d u = t.b - t.a, v = t.c - t.a;
    const double twice = std::abs(u.x() * v.y() - u.y() * v.x());
    const double scale = std::max(u.squaredNorm(), v.squaredNorm());
    if (!(twice > 1e-12 * scale)) continue;  // edge-on: the neighbours cover it
    area += 0.5 * twice;
    for (const auto& p : {t.a, t.b, t.c}) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    tris_.push_back(t);
  }
  if (tris_.empty()) return;
  // About two triangles per cell.
  cell_ = std::max(std::sqrt(area / static_cast<double>(tris_.size())) * 1.5, 1e-12);
  lo_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_)) + 1);
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    const Tri& t = tris_[i];
    const Eigen::Vector2d tlo = t.a.cwiseMin(t.b).cwiseMin(t.c), thi = t.a.cwiseMax(t.b).cwiseMax(t.c);
    const int x0 = static_cast<int>((tlo.x() - lo_.x()) / cell_), x1 = static_cast<int>((thi.x() - lo_.x()) / cell_);
    const int y0 = static_cast<int>((tlo.y() - lo_.y()) / cell_), y1 = static_cast<int>((thi.y() - lo_.y()) / cell_);
    for (int x = x0; x <= std::min(x1, nx_ - 1); ++x)
      for (int y = y0; y <= std::min(y1, ny_ - 1); ++y)
        cells_[static_cast<std::size_t>(x) * ny_ + y].push_back(static_cast<int>(i));
  }
}

std::optional<double> HeightField::height(double x, double y) const {
  if (cells_.empty()) return std::nullopt;
  const double fx = (x - lo_.x()) / cell_, fy = (y - lo_.y()) / cell_;
  if (fx < 0 || fy < 0 || fx >= nx_ || fy >= ny_) return std::nullopt;
  const Eigen::Vector2d p(x, y);
  for (int i : cells_[static_cast<std::size_t>(fx) * ny_ + static_cast<std::size_t>(fy)]) {
    const Tri& t = tris_[i];
    // Barycentric coordinates of p in the projected triangle.
    const Eigen::Vector2d u = t.b - t.a, v = t.c - t.a, w = p - t.a;
    const double det = u.x() * v.y() - u.y() * v.x();
    const double s = (w.x() * v.y() - w.y() * v.x()) / det;
    const double r = (u.x() * w.y() - u.y() * w.x()) / det;
    const double tol = -1e-12;
    if (s >= tol && r >= tol && s + r <= 1 - tol) return (1 - s - r) * t.z[0] + s * t.z[1] + r * t.z[2];
  }
  return std::nullopt;
}

}  // namespace memshell::measures

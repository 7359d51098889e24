#include "memshell/scene/scene_context.h"

#include <algorithm>
#include <cmath>

#include "memshell/discretisation/surface_point.h"

namespace memshell::scene {

ReferenceQuadrature reference_quadrature(const discretisation::LoopSurface& surface) {
  ReferenceQuadrature r;
  const auto& elements = surface.elements();
  for (const auto& e : elements) {
    const Eigen::MatrixX3d Xe = surface.element_points(e);
    r.counts.push_back(e.quadrature_count());
    for (int q = 0; q < e.quadrature_count(); ++q) {
      const auto jet = discretisation::make_jet<double>(Xe, e.at(q));
      const auto sp = discretisation::surface_point(jet);
      r.points.push_back(sp.x);
      r.area.push_back(e.weights[q] * sp.area_element);
    }
  }
  r.element_face.resize(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i)
    r.element_face[i] = surface.control_mesh().source_face[elements[i].face];
  return r;
}

double max_tension(const std::vector<Case>& all) {
  double gamma = 0.0;
  for (const auto& s : all) {
    gamma = std::max(gamma, std::abs(s.constraints.tension));
    for (const auto& b : s.boundaries) gamma = std::max(gamma, std::abs(b.tension));
  }
  return gamma;
}

double total_pressure(const Case& c) {
  double p = c.constraints.pressure;
  for (const auto& l : c.loads)
    if (l.type == Load::Type::pressure) p += l.value;
  return p;
}

}  // namespace memshell::scene

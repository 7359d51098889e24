// The state a measure reads (measure_input.h).
#include "memshell/measures/measure_input.h"

#include "memshell/core/error.h"

namespace memshell::measures {

double MeasureRequest::value(const std::string& key) const {
  const auto it = values.find(key);
  if (it == values.end())
    throw Error("internal error: measure '" + name + "' has no parameter '" + key + "'");
  return it->second;
}

double component_of(const Eigen::Vector3d& v, Component c, const Eigen::Vector3d& normal) {
  switch (c) {
    case Component::x:
      return v.x();
    case Component::y:
      return v.y();
    case Component::z:
      return v.z();
    case Component::normal:
      return v.dot(normal);
    case Component::magnitude:
      return v.norm();
  }
  return 0.0;
}

double vertex_displacement(const MeasureInput& in, int i, Component c) {
  const Eigen::Vector3d u =
      (in.limit_positions().row(i) - in.reference_positions().row(i)).transpose();
  return component_of(u, c, in.reference_normals().row(i).transpose());
}

Gyration gyration(const Eigen::MatrixX3d& points) {
  Gyration g;
  g.centred = points.rowwise() - points.colwise().mean();
  g.tensor = g.centred.transpose() * g.centred / static_cast<double>(points.rows());
  return g;
}

}  // namespace memshell::measures

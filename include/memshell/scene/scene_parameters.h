#pragma once
// The numbers of a case that may change along a continuation (SceneParameters), and what
// treats them all alike: interpolation between two steps (the load-step ramp and its
// cut-backs, arc length's parameters between the first and the last case) and the
// linearity check of arc length. Both go through visit_parameters, the one list of the
// members: a new continuation parameter is a member and its line there, then its reading
// from the case and its application to the terms (Scene::parameters, Scene::apply).

#include <vector>

namespace memshell::scene {

struct SceneParameters {
  double kB = 0.0;                   ///< pN nm, kB = 2 kappa
  std::vector<double> H0;            ///< 1/nm at every surface quadrature point (flat)
  double tension = 0.0;              ///< pN/nm
  double pressure = 0.0;             ///< pN/nm^2 (constraints.pressure + pressure loads)
  std::vector<double> load_values;   ///< per [[load]]: pN, pN/nm^2 or nm
  double area_target = 0.0;          ///< nm^2 (if area = global)
  double volume_target = 0.0;        ///< nm^3 (if a volume constraint)
  std::vector<double> slope_angles;  ///< rad, per [[boundary]] entry
  std::vector<double> rim_tensions;  ///< pN/nm, per [[boundary]] entry (the frame tension)
};

/// Every member of p: scalar(double&) for the scalars, then vector(std::vector<double>&) for
/// the fields and per-entry lists (P = SceneParameters or const SceneParameters).
template <class P, class Scalar, class Vector>
void visit_parameters(P& p, Scalar&& scalar, Vector&& vector) {
  scalar(p.kB);
  scalar(p.tension);
  scalar(p.pressure);
  scalar(p.area_target);
  scalar(p.volume_target);
  vector(p.H0);
  vector(p.load_values);
  vector(p.slope_angles);
  vector(p.rim_tensions);
}

/// Linear interpolation a + t (b - a) of every number (same case structure).
SceneParameters interpolate(const SceneParameters& a, const SceneParameters& b, double t);

/// Largest difference between two parameter sets of the same case structure, relative to
/// the largest magnitude of each kind of number (the scalars together, each list on its
/// own); infinite if a list differs in length.
double parameter_mismatch(const SceneParameters& a, const SceneParameters& b);

}  // namespace memshell::scene

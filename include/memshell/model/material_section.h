#pragma once
// [material] with [material.H0_field] and [material.stabilisation]: moduli and
// spontaneous curvature; the schemas and the parser.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "memshell/model/key_schema.h"

namespace memshell::model {

/// [material.H0_field]: spontaneous curvature varying over the surface,
/// H0(s) = out + (in - out) * ½(1 - tanh((s - radius)/width)), s a distance from center.
struct H0Field {
  enum class Coordinate { radius, geodesic, area };
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< nm
  double radius = 0.0;         ///< nm (for coordinate = area: sqrt(A/pi) of the coat)
  double width = 0.0;          ///< nm
  double value_inside = 0.0;   ///< 1/nm
  double value_outside = 0.0;  ///< 1/nm
  Coordinate coordinate = Coordinate::radius;
};

/// [material.stabilisation]: in-plane shear/viscous regularisation (paper: the
/// in-plane modes are otherwise singular).
struct Stabilisation {
  enum class Reference { initial, previous_step };
  /// What the shear term sees: all motion, or the tangential part of each control point's
  /// motion since the last converged state (physics/tangential_projection.h).
  enum class Projection { none, tangential };
  std::optional<double> mu;  ///< pN/nm; unset: the default of scene.h
  Reference reference = Reference::previous_step;
  Projection projection = Projection::none;
  /// previous_step: at most this many Newton solves per continuation step, each
  /// re-referenced to the last; 0 = the default (8 closed, 1 open; docs/solver.md).
  int passes = 0;
};

/// [material]
struct Material {
  double kB = 0.0;  ///< bending modulus, pN nm; kB = 2κ (w = kB (H − H0)² + kG K)
  double kG = 0.0;  ///< Gaussian modulus, pN nm
  double H0 = 0.0;  ///< constant spontaneous mean curvature, 1/nm
  std::optional<H0Field> H0_field;
  std::optional<Stabilisation> stabilisation;
};

struct Case;

SectionSchema material_schema();
SectionSchema h0_field_schema();
SectionSchema stabilisation_schema();
/// Parse [material] and its sub-tables (their keys' lines are recorded in c).
Material parse_material(const Section& s, Case& c);

}  // namespace memshell::model

#pragma once
// [[boundary]]: conditions on boundary loops; the schema and the parser.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/model/key_schema.h"
#include "memshell/model/region_selector.h"

namespace memshell::model {

/// [[boundary]]: a condition on one boundary loop, imposed on the limit surface.
struct BoundaryCondition {
  enum class Type { clamped, pinned, free, slope, roller };
  RegionSelector where;
  Type condition = Type::clamped;
  double angle_deg = 0.0;  ///< slope: angle between the surface and the plane ⟂ direction
  Eigen::Vector3d direction =
      Eigen::Vector3d::UnitZ();   ///< slope: reference normal; roller: the free direction
  std::optional<double> penalty;  ///< pN/nm (0/absent = the solver's default enforcement)
  /// pN/nm: the position's penalty alone, overriding `penalty` for it (the slope keeps
  /// penalty h²). A soft slope penalty keeps the tangent definite (piezo_footprint.md 5b);
  /// the position penalty does not need to be soft, and a stiff one lets the position's
  /// Uzawa updates converge in a few steps.
  std::optional<double> position_penalty;
  /// enforcement = "augmented": multipliers per rim edge for the position and slope
  /// conditions, updated by Uzawa between Newton solves (slope_penalty.h).
  bool augmented = false;
  /// augmented: the Uzawa updates stop when the edge means of the slope mismatch
  /// n . unit(tau x n*) and of |x_c − x*_c| / h (h the mean edge length) are at most this.
  double tolerance = 1e-4;
  /// clamped, pinned, slope: hold the rim's position along `direction` only and let it slide
  /// in the plane ⟂ direction (the paper's budding rim, Fig. 1c); the in-plane rigid motions
  /// are then removed by fixing control points (Scene::choose_in_plane_rigid_dofs).
  bool slide = false;
  /// The reservoir's pull on a sliding or free rim (pN/nm): energy −γ · (the area the rim
  /// encloses, projected on the plane ⟂ direction), physics/frame_tension.h.
  double tension = 0.0;
};

struct Case;

SectionSchema boundary_schema();
/// Parse every [[boundary]] entry (their keys' lines are recorded in c).
std::vector<BoundaryCondition> parse_boundaries(const std::vector<Section>& entries, Case& c);
std::string to_string(BoundaryCondition::Type t);

}  // namespace memshell::model

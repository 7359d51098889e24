#pragma once
// [constraints]: area, volume, tension, pressure; the schema and the parser.

#include <optional>
#include <string>

#include "memshell/model/key_schema.h"

namespace memshell::model {

/// [constraints]
struct Constraints {
  enum class Area { none, global, local };
  enum class Volume { none, fixed, value };
  Area area = Area::none;
  Volume volume = Volume::none;
  double volume_value = 0.0;  ///< nm^3, for Volume::value
  /// Reduced volume v = V / (4π/3 R_A³), R_A = sqrt(A/4π); the target volume follows
  /// from the (constrained) area. Implies a volume constraint.
  std::optional<double> reduced_volume;
  double tension = 0.0;   ///< pN/nm, γ ≥ 0 (reservoir tension at the rim / area penalty)
  double pressure = 0.0;  ///< pN/nm², inside minus outside (closed surfaces)
  /// area = local: modulus K_a of the augmented Lagrangian (pN/nm); absent = the scene's
  /// default (scene.h).
  std::optional<double> area_modulus;
  /// area = local: the Uzawa updates stop when max |J - 1| over the quadrature points is
  /// at most this.
  double area_tolerance = 1e-6;
  /// area = local: how J = 1 is held (docs/solver.md "Local area incompressibility"):
  /// weak = one constraint per node, int N_a (J - 1) dA = 0 (physics/weak_local_area.h);
  /// subgrid (default, the stable pair) = weak with the hats of the input mesh and the
  /// displacement on the control mesh subdivided at least once (mesh.refine >= 1 implied);
  /// pointwise = at every quadrature point (physics/local_area.h; over-constrained).
  enum class LocalAreaForm { subgrid, weak, pointwise };
  LocalAreaForm local_area_form = LocalAreaForm::subgrid;
  /// area = local, weak form: where the multiplier hats live (discretisation/node_patches.h):
  /// the control mesh, or the input mesh under a once-subdivided control mesh (subgrid).
  enum class LocalAreaMesh { control, input };
  LocalAreaMesh local_area_mesh = LocalAreaMesh::control;
};

SectionSchema constraints_schema();
Constraints parse_constraints(const Section& s);

}  // namespace memshell::model

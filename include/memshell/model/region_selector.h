#pragma once
// Region selectors as a case file writes them: which vertices or faces a boundary
// condition, load or measure acts on — a boundary loop by index or by name (generators
// name rims "outer"/"inner"/"top"/"bottom"), the loop nearest a point, the vertex nearest
// a point, vertices within a radius of a point or of an axis, inside a box, on the positive
// side of a plane, or the faces of an OBJ group/material. Resolving a selector on a mesh is
// the scene's (scene/region_selector.h).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/model/key_schema.h"

namespace memshell::model {

struct RegionSelector {
  enum class Kind {
    all,             ///< every vertex / face
    loop_index,      ///< boundary loop `loop = 0` (order of Connectivity::boundary_loops)
    loop_name,       ///< boundary loop `loop = "outer"` (TriangleMesh::named_loops)
    nearest_loop,    ///< the boundary loop with the vertex nearest `nearest_point`
    nearest_vertex,  ///< the single vertex nearest `point`
    sphere,          ///< |x - center| <= radius
    cylinder,        ///< distance to the axis through axis_point along axis <= radius
    box,             ///< box_min <= x <= box_max componentwise
    group,           ///< faces of an OBJ group / material (vertices: their corners)
    half_space,      ///< (x - plane_point) . plane_normal >= 0
  };
  Kind kind = Kind::all;
  int loop_index = -1;
  std::string name;  ///< loop or group name
  Eigen::Vector3d point =
      Eigen::Vector3d::Zero();  ///< nm: nearest_point / point / center / axis_point / plane_point
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< cylinder axis or plane normal (normalised)
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();  ///< nm
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();  ///< nm
  double radius = 0.0;                                ///< nm
  // Where the selector was defined, for error messages.
  std::string file;
  std::string key;  ///< dotted key of the defining entry, e.g. "load[0].center"
  int line = 0;

  /// Short description, e.g. "loop \"outer\"", "sphere r=5 at (0, 0, 0)".
  std::string describe() const;
  /// True for kinds that select a whole boundary loop (valid for [[boundary]]).
  bool selects_loop() const {
    return kind == Kind::loop_index || kind == Kind::loop_name || kind == Kind::nearest_loop;
  }
};

/// The selector keys (loop, nearest_point, point, center, radius, axis, axis_point,
/// box_min, box_max, group, plane_point, plane_normal, all) appended to an entry's schema.
void declare_selector_keys(std::vector<KeySpec>& keys);

/// Read the selector of an entry: exactly one kind must be given (InputError otherwise).
/// @param[in] allow_empty  if true, an entry without selector keys selects everything
RegionSelector parse_selector(const Section& section, bool allow_empty);

/// For the geometric kinds (all, sphere, cylinder, box, half_space): is point x (nm) inside?
/// False for the other kinds (loops, single points, groups), which are not point sets.
bool region_contains(const RegionSelector& selector, const Eigen::Vector3d& x);

}  // namespace memshell::model

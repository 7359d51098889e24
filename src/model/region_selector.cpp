#include "memshell/model/region_selector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "memshell/core/error.h"

namespace memshell::model {

namespace {
std::string fmt(const Eigen::Vector3d& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

[[noreturn]] void fail(const RegionSelector& s, const std::string& message) {
  throw InputError(message, s.file, s.key, s.line);
}
}  // namespace

std::string RegionSelector::describe() const {
  std::ostringstream os;
  switch (kind) {
    case Kind::all:
      return "the whole surface";
    case Kind::loop_index:
      os << "boundary loop " << loop_index;
      break;
    case Kind::loop_name:
      os << "boundary loop \"" << name << "\"";
      break;
    case Kind::nearest_loop:
      os << "the boundary loop nearest " << fmt(point);
      break;
    case Kind::nearest_vertex:
      os << "the vertex nearest " << fmt(point);
      break;
    case Kind::sphere:
      os << "vertices within " << radius << " nm of " << fmt(point);
      break;
    case Kind::cylinder:
      os << "vertices within " << radius << " nm of the axis through " << fmt(point) << " along "
         << fmt(axis);
      break;
    case Kind::box:
      os << "vertices in the box " << fmt(box_min) << " - " << fmt(box_max);
      break;
    case Kind::group:
      os << "faces of group \"" << name << "\"";
      break;
    case Kind::half_space:
      os << "vertices on the side of " << fmt(axis) << " of the plane through " << fmt(point);
      break;
  }
  return os.str();
}

void declare_selector_keys(std::vector<KeySpec>& keys) {
  auto add = [&](KeySpec k) { keys.push_back(std::move(k)); };
  add({.name = "loop",
       .kinds = kind_integer | kind_string,
       .help =
           "Region: a boundary loop by index (0, 1, ... as listed by `memshell mesh info`) or by "
           "name (generators name rims \"outer\", \"inner\", \"top\", \"bottom\")",
       .min = 0.0});
  add({.name = "nearest_point",
       .kinds = kind_vector3,
       .unit = "nm",
       .help = "Region: the boundary loop passing nearest to this point"});
  add({.name = "point",
       .kinds = kind_vector3,
       .unit = "nm",
       .help = "Region: the single vertex nearest to this point"});
  add({.name = "center",
       .kinds = kind_vector3,
       .unit = "nm",
       .help = "Region: vertices within `radius` of this point"});
  add({.name = "axis",
       .kinds = kind_vector3,
       .help = "Region: vertices within `radius` of the axis along this direction through "
               "`axis_point`"});
  add({.name = "axis_point",
       .kinds = kind_vector3,
       .unit = "nm",
       .help = "A point on the `axis` (default the origin)"});
  add({.name = "radius",
       .kinds = kind_real,
       .unit = "nm",
       .help = "Radius of the `center` sphere or the `axis` cylinder",
       .min = 0.0,
       .min_exclusive = true});
  add({.name = "box_min",
       .kinds = kind_vector3,
       .unit = "nm",
       .help = "Region: vertices inside the box from `box_min` to `box_max`"});
  add({.name = "box_max", .kinds = kind_vector3, .unit = "nm", .help = "Upper corner of the box"});
  add({.name = "group",
       .kinds = kind_string,
       .help = "Region: the faces of an OBJ group or material of an imported mesh"});
  add({.name = "plane_normal",
       .kinds = kind_vector3,
       .help = "Region: vertices on the side of the plane that this normal points to"});
  add({.name = "plane_point",
       .kinds = kind_vector3,
       .unit = "nm",
       .help = "A point on the plane of `plane_normal` (default the origin)"});
  add({.name = "all", .kinds = kind_boolean, .help = "Region: the whole surface (all = true)"});
}

RegionSelector parse_selector(const Section& s, bool allow_empty) {
  RegionSelector sel;
  sel.file = s.file();
  // The keys that start a selector; companions (radius, axis_point, plane_point, box_max)
  // are checked against the kind below.
  const char* starters[] = {"loop",    "nearest_point", "point",        "center", "axis",
                            "box_min", "group",         "plane_normal", "all"};
  std::vector<std::string> given;
  for (const char* k : starters)
    if (s.has(k)) given.emplace_back(k);
  if (given.size() > 1)
    s.fail(given[1], "only one region may be given per entry, found '" + given[0] + "' and '" +
                         given[1] + "'");
  if (given.empty()) {
    for (const char* companion : {"radius", "axis_point", "plane_point", "box_max"})
      if (s.has(companion))
        s.fail(companion, std::string("'") + companion +
                              "' needs its region key (center/axis, axis, plane_normal, box_min)");
    if (!allow_empty)
      throw InputError(
          "no region given: add one of loop, nearest_point, point, center + radius, axis + "
          "radius, box_min + box_max, group, plane_normal, all",
          s.file(), s.where(), s.table_line());
    sel.kind = RegionSelector::Kind::all;
    sel.key = s.where();
    sel.line = s.table_line();
    return sel;
  }
  const std::string k = given[0];
  sel.key = s.key_path(k);
  sel.line = s.line(k);
  auto only = [&](std::initializer_list<const char*> companions) {
    for (const char* c : {"radius", "axis_point", "plane_point", "box_max"}) {
      bool ok = false;
      for (const char* a : companions) ok = ok || std::string(a) == c;
      if (!ok) s.forbid(c, "does not apply to a region given by '" + k + "'");
    }
  };
  using K = RegionSelector::Kind;
  if (k == "loop") {
    only({});
    if (s.is("loop", kind_integer)) {
      sel.kind = K::loop_index;
      sel.loop_index = s.integer("loop");
    } else {
      sel.kind = K::loop_name;
      sel.name = s.string("loop");
    }
  } else if (k == "nearest_point") {
    only({});
    sel.kind = K::nearest_loop;
    sel.point = s.vector3(k);
  } else if (k == "point") {
    only({});
    sel.kind = K::nearest_vertex;
    sel.point = s.vector3(k);
  } else if (k == "center") {
    only({"radius"});
    s.require("radius");
    sel.kind = K::sphere;
    sel.point = s.vector3(k);
    sel.radius = s.real("radius");
  } else if (k == "axis") {
    only({"radius", "axis_point"});
    s.require("radius");
    sel.kind = K::cylinder;
    sel.axis = s.vector3(k);
    if (sel.axis.norm() == 0.0) s.fail(k, "the axis direction must not be zero");
    sel.axis.normalize();
    if (s.has("axis_point")) sel.point = s.vector3("axis_point");
    sel.radius = s.real("radius");
  } else if (k == "box_min") {
    only({"box_max"});
    s.require("box_max");
    sel.kind = K::box;
    sel.box_min = s.vector3(k);
    sel.box_max = s.vector3("box_max");
    if ((sel.box_max.array() < sel.box_min.array()).any())
      s.fail("box_max", "box_max must be >= box_min in every component");
  } else if (k == "group") {
    only({});
    sel.kind = K::group;
    sel.name = s.string(k);
  } else if (k == "plane_normal") {
    only({"plane_point"});
    sel.kind = K::half_space;
    sel.axis = s.vector3(k);
    if (sel.axis.norm() == 0.0) s.fail(k, "the plane normal must not be zero");
    sel.axis.normalize();
    if (s.has("plane_point")) sel.point = s.vector3("plane_point");
  } else if (k == "all") {
    only({});
    if (!s.boolean(k)) s.fail(k, "all = false selects nothing; leave the key out instead");
    sel.kind = K::all;
  }
  return sel;
}

bool region_contains(const RegionSelector& s, const Eigen::Vector3d& x) {
  using K = RegionSelector::Kind;
  switch (s.kind) {
    case K::all:
      return true;
    case K::sphere:
      return (x - s.point).norm() <= s.radius;
    case K::cylinder: {
      const Eigen::Vector3d d = x - s.point;
      return (d - d.dot(s.axis) * s.axis).norm() <= s.radius;
    }
    case K::box:
      return (x.array() >= s.box_min.array()).all() && (x.array() <= s.box_max.array()).all();
    case K::half_space:
      return (x - s.point).dot(s.axis) >= 0.0;
    default:
      return false;
  }
}

}  // namespace memshell::model

#include "memshell/model/load_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

namespace {

/// band_pressure with half_width: the axial band (center, axis, half_width, edge_width,
/// profile); every other region key is refused.
Load::AxisBand parse_axis_band(const Section& s) {
  Load::AxisBand b;
  for (const char* k : {"loop", "nearest_point", "point", "radius", "axis_point", "box_min",
                        "box_max", "group", "plane_normal", "plane_point", "all"})
    s.forbid(k, "does not apply to a band given by 'half_width' (center, axis, half_width)");
  s.require("center");
  s.require("axis");
  b.center = s.vector3("center");
  b.axis = s.vector3("axis");
  if (b.axis.norm() == 0.0) s.fail("axis", "the axis direction must not be zero");
  b.axis.normalize();
  b.half_width = s.real("half_width");
  if (s.has("edge_width")) {
    b.edge_width = s.real("edge_width");
    if (b.edge_width > b.half_width)
      s.fail("edge_width", "edge_width (" + std::to_string(b.edge_width) +
                               " nm) must not exceed half_width (" +
                               std::to_string(b.half_width) + " nm): the edge lies inside the band");
    b.profile = s.has("profile") && s.string("profile") == "tanh" ? Load::AxisBand::Profile::tanh
                                                                  : Load::AxisBand::Profile::cosine;
  } else if (s.has("profile")) {
    s.fail("profile", "'profile' needs 'edge_width' (the sharp band has no edge profile)");
  }
  return b;
}

}  // namespace

SectionSchema load_schema() {
  SectionSchema s{.path = "load",
                  .array = true,
                  .help = "External loads; each acts on a region (the selector keys below)."};
  s.keys = {
      {.name = "type",
       .kinds = kind_string,
       .required = true,
       .help = "`point_force` (at the vertex nearest `point`, pN); `patch_force` (total force "
               "spread over a region by area, pN); `band_pressure` (normal pressure on a region, "
               "pN/nm²); `pressure` (normal pressure, whole surface by default, pN/nm²); "
               "`displacement` (prescribed, nm)",
       .allowed = {"point_force", "patch_force", "band_pressure", "pressure", "displacement"}},
      {.name = "value",
       .kinds = kind_real,
       .unit = "pN, pN/nm² or nm",
       .help = "Magnitude (a fixed load)"},
      {.name = "ramp",
       .kinds = kind_real_array,
       .unit = "as value",
       .help = "[start, stop]: magnitude ramped linearly over the continuation steps"},
      {.name = "direction",
       .kinds = kind_vector3,
       .help = "point_force, patch_force, displacement: direction (normalised; default z)"},
      {.name = "half_width",
       .kinds = kind_real,
       .unit = "nm",
       .help = "band_pressure: the band |(X − center)·axis| ≤ half_width of the reference "
               "surface (needs `center` and `axis`, no other region keys) with the axis form "
               "of the pressure, −p ∫ ½ (x − c)⊥·n da (band_pressure.h)",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "edge_width",
       .kinds = kind_real,
       .unit = "nm",
       .help = "half_width bands: width of a smooth edge inside the band where the pressure "
               "falls from p to 0 at |(X − center)·axis| = half_width (≤ half_width)",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "profile",
       .kinds = kind_string,
       .default_value = "\"cosine\"",
       .help = "edge_width: shape of the edge, `cosine` (½(1 + cos), C¹) or `tanh` (rescaled to "
               "be exactly 1 and 0 at the ends of the edge)",
       .allowed = {"cosine", "tanh"}},
  };
  declare_selector_keys(s.keys);
  s.notes = "Give exactly one of `value` and `ramp`. `point_force` needs `point`. A "
            "`band_pressure` with `half_width` takes `center` (a point on the axis) and `axis` "
            "together as its band, not as region selectors.";
  return s;
}

std::vector<Load> parse_loads(const std::vector<Section>& entries, Case& c) {
  std::vector<Load> out;
  using T = Load::Type;
  using K = RegionSelector::Kind;
  for (const auto& s : entries) {
    record_lines(s, c);
    Load l;
    const std::string type = s.string("type");
    l.type = enum_of<T>(type, {{"point_force", T::point_force},
                               {"patch_force", T::patch_force},
                               {"band_pressure", T::band_pressure},
                               {"pressure", T::pressure},
                               {"displacement", T::displacement}});
    if (s.has("half_width")) {
      if (l.type != T::band_pressure)
        s.fail("half_width", "applies to a band_pressure only, not to a " + type);
      l.band = parse_axis_band(s);
      l.where.kind = K::all;
      l.where.file = s.file();
      l.where.key = s.key_path("half_width");
      l.where.line = s.line("half_width");
    } else {
      for (const char* k : {"edge_width", "profile"})
        if (s.has(k)) s.fail(k, std::string("'") + k + "' needs 'half_width' (an axis band)");
      l.where = parse_selector(s, l.type == T::pressure);
    }
    if (l.type == T::point_force && l.where.kind != K::nearest_vertex)
      throw InputError("a point_force acts at one vertex: give point = [x, y, z] (nm), not " +
                           l.where.describe(),
                       l.where.file, l.where.key, l.where.line);
    if (l.type != T::point_force && l.type != T::displacement && l.where.kind == K::nearest_vertex)
      s.fail("point", "a " + type + " acts on a region, not a single vertex (use point_force)");
    if (s.has("value") == s.has("ramp"))
      throw InputError("give exactly one of 'value' (fixed) and 'ramp' ([start, stop])", s.file(),
                       s.has("value") ? s.key_path("ramp") : s.where(),
                       s.has("value") ? s.line("ramp") : s.table_line());
    if (s.has("value")) {
      l.value = s.real("value");
    } else {
      const auto r = s.reals("ramp");
      if (r.size() != 2) s.fail("ramp", "ramp must be [start, stop]");
      l.ramp = std::make_pair(r[0], r[1]);
      l.value = r[1];
    }
    if (l.type == T::point_force || l.type == T::patch_force || l.type == T::displacement) {
      if (s.has("direction")) {
        l.direction = s.vector3("direction");
        if (l.direction.norm() == 0.0) s.fail("direction", "direction must not be zero");
        l.direction.normalize();
      }
    } else {
      s.forbid("direction", "does not apply to a " + type + " (it acts along the normal)");
    }
    out.push_back(l);
  }
  return out;
}

double load_magnitude(const Load& load, double t) {
  if (!load.ramp) return load.value;
  return load.ramp->first + t * (load.ramp->second - load.ramp->first);
}

std::string to_string(Load::Type t) {
  switch (t) {
    case Load::Type::point_force:
      return "point_force";
    case Load::Type::patch_force:
      return "patch_force";
    case Load::Type::band_pressure:
      return "band_pressure";
    case Load::Type::pressure:
      return "pressure";
    case Load::Type::displacement:
      return "displacement";
  }
  return "?";
}

}  // namespace memshell::model

#include "memshell/model/measure_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

SectionSchema measure_schema() {
  SectionSchema s{.path = "measure",
                  .array = true,
                  .help =
                      "Quantities computed at each converged step: summary.json "
                      "`measures{name}` and a history.csv column `name`."};
  s.keys = {
      {.name = "type",
       .kinds = kind_string,
       .required = true,
       .help = "`reaction_force` (on a loop or point, pN); `displacement` (of a point, nm); "
               "`max_H`, `min_H` (1/nm); `footprint_radius` (radius where u falls to `fraction` "
               "of its rim value, mean over 64 rays, nm); `symmetry` (deviation from "
               "axisymmetry, nm); `area` (nm²); `volume` (nm³); `tube_radius` (mean distance "
               "from `axis` of the limit surface between `above_base` and `below_tip`, nm); "
               "`rim_asymmetry` (non-axisymmetry of u around a rim, see `mode`). "
               "footprint_radius and rim_asymmetry take the rim as `loop` on a flat patch in "
               "z = 0 and measure u = z - (mean z of the outermost other loop); "
               "`delta_h_median` (the paper's symmetry-breaking indicator Δh_med: range of H "
               "on 20 cuts at heights of the displacement `component`, median; 0 when "
               "axisymmetric); `coat_area` (area of the spontaneous-curvature coat in the current "
               "configuration, ∫ (H0 − H0_min)/(H0_max − H0_min) dA over the quadrature points, "
               "nm²; 0 for a constant H0); `neck_axis_ratio` (ratio ≥ 1 of the principal axes "
               "of the tube's cross-section, from its second area moments over the band "
               "between `above_base` and `below_tip` around `axis`; 1 when axisymmetric, a/b "
               "for an elliptic section); `neck_offset` (distance of the centroid of that cross-section "
               "from `axis`, nm: the lateral shift of a buckled neck; 0 when axisymmetric); "
               "`neck_ring_radius` (radius of that cross-section about its own centroid, 2V / "
               "∫ n·ρ̂ dA with ρ̂ from the centroid, nm: the ring radius of a neck that moved "
               "off the axis); `axial_skewness` (skewness <s³>/<s²>^{3/2} of the "
               "limit vertices along the long principal axis: 0 when up-down symmetric, "
               "nonzero for a pear)",
       .allowed = {"reaction_force", "displacement", "max_H", "min_H", "footprint_radius",
                   "symmetry", "area", "volume", "tube_radius", "rim_asymmetry",
                   "delta_h_median", "coat_area", "neck_axis_ratio", "neck_offset",
                   "neck_ring_radius", "axial_skewness"}},
      {.name = "name",
       .kinds = kind_string,
       .help = "Column name (letters, digits, `_`; default: the type)"},
      {.name = "component",
       .kinds = kind_string,
       .default_value = "\"z\"",
       .help = "Component of vector measures",
       .allowed = {"x", "y", "z", "normal", "magnitude"}},
      {.name = "above_base",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "nm",
       .help = "tube_radius: the height band starts this far above the base plane (through "
               "`axis_point`, normal `axis`)",
       .min = 0.0},
      {.name = "below_tip",
       .kinds = kind_real,
       .default_value = "0.0",
       .unit = "nm",
       .help = "tube_radius: the height band ends this far below the tip",
       .min = 0.0},
      {.name = "fraction",
       .kinds = kind_real,
       .default_value = "0.1",
       .help = "footprint_radius: u has fallen to this fraction of its rim value",
       .min = 0.0,
       .min_exclusive = true,
       .max = 1.0},
      {.name = "offset",
       .kinds = kind_real,
       .default_value = "1.0",
       .unit = "nm",
       .help = "rim_asymmetry: radius of the sampling circle outside the rim",
       .min = 0.0},
      {.name = "mode",
       .kinds = kind_integer,
       .default_value = "0",
       .help = "rim_asymmetry: 0 = (max u - min u) / mean u on the circle; m > 0 = amplitude "
               "of cos(m θ) in u over its mean (3: the Piezo1 trimer)",
       .min = 0.0,
       .max = 12.0},
  };
  declare_selector_keys(s.keys);
  return s;
}

std::vector<Measure> parse_measures(const std::vector<Section>& entries, Case& c) {
  std::vector<Measure> out;
  using T = Measure::Type;
  using K = RegionSelector::Kind;
  for (const auto& s : entries) {
    record_lines(s, c);
    Measure m;
    const std::string type = s.string("type");
    m.type = enum_of<T>(type, {{"reaction_force", T::reaction_force},
                               {"displacement", T::displacement},
                               {"max_H", T::max_H},
                               {"min_H", T::min_H},
                               {"footprint_radius", T::footprint_radius},
                               {"symmetry", T::symmetry},
                               {"area", T::area},
                               {"volume", T::volume},
                               {"tube_radius", T::tube_radius},
                               {"rim_asymmetry", T::rim_asymmetry},
                               {"delta_h_median", T::delta_h_median},
                               {"coat_area", T::coat_area},
                               {"neck_axis_ratio", T::neck_axis_ratio},
                               {"neck_offset", T::neck_offset},
                               {"neck_ring_radius", T::neck_ring_radius},
                               {"axial_skewness", T::axial_skewness}});
    const bool needs_region = m.type == T::reaction_force || m.type == T::displacement;
    m.where = parse_selector(s, !needs_region);
    if (m.type == T::displacement && m.where.kind != K::nearest_vertex)
      throw InputError("a displacement measure is taken at one vertex: give point = [x, y, z]",
                       m.where.file, m.where.key, m.where.line);
    if ((m.type == T::tube_radius || m.type == T::neck_axis_ratio || m.type == T::neck_offset ||
         m.type == T::neck_ring_radius) &&
        m.where.kind != K::all &&
        m.where.kind != K::cylinder)
      throw InputError("a tube_radius measure takes its axis from axis = [x, y, z] (+ axis_point)",
                       m.where.file, m.where.key, m.where.line);
    m.above_base = s.real("above_base");
    m.below_tip = s.real("below_tip");
    if ((m.type == T::footprint_radius || m.type == T::rim_asymmetry) && !m.where.selects_loop())
      throw InputError("a " + type + " measure needs the rim as loop = \"inner\" (or an index)",
                       c.file, s.key_path("type"), s.line("type"));
    m.fraction = s.real("fraction");
    m.offset = s.real("offset");
    m.mode = s.integer("mode");
    m.name = s.has("name") ? s.string("name") : type;
    if (!valid_name(m.name, false))
      s.fail("name", "measure name '" + m.name + "' may contain only letters, digits and '_'");
    using C = Measure::Component;
    m.component = enum_of<C>(s.string("component"), {{"x", C::x},
                                                     {"y", C::y},
                                                     {"z", C::z},
                                                     {"normal", C::normal},
                                                     {"magnitude", C::magnitude}});
    for (const auto& o : out)
      if (o.name == m.name)
        s.fail(s.has("name") ? "name" : "type",
               "a measure named '" + m.name + "' already exists; give this one a 'name'");
    out.push_back(m);
  }
  return out;
}

std::string to_string(Measure::Type t) {
  switch (t) {
    case Measure::Type::reaction_force:
      return "reaction_force";
    case Measure::Type::displacement:
      return "displacement";
    case Measure::Type::max_H:
      return "max_H";
    case Measure::Type::min_H:
      return "min_H";
    case Measure::Type::footprint_radius:
      return "footprint_radius";
    case Measure::Type::symmetry:
      return "symmetry";
    case Measure::Type::area:
      return "area";
    case Measure::Type::volume:
      return "volume";
    case Measure::Type::tube_radius:
      return "tube_radius";
    case Measure::Type::rim_asymmetry:
      return "rim_asymmetry";
    case Measure::Type::delta_h_median:
      return "delta_h_median";
    case Measure::Type::coat_area:
      return "coat_area";
    case Measure::Type::neck_axis_ratio:
      return "neck_axis_ratio";
    case Measure::Type::neck_offset:
      return "neck_offset";
    case Measure::Type::neck_ring_radius:
      return "neck_ring_radius";
    case Measure::Type::axial_skewness:
      return "axial_skewness";
  }
  return "?";
}

}  // namespace memshell::model

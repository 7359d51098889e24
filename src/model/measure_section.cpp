#include "memshell/model/measure_section.h"

#include <optional>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/measures/measure_registry.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

namespace {

using measures::MeasureKind;
using measures::Selection;

KeySpec key_of(const measures::MeasureParameter& p) {
  return {.name = p.name,
          .kinds = p.integer ? kind_integer : kind_real,
          .default_value = p.default_value,
          .unit = p.unit,
          .help = p.help,
          .min = p.min,
          .min_exclusive = p.min_exclusive,
          .max = p.max};
}

// The types' own parameters, each once (types that share a key declare it alike).
std::vector<KeySpec> parameter_keys(const std::vector<MeasureKind>& kinds) {
  std::vector<KeySpec> keys;
  for (const auto& k : kinds)
    for (const auto& p : k.parameters) {
      bool known = false;
      for (const auto& key : keys) known |= key.name == p.name;
      if (!known) keys.push_back(key_of(p));
    }
  return keys;
}

// The types of kinds that read `component` (sel = nothing) or take selector sel, as a list.
std::string joined_types(const std::vector<MeasureKind>& kinds, std::optional<Selection> sel) {
  std::string out;
  for (const auto& k : kinds)
    if (sel ? k.selection == *sel : k.uses_component)
      out += (out.empty() ? "`" : ", `") + k.type + "`";
  return out;
}

// The selector the type takes, checked as its kind declares (measure_kind.h).
RegionSelector parse_measure_selector(const Section& s, const MeasureKind& kind, const Case& c) {
  using K = RegionSelector::Kind;
  const Selection sel = kind.selection;
  RegionSelector w = parse_selector(s, !(sel == Selection::region || sel == Selection::point));
  if (sel == Selection::point && w.kind != K::nearest_vertex)
    throw InputError("a " + kind.type + " measure is taken at one vertex: give point = [x, y, z]",
                     w.file, w.key, w.line);
  if (sel == Selection::axis && w.kind != K::all && w.kind != K::cylinder)
    throw InputError("a " + kind.type +
                         " measure takes its axis from axis = [x, y, z] (+ axis_point)",
                     w.file, w.key, w.line);
  if (sel == Selection::loop && !w.selects_loop())
    throw InputError("a " + kind.type + " measure needs the rim as loop = \"inner\" (or an index)",
                     c.file, s.key_path("type"), s.line("type"));
  return w;
}

// The type's parameters; another type's keys and an unread component are refused.
void read_parameters(const Section& s, const MeasureKind& kind,
                     const std::vector<MeasureKind>& kinds, Measure& m) {
  for (const auto& key : parameter_keys(kinds)) {
    bool own = false;
    for (const auto& p : kind.parameters) own |= p.name == key.name;
    if (!own) s.forbid(key.name, "does not apply to a " + kind.type + " measure");
  }
  if (!kind.uses_component) s.forbid("component", "does not apply to a " + kind.type + " measure");
  for (const auto& p : kind.parameters)
    m.values[p.name] = p.integer ? static_cast<double>(s.integer(p.name)) : s.real(p.name);
  using C = Measure::Component;
  m.component = enum_of<C>(s.string("component"), {{"x", C::x},
                                                   {"y", C::y},
                                                   {"z", C::z},
                                                   {"normal", C::normal},
                                                   {"magnitude", C::magnitude}});
}

}  // namespace

double Measure::value(const std::string& key) const {
  const auto it = values.find(key);
  if (it == values.end())
    throw Error("internal error: a " + type + " measure has no parameter '" + key + "'");
  return it->second;
}

SectionSchema measure_schema() {
  const std::vector<MeasureKind> kinds = measures::measure_kinds();
  SectionSchema s{.path = "measure",
                  .array = true,
                  .help =
                      "Quantities computed at each converged step: summary.json "
                      "`measures{name}` and a history.csv column `name`."};
  KeySpec type{.name = "type", .kinds = kind_string, .required = true};
  for (const auto& k : kinds) {
    type.help += (type.help.empty() ? "`" : "; `") + k.type + "` (" + k.help + ")";
    type.allowed.push_back(k.type);
  }
  s.keys = {type,
            {.name = "name",
             .kinds = kind_string,
             .help = "Column name (letters, digits, `_`; default: the type)"},
            {.name = "component",
             .kinds = kind_string,
             .default_value = "\"z\"",
             .help = "Component of vector measures (" +
                     joined_types(kinds, std::nullopt) +
                     "); `normal`: along the reference limit normal",
             .allowed = {"x", "y", "z", "normal", "magnitude"}}};
  for (auto& key : parameter_keys(kinds)) s.keys.push_back(std::move(key));
  declare_selector_keys(s.keys);
  auto with = [&](Selection sel) { return joined_types(kinds, sel); };
  s.notes = "Each type reads only its own keys (another type's key is refused). The selector "
            "is required by " + with(Selection::region) + " (any region), " +
            with(Selection::point) + " (`point`) and " + with(Selection::loop) +
            " (the rim as `loop`); " + with(Selection::axis) +
            " take `axis` (+ `axis_point`, `radius`) or the z axis through the origin; the "
            "other types read no selector.";
  return s;
}

std::vector<Measure> parse_measures(const std::vector<Section>& entries, Case& c) {
  const std::vector<MeasureKind> kinds = measures::measure_kinds();
  std::vector<Measure> out;
  for (const auto& s : entries) {
    record_lines(s, c);
    Measure m;
    m.type = s.string("type");
    const MeasureKind* kind = measures::find_measure_kind(kinds, m.type);
    MEMSHELL_ASSERT(kind, "the schema allows only the registered measure types");
    m.where = parse_measure_selector(s, *kind, c);
    read_parameters(s, *kind, kinds, m);
    m.name = s.has("name") ? s.string("name") : m.type;
    if (!valid_name(m.name, false))
      s.fail("name", "measure name '" + m.name + "' may contain only letters, digits and '_'");
    for (const auto& o : out)
      if (o.name == m.name)
        s.fail(s.has("name") ? "name" : "type",
               "a measure named '" + m.name + "' already exists; give this one a 'name'");
    out.push_back(m);
  }
  return out;
}

}  // namespace memshell::model

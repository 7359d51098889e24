#pragma once
// [[measure]]: quantities reported per step; the schema and the parser. The measure types,
// their keys and the selector each takes are the measures' own (measures/measure_registry.h):
// this section reads an entry as its type declares and never evaluates it.

#include <map>
#include <string>
#include <vector>

#include "memshell/measures/measure_kind.h"
#include "memshell/model/key_schema.h"
#include "memshell/model/region_selector.h"

namespace memshell::model {

/// [[measure]]: a quantity reported per step (summary.json measures, history.csv column).
struct Measure {
  std::string type;  ///< a measure type of measures::measure_kinds()
  std::string name;  ///< column name (default: the type)
  RegionSelector where;
  using Component = measures::Component;
  Component component = Component::z;
  /// Every parameter the type declares (tube_radius: above_base, below_tip, ...), given or
  /// its default.
  std::map<std::string, double> values;
  /// A declared parameter's value (Error if the type does not declare it).
  double value(const std::string& key) const;
};

struct Case;

SectionSchema measure_schema();
/// Parse every [[measure]] entry (their keys' lines are recorded in c).
std::vector<Measure> parse_measures(const std::vector<Section>& entries, Case& c);

}  // namespace memshell::model

#pragma once
// Declarative key schema for case files (after deal.II's ParameterHandler):
// every case-file section declares its keys once — type, default, unit, range, allowed
// values, help — and then reads its own table through a Section, which rejects unknown
// keys (suggesting the nearest valid one), wrong types, missing required keys and
// out-of-range values with an InputError that names the file, the dotted key and the line.
// The same declarations generate docs/case-reference.md (schema_markdown), so the
// documentation cannot drift from what the parser accepts.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>
#include <Eigen/Core>

namespace memshell::model {

/// TOML value kinds a key accepts; combine with | (e.g. integer | string for `loop`).
enum ValueKind : unsigned {
  kind_boolean = 1u << 0,
  kind_integer = 1u << 1,
  kind_real = 1u << 2,  ///< a float; integers are accepted where a real is expected
  kind_string = 1u << 3,
  kind_real_array = 1u << 4,
  kind_string_array = 1u << 5,
  kind_vector3 = 1u << 6,  ///< array of exactly three numbers
  kind_table = 1u << 7,    ///< a sub-section (declared by its own SectionSchema)
  kind_table_array = 1u << 8,
};

/// One key of a section.
struct KeySpec {
  std::string name;
  unsigned kinds = kind_real;
  /// Default in TOML value syntax ("1e-10", "\"interpolate\"", "[\"obj\"]"); "" = none.
  std::string default_value;
  bool required = false;
  std::string unit;  ///< "pN nm", "nm", "1/nm", "" for dimensionless
  std::string help;
  std::optional<double> min;  ///< numeric lower bound (inclusive unless min_exclusive)
  bool min_exclusive = false;
  std::optional<double> max;         ///< numeric upper bound (inclusive)
  std::vector<std::string> allowed;  ///< allowed strings (also for string arrays)
};

/// The declared keys of one table. Sub-tables are keys of kind_table / kind_table_array
/// whose schema is declared separately under the dotted path (e.g. "material.H0_field").
struct SectionSchema {
  std::string path;    ///< dotted path, "" for the top level; array sections: "boundary"
  bool array = false;  ///< [[path]] (array of tables)
  std::string help;
  std::vector<KeySpec> keys;
  std::string notes;  ///< extra rules for the documentation (mutually exclusive keys, ...)
  const KeySpec* find(const std::string& name) const;
};

/// Human-readable kind list ("integer or string").
std::string describe_kinds(unsigned kinds);

/// The closest of `candidates` to `word` by edit distance, or "" if none is close.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

/// Read access to one table, validated against its schema. Construction throws
/// InputError on the first unknown key. Getters return the value or the declared default,
/// and throw InputError (file, dotted key, line) on a wrong type, a missing required key,
/// an out-of-range number or a string outside `allowed`.
class Section {
 public:
  /// @param[in] table   the TOML table (nullptr = section absent: every key takes its default)
  /// @param[in] schema  declarations; must outlive the Section
  /// @param[in] file    case file, for messages
  /// @param[in] where   dotted display path of the table ("material", "boundary[1]")
  Section(const toml::table* table, const SectionSchema& schema, std::string file,
          std::string where);

  bool present() const { return table_ != nullptr; }
  /// True if the key is given in the file (not just defaulted).
  bool has(const std::string& key) const;
  /// Line of the key in the file (of the table when the key is absent; 0 if unknown).
  int line(const std::string& key) const;
  /// Line of the table itself (0 if absent or unknown).
  int table_line() const;
  /// Dotted display path of key: "material.kB", "boundary[1].condition".
  std::string key_path(const std::string& key) const;
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  /// Names of the declared keys given in the table, in schema order.
  std::vector<std::string> given_keys() const;

  double real(const std::string& key) const;
  std::optional<double> optional_real(const std::string& key) const;
  /// An integer key, checked to lie in the schema's range and to fit the int that holds it
  /// (a wider TOML integer is an InputError naming the key and the allowed range).
  int integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::vector<double> reals(const std::string& key) const;
  std::vector<std::string> strings(const std::string& key) const;
  Eigen::Vector3d vector3(const std::string& key) const;
  std::optional<Eigen::Vector3d> optional_vector3(const std::string& key) const;
  /// True if the value of key (given or default) is of this kind.
  bool is(const std::string& key, ValueKind kind) const;

  /// Sub-table key (kind_table) read with its own schema; absent -> present() == false.
  Section table(const std::string& key, const SectionSchema& schema) const;
  /// Array-of-tables key (kind_table_array): one Section per entry, "key[i]".
  std::vector<Section> table_array(const std::string& key, const SectionSchema& schema) const;

  /// Throw InputError about key (file, dotted key, line of the key or of the table).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Require key to be given; throws "missing required key" otherwise.
  void require(const std::string& key) const;
  /// Reject key if given, e.g. "does not apply to generator 'disk'".
  void forbid(const std::string& key, const std::string& reason) const;

 private:
  const KeySpec& spec(const std::string& key) const;
  /// The node for key: the table's value or the parsed default (nullptr if neither).
  const toml::node* node(const std::string& key) const;
  void check_kind(const std::string& key, const toml::node& n) const;
  void check_range(const std::string& key, double v) const;

  const toml::table* table_;
  const SectionSchema* schema_;
  std::string file_;
  std::string where_;
  toml::table defaults_;  ///< parsed default values, by key name
};

/// Markdown reference of a list of sections: one table of keys (type, default, unit,
/// range/allowed, description) per section, in order.
std::string schema_markdown(const std::vector<SectionSchema>& sections);

}  // namespace memshell::model

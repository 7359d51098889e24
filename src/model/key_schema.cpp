#include "memshell/model/key_schema.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

#include "memshell/core/error.h"

namespace memshell::model {

const KeySpec* SectionSchema::find(const std::string& name) const {
  for (const auto& k : keys)
    if (k.name == name) return &k;
  return nullptr;
}

std::string describe_kinds(unsigned kinds) {
  static const std::pair<unsigned, const char*> names[] = {{kind_boolean, "boolean"},
                                                           {kind_integer, "integer"},
                                                           {kind_real, "number"},
                                                           {kind_string, "string"},
                                                           {kind_real_array, "number array"},
                                                           {kind_string_array, "string array"},
                                                           {kind_vector3, "[x, y, z]"},
                                                           {kind_table, "table"},
                                                           {kind_table_array, "array of tables"}};
  std::string out;
  for (const auto& [bit, name] : names) {
    if (!(kinds & bit)) continue;
    if (!out.empty()) out += " or ";
    out += name;
  }
  return out;
}

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// The set of kinds a TOML node satisfies (an integer is also a number, [1,2,3] is both
/// a number array and a vector).
unsigned kinds_of(const toml::node& n) {
  if (n.is_boolean()) return kind_boolean;
  if (n.is_integer()) return kind_integer | kind_real;
  if (n.is_floating_point()) return kind_real;
  if (n.is_string()) return kind_string;
  if (n.is_table()) return kind_table;
  if (const auto* arr = n.as_array()) {
    if (arr->empty()) return kind_real_array | kind_string_array | kind_table_array;
    if (arr->is_array_of_tables()) return kind_table_array;
    bool numbers = true, strings = true;
    for (const auto& e : *arr) {
      numbers = numbers && (e.is_integer() || e.is_floating_point());
      strings = strings && e.is_string();
    }
    if (numbers) return kind_real_array | (arr->size() == 3 ? kind_vector3 : 0u);
    if (strings) return kind_string_array;
  }
  return 0;
}

std::string kind_of_text(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array: {
      const auto& arr = *n.as_array();
      return "an array of " + std::to_string(arr.size()) + " element(s)";
    }
    default:
      return "a date/time";
  }
}

/// Values set by --set are parsed with source path "--set ..." (overrides.cpp); their
/// line numbers refer to that one-line snippet, not to the case file.
bool from_override(const toml::source_region& r) {
  return r.path && r.path->rfind("--set", 0) == 0;
}

/// Line of a key/value pair in the case file, 0 if it did not come from the file.
int file_line(const toml::key& key, const toml::node& value) {
  if (!from_override(key.source()) && key.source().begin.line > 0)
    return static_cast<int>(key.source().begin.line);
  if (!from_override(value.source())) return static_cast<int>(value.source().begin.line);
  return 0;
}

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1), best_prefix = 0;
  const std::string lw = lower(word);
  for (const auto& c : candidates) {
    const std::string lc = lower(c);
    const std::size_t d = lc == lw ? 0 : edit_distance(lw, lc) + 1;
    // Ties go to the longer common prefix: "step" -> "steps", not "stop".
    std::size_t prefix = 0;
    while (prefix < lw.size() && prefix < lc.size() && lw[prefix] == lc[prefix]) ++prefix;
    if (d < best_d || (d == best_d && prefix > best_prefix)) {
      best_d = d;
      best = c;
      best_prefix = prefix;
    }
  }
  // Accept up to a third of the word's length in edits (at least 2): "tolerence" ->
  // "tolerance", "kb" -> "kB", but not "foo" -> "mu".
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3) + 1;
  return best_d <= limit ? best : std::string();
}

Section::Section(const toml::table* table, const SectionSchema& schema, std::string file,
                 std::string where)
    : table_(table), schema_(&schema), file_(std::move(file)), where_(std::move(where)) {
  for (const auto& k : schema.keys) {
    if (k.default_value.empty()) continue;
    toml::table t = toml::parse("x = " + k.default_value);
    defaults_.insert(k.name, *t.get("x"));
  }
  if (!table_) return;
  for (const auto& [key, value] : *table_) {
    const std::string name(key.str());
    if (schema.find(name)) continue;
    std::vector<std::string> names;
    for (const auto& k : schema.keys) names.push_back(k.name);
    std::string msg = "unknown key '" + name + "'";
    if (where_.empty()) msg = "unknown section or key '" + name + "'";
    const std::string guess = nearest_name(name, names);
    if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
    std::string valid;
    for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
    msg += " (valid " + std::string(where_.empty() ? "sections" : "keys in [" + where_ + "]") +
           ": " + valid + ")";
    if (from_override(value.source())) msg += " (given with --set)";
    throw InputError(msg, file_, key_path(name), file_line(key, value));
  }
}

const KeySpec& Section::spec(const std::string& key) const {
  const KeySpec* s = schema_->find(key);
  MEMSHELL_ASSERT(s, "key '" << key << "' read but not declared in [" << schema_->path << "]");
  if (!s) throw Error("internal error: key '" + key_path(key) + "' is not declared");
  return *s;
}

bool Section::has(const std::string& key) const { return table_ && table_->contains(key); }

int Section::line(const std::string& key) const {
  if (table_) {
    auto it = table_->find(key);
    if (it != table_->end()) return file_line(it->first, it->second);
  }
  return table_line();
}

int Section::table_line() const {
  return table_ ? static_cast<int>(table_->source().begin.line) : 0;
}

std::vector<std::string> Section::given_keys() const {
  std::vector<std::string> out;
  for (const auto& k : schema_->keys)
    if (has(k.name)) out.push_back(k.name);
  return out;
}

std::string Section::key_path(const std::string& key) const {
  return where_.empty() ? key : where_ + "." + key;
}

void Section::fail(const std::string& key, const std::string& message) const {
  std::string msg = message;
  // Values inserted by --set carry no source position; say where they came from.
  if (const toml::node* n = table_ ? table_->get(key) : nullptr; n && from_override(n->source()))
    msg += " (value given with --set)";
  throw InputError(msg, file_, key_path(key), line(key));
}

void Section::require(const std::string& key) const {
  if (has(key)) return;
  const KeySpec& s = spec(key);
  std::string msg = "missing required key '" + key + "' (" + describe_kinds(s.kinds);
  if (!s.unit.empty()) msg += ", " + s.unit;
  msg += "): " + s.help;
  throw InputError(msg, file_, key_path(key), table_line());
}

void Section::forbid(const std::string& key, const std::string& reason) const {
  if (has(key)) fail(key, "key '" + key + "' " + reason);
}

const toml::node* Section::node(const std::string& key) const {
  const KeySpec& s = spec(key);
  if (table_) {
    if (const toml::node* n = table_->get(key)) {
      check_kind(key, *n);
      return n;
    }
  }
  if (s.required) require(key);
  return defaults_.get(key);
}

void Section::check_kind(const std::string& key, const toml::node& n) const {
  const KeySpec& s = spec(key);
  if (kinds_of(n) & s.kinds) return;
  fail(key, "expected " + describe_kinds(s.kinds) + ", got " + kind_of_text(n));
}

void Section::check_range(const std::string& key, double v) const {
  const KeySpec& s = spec(key);
  if (!std::isfinite(v)) fail(key, "must be a finite number, got " + format_number(v));
  if (s.min) {
    const bool bad = s.min_exclusive ? !(v > *s.min) : !(v >= *s.min);
    if (bad)
      fail(key, "must be " + std::string(s.min_exclusive ? "> " : ">= ") + format_number(*s.min) +
                    ", got " + format_number(v));
  }
  if (s.max && v > *s.max)
    fail(key, "must be <= " + format_number(*s.max) + ", got " + format_number(v));
}

bool Section::is(const std::string& key, ValueKind kind) const {
  const toml::node* n = nullptr;
  if (table_) n = table_->get(key);
  if (!n) n = defaults_.get(key);
  return n && (kinds_of(*n) & kind);
}

double Section::real(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "no value given and no default (internal: use optional_real)");
  if (!(kinds_of(*n) & kind_real)) fail(key, "expected a number, got " + kind_of_text(*n));
  const double v = n->value<double>().value();
  check_range(key, v);
  return v;
}

std::optional<double> Section::optional_real(const std::string& key) const {
  if (!has(key) && !defaults_.contains(key)) {
    if (spec(key).required) require(key);
    return std::nullopt;
  }
  return real(key);
}

int Section::integer(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "no value given and no default");
  if (!n->is_integer()) fail(key, "expected an integer, got " + kind_of_text(*n));
  const std::int64_t v = n->value<std::int64_t>().value();
  // Every integer setting is held in an int: the allowed range is the schema's clipped to
  // int, so a wider TOML integer is refused here instead of wrapping in a narrowing
  // conversion. Compared as integers (a double cannot tell 2^63 - 1 from 2^63).
  const KeySpec& declared = spec(key);
  std::int64_t lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  if (declared.min)
    lo = std::max(lo, static_cast<std::int64_t>(declared.min_exclusive
                                                     ? std::floor(*declared.min) + 1.0
                                                     : std::ceil(*declared.min)));
  if (declared.max) hi = std::min(hi, static_cast<std::int64_t>(std::floor(*declared.max)));
  if (v < lo || v > hi)
    fail(key, (v < lo ? "must be >= " + std::to_string(lo) : "must be <= " + std::to_string(hi)) +
                  " (an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "]), got " + std::to_string(v));
  return static_cast<int>(v);
}

bool Section::boolean(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "no value given and no default");
  if (!n->is_boolean()) fail(key, "expected true or false, got " + kind_of_text(*n));
  return n->value<bool>().value();
}

namespace {
void check_allowed(const Section& s, const KeySpec& spec, const std::string& key,
                   const std::string& v) {
  if (spec.allowed.empty() ||
      std::find(spec.allowed.begin(), spec.allowed.end(), v) != spec.allowed.end())
    return;
  std::string list;
  for (const auto& a : spec.allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  std::string msg = "'" + v + "' is not one of " + list;
  const std::string guess = nearest_name(v, spec.allowed);
  if (!guess.empty()) msg += "; did you mean \"" + guess + "\"?";
  s.fail(key, msg);
}
}  // namespace

std::string Section::string(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "no value given and no default");
  if (!n->is_string()) fail(key, "expected a string, got " + kind_of_text(*n));
  std::string v = n->value<std::string>().value();
  check_allowed(*this, spec(key), key, v);
  return v;
}

std::vector<double> Section::reals(const std::string& key) const {
  const toml::node* n = node(key);
  std::vector<double> out;
  if (!n) return out;
  if (!(kinds_of(*n) & kind_real_array))
    fail(key, "expected an array of numbers, got " + kind_of_text(*n));
  for (const auto& e : *n->as_array()) {
    const double v = e.value<double>().value();
    check_range(key, v);
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Section::strings(const std::string& key) const {
  const toml::node* n = node(key);
  std::vector<std::string> out;
  if (!n) return out;
  if (!(kinds_of(*n) & kind_string_array))
    fail(key, "expected an array of strings, got " + kind_of_text(*n));
  for (const auto& e : *n->as_array()) {
    out.push_back(e.value<std::string>().value());
    check_allowed(*this, spec(key), key, out.back());
  }
  return out;
}

Eigen::Vector3d Section::vector3(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "no value given and no default");
  if (!(kinds_of(*n) & kind_vector3))
    fail(key, "expected [x, y, z] (three numbers), got " + kind_of_text(*n));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    v[i] = n->as_array()->get(static_cast<std::size_t>(i))->value<double>().value();
    if (!std::isfinite(v[i])) fail(key, "components must be finite numbers");
  }
  return v;
}

std::optional<Eigen::Vector3d> Section::optional_vector3(const std::string& key) const {
  if (!has(key) && !defaults_.contains(key)) {
    if (spec(key).required) require(key);
    return std::nullopt;
  }
  return vector3(key);
}

Section Section::table(const std::string& key, const SectionSchema& schema) const {
  const toml::node* n = node(key);
  if (!n) return Section(nullptr, schema, file_, key_path(key));
  if (!n->is_table()) fail(key, "expected a table, got " + kind_of_text(*n));
  return Section(n->as_table(), schema, file_, key_path(key));
}

std::vector<Section> Section::table_array(const std::string& key,
                                          const SectionSchema& schema) const {
  const toml::node* n = node(key);
  std::vector<Section> out;
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr || !(kinds_of(*n) & kind_table_array))
    fail(key, "expected an array of tables ([[" + key + "]] entries), got " + kind_of_text(*n));
  for (std::size_t i = 0; i < arr->size(); ++i)
    out.emplace_back(arr->get(i)->as_table(), schema, file_,
                     key_path(key) + "[" + std::to_string(i) + "]");
  return out;
}

namespace {
std::string escape_md(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}
}  // namespace

std::string schema_markdown(const std::vector<SectionSchema>& sections) {
  std::ostringstream os;
  for (const auto& s : sections) {
    if (s.path.empty()) continue;
    os << "## `" << (s.array ? "[[" : "[") << s.path << (s.array ? "]]" : "]") << "`\n\n";
    if (!s.help.empty()) os << s.help << "\n\n";
    os << "| key | type | default | unit | allowed | description |\n";
    os << "|---|---|---|---|---|---|\n";
    for (const auto& k : s.keys) {
      std::string range;
      if (!k.allowed.empty()) {
        for (const auto& a : k.allowed) range += (range.empty() ? "" : ", ") + ("`" + a + "`");
      } else if (k.min || k.max) {
        if (k.min) range += (k.min_exclusive ? "> " : "≥ ") + format_number(*k.min);
        if (k.max) range += (range.empty() ? "" : ", ") + ("≤ " + format_number(*k.max));
      }
      std::string def = k.required                ? "**required**"
                        : k.default_value.empty() ? "—"
                                                  : "`" + k.default_value + "`";
      os << "| `" << k.name << "` | " << describe_kinds(k.kinds) << " | " << escape_md(def) << " | "
         << (k.unit.empty() ? "—" : k.unit) << " | " << escape_md(range.empty() ? "—" : range)
         << " | " << escape_md(k.help) << " |\n";
    }
    os << "\n";
    if (!s.notes.empty()) os << s.notes << "\n\n";
  }
  return os.str();
}

}  // namespace memshell::model

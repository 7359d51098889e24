#pragma once
// `--set key.path=value` overrides of case-file keys and dotted-path access to a parsed
// TOML table. Paths are dotted keys; an array element is named by an index component,
// "boundary.0.penalty" or "boundary[0].penalty". The value uses TOML value syntax
// (1e-9, true, [0, 0, 1], "control"); a bare word that is not valid TOML (control) is
// taken as a string, so `--set mesh.fit=control` works without shell quoting.
// Overriding only edits the table: unknown paths are rejected afterwards by the schema
// exactly like keys in the file.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace memshell::model {

/// One override as given on the command line (recorded in summary.json "overrides").
struct Override {
  std::string key;    ///< dotted path
  std::string value;  ///< value text as given
};

/// Split "key.path=value" (InputError naming --set if malformed).
Override parse_override(const std::string& argument);

/// Set the key in table, creating intermediate tables; throws InputError (key "--set")
/// if the value is not a TOML value or the path runs through a non-table value.
void apply_override(toml::table& table, const Override& override_);

/// Split a dotted path into components ("load[1].value" -> {"load", "1", "value"}).
std::vector<std::string> split_key_path(const std::string& path);

/// The array index a path component names ("0", "12"), or nullopt if it is not a decimal
/// number that fits std::size_t.
std::optional<std::size_t> array_index(const std::string& component);

/// The node at a dotted path, or nullptr.
const toml::node* find_key_path(const toml::table& table, const std::string& path);

/// Set the node at a dotted path (intermediate tables are created). Throws InputError
/// (key = path, file = context) when the path crosses a value or an array index is out
/// of range.
void set_key_path(toml::table& table, const std::string& path, toml::node&& value,
                  const std::string& context);

}  // namespace memshell::model

#include "memshell/model/overrides.h"

#include <cctype>
#include <charconv>

#include "memshell/core/error.h"

namespace memshell::model {

namespace {

bool is_index(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

bool is_bare_word(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return !std::isdigit(static_cast<unsigned char>(s[0])) && s[0] != '-';
}

}  // namespace

std::optional<std::size_t> array_index(const std::string& component) {
  if (!is_index(component)) return std::nullopt;
  std::size_t k = 0;
  const char* end = component.data() + component.size();
  const auto [ptr, ec] = std::from_chars(component.data(), end, k);
  if (ec != std::errc() || ptr != end) return std::nullopt;  // more digits than size_t holds
  return k;
}

Override parse_override(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("expected KEY=VALUE (e.g. solver.tolerance=1e-9), got '" + argument + "'", "",
                     "--set");
  Override o{argument.substr(0, eq), argument.substr(eq + 1)};
  while (!o.key.empty() && std::isspace(static_cast<unsigned char>(o.key.back()))) o.key.pop_back();
  while (!o.key.empty() && std::isspace(static_cast<unsigned char>(o.key.front())))
    o.key.erase(o.key.begin());
  for (const auto& c : split_key_path(o.key))
    if (c.empty())
      throw InputError("empty component in key path '" + o.key + "'", "", "--set " + o.key);
  return o;
}

std::vector<std::string> split_key_path(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      out.push_back(cur);
      cur.clear();
    } else if (c == '[') {
      out.push_back(cur);
      cur.clear();
      const auto close = path.find(']', i);
      if (close == std::string::npos) {
        out.push_back(path.substr(i + 1));
        return out;
      }
      out.push_back(path.substr(i + 1, close - i - 1));
      i = close;
      if (i + 1 < path.size() && path[i + 1] == '.') ++i;
      if (i + 1 >= path.size()) return out;
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

const toml::node* find_key_path(const toml::table& table, const std::string& path) {
  const toml::node* cur = &table;
  for (const auto& c : split_key_path(path)) {
    if (const auto* t = cur->as_table()) {
      cur = t->get(c);
    } else if (const auto* a = cur->as_array(); a && is_index(c)) {
      const auto k = array_index(c);
      if (!k) return nullptr;
      cur = a->get(*k);
    } else {
      return nullptr;
    }
    if (!cur) return nullptr;
  }
  return cur;
}

void set_key_path(toml::table& table, const std::string& path, toml::node&& value,
                  const std::string& context) {
  const auto parts = split_key_path(path);
  toml::node* cur = &table;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& c = parts[i];
    const bool last = i + 1 == parts.size();
    walked += (walked.empty() ? "" : ".") + c;
    if (auto* t = cur->as_table()) {
      if (last) {
        t->insert_or_assign(c, std::move(value));
        return;
      }
      toml::node* next = t->get(c);
      if (!next) next = &t->insert_or_assign(c, toml::table{}).first->second;
      cur = next;
    } else if (auto* a = cur->as_array()) {
      if (!is_index(c))
        throw InputError("'" + walked.substr(0, walked.size() - c.size() - 1) +
                             "' is an array; name an element by its index (e.g. .0)",
                         context, path);
      const auto index = array_index(c);
      if (!index || *index > a->size() || (*index == a->size() && last))
        throw InputError("index " + c + " is out of range (the array has " +
                             std::to_string(a->size()) + " entries)",
                         context, path);
      const std::size_t k = *index;
      if (k == a->size()) a->push_back(toml::table{});  // append a new [[entry]]
      if (last) {
        a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(k), std::move(value));
        return;
      }
      cur = a->get(k);
    } else {
      throw InputError("'" + walked.substr(0, walked.size() - c.size() - 1) +
                           "' is a value, not a table, so it has no key '" + c + "'",
                       context, path);
    }
  }
}

void apply_override(toml::table& table, const Override& o) {
  toml::table parsed;
  try {
    // The source path marks the value as coming from --set (see key_schema.cpp).
    parsed = toml::parse("x = " + o.value, "--set " + o.key);
  } catch (const toml::parse_error& e) {
    if (!is_bare_word(o.value))
      throw InputError("'" + o.value + "' is not a TOML value (" + std::string(e.description()) +
                           "); strings need quotes: --set 'key=\"text\"'",
                       "", "--set " + o.key);
    parsed.insert_or_assign("x", o.value);
  }
  set_key_path(table, o.key, std::move(*parsed.get("x")), "--set");
}

}  // namespace memshell::model

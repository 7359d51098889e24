#include "memshell/output/run_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "memshell/core/error.h"
#include "memshell/output/atomic_file.h"
#include "memshell/version.h"

namespace memshell::output {

namespace {

using nlohmann::ordered_json;

double finite(double v, const std::string& what) {
  if (!std::isfinite(v)) {
    std::ostringstream os;
    os << "refusing to write a non-finite value (" << v << ") for " << what;
    throw Error(os.str());
  }
  return v;
}

ordered_json step_json(const StepRecord& s) {
  const std::string at = "step " + std::to_string(s.step) + " ";
  ordered_json j;
  j["step"] = s.step;
  j["parameter"] = finite(s.parameter, at + "parameter");
  j["energy"] = {{"bending", finite(s.energy.bending, at + "energy.bending")},
                 {"gaussian", finite(s.energy.gaussian, at + "energy.gaussian")},
                 {"tension", finite(s.energy.tension, at + "energy.tension")},
                 {"constraint", finite(s.energy.constraint, at + "energy.constraint")},
                 {"total", finite(s.energy.total, at + "energy.total")}};
  j["area"] = finite(s.area, at + "area");
  j["volume"] = s.volume ? ordered_json(finite(*s.volume, at + "volume")) : ordered_json(nullptr);
  j["residual"] = finite(s.residual, at + "residual");
  j["newton_iterations"] = s.newton_iterations;
  j["negative_eigenvalues"] =
      s.negative_eigenvalues ? ordered_json(*s.negative_eigenvalues) : ordered_json(nullptr);
  j["min_eigenvalue"] = s.min_eigenvalue
                            ? ordered_json(finite(*s.min_eigenvalue, at + "min_eigenvalue"))
                            : ordered_json(nullptr);
  ordered_json ev = ordered_json::array();
  for (double v : s.smallest_eigenvalues) ev.push_back(finite(v, at + "smallest_eigenvalues"));
  j["smallest_eigenvalues"] = ev;
  ordered_json m = ordered_json::object();
  for (const auto& [name, v] : s.measures) m[name] = finite(v, at + "measures." + name);
  j["measures"] = m;
  return j;
}

/// Shortest text that reads back to the same double (0.4, not 0.40000000000000002).
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string summary_json(const RunSummary& s) {
  if (s.status != "converged" && s.status != "failed" && s.status != "interrupted")
    throw Error("summary status must be \"converged\", \"failed\" or \"interrupted\", got \"" +
                s.status + "\"");
  ordered_json j;
  j["status"] = s.status;
  j["reason"] = s.reason;
  j["case"] = s.case_name;
  j["case_file"] = s.case_file;
  j["description"] = s.description;
  j["active_terms"] = s.active_terms;
  if (!s.in_plane.empty()) j["in_plane"] = s.in_plane;
  if (s.mesh) {
    j["mesh"] = {{"vertices", s.mesh->vertices},
                 {"faces", s.mesh->faces},
                 {"boundary_loops", s.mesh->boundary_loops},
                 {"genus", s.mesh->genus}};
  } else {
    j["mesh"] = nullptr;
  }
  j["dofs"] = s.dofs;
  ordered_json steps = ordered_json::array();
  for (const auto& st : s.steps) steps.push_back(step_json(st));
  j["steps"] = steps;
  j["final"] = s.steps.empty() ? ordered_json(nullptr) : steps.back();
  ordered_json critical = ordered_json::array();
  for (const auto& c : s.critical_points) {
    const std::string at = "critical point at step " + std::to_string(c.step) + " ";
    critical.push_back({{"step", c.step},
                        {"parameter", finite(c.parameter, at + "parameter")},
                        {"type", c.type},
                        {"eigenvalue", finite(c.eigenvalue, at + "eigenvalue")},
                        {"index", c.index},
                        {"cosine", finite(c.cosine, at + "cosine")},
                        {"located", c.located}});
  }
  j["critical_points"] = critical;
  j["wall_time_s"] = finite(s.wall_time_s, "wall_time_s");
  j["version"] = memshell::version_string;
  ordered_json o = ordered_json::object();
  for (const auto& [k, v] : s.overrides) o[k] = v;
  j["overrides"] = o;
  return j.dump(2) + "\n";
}

const std::vector<std::string>& history_columns() {
  static const std::vector<std::string> columns = {
      "step",           "parameter",         "energy_bending",    "energy_gaussian",
      "energy_tension", "energy_constraint", "energy_total",      "area",
      "volume",         "residual",          "newton_iterations", "negative_eigenvalues",
      "min_eigenvalue"};
  return columns;
}

std::string history_measure_column(const std::string& measure) {
  const auto& fixed = history_columns();
  const bool taken = std::find(fixed.begin(), fixed.end(), measure) != fixed.end();
  return taken ? "measure_" + measure : measure;
}

std::string history_csv(const std::vector<StepRecord>& steps) {
  std::vector<std::string> measure_names;
  if (!steps.empty())
    for (const auto& m : steps.front().measures) measure_names.push_back(m.first);
  std::ostringstream os;
  bool first = true;
  for (const auto& c : history_columns()) {
    os << (first ? "" : ",") << c;
    first = false;
  }
  for (const auto& n : measure_names) os << ',' << csv_field(history_measure_column(n));
  os << '\n';
  for (const auto& s : steps) {
    const std::string at = "history.csv step " + std::to_string(s.step) + " ";
    if (s.measures.size() != measure_names.size())
      throw Error(at + "has " + std::to_string(s.measures.size()) + " measures, step " +
                  std::to_string(steps.front().step) + " has " +
                  std::to_string(measure_names.size()));
    os << s.step << ',' << number(finite(s.parameter, at + "parameter")) << ','
       << number(finite(s.energy.bending, at + "energy_bending")) << ','
       << number(finite(s.energy.gaussian, at + "energy_gaussian")) << ','
       << number(finite(s.energy.tension, at + "energy_tension")) << ','
       << number(finite(s.energy.constraint, at + "energy_constraint")) << ','
       << number(finite(s.energy.total, at + "energy_total")) << ','
       << number(finite(s.area, at + "area")) << ','
       << (s.volume ? number(finite(*s.volume, at + "volume")) : "") << ','
       << number(finite(s.residual, at + "residual")) << ',' << s.newton_iterations << ','
       << (s.negative_eigenvalues ? std::to_string(*s.negative_eigenvalues) : "") << ','
       << (s.min_eigenvalue ? number(finite(*s.min_eigenvalue, at + "min_eigenvalue")) : "");
    for (std::size_t i = 0; i < measure_names.size(); ++i) {
      if (s.measures[i].first != measure_names[i])
        throw Error(at + "measure '" + s.measures[i].first + "' where earlier steps have '" +
                    measure_names[i] + "'");
      os << ',' << number(finite(s.measures[i].second, at + measure_names[i]));
    }
    os << '\n';
  }
  return os.str();
}

void write_summary(const std::filesystem::path& file, const RunSummary& summary) {
  write_file_atomically(file, summary_json(summary));
}

void write_history(const std::filesystem::path& file, const std::vector<StepRecord>& steps) {
  write_file_atomically(file, history_csv(steps));
}

}  // namespace memshell::output

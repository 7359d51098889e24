#pragma once
// summary.json and history.csv of a run (docs/design.md, "Command-line contract"). The records
// are plain structs filled by the scene/solver; writing is atomic (temp file + rename) so
// a reader never sees a half-written file, and a non-finite number is never written: it
// throws memshell::Error naming the field instead (a NaN in a summary hides a bug).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace memshell::output {

/// Energies of one state, pN nm. total = bending + gaussian + tension + constraint (+ loads).
struct EnergyBreakdown {
  double bending = 0.0;     ///< ∫ kB (H − H0)² dA, kB = 2κ
  double gaussian = 0.0;    ///< ∫ kG K dA
  double tension = 0.0;     ///< γ A
  double constraint = 0.0;  ///< multiplier and penalty terms (area, volume, stabilisation)
  double total = 0.0;
};

/// One converged step (a row of history.csv, an entry of summary.json "steps").
struct StepRecord {
  int step = 0;            ///< 0-based index of the converged step
  double parameter = 0.0;  ///< value of the continuation parameter (or load factor)
  EnergyBreakdown energy;
  double area = 0.0;             ///< nm²
  std::optional<double> volume;  ///< nm³, closed surfaces only
  double residual = 0.0;         ///< final relative residual
  int newton_iterations = 0;
  std::optional<int> negative_eigenvalues;  ///< inertia of the constrained Hessian, if computed
  std::optional<double> min_eigenvalue;     ///< smallest eigenvalue, if computed
  /// The smallest eigenvalues of the constrained Hessian, ascending (pN/nm; empty if not
  /// computed; solver/eigen_analysis.h). min_eigenvalue is the first.
  std::vector<double> smallest_eigenvalues;
  /// Named measures in case-file order; every step must carry the same names.
  std::vector<std::pair<std::string, double>> measures;
};

/// A critical point between two converged steps (solver/critical_points.h).
struct CriticalPointRecord {
  int step = 0;            ///< the converged step after the crossing
  double parameter = 0.0;  ///< located (or secant-estimated) continuation parameter
  std::string type;        ///< "limit_point" | "bifurcation"
  double eigenvalue = 0.0; ///< the crossing eigenvalue at the nearest solved state (pN/nm)
  int index = 0;           ///< its index among the smallest eigenvalues (0 = smallest)
  double cosine = 0.0;     ///< |q^T dF/dp| / (|q| |dF/dp|): ~0 bifurcation, else limit point
  bool located = false;    ///< false: secant estimate between the two steps only
};

struct MeshSummary {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t boundary_loops = 0;
  int genus = 0;
};

struct RunSummary {
  std::string status = "failed";  ///< "converged" | "failed" | "interrupted"
  std::string reason;             ///< why it failed, or "" / a note when converged
  std::string case_name;
  std::string case_file;
  std::string description;
  std::vector<std::string> active_terms;  ///< names of the physics terms the scene built
  /// How the control points move in-plane: "gauge" (the mesh gauge), "stabilisation" (the
  /// shear stabilisation and its passes), "normal" (normal-only updates); "" when not a 3D run.
  std::string in_plane;
  std::optional<MeshSummary> mesh;        ///< absent if the run stopped before the mesh
  std::size_t dofs = 0;
  std::vector<StepRecord> steps;  ///< converged steps, in order
  std::vector<CriticalPointRecord> critical_points;  ///< in step order
  double wall_time_s = 0.0;
  /// --set overrides as given (key, value text), in command-line order.
  std::vector<std::pair<std::string, std::string>> overrides;
};

/// summary.json text (pretty-printed). Keys: status, reason, case, case_file, description,
/// active_terms, in_plane, mesh {vertices, faces, boundary_loops, genus} (or null), dofs, steps
/// [...] (each with smallest_eigenvalues [...]), final (last step or null),
/// critical_points [{step, parameter, type, eigenvalue, index, cosine, located}],
/// wall_time_s, version, overrides {key: value}.
/// Throws Error on a non-finite number or an unknown status.
std::string summary_json(const RunSummary& summary);

/// The fixed columns of history.csv, before the measure columns.
const std::vector<std::string>& history_columns();

/// The history.csv column of a measure: its name, or "measure_<name>" when a fixed column
/// has that name (a measure named area or volume; one header never names a column twice).
std::string history_measure_column(const std::string& measure);

/// history.csv text: header (history_columns() then the measure columns) and one row per
/// step; optional values that were not computed are empty cells. Throws Error if the
/// steps carry different measure names or a number is not finite.
std::string history_csv(const std::vector<StepRecord>& steps);

/// Write summary.json / history.csv atomically (output/atomic_file.h: temp file + rename).
void write_summary(const std::filesystem::path& file, const RunSummary& summary);
void write_history(const std::filesystem::path& file, const std::vector<StepRecord>& steps);

}  // namespace memshell::output

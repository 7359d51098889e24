#pragma once
// The commands of the memshell executable. src/cli/main.cpp parses the command line
// with CLI11 (kept in that one file: it compiles slowly) into these option structs and
// calls the matching function; each function returns the process exit code and may
// throw memshell::Error subclasses, which main() maps to exit codes: 2 invalid input,
// 3 no convergence, 1 anything else. max_memory_bytes is the --max-memory budget of the
// resource estimates (memshell/scene/resource_estimate.h; 0 = 80 % of physical memory).

#include <optional>
#include <string>
#include <vector>

namespace memshell::cli {

struct MeshInfoOptions {
  std::string mesh;
  bool json = false;
  double max_memory_bytes = 0;
};
int mesh_info(const MeshInfoOptions& o);

struct MeshRepairOptions {
  std::string mesh;
  std::string output;
  std::optional<double> remesh_edge_length;
  double max_memory_bytes = 0;
};
int mesh_repair(const MeshRepairOptions& o);

struct MeshConvertOptions {
  std::string mesh;
  std::string output;
  double max_memory_bytes = 0;
};
int mesh_convert(const MeshConvertOptions& o);

struct EnergyOptions {
  std::string mesh;
  double kB = 1.0;  ///< bending modulus kB = 2 kappa (pN nm)
  double kG = 0.0;  ///< Gaussian modulus (pN nm)
  double H0 = 0.0;  ///< spontaneous mean curvature (1/nm)
  std::string fit = "normal";
  int quadrature = 0;  ///< 0 = the default rule
  bool json = false;
  double max_memory_bytes = 0;
};
int energy(const EnergyOptions& o);

struct RunOptions {
  std::string case_file;
  std::string out_dir;  ///< "" = out/<case name>
  std::vector<std::string> set;
  int threads = 0;  ///< 0 = all cores
  bool quiet = false;
  bool verbose = false;  ///< Newton iterations too (debug level)
  std::string resume;  ///< directory of an earlier run to continue
  double max_memory_bytes = 0;
  bool overwrite = false;  ///< the run's files replace earlier results, whatever the outcome
  bool axisymmetric = false;  ///< solve with the 1D stage (driver/axisymmetric_run.h)
  bool allow_self_intersections = false;  ///< run a self-intersecting mesh (with a warning)
  /// Off a terminal: seconds between progress lines inside a step (cli/progress_lines.h);
  /// < 0: none.
  double progress_interval_s = 10.0;
  std::string backend = "serial";  ///< --backend: serial | petsc (docs/parallel.md)
  int rank = 0;       ///< this process's MPI rank: only rank 0 writes files and prints
  int processes = 1;  ///< processes of the MPI run
  int local_processes = 1;  ///< of them on this machine (they share its cores)
};
int run(const RunOptions& o);

struct ConvergenceStudyOptions {
  std::string case_file;
  int level_min = 0;
  int level_max = 3;
  std::optional<double> reference;
  std::string out_dir;
  double max_memory_bytes = 0;
};
int study_convergence(const ConvergenceStudyOptions& o);

}  // namespace memshell::cli

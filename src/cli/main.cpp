// memshell command line. The only file that includes CLI11 (it compiles slowly) and the
// only place that maps exceptions to exit codes: 0 success, 2 invalid input, 3 solver did
// not converge, 1 anything else.

#include <CLI/CLI.hpp>
#include <cmath>
#include <exception>
#include <iostream>
#include <new>
#include <optional>
#include <sstream>

#include "memshell/cli/commands.h"
#include "memshell/cli/stop_signals.h"
#include "memshell/core/error.h"
#include "memshell/scene/resource_estimate.h"
#include "memshell/solver/mpi_session.h"
#include "memshell/version.h"

namespace {

using namespace memshell;

/// Every option value as text: the commands check the numbers themselves, so a bad value
/// gets a message naming the flag (CLI11's range checks print the full double range).
struct MemoryFlag {
  std::string text;
  CLI::Option* option = nullptr;
  void add(CLI::App* app) {
    option = app->add_option("--max-memory", text,
                             "Memory budget of the resource estimate, e.g. 8G, 512M (default: 80 % "
                             "of physical memory)");
  }
  double bytes() const {
    return option && option->count() > 0 ? scene::parse_memory_size(text, "--max-memory") : 0.0;
  }
};

/// An option given explicitly as "" (e.g. --out "") is an error, not the default.
void require_non_empty(const CLI::Option* opt, const std::string& value, const char* what) {
  if (opt->count() > 0 && value.empty())
    throw InputError(std::string("needs ") + what + ", got an empty string", "",
                     opt->get_name());
}

int parse_threads(const std::string& text) {
  std::size_t used = 0;
  int n = -1;
  try {
    n = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || n < 0)
    throw InputError("needs a whole number of threads >= 0 (0: all cores), got '" + text + "'", "",
                     "--threads");
  return n;
}

double parse_edge_length(const std::string& text) {
  std::size_t used = 0;
  double h = 0;
  try {
    h = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(h) || !(h > 0))
    throw InputError("the target edge length must be a positive number of nm, got '" + text + "'",
                     "", "--remesh");
  return h;
}

/// CLI11 answers an unknown command word with "A subcommand is required", naming neither the
/// word nor the commands: name both.
void check_command_words(int argc, char** argv) {
  auto known = [](const std::string& word, std::initializer_list<const char*> names) {
    if (!word.empty() && word[0] == '-') return true;  // options (--help, --version) pass
    for (const char* n : names)
      if (word == n) return true;
    return false;
  };
  if (argc > 1 && !known(argv[1], {"run", "mesh", "energy", "study"}))
    throw InputError(std::string("unknown command '") + argv[1] +
                     "' (commands: run, mesh, energy, study; --help lists them)");
  const std::string first = argc > 1 ? argv[1] : "";
  if (argc > 2 && first == "mesh" && !known(argv[2], {"info", "repair", "convert"}))
    throw InputError(std::string("unknown command 'mesh ") + argv[2] +
                     "' (mesh commands: info, repair, convert)");
  if (argc > 2 && first == "study" && !known(argv[2], {"convergence"}))
    throw InputError(std::string("unknown command 'study ") + argv[2] +
                     "' (study commands: convergence)");
}

/// The `energy` command and its flags, bound to `energy`.
/// The `run` command's options, parsed into run (threads as text, checked after parsing).
struct RunCommand {
  CLI::App* cmd = nullptr;
  CLI::Option* out = nullptr;
  CLI::Option* threads = nullptr;
};
RunCommand add_run_command(CLI::App& app, cli::RunOptions& run, std::string& threads,
                           MemoryFlag& memory) {
  RunCommand c;
  auto* run_cmd = c.cmd = app.add_subcommand("run", "Solve the scene described by a case file");
  run_cmd->add_option("case", run.case_file, "Case file (TOML)")->required();
  c.out =
      run_cmd->add_option("--out", run.out_dir, "Output directory (default out/<case name>)");
  run_cmd->add_option("--set", run.set, "Override a case key: --set solver.tolerance=1e-9")
      ->take_all();
  c.threads = run_cmd->add_option("--threads", threads, "Threads (default: all cores)");
  run_cmd->add_flag("--quiet", run.quiet, "Print only errors");
  run_cmd->add_flag("--verbose", run.verbose,
                    "Also print every Newton iteration (residual, energy, step, linear-solve time)");
  run_cmd->add_option("--resume", run.resume, "Continue the run in this directory");
  memory.add(run_cmd);
  run_cmd->add_flag("--overwrite", run.overwrite,
                    "Delete the earlier results in the output directory when the run ends "
                    "(default: kept, moved to DIR.old-N if this run succeeds, else this run "
                    "goes to DIR.failed-N)");
  run_cmd
      ->add_option("--backend", run.backend,
                   "Where Newton's factorisations run: serial (default; CHOLMOD and MUMPS in "
                   "this process) or petsc (MUMPS through PETSc over the processes of "
                   "mpirun -n N; docs/parallel.md)");
  run_cmd->add_flag("--axisymmetric", run.axisymmetric,
                    "Solve the case as an axisymmetric problem (1D, docs/axisymmetric.md); "
                    "exit 2 naming the key if it is not axisymmetric");
  run_cmd->add_option("--progress-interval", run.progress_interval_s,
                      "Off a terminal: a progress line (step, Newton iteration, residual, "
                      "elapsed time) at most every this many seconds inside a step; 0: at every "
                      "Newton iteration, negative: none (default 10)");
  run_cmd->add_flag("--allow-self-intersections", run.allow_self_intersections,
                    "Run a mesh that intersects itself (default: refused, exit 2 naming the "
                    "first intersecting face pair)");
  return c;
}

CLI::App* add_energy_command(CLI::App& app, cli::EnergyOptions& energy) {
  auto* energy_cmd =
      app.add_subcommand("energy", "Area, volume, Willmore and Helfrich energy of a limit surface");
  energy_cmd->add_option("mesh", energy.mesh, "Mesh file or generator spec")->required();
  energy_cmd->add_option("--kB", energy.kB, "Bending modulus kB = 2 kappa (pN nm, >= 0)");
  energy_cmd->add_option("--kG", energy.kG, "Gaussian modulus (pN nm)");
  energy_cmd->add_option("--H0", energy.H0, "Spontaneous mean curvature (1/nm)");
  energy_cmd
      ->add_option("--fit", energy.fit,
                   "normal (default: limit points moved along the normals into the vertices' "
                   "tangent planes, rims interpolated), interpolate (limit points at the "
                   "vertices; folds on irregular meshes), control, or quasi (one step towards "
                   "interpolation)")
      ->check(CLI::IsMember({"normal", "interpolate", "control", "quasi"}));
  energy_cmd->add_option("--quadrature", energy.quadrature, "Points of the triangle rule (default: recommended)");
  energy_cmd->add_flag("--json", energy.json, "Print JSON");
  return energy_cmd;
}

/// `--levels A:B` of `study convergence` into o (0 <= A <= B), else InputError.
void parse_levels(const std::string& levels, cli::ConvergenceStudyOptions& o) {
  char colon = 0;
  std::istringstream is(levels);
  if (!(is >> o.level_min >> colon >> o.level_max) || colon != ':' || o.level_min < 0 ||
      o.level_max < o.level_min)
    throw InputError("--levels must be A:B with 0 <= A <= B, got '" + levels + "'", "",
                     "--levels");
}

int dispatch(int argc, char** argv, std::string& context, const solver::MpiSession& mpi) {
  check_command_words(argc, argv);
  CLI::App app{"memshell: Helfrich membrane mechanics on Loop subdivision surfaces"};
  app.set_version_flag("--version", std::string("memshell ") + memshell::version_string);
  app.require_subcommand(1);

  cli::RunOptions run;
  MemoryFlag run_memory, info_memory, repair_memory, convert_memory, energy_memory, conv_memory;
  std::string threads;
  const RunCommand rc = add_run_command(app, run, threads, run_memory);
  auto* run_cmd = rc.cmd;

  auto* mesh_cmd = app.add_subcommand("mesh", "Inspect, repair and convert meshes");
  mesh_cmd->require_subcommand(1);
  cli::MeshInfoOptions info;
  auto* info_cmd = mesh_cmd->add_subcommand("info", "Topology and quality of a mesh");
  info_cmd->add_option("mesh", info.mesh, "Mesh file (stl, obj, ply, off) or generator spec")
      ->required();
  info_cmd->add_flag("--json", info.json, "Print JSON instead of text");
  info_memory.add(info_cmd);
  cli::MeshRepairOptions repair;
  auto* repair_cmd = mesh_cmd->add_subcommand("repair", "Repair (and optionally remesh) a mesh");
  repair_cmd->add_option("mesh", repair.mesh, "Input mesh file or generator spec")->required();
  repair_cmd->add_option("-o,--output", repair.output, "Output mesh file")->required();
  std::string remesh;
  auto* remesh_opt = repair_cmd->add_option(
      "--remesh", remesh, "Isotropic remeshing to this target edge length (nm, > 0)");
  repair_memory.add(repair_cmd);
  cli::MeshConvertOptions convert;
  auto* convert_cmd = mesh_cmd->add_subcommand("convert", "Convert between mesh formats");
  convert_cmd->add_option("mesh", convert.mesh, "Input mesh file or generator spec")->required();
  convert_cmd->add_option("-o,--output", convert.output, "Output file (format from extension)")
      ->required();
  convert_memory.add(convert_cmd);

  cli::EnergyOptions energy;
  auto* energy_cmd = add_energy_command(app, energy);
  energy_memory.add(energy_cmd);

  auto* study_cmd = app.add_subcommand("study", "Parameter and convergence studies");
  study_cmd->require_subcommand(1);
  cli::ConvergenceStudyOptions conv;
  std::string levels = "0:3";
  auto* conv_cmd = study_cmd->add_subcommand("convergence", "Run a case on refined meshes");
  conv_cmd->add_option("case", conv.case_file, "Case file")->required();
  conv_cmd->add_option("--levels", levels, "Refinement levels A:B");
  conv_cmd->add_option("--reference", conv.reference, "Exact value of the measured quantity");
  auto* conv_out = conv_cmd->add_option("--out", conv.out_dir, "Output directory")->required();
  conv_memory.add(conv_cmd);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  // Only `run --backend petsc` shares its work between the processes of an MPI run; any
  // other command would run N times over, each printing and writing.
  if (mpi.size() > 1 && !run_cmd->parsed())
    throw InputError("this command runs in one process, this run has " +
                     std::to_string(mpi.size()) + " (only run --backend petsc uses mpirun -n N)");
  if (run_cmd->parsed()) {
    context = "run " + run.case_file;
    require_non_empty(rc.out, run.out_dir, "a directory");
    if (rc.threads->count() > 0) run.threads = parse_threads(threads);
    run.max_memory_bytes = run_memory.bytes();
    run.rank = mpi.rank();
    run.processes = mpi.size();
    run.local_processes = mpi.local_size();
    return cli::run(run);
  }
  if (info_cmd->parsed()) {
    context = "mesh info " + info.mesh;
    info.max_memory_bytes = info_memory.bytes();
    return cli::mesh_info(info);
  }
  if (repair_cmd->parsed()) {
    context = "mesh repair " + repair.mesh;
    if (remesh_opt->count() > 0) repair.remesh_edge_length = parse_edge_length(remesh);
    repair.max_memory_bytes = repair_memory.bytes();
    return cli::mesh_repair(repair);
  }
  if (convert_cmd->parsed()) {
    context = "mesh convert " + convert.mesh;
    convert.max_memory_bytes = convert_memory.bytes();
    return cli::mesh_convert(convert);
  }
  if (energy_cmd->parsed()) {
    context = "energy " + energy.mesh;
    energy.max_memory_bytes = energy_memory.bytes();
    return cli::energy(energy);
  }
  if (conv_cmd->parsed()) {
    context = "study convergence " + conv.case_file;
    require_non_empty(conv_out, conv.out_dir, "a directory");
    parse_levels(levels, conv);
    conv.max_memory_bytes = conv_memory.bytes();
    return cli::study_convergence(conv);
  }
  return 1;
}

/// The exit code of the command, its error messages printed (by rank 0; other ranks print
/// theirs with their rank, in case the failure is theirs alone).
int run_command(int argc, char** argv, const solver::MpiSession& mpi) {
  std::string context = "memshell";
  const std::string who = mpi.root() ? "error: " : "rank " + std::to_string(mpi.rank()) + ": error: ";
  try {
    return dispatch(argc, argv, context, mpi);
  } catch (const memshell::InputError& e) {
    std::cerr << who << e.what() << '\n';
    return 2;
  } catch (const memshell::MeshError& e) {
    std::cerr << who << e.what() << '\n';
    return 2;
  } catch (const memshell::ConvergenceError& e) {
    std::cerr << who << e.what() << '\n';
    return 3;
  } catch (const memshell::Error& e) {
    std::cerr << who << e.what() << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << who << context
              << ": out of memory (the input is larger than this machine holds; --max-memory "
                 "sets the budget the resource estimate refuses inputs against)\n";
    return 1;
  } catch (const std::exception& e) {
    // Exceptions of the libraries (standard library, Eigen, Spectra, CHOLMOD, assimp, CGAL)
    // are not messages for the user: say which command failed and keep their text as detail.
    std::cerr << who << context
              << ": internal failure in a numerical or file library (detail: " << e.what()
              << "); the input may be outside the range the solver handles\n";
    return 1;
  } catch (...) {
    std::cerr << who << context << ": internal failure (unknown exception)\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // SIGINT and SIGTERM are taken by a thread of their own from here on, before MPI, OpenMP or
  // a library starts a thread (each inherits the blocked mask).
  const memshell::cli::SignalWatch signals;
  // MPI and PETSc for the process's lifetime (a build with the PETSc backend; otherwise
  // nothing): the one place that starts and ends them.
  std::optional<solver::MpiSession> mpi;
  try {
    mpi.emplace();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  const int code = run_command(argc, argv, *mpi);
  // A failure in a run of several processes: the others may be waiting in a collective
  // operation for this one, so the run is ended with this exit code (mpirun passes it on).
  if (code != 0 && mpi->size() > 1) mpi->abort(code);
  return code;
}

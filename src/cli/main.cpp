// memshell command line. The only file that includes CLI11 (it compiles slowly) and the
// only place that maps exceptions to exit codes (house rule 10, DESIGN.md):
// 0 success, 2 invalid input, 3 solver did not converge, 1 anything else.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <sstream>

#include "memshell/cli/commands.h"
#include "memshell/core/error.h"
#include "memshell/version.h"

namespace {

using namespace memshell;

int dispatch(int argc, char** argv) {
  CLI::App app{"memshell: Helfrich membrane mechanics on Loop subdivision surfaces"};
  app.set_version_flag("--version", std::string("memshell ") + memshell::version_string);
  app.require_subcommand(1);

  cli::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Solve the scene described by a case file");
  run_cmd->add_option("case", run.case_file, "Case file (TOML)")->required();
  run_cmd->add_option("--out", run.out_dir, "Output directory (default out/<case name>)");
  run_cmd->add_option("--set", run.set, "Override a case key: --set solver.tolerance=1e-9")
      ->take_all();
  run_cmd->add_option("--threads", run.threads, "Threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_flag("--quiet", run.quiet, "Print only errors");
  run_cmd->add_flag("--verbose", run.verbose,
                    "Also print every Newton iteration (residual, energy, step, linear-solve time)");
  run_cmd->add_option("--resume", run.resume, "Continue the run in this directory");
  run_cmd->add_flag("--overwrite", run.overwrite,
                    "Delete the earlier results in the output directory when the run ends "
                    "(default: kept, moved to DIR.old-N if this run succeeds, else this run "
                    "goes to DIR.failed-N)");

  auto* mesh_cmd = app.add_subcommand("mesh", "Inspect, repair and convert meshes");
  mesh_cmd->require_subcommand(1);
  cli::MeshInfoOptions info;
  auto* info_cmd = mesh_cmd->add_subcommand("info", "Topology and quality of a mesh");
  info_cmd->add_option("mesh", info.mesh, "Mesh file (stl, obj, ply, off) or generator spec")
      ->required();
  info_cmd->add_flag("--json", info.json, "Print JSON instead of text");
  cli::MeshRepairOptions repair;
  auto* repair_cmd = mesh_cmd->add_subcommand("repair", "Repair (and optionally remesh) a mesh");
  repair_cmd->add_option("mesh", repair.mesh, "Input mesh file")->required();
  repair_cmd->add_option("-o,--output", repair.output, "Output mesh file")->required();
  repair_cmd->add_option("--remesh", repair.remesh_edge_length,
                         "Isotropic remeshing to this target edge length (nm)")
      ->check(CLI::PositiveNumber);
  cli::MeshConvertOptions convert;
  auto* convert_cmd = mesh_cmd->add_subcommand("convert", "Convert between mesh formats");
  convert_cmd->add_option("mesh", convert.mesh, "Input mesh file")->required();
  convert_cmd->add_option("-o,--output", convert.output, "Output file (format from extension)")
      ->required();

  cli::EnergyOptions energy;
  auto* energy_cmd =
      app.add_subcommand("energy", "Area, volume, Willmore and Helfrich energy of a limit surface");
  energy_cmd->add_option("mesh", energy.mesh, "Mesh file")->required();
  energy_cmd->add_option("--kB", energy.kB, "Bending modulus kB = 2 kappa (pN nm)");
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

  auto* study_cmd = app.add_subcommand("study", "Parameter and convergence studies");
  study_cmd->require_subcommand(1);
  cli::ConvergenceStudyOptions conv;
  std::string levels = "0:3";
  auto* conv_cmd = study_cmd->add_subcommand("convergence", "Run a case on refined meshes");
  conv_cmd->add_option("case", conv.case_file, "Case file")->required();
  conv_cmd->add_option("--levels", levels, "Refinement levels A:B");
  conv_cmd->add_option("--reference", conv.reference, "Exact value of the measured quantity");
  conv_cmd->add_option("--out", conv.out_dir, "Output directory")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  if (run_cmd->parsed()) return cli::run(run);
  if (info_cmd->parsed()) return cli::mesh_info(info);
  if (repair_cmd->parsed()) return cli::mesh_repair(repair);
  if (convert_cmd->parsed()) return cli::mesh_convert(convert);
  if (energy_cmd->parsed()) return cli::energy(energy);
  if (conv_cmd->parsed()) {
    char colon = 0;
    std::istringstream is(levels);
    if (!(is >> conv.level_min >> colon >> conv.level_max) || colon != ':' ||
        conv.level_min < 0 || conv.level_max < conv.level_min) {
      throw InputError("--levels must be A:B with 0 <= A <= B, got '" + levels + "'", "",
                       "--levels");
    }
    return cli::study_convergence(conv);
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const memshell::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const memshell::MeshError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const memshell::ConvergenceError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}

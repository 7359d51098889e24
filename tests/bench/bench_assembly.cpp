// One Newton iteration of memshell split into its parts, on one generated mesh: build of
// the Loop basis data (once per mesh), full assembly (energy, gradient and Hessian of all
// terms), energy-only assembly (what a line-search trial costs), CHOLMOD symbolic
// analysis (once per mesh), numeric factorisation and the m + 1 solves of the Schur
// complement step (kkt_solver.h). Prints one JSON line, so that tools/bench-scaling can
// run each size in its own process (peak memory from getrusage is then per size).
//
// The problems are the two that `memshell run` solves most (scene.h):
//  - closed (icosphere, cube_sphere): bending kB (H - H0)^2 (kB = 2 kappa = 40 pN nm,
//    H0 = 0.3/R), shear stabilisation and its dilational part (LocalAreaTerm, Ka = mu),
//    area and volume constraints with nonzero multipliers, 9 fixed dofs (three vertices);
//  - open (disk): bending, tension, shear stabilisation, the clamped rim as position and
//    slope penalties on the boundary edges.
// The current configuration is the reference one with a smooth normal bump of 1 % of the
// size, so that no kernel sees a special (umbilic, flat) point.
//
// Usage: bench_assembly SPEC [--threads N] [--repeat R] [--no-factor] [--ldlt]
//                     [--quadrature P] [--ring-depth D] [--ring-tolerance T]
//   SPEC: a generator spec (generator_spec.h), e.g. icosphere:R=1,level=5 or disk:R=1,h=0.02
//   --quadrature P      triangle rule points (quadrature.h; default 6)
//   --ring-depth D      subdivision rings at every extraordinary vertex (0: one rule per face)
//   --ring-tolerance T  ring depth from this tolerance (ring_depth(); default matched to
//                       the rule, matched_ring_tolerance())
// --ldlt adds the numeric LDL^T of the same matrix: MUMPS in this process (SparseLdlt) and,
// in a build with the PETSc backend, MUMPS through PETSc over the processes of the run
// (PetscLdlt; `mpiexec -n N bench_assembly ... --ldlt`, rank 0 prints) with MUMPS's factor
// statistics (entries, flops, memory of the largest process and of all).
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <omp.h>

#include "memshell/assembly/assembler.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/physics/area.h"
#include "memshell/physics/bending.h"
#include "memshell/physics/local_area.h"
#include "memshell/physics/position_penalty.h"
#include "memshell/physics/shear_stabilisation.h"
#include "memshell/physics/slope_penalty.h"
#include "memshell/physics/tension.h"
#include "memshell/physics/volume.h"
#include "memshell/solver/linear_backend.h"
#include "memshell/solver/mpi_session.h"
#include "memshell/solver/petsc_ldlt.h"
#include "memshell/solver/sparse_cholesky.h"
#include "memshell/solver/sparse_ldlt.h"

namespace {

using namespace memshell;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of the process (all threads), s: when other processes share the cores the robust measure of
/// single-thread work (wall time includes waiting for a core).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// CPU time of the run with the median wall time, per part (filled by median_time).
std::vector<std::pair<std::string, double>> cpu_times;

/// Median wall time of r runs of f (seconds); its CPU time is recorded under name.
template <class F>
double median_time(const char* name, int r, F&& f) {
  std::vector<std::pair<double, double>> t;
  for (int i = 0; i < r; ++i) {
    const auto t0 = Clock::now();
    const double c0 = cpu_seconds();
    f();
    t.emplace_back(seconds_since(t0), cpu_seconds() - c0);
  }
  std::sort(t.begin(), t.end());
  cpu_times.emplace_back(name, t[t.size() / 2].second);
  return t[t.size() / 2].first;
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

/// --ldlt (header comment): the JSON fields of both LDL^T factorisations of K + shift I.
std::string ldlt_fields(const assembly::SparsePattern& p, const Eigen::VectorXd& h, double shift,
                        int repeat, int processes) {
  char buf[640];
  solver::SparseLdlt serial(p);
  serial.factorize(h, shift);
  const double t_serial = median_time("c_ldlt", repeat, [&] { serial.factorize(h, shift); });
  std::snprintf(buf, sizeof buf, ", \"t_ldlt\": %.6g, \"ldlt_negative\": %d", t_serial,
                serial.inertia().negative);
  std::string out = buf;
  if (!solver::petsc_available()) return out + ", \"t_petsc_ldlt\": null";
  solver::PetscLdlt petsc(p);
  petsc.factorize(h, shift);
  const double t = median_time("c_petsc_ldlt", repeat, [&] { petsc.factorize(h, shift); });
  const solver::FactorStatistics st = petsc.statistics();
  std::snprintf(buf, sizeof buf,
                ", \"processes\": %d, \"t_petsc_ldlt\": %.6g, \"petsc_negative\": %d, "
                "\"factor_entries\": %.6g, \"factor_flops\": %.6g, \"factor_mb_max\": %.6g, "
                "\"factor_mb_total\": %.6g",
                processes, t, petsc.inertia().negative, st.entries, st.flops, st.peak_mb_max,
                st.peak_mb_total);
  return out + buf;
}

}  // namespace

int main(int argc, char** argv) {
  // MPI and PETSc in a build with the PETSc backend (its serial LDL^T needs them too).
  const solver::MpiSession mpi;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_assembly SPEC [--threads N] [--repeat R] [--no-factor] [--ldlt] "
                 "[--quadrature P] [--ring-depth D] [--ring-tolerance T]\n");
    return 2;
  }
  const std::string spec = argv[1];
  int threads = 1, repeat = 3;
  bool factor = true, ldlt = false;
  discretisation::LoopSurfaceOptions so;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::atoi(argv[++i]);
    else if (a == "--no-factor")
      factor = false;
    else if (a == "--quadrature" && i + 1 < argc)
      so.quadrature = std::atoi(argv[++i]);
    else if (a == "--ring-depth" && i + 1 < argc)
      so.rings.depth = std::atoi(argv[++i]);
    else if (a == "--ring-tolerance" && i + 1 < argc)
      so.rings.tolerance = std::atof(argv[++i]);
    else if (a == "--ldlt")
      ldlt = true;
    else {
      std::fprintf(stderr, "bench_assembly: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  omp_set_num_threads(threads);

  auto t0 = Clock::now();
  const mesh::TriangleMesh input = mesh::generate_mesh(spec);
  const double t_mesh = seconds_since(t0);

  t0 = Clock::now();
  so.fit = discretisation::FitMode::control;  // no fit solve: the basis build is measured
  const discretisation::LoopSurface surface(input, so);
  const double t_basis = seconds_since(t0);
  const bool closed = surface.closed();

  const Eigen::MatrixX3d X = surface.control_points();
  const Eigen::Vector3d lo = X.colwise().minCoeff(), hi = X.colwise().maxCoeff();
  const double size = (hi - lo).maxCoeff();
  double h = 0.0;  // mean edge length of the input mesh
  {
    int count = 0;
    for (const mesh::Face& f : input.faces)
      for (int k = 0; k < 3; ++k) {
        h += (input.positions[f[k]] - input.positions[f[(k + 1) % 3]]).norm();
        ++count;
      }
    h /= count;
  }
  const double kB = 40.0, mu = 1e-3 * kB / (h * h);
  physics::BendingTerm bending(physics::QuadratureField(kB), physics::QuadratureField(0.3 / size));
  physics::ShearStabilisationTerm shear(mu);
  physics::LocalAreaTerm dilation(mu);
  physics::TensionTerm tension(0.01);
  physics::PositionPenaltyTerm pin(physics::QuadratureField(1e3 * kB / (h * h * h)),
                                   physics::Domain::boundary);
  physics::SlopePenaltyTerm slope(1e3 * kB / h, physics::SlopeTarget::reference_normal);
  physics::AreaTerm area;
  physics::VolumeTerm volume;

  std::vector<assembly::TermBinding> terms;
  std::vector<assembly::FixedDof> fixed;
  std::vector<assembly::GlobalConstraint> constraints;
  terms.push_back({&bending, std::nullopt});
  terms.push_back({&shear, std::nullopt});
  if (closed) {
    terms.push_back({&dilation, std::nullopt});
    constraints.push_back({"area", &area, 0.0, std::nullopt});
    constraints.push_back({"volume", &volume, 0.0, std::nullopt});
    // Rigid-body modes: three far-apart vertices fixed (9 dofs; a benchmark, not a 3-2-1).
    int a = 0, b = 0, c = 0;
    for (int i = 0; i < X.rows(); ++i)
      if ((X.row(i) - X.row(a)).norm() > (X.row(b) - X.row(a)).norm()) b = i;
    const Eigen::Vector3d ab = (X.row(b) - X.row(a)).transpose().normalized();
    double best = -1.0;
    for (int i = 0; i < X.rows(); ++i) {
      const Eigen::Vector3d r = (X.row(i) - X.row(a)).transpose();
      const double d = (r - r.dot(ab) * ab).norm();
      if (d > best) best = d, c = i;
    }
    for (int v : {a, b, c})
      for (int k = 0; k < 3; ++k)
        fixed.push_back({discretisation::ControlId(v), k, X(v, k)});
  } else {
    terms.push_back({&tension, std::nullopt});
    terms.push_back({&pin, std::nullopt});
    terms.push_back({&slope, std::nullopt});
  }

  t0 = Clock::now();
  const assembly::Assembler assembler(static_cast<int>(surface.control_count()),
                                      surface.elements(), surface.boundary_edges(), terms,
                                      fixed, constraints);
  const double t_setup = seconds_since(t0);

  assembly::State s = assembler.make_state(X);
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  for (int i = 0; i < X.rows(); ++i) {
    const Eigen::Vector3d p = X.row(i).transpose();
    const Eigen::Vector3d nrm = closed ? (p - centre).normalized() : Eigen::Vector3d::UnitZ();
    const double bump = 0.01 * size * std::sin(3.0 * p.x() / size) * std::cos(2.0 * p.y() / size);
    s.x.row(i) += bump * nrm.transpose();
  }
  assembler.apply_fixed(s.x);
  s.multipliers = Eigen::VectorXd::Constant(assembler.constraint_count(), 1e-3);

  assembly::SystemValues values = assembler.make_values();
  int qp = 0;
  for (const auto& e : surface.elements()) qp += e.quadrature_count();
  for (const auto& e : surface.boundary_edges()) qp += e.quadrature_count();

  assembler.assemble(s, {true, true}, values);  // warm-up (page faults of the outputs)
  const double t_assembly = median_time("c_assembly", repeat, [&] { assembler.assemble(s, {true, true}, values); });
  const double t_gradient =
      median_time("c_gradient", repeat, [&] { assembler.assemble(s, {true, false}, values); });
  const double t_energy = median_time("c_energy", repeat, [&] { assembler.assemble_energy(s, values); });
  assembler.assemble(s, {true, true}, values);

  double t_symbolic = 0.0, t_numeric = 0.0, t_solve = 0.0, shift = 0.0;
  std::string status = "skipped", ldlt_json;
  if (factor) {
    t0 = Clock::now();
    const double c0 = cpu_seconds();
    solver::SparseCholesky llt(assembler.pattern(), solver::FactorMethod::supernodal_llt);
    t_symbolic = seconds_since(t0);
    cpu_times.emplace_back("c_symbolic", cpu_seconds() - c0);
    // The bump and the multipliers may make K slightly indefinite: shift as Newton would.
    double diag = 0.0;
    for (int col = 0; col < assembler.pattern().size; ++col)
      diag = std::max(diag, std::abs(values.hessian[assembler.pattern().column_starts[col + 1] - 1]));
    solver::FactorStatus st = llt.factorize(values.hessian, 0.0);
    for (double tau = 1e-8 * diag; st != solver::FactorStatus::ok && tau < diag; tau *= 10.0) {
      shift = tau;
      st = llt.factorize(values.hessian, shift);
    }
    status = solver::to_string(st);
    t_numeric = median_time("c_numeric", repeat, [&] { llt.factorize(values.hessian, shift); });
    Eigen::MatrixXd rhs(assembler.free_dof_count(), assembler.constraint_count() + 1);
    rhs.col(0) = values.gradient;
    rhs.rightCols(assembler.constraint_count()) = values.constraint_gradients;
    if (llt.status() == solver::FactorStatus::ok)
      t_solve = median_time("c_solve", repeat, [&] {
        const Eigen::MatrixXd sol = llt.solve(rhs);
        if (!std::isfinite(sol(0, 0))) std::abort();
      });
    if (ldlt) ldlt_json = ldlt_fields(assembler.pattern(), values.hessian, shift, repeat, mpi.size());
  }
  if (!mpi.root()) return 0;

  std::printf(
      "{\"spec\": \"%s\", \"closed\": %s, \"threads\": %d, \"vertices\": %zu, \"controls\": %zu, "
      "\"elements\": %zu, \"quadrature_points\": %d, \"dofs\": %d, \"hessian_nonzeros\": %d, "
      "\"t_mesh\": %.6g, \"t_basis\": %.6g, \"t_setup\": %.6g, \"t_assembly\": %.6g, "
      "\"t_gradient\": %.6g, \"t_energy\": %.6g, \"t_symbolic\": %.6g, \"t_numeric\": %.6g, "
      "\"t_solve\": %.6g, \"factor_status\": \"%s\", \"shift\": %.3g, \"qp_per_s\": %.6g, "
      "\"peak_rss_mib\": %.1f",
      spec.c_str(), closed ? "true" : "false", threads, input.positions.size(),
      surface.control_count(), surface.elements().size(), qp, assembler.free_dof_count(),
      assembler.pattern().nonzeros(), t_mesh, t_basis, t_setup, t_assembly, t_gradient, t_energy,
      t_symbolic, t_numeric, t_solve, status.c_str(), shift, qp / t_assembly, peak_rss_mib());
  std::printf("%s", ldlt_json.c_str());
  for (const auto& [name, c] : cpu_times) std::printf(", \"%s\": %.6g", name.c_str(), c);
  std::printf("}\n");
  return 0;
}

#pragma once
// Generic assembly of the discrete membrane problem: energy,
// free-dof gradient, constraint values and gradients, and the free-dof Hessian of the
// Lagrangian L = E + sum_k lambda_k (G_k - G_k0) in a fixed upper-triangular CSC pattern.
//
// Structure (built once in the constructor):
//  - free dofs: all 3 * control_count dofs minus the fixed ones and minus the idle ones
//    (touched by no element that a term or constraint integrates), numbered in increasing
//    global dof order;
//  - the pattern of the free Hessian (SparsePattern), reused for every assembly;
//  - a greedy colouring of all elements (surface, boundary, then node patches) by shared
//    control points.
// Node patches (Domain::node_patch, discretisation/node_patches.h) are work items like the
// elements: a term on them sees the union of a node's element patches as one "element"
// (controls only); the pattern and the colouring include their couplings, so a term whose
// value at a node depends on several elements (the weak local area constraint) assembles
// with the same determinism.
// Assembly loops over colours in order and over the elements of one colour in parallel
// (OpenMP). Elements of one colour touch disjoint dofs, so each global entry receives its
// contributions in the order (colour, element, term) whatever the thread count: results
// are bitwise identical for 1, 2, ... threads. Element energies go into per-(element, term)
// slots and are summed serially in slot order for the same reason.
//
// Boundary conditions live in one place: scatter_local() drops the rows
// and columns of fixed dofs when a local vector/matrix enters the global arrays
// (elimination; the fixed values are written into the state by apply_fixed()).
// Per-thread scratch is sized once per call; the element loop allocates nothing itself
// (terms may, which is their business).
//
// Fused path: an element whose terms all have a jet density
// (Term::has_jet_density, every PointwiseTerm) is assembled by summing the jet gradients and
// Hessians of all its terms at each quadrature point and applying the chain rule through
// the basis once, as dense products with the element's basis matrix (assemble_fused); other
// elements go through Term::evaluate per term. Hessian entries are scattered through
// per-element control-pair offsets computed once (build_scatter_offsets), not searched.
// docs/performance.md has the measurements. Terms are called concurrently from several
// threads: Term::evaluate must be thread-safe (no mutable members). An exception thrown
// by a term is caught inside the parallel region and rethrown after it.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/energy_report.h"
#include "memshell/assembly/problem.h"
#include "memshell/assembly/sparse_pattern.h"
#include "memshell/assembly/state.h"
#include "memshell/discretisation/element_basis.h"

namespace memshell::assembly {

/// What assemble() computes besides the energy and constraint values.
struct AssemblyRequest {
  bool gradient = true;
  bool hessian = true;
};

/// Output of one assembly; sized by the Assembler, reused across calls.
struct SystemValues {
  EnergyReport energy;
  /// m constraint values G_k(x).
  Eigen::VectorXd constraint_values;
  /// n_free gradient dE/du (pN), without the multiplier part.
  Eigen::VectorXd gradient;
  /// n_free x m: column k is dG_k/du.
  Eigen::MatrixXd constraint_gradients;
  /// nnz values of the free Hessian of L (pN/nm) in Assembler::pattern() order:
  /// d2E/du2 + sum_k lambda_k d2G_k/du2.
  Eigen::VectorXd hessian;
  /// sqrt(sum_e |g_e|^2) over the elements' free-dof force vectors (pN) before they
  /// cancel in the sum: the scale of the internal forces, a reference for "small"
  /// residuals when the net residual is itself at round-off (computed with gradients).
  double force_scale = 0.0;
};

class Assembler {
 public:
  /// @param[in] control_count      number of control points (rows of State::x)
  /// @param[in] surface_elements   basis data of the surface triangles
  /// @param[in] boundary_elements  basis data of the boundary edges
  /// @param[in] terms              terms with their element subsets (non-owning)
  /// @param[in] fixed              Dirichlet conditions (a dof listed twice: last wins)
  /// @param[in] constraints        global constraints (non-owning quantity terms)
  /// @param[in] node_patches       work items of Domain::node_patch terms (controls only)
  /// Throws InputError for an element index or control id out of range.
  Assembler(int control_count, std::vector<discretisation::ElementBasis> surface_elements,
            std::vector<discretisation::ElementBasis> boundary_elements,
            std::vector<TermBinding> terms, std::vector<FixedDof> fixed = {},
            std::vector<GlobalConstraint> constraints = {},
            std::vector<discretisation::ElementBasis> node_patches = {});

  int control_count() const { return control_count_; }
  int dof_count() const { return 3 * control_count_; }
  int free_dof_count() const { return static_cast<int>(free_dofs_.size()); }
  /// Dofs that no integrated element touches (held at their values, not unknowns).
  int idle_dof_count() const { return idle_dof_count_; }
  int constraint_count() const { return static_cast<int>(constraints_.size()); }
  int term_count() const { return static_cast<int>(terms_.size()); }
  int colour_count() const { return static_cast<int>(colours_.size()); }
  const SparsePattern& pattern() const { return pattern_; }
  const std::vector<discretisation::ElementBasis>& surface_elements() const { return surface_; }
  const std::vector<discretisation::ElementBasis>& boundary_elements() const { return boundary_; }
  const std::vector<discretisation::ElementBasis>& node_patches() const { return nodes_; }
  /// The work items of a domain.
  const std::vector<discretisation::ElementBasis>& domain_elements(physics::Domain d) const;
  const std::vector<TermBinding>& terms() const { return terms_; }
  const std::vector<GlobalConstraint>& constraints() const { return constraints_; }
  /// Global dof index of free dof f.
  int free_dof(int f) const { return free_dofs_[f]; }
  /// Free index of global dof d, or -1 if d is fixed.
  int free_index(int d) const { return free_index_[d]; }

  /// Change a prescribed value (displacement control); the pattern is unaffected.
  /// Throws InputError if (c, component) is not a fixed dof.
  void set_fixed_value(discretisation::ControlId c, int component, double value);
  /// Change the target G_k0 of constraint k.
  void set_constraint_target(int k, double target);
  double constraint_target(int k) const { return constraints_[k].target; }

  /// A state at the given control points: X = x, multipliers zero, fixed values applied.
  State make_state(const Eigen::MatrixX3d& x) const;
  /// Write the prescribed values into x (control_count x 3).
  void apply_fixed(Eigen::MatrixX3d& x) const;
  /// Re-referencing (stabilisation against the previous step): X = x.
  static void rereference(State& s) { s.X = s.x; }
  /// Free-dof vector u (n_free) of x, and the inverse (fixed entries of x untouched).
  Eigen::VectorXd gather_free(const Eigen::MatrixX3d& x) const;
  void add_to_free(const Eigen::Ref<const Eigen::VectorXd>& du, double alpha,
                   Eigen::MatrixX3d& x) const;

  /// Size the outputs (once) for this assembler.
  SystemValues make_values() const;
  /// Assemble at state s (x, X, multipliers; multipliers may be empty = zero).
  /// @param[out] out  sized by make_values(); energy and constraint values always,
  ///                  gradient / constraint gradients and Hessian on request
  void assemble(const State& s, const AssemblyRequest& request, SystemValues& out) const;
  /// Energy report and constraint values only (cheap merit evaluation).
  void assemble_energy(const State& s, SystemValues& out) const {
    assemble(s, AssemblyRequest{false, false}, out);
  }

 private:
  struct Task {
    int binding;  // < term_count(): a term; otherwise constraint binding - term_count()
    int slot;     // energy slot
    bool jet;     // the binding's term has a jet density (read once, not per quadrature point)
  };
  struct Scratch;

  const discretisation::ElementBasis& element(int item) const {
    if (item < surface_count()) return surface_[item];
    if (item < surface_count() + boundary_count()) return boundary_[item - surface_count()];
    return nodes_[item - surface_count() - boundary_count()];
  }
  int surface_count() const { return static_cast<int>(surface_.size()); }
  int boundary_count() const { return static_cast<int>(boundary_.size()); }
  /// All work items: surface elements, boundary elements, node patches.
  int item_count() const { return surface_count() + boundary_count() + static_cast<int>(nodes_.size()); }
  /// First work item of a domain.
  int domain_offset(physics::Domain d) const {
    return d == physics::Domain::surface    ? 0
           : d == physics::Domain::boundary ? surface_count()
                                            : surface_count() + boundary_count();
  }
  int domain_element(int item) const {
    if (item < surface_count()) return item;
    if (item < surface_count() + boundary_count()) return item - surface_count();
    return item - surface_count() - boundary_count();
  }
  const physics::Term* binding_term(int b) const {
    return b < term_count() ? terms_[b].term : constraints_[b - term_count()].quantity;
  }
  void build_tasks();
  /// The fused path for items whose terms all have a jet density (one chain rule for all).
  void assemble_fused(int item, const State& s, const Eigen::VectorXd& lambda, bool want_g,
                      bool want_h, Scratch& w, std::vector<double>& slot_energy,
                      std::vector<double>& item_force, SystemValues& out,
                      double* h_values) const;
  /// The fused path's quadrature loop (fused_assembly.cpp): the per-task energies, the jet
  /// gradients w.gm / w.cgm and the half-contracted Hessian w.Z of the item's jet terms.
  void fused_jet_sums(int item, const physics::ElementState& es, const Eigen::VectorXd& lambda,
                      bool want_g, bool want_h, Scratch& w) const;
  /// g = V G into w.g_sum (constraint gradients straight into out), the item's force.
  void fused_gradient(int item, Scratch& w, std::vector<double>& item_force,
                      SystemValues& out) const;
  /// H = Z V^T into w.h_sum, exactly symmetric.
  void fused_hessian(int item, Scratch& w) const;
  /// Copies the element's control points (x, X) and their free-dof indices into w.
  void gather_element(const discretisation::ElementBasis& basis, const State& s,
                      Scratch& w) const;
  void assemble_item(int item, const State& s, const Eigen::VectorXd& lambda, bool want_g,
                     bool want_h, Scratch& w, std::vector<double>& slot_energy,
                     std::vector<double>& item_force, SystemValues& out,
                     double* h_values) const;
  /// Below this many elements the loop runs on one thread (same result, less overhead).
  static constexpr int kParallelThreshold = 512;
  /// Largest work item (controls) of the cached Hessian scatter; larger ones (node patches
  /// of the subgrid multiplier mesh can reach ~70) make the whole assembly use searches.
  static constexpr int kMaxCachedControls = 128;
  /// The one routine that moves local arrays into global ones, dropping fixed dofs.
  /// scatter_local through the per-element offsets of build_scatter_offsets (same sums, in
  /// the same order per entry; no searches).
  void scatter(int item, int n, const int* local_free, const Eigen::VectorXd* g_local,
               const Eigen::MatrixXd* h_local, Eigen::Ref<Eigen::VectorXd> g,
               double* h_values) const;
  void build_scatter_offsets();
  void scatter_hessian_cached(int item, int n, const int* local_free,
                              const Eigen::MatrixXd& h_local, double* h_values) const;
  void scatter_local(const int* local_free, int local_size, const Eigen::VectorXd* g_local,
                     const Eigen::MatrixXd* h_local, Eigen::Ref<Eigen::VectorXd> g,
                     double* h_values) const;

  int control_count_ = 0;
  int idle_dof_count_ = 0;
  std::vector<discretisation::ElementBasis> surface_;
  std::vector<discretisation::ElementBasis> boundary_;
  std::vector<discretisation::ElementBasis> nodes_;
  std::vector<TermBinding> terms_;
  std::vector<GlobalConstraint> constraints_;
  std::vector<int> fixed_dofs_;         // global dof indices, ascending
  std::vector<double> fixed_values_;    // same order
  std::vector<int> free_dofs_;          // free index -> global dof
  std::vector<int> free_index_;         // global dof -> free index or -1
  std::vector<std::vector<int>> colours_;  // work items per colour
  std::vector<int> task_starts_;        // CSR over work items
  std::vector<Task> tasks_;
  int slot_count_ = 0;
  int max_controls_ = 0;
  int max_points_ = 0;               // quadrature points of the largest element
  int max_tasks_ = 0;                // tasks of the busiest item
  std::vector<char> fused_;          // per item: all its terms have a jet density
  // Per item, n x n offsets (row a, column b) of control a's first free row in control b's
  // free columns, from the column start (pairs with first free dofs r_a <= r_b only).
  std::vector<std::size_t> scatter_start_;
  std::vector<std::uint16_t> scatter_offsets_;
  SparsePattern pattern_;
};

}  // namespace memshell::assembly

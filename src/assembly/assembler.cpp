#include "memshell/assembly/assembler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <map>
#include <string>

#include <omp.h>

#include "memshell/assembly/assembler_scratch.h"
#include "memshell/assembly/element_colouring.h"
#include "memshell/core/error.h"

namespace memshell::assembly {

using discretisation::ControlId;
using discretisation::ElementBasis;

namespace {

void check_subset(const std::optional<std::vector<int>>& elements, int domain_size,
                  const std::string& what) {
  if (!elements) return;
  for (int e : *elements)
    if (e < 0 || e >= domain_size)
      throw InputError(what + ": element index " + std::to_string(e) + " out of range [0, " +
                       std::to_string(domain_size) + ")");
}

}  // namespace

Assembler::Assembler(int control_count, std::vector<ElementBasis> surface_elements,
                     std::vector<ElementBasis> boundary_elements, std::vector<TermBinding> terms,
                     std::vector<FixedDof> fixed, std::vector<GlobalConstraint> constraints,
                     std::vector<ElementBasis> node_patches)
    : control_count_(control_count),
      surface_(std::move(surface_elements)),
      boundary_(std::move(boundary_elements)),
      nodes_(std::move(node_patches)),
      terms_(std::move(terms)),
      constraints_(std::move(constraints)) {
  if (control_count_ < 0) throw InputError("assembler: negative control point count");
  for (const auto* list : {&surface_, &boundary_, &nodes_})
    for (std::size_t e = 0; e < list->size(); ++e) {
      const ElementBasis& b = (*list)[e];
      for (ControlId c : b.controls)
        if (!c.valid() || c.value >= control_count_)
          throw InputError("assembler: element " + std::to_string(e) + " refers to control " +
                           std::to_string(c.value) + " of " + std::to_string(control_count_));
      max_controls_ = std::max(max_controls_, static_cast<int>(b.controls.size()));
    }
  for (const auto& t : terms_) {
    if (!t.term) throw InputError("assembler: null term");
    const int n = static_cast<int>(domain_elements(t.term->domain()).size());
    check_subset(t.elements, n, "term " + t.term->name());
  }
  for (const auto& c : constraints_) {
    if (!c.quantity) throw InputError("assembler: constraint " + c.name + " without quantity");
    const int n = static_cast<int>(domain_elements(c.quantity->domain()).size());
    check_subset(c.elements, n, "constraint " + c.name);
  }

  // Fixed dofs (last value wins for a repeated dof).
  std::map<int, double> fixed_map;
  for (const FixedDof& f : fixed) {
    if (!f.control.valid() || f.control.value >= control_count_ || f.component < 0 ||
        f.component > 2)
      throw InputError("assembler: fixed dof (control " + std::to_string(f.control.value) +
                       ", component " + std::to_string(f.component) + ") out of range");
    fixed_map[dof_index(f.control, f.component)] = f.value;
  }
  for (const auto& [d, v] : fixed_map) {
    fixed_dofs_.push_back(d);
    fixed_values_.push_back(v);
  }
  build_tasks();

  // Free dofs: neither fixed nor idle. A control point that no integrated element of any
  // term or constraint touches (e.g. the outer ring of the ghost layer after a global
  // subdivision, control_mesh.h) has a zero row and column: kept as an unknown it makes the
  // Hessian singular, so every Cholesky attempt fails and inertia control shifts the whole
  // system on every iteration (a Levenberg-Marquardt crawl even on linear problems). Such
  // dofs are held at their values instead (not fixed: apply_fixed leaves them alone).
  std::vector<char> touched(dof_count(), 0);
  const int item_total = item_count();
  for (int i = 0; i < item_total; ++i) {
    if (task_starts_[i] == task_starts_[i + 1]) continue;
    for (ControlId c : element(i).controls)
      for (int k = 0; k < 3; ++k) touched[dof_index(c, k)] = 1;
  }
  free_index_.assign(dof_count(), -1);
  for (const auto& [d, v] : fixed_map) free_index_[d] = -2;
  for (int d = 0; d < dof_count(); ++d)
    if (free_index_[d] == -1 && touched[d]) {
      free_index_[d] = static_cast<int>(free_dofs_.size());
      free_dofs_.push_back(d);
    } else {
      free_index_[d] = -1;
      if (!touched[d]) ++idle_dof_count_;
    }
  for (const auto* list : {&surface_, &boundary_, &nodes_})
    for (const ElementBasis& b : *list) max_points_ = std::max(max_points_, b.quadrature_count());
  const int item_total_count = item_count();
  fused_.assign(item_total_count, 0);
  // An item is fused when some of its terms are jet densities and every other task is a
  // term (not a constraint): those few (e.g. the tangentially projected stabilisation,
  // physics/tangential_projection.h) are evaluated element-wise and added to the fused sum.
  for (int i = 0; i < item_total_count; ++i) {
    bool any_jet = false, rest_are_terms = true;
    for (int t = task_starts_[i]; t < task_starts_[i + 1]; ++t) {
      const bool jet = tasks_[t].jet;
      any_jet = any_jet || jet;
      rest_are_terms = rest_are_terms && (jet || tasks_[t].binding < term_count());
    }
    fused_[i] = any_jet && rest_are_terms ? 1 : 0;
    max_tasks_ = std::max(max_tasks_, task_starts_[i + 1] - task_starts_[i]);
  }

  // Pattern and colouring over all work items (surface, boundary elements, node patches).
  const int items = item_count();
  std::vector<std::vector<int>> item_dofs(items), item_controls(items);
  for (int i = 0; i < items; ++i) {
    if (task_starts_[i] == task_starts_[i + 1]) continue;  // no term integrates here
    for (ControlId c : element(i).controls) {
      item_controls[i].push_back(c.value);
      for (int k = 0; k < 3; ++k) item_dofs[i].push_back(free_index_[dof_index(c, k)]);
    }
  }
  pattern_ = build_upper_pattern(free_dof_count(), item_dofs);
  build_scatter_offsets();
  colours_ = colour_elements(control_count_, item_controls);
  // Items without tasks were coloured too (they have no controls, so colour 0); drop them.
  for (auto& cls : colours_)
    cls.erase(std::remove_if(cls.begin(), cls.end(),
                             [&](int i) { return task_starts_[i] == task_starts_[i + 1]; }),
              cls.end());
  colours_.erase(std::remove_if(colours_.begin(), colours_.end(),
                                [](const std::vector<int>& c) { return c.empty(); }),
                 colours_.end());
}

void Assembler::build_scatter_offsets() {
  // For a control pair (a, b) of an element whose first free dofs satisfy r_a <= r_b, the
  // free rows of a are consecutive in every free column of b, at the same offset from the
  // column start (every column of b holds the rows of all controls that share an element
  // with b, up to the column's own dof). One offset per pair replaces n^2 binary searches
  // per element and assembly by one per pair, once.
  const int items = item_count();
  scatter_start_.assign(items + 1, 0);
  for (int i = 0; i < items; ++i) {
    const std::size_t n = task_starts_[i] == task_starts_[i + 1] ? 0 : element(i).controls.size();
    scatter_start_[i + 1] = scatter_start_[i] + n * n;
  }
  scatter_offsets_.assign(scatter_start_[items], 0);
  for (int col = 0; col < pattern_.size; ++col)
    if (pattern_.column_starts[col + 1] - pattern_.column_starts[col] > 65535) {
      scatter_offsets_.clear();  // offsets do not fit 16 bits: binary search instead
      return;
    }
  if (max_controls_ > kMaxCachedControls) {
    scatter_offsets_.clear();  // larger than scatter_hessian_cached's local arrays
    return;
  }
  auto first_free = [&](ControlId c) {
    for (int k = 0; k < 3; ++k)
      if (free_index_[dof_index(c, k)] >= 0) return free_index_[dof_index(c, k)];
    return -1;
  };
  for (int i = 0; i < items; ++i) {
    if (task_starts_[i] == task_starts_[i + 1]) continue;
    const auto& controls = element(i).controls;
    const std::size_t n = controls.size();
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) {
        const int ra = first_free(controls[a]), rb = first_free(controls[b]);
        if (ra < 0 || rb < 0 || ra > rb) continue;
        const int pos = pattern_.find(ra, rb);
        MEMSHELL_ASSERT(pos >= 0, "pair (" << ra << ", " << rb << ") not in the pattern");
        scatter_offsets_[scatter_start_[i] + a * n + b] =
            static_cast<std::uint16_t>(pos - pattern_.column_starts[rb]);
      }
  }
}

void Assembler::scatter_hessian_cached(int item, int n, const int* local_free,
                                       const Eigen::MatrixXd& h_local, double* h_values) const {
  // Free components of each control (in order) and its first free dof.
  int first[kMaxCachedControls], comps[kMaxCachedControls][3], count[kMaxCachedControls];
  MEMSHELL_ASSERT(n <= kMaxCachedControls, "element with " << n << " controls");
  for (int a = 0; a < n; ++a) {
    count[a] = 0;
    first[a] = -1;
    for (int c = 0; c < 3; ++c)
      if (local_free[3 * a + c] >= 0) {
        if (count[a] == 0) first[a] = local_free[3 * a + c];
        comps[a][count[a]++] = c;
      }
  }
  const std::uint16_t* rel = scatter_offsets_.data() + scatter_start_[item];
  const int* starts = pattern_.column_starts.data();
  for (int b = 0; b < n; ++b) {
    if (count[b] == 0) continue;
    for (int a = 0; a < n; ++a) {
      if (count[a] == 0 || first[a] > first[b]) continue;
      const int offset = rel[a * n + b];
      for (int dd = 0; dd < count[b]; ++dd) {
        double* column = h_values + starts[first[b] + dd] + offset;
        const int lc = 3 * b + comps[b][dd];
        const int rows = a == b ? dd + 1 : count[a];  // diagonal block: upper triangle
        for (int cc = 0; cc < rows; ++cc) column[cc] += h_local(3 * a + comps[a][cc], lc);
      }
    }
  }
}

const std::vector<ElementBasis>& Assembler::domain_elements(physics::Domain d) const {
  switch (d) {
    case physics::Domain::surface: return surface_;
    case physics::Domain::boundary: return boundary_;
    case physics::Domain::node_patch: return nodes_;
  }
  return surface_;
}

void Assembler::build_tasks() {
  const int items = item_count();
  const int bindings = term_count() + constraint_count();
  std::vector<std::vector<Task>> per_item(items);
  slot_count_ = 0;
  for (int b = 0; b < bindings; ++b) {
    const physics::Term* t = binding_term(b);
    const auto& subset = b < term_count() ? terms_[b].elements
                                          : constraints_[b - term_count()].elements;
    const int offset = domain_offset(t->domain());
    const int n = static_cast<int>(domain_elements(t->domain()).size());
    const bool jet = t->has_jet_density();
    auto add = [&](int e) { per_item[offset + e].push_back(Task{b, slot_count_++, jet}); };
    if (subset) {
      for (int e : *subset) add(e);
    } else {
      for (int e = 0; e < n; ++e) add(e);
    }
  }
  task_starts_.assign(items + 1, 0);
  tasks_.clear();
  for (int i = 0; i < items; ++i) {
    // Tasks in binding order within an element: the local sum order is fixed.
    std::sort(per_item[i].begin(), per_item[i].end(),
              [](const Task& a, const Task& b) { return a.binding < b.binding; });
    tasks_.insert(tasks_.end(), per_item[i].begin(), per_item[i].end());
    task_starts_[i + 1] = static_cast<int>(tasks_.size());
  }
}

void Assembler::set_fixed_value(ControlId c, int component, double value) {
  const int d = dof_index(c, component);
  const auto it = std::lower_bound(fixed_dofs_.begin(), fixed_dofs_.end(), d);
  if (it == fixed_dofs_.end() || *it != d)
    throw InputError("assembler: control " + std::to_string(c.value) + " component " +
                     std::to_string(component) + " is not a fixed dof");
  fixed_values_[it - fixed_dofs_.begin()] = value;
}

void Assembler::set_constraint_target(int k, double target) { constraints_.at(k).target = target; }

State Assembler::make_state(const Eigen::MatrixX3d& x) const {
  State s;
  s.x = x;
  apply_fixed(s.x);
  s.X = s.x;
  s.multipliers = Eigen::VectorXd::Zero(constraint_count());
  return s;
}

void Assembler::apply_fixed(Eigen::MatrixX3d& x) const {
  for (std::size_t i = 0; i < fixed_dofs_.size(); ++i)
    x(fixed_dofs_[i] / 3, fixed_dofs_[i] % 3) = fixed_values_[i];
}

Eigen::VectorXd Assembler::gather_free(const Eigen::MatrixX3d& x) const {
  Eigen::VectorXd u(free_dof_count());
  for (int f = 0; f < free_dof_count(); ++f) u[f] = x(free_dofs_[f] / 3, free_dofs_[f] % 3);
  return u;
}

void Assembler::add_to_free(const Eigen::Ref<const Eigen::VectorXd>& du, double alpha,
                            Eigen::MatrixX3d& x) const {
  for (int f = 0; f < free_dof_count(); ++f)
    x(free_dofs_[f] / 3, free_dofs_[f] % 3) += alpha * du[f];
}

SystemValues Assembler::make_values() const {
  SystemValues v;
  v.energy.by_term.assign(term_count(), 0.0);
  for (const auto& t : terms_) v.energy.term_names.push_back(t.term->name());
  v.constraint_values = Eigen::VectorXd::Zero(constraint_count());
  v.gradient = Eigen::VectorXd::Zero(free_dof_count());
  v.constraint_gradients = Eigen::MatrixXd::Zero(free_dof_count(), constraint_count());
  v.hessian = Eigen::VectorXd::Zero(pattern_.nonzeros());
  return v;
}

void Assembler::scatter_local(const int* local_free, int local_size,
                              const Eigen::VectorXd* g_local, const Eigen::MatrixXd* h_local,
                              Eigen::Ref<Eigen::VectorXd> g, double* h_values) const {
  if (g_local)
    for (int i = 0; i < local_size; ++i)
      if (local_free[i] >= 0) g[local_free[i]] += (*g_local)[i];
  if (h_local)
    for (int j = 0; j < local_size; ++j) {
      const int col = local_free[j];
      if (col < 0) continue;  // eliminated column (fixed dof)
      for (int i = 0; i < local_size; ++i) {
        const int row = local_free[i];
        if (row < 0 || row > col) continue;  // eliminated row, or lower triangle
        const int pos = pattern_.find(row, col);
        MEMSHELL_ASSERT(pos >= 0, "entry (" << row << ", " << col << ") not in the pattern");
        h_values[pos] += (*h_local)(i, j);
      }
    }
}

void Assembler::scatter(int item, int n, const int* local_free, const Eigen::VectorXd* g_local,
                        const Eigen::MatrixXd* h_local, Eigen::Ref<Eigen::VectorXd> g,
                        double* h_values) const {
  if (!h_local || scatter_offsets_.empty()) {
    scatter_local(local_free, 3 * n, g_local, h_local, g, h_values);
    return;
  }
  scatter_local(local_free, 3 * n, g_local, nullptr, g, h_values);
  scatter_hessian_cached(item, n, local_free, *h_local, h_values);
}

void Assembler::gather_element(const ElementBasis& basis, const State& s, Scratch& w) const {
  for (std::size_t a = 0; a < basis.controls.size(); ++a) {
    const int c = basis.controls[a].value;
    const auto i = static_cast<Eigen::Index>(a);
    w.x.row(i) = s.x.row(c);
    w.X.row(i) = s.X.row(c);
    for (int comp = 0; comp < 3; ++comp) w.local_free[3 * i + comp] = free_index_[3 * c + comp];
  }
}

void Assembler::assemble_item(int item, const State& s, const Eigen::VectorXd& lambda,
                              bool want_g, bool want_h, Scratch& w,
                              std::vector<double>& slot_energy,
                              std::vector<double>& item_force, SystemValues& out,
                              double* h_values) const {
  if (fused_[item] && (want_g || want_h)) {
    assemble_fused(item, s, lambda, want_g, want_h, w, slot_energy, item_force, out, h_values);
    return;
  }
  const ElementBasis& basis = element(item);
  const int n = static_cast<int>(basis.controls.size());
  const int nd = 3 * n;
  gather_element(basis, s, w);
  const physics::ElementState es{basis, w.x.topRows(n), w.X.topRows(n), domain_element(item)};
  auto g_term = w.g_term.head(nd);
  auto h_term = w.h_term.topLeftCorner(nd, nd);
  if (want_g) w.g_sum.head(nd).setZero();
  if (want_h) w.h_sum.topLeftCorner(nd, nd).setZero();
  for (int t = task_starts_[item]; t < task_starts_[item + 1]; ++t) {
    const Task& task = tasks_[t];
    double e = 0.0;
    binding_term(task.binding)->evaluate(es, want_g, want_h, e, g_term, h_term);
    slot_energy[task.slot] = e;
    if (task.binding < term_count()) {
      if (want_g) w.g_sum.head(nd) += g_term;
      if (want_h) w.h_sum.topLeftCorner(nd, nd) += h_term;
    } else {
      const int kc = task.binding - term_count();
      // Constraint gradient: its own column, disjoint rows within a colour.
      if (want_g)
        for (int i = 0; i < nd; ++i)
          if (w.local_free[i] >= 0) out.constraint_gradients(w.local_free[i], kc) += g_term[i];
      if (want_h) w.h_sum.topLeftCorner(nd, nd) += lambda[kc] * h_term;
    }
  }
  if (want_g) {
    double f2 = 0.0;
    for (int i = 0; i < nd; ++i)
      if (w.local_free[i] >= 0) f2 += w.g_sum[i] * w.g_sum[i];
    item_force[item] = f2;
  }
  // Only the first nd entries of g_sum / h_sum are read (local_size = nd).
  scatter(item, n, w.local_free.data(), want_g ? &w.g_sum : nullptr,
          want_h ? &w.h_sum : nullptr, out.gradient, h_values);
}

void Assembler::assemble(const State& s, const AssemblyRequest& request,
                         SystemValues& out) const {
  MEMSHELL_ASSERT(s.x.rows() == control_count_ && s.X.rows() == control_count_,
                  "state has " << s.x.rows() << " control points, expected " << control_count_);
  const bool want_g = request.gradient || request.hessian;  // constraints need gradients
  const bool want_h = request.hessian;
  const int m = constraint_count();
  if (out.gradient.size() != free_dof_count() || out.hessian.size() != pattern_.nonzeros() ||
      out.constraint_gradients.cols() != m)
    out = make_values();
  if (want_g) {
    out.gradient.setZero();
    out.constraint_gradients.setZero();
  }
  if (want_h) out.hessian.setZero();
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
  if (s.multipliers.size() == m) lambda = s.multipliers;

  std::vector<double> slot_energy(slot_count_, 0.0);
  std::vector<double> item_force(task_starts_.size() - 1, 0.0);
  const int threads = std::max(1, omp_get_max_threads());
  std::vector<Scratch> scratch;
  scratch.reserve(threads);
  for (int t = 0; t < threads; ++t)
    scratch.emplace_back(max_controls_, max_points_, m, max_tasks_);

  double* h_values = out.hessian.data();
  // One parallel region, one work-shared loop per colour (implicit barrier between
  // colours). Small problems run serially: the result is the same either way.
  int total_items = 0;
  for (const auto& colour : colours_) total_items += static_cast<int>(colour.size());
  std::exception_ptr error;
#pragma omp parallel num_threads(threads) if (total_items >= kParallelThreshold)
  {
    Scratch& w = scratch[omp_get_thread_num()];
    for (const std::vector<int>& colour : colours_) {
      const int count = static_cast<int>(colour.size());
#pragma omp for schedule(static)
      for (int k = 0; k < count; ++k) {
        try {
          assemble_item(colour[k], s, lambda, want_g, want_h, w, slot_energy, item_force, out,
                        h_values);
        } catch (...) {
          // Exceptions must not leave an OpenMP region; keep the first, rethrow below.
#pragma omp critical(memshell_assembly_error)
          if (!error) error = std::current_exception();
        }
      }
    }
  }
  if (error) std::rethrow_exception(error);

  // Serial sums in slot / element order: deterministic.
  if (want_g) {
    double f2 = 0.0;
    for (double f : item_force) f2 += f;
    out.force_scale = std::sqrt(f2);
  }
  EnergyReport& r = out.energy;
  r.by_category.fill(0.0);
  r.by_term.assign(term_count(), 0.0);
  out.constraint_values.setZero(m);
  r.total = 0.0;
  std::vector<double> binding_sum(term_count() + m, 0.0);
  {
    // Slots were assigned binding-major, so slot order is binding order.
    int slot = 0;
    for (int b = 0; b < term_count() + m; ++b) {
      const auto& subset = b < term_count() ? terms_[b].elements : constraints_[b - term_count()].elements;
      const physics::Term* t = binding_term(b);
      const int n = subset ? static_cast<int>(subset->size())
                           : static_cast<int>(domain_elements(t->domain()).size());
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += slot_energy[slot++];
      binding_sum[b] = sum;
    }
  }
  for (int b = 0; b < term_count(); ++b) {
    r.by_term[b] = binding_sum[b];
    r.by_category[static_cast<int>(terms_[b].term->category())] += binding_sum[b];
    r.total += binding_sum[b];
  }
  r.lagrangian = r.total;
  for (int k = 0; k < m; ++k) {
    out.constraint_values[k] = binding_sum[term_count() + k];
    r.lagrangian += lambda[k] * (out.constraint_values[k] - constraints_[k].target);
  }
}

}  // namespace memshell::assembly

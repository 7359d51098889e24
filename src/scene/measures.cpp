#include "memshell/scene/measures.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "memshell/assembly/gather_controls.h"
#include "memshell/core/error.h"
#include "memshell/measures/measure_input.h"
#include "memshell/measures/measure_registry.h"
#include "memshell/scene/region_selector.h"
#include "memshell/scene/select_controls.h"

namespace memshell::scene {

std::vector<Measure> supported_measures(const Case& c, const Log& log) {
  std::vector<Measure> out;
  (void)log;  // every measure type is implemented
  for (const auto& m : c.measures) out.push_back(m);
  return out;
}

namespace {

// Adds the gradient of one binding (term over its elements) into g (all dofs).
void add_term_gradient(const Scene& scene, const assembly::State& s, const physics::Term& term,
                       const std::optional<std::vector<int>>& subset, double factor,
                       Eigen::VectorXd& g) {
  const auto& elems = scene.assembler().domain_elements(term.domain());
  std::vector<int> list;
  if (subset) {
    list = *subset;
  } else {
    list.resize(elems.size());
    for (std::size_t i = 0; i < elems.size(); ++i) list[i] = static_cast<int>(i);
  }
  Eigen::MatrixX3d x, X;
  Eigen::VectorXd ge;
  for (int ei : list) {
    const auto& e = elems[ei];
    const int n = static_cast<int>(e.controls.size());
    assembly::gather_controls(e, s, x, X);
    ge.resize(3 * n);
    const physics::ElementState es{e, x, X, ei};
    term.gradient(es, ge);
    for (int a = 0; a < n; ++a)
      g.segment<3>(3 * e.controls[a].value) += factor * ge.segment<3>(3 * a);
  }
}

}  // namespace

Eigen::VectorXd full_gradient(const Scene& scene, const assembly::State& s,
                              const std::vector<const physics::Term*>* only) {
  const auto& A = scene.assembler();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(A.dof_count());
  for (const auto& b : A.terms()) {
    if (only && std::find(only->begin(), only->end(), b.term) == only->end()) continue;
    add_term_gradient(scene, s, *b.term, b.elements, 1.0, g);
  }
  if (!only) {
    for (int k = 0; k < A.constraint_count(); ++k) {
      const double lambda = k < s.multipliers.size() ? s.multipliers[k] : 0.0;
      if (lambda == 0.0) continue;
      add_term_gradient(scene, s, *A.constraints()[k].quantity, A.constraints()[k].elements, lambda,
                        g);
    }
  }
  return g;
}

Eigen::Vector3d reaction_force(const Scene& scene, const assembly::State& s,
                               const RegionSelector& where) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  // Rims held by penalties: the support force on the membrane is -dE_pen/dx summed.
  std::set<int> vertices;
  for (auto v : select_controls(scene.mesh(), scene.loops(), scene.surface().control_mesh(),
                                scene.initial_state().X, where))
    vertices.insert(v.value);
  if (where.selects_loop()) {
    const int loop = select_loop(scene.mesh(), scene.loops(), where);
    for (const auto& rim : scene.rims()) {
      if (rim.loop != loop) continue;
      const Eigen::VectorXd g = full_gradient(scene, s, &rim.terms);
      for (Eigen::Index i = 0; i < g.size() / 3; ++i) r -= g.segment<3>(3 * i);
    }
  }
  // Fixed dofs of the region's control points: the support balances the internal force,
  // R = dL/dx there.
  bool any_fixed = false;
  for (const auto& f : scene.fixed_dofs()) any_fixed |= vertices.count(f.control.value) > 0;
  if (any_fixed) {
    const Eigen::VectorXd g = full_gradient(scene, s);
    for (const auto& f : scene.fixed_dofs())
      if (vertices.count(f.control.value))
        r[f.component] += g[assembly::dof_index(f.control, f.component)];
  }
  return r;
}

namespace {

// The request of measure m: its selector resolved on the scene's mesh as its kind asks.
measures::MeasureRequest request_of(const Scene& scene, const assembly::State& s,
                                    const Measure& m, const measures::MeasureKind& kind) {
  using measures::Selection;
  measures::MeasureRequest r{.name = m.name, .component = m.component, .values = m.values};
  switch (kind.selection) {
    case Selection::none:
      break;
    case Selection::region:
      r.reaction = [&scene, &s, &m] { return reaction_force(scene, s, m.where); };
      break;
    case Selection::point:
      r.vertex = select_vertices(scene.mesh(), scene.loops(), m.where).front().value;
      break;
    case Selection::axis:
      if (m.where.kind == RegionSelector::Kind::cylinder)
        r.axis = {.point = m.where.point, .direction = m.where.axis, .radius = m.where.radius};
      break;
    case Selection::loop:
      r.loop = select_loop(scene.mesh(), scene.loops(), m.where);
      break;
  }
  return r;
}

}  // namespace

std::vector<std::pair<std::string, double>> compute_measures(const Scene& scene,
                                                             const assembly::State& s,
                                                             const std::vector<Measure>& ms) {
  std::vector<std::pair<std::string, double>> out;
  if (ms.empty()) return out;
  const std::vector<measures::MeasureKind> kinds = measures::measure_kinds();
  const measures::MeasureInput input(scene.surface(), scene.mesh(), scene.loops(),
                                     scene.reference_limit_positions(),
                                     scene.reference_limit_normals(),
                                     scene.current_parameters()["H0"]);
  for (const auto& m : ms) {
    const measures::MeasureKind* kind = measures::find_measure_kind(kinds, m.type);
    MEMSHELL_ASSERT(kind, "the case model reads only registered measure types");
    const double value = kind->evaluate(input, request_of(scene, s, m, *kind));
    if (!std::isfinite(value))
      throw Error("measure '" + m.name + "' is not finite (" + std::to_string(value) + ")");
    out.emplace_back(m.name, value);
  }
  return out;
}

}  // namespace memshell::scene

#include "memshell/scene/rim_field.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "memshell/assembly/gather_controls.h"
#include "memshell/core/error.h"
#include "memshell/physics/position_penalty.h"
#include "memshell/physics/slope_penalty.h"

namespace memshell::scene {

namespace {
// Calls f(edge index, ElementState) for the given boundary edges at state s.
template <class F>
void for_each_boundary_edge(const assembly::Assembler& A, const assembly::State& s,
                            const std::vector<int>& edges, F&& f) {
  const auto& elems = A.boundary_elements();
  Eigen::MatrixX3d x, X;
  for (int ei : edges) {
    const auto& e = elems[static_cast<std::size_t>(ei)];
    assembly::gather_controls(e, s, x, X);
    f(ei, physics::ElementState{e, x, X, ei});
  }
}
}  // namespace

RimField::RimField(std::vector<AugmentedRim> rims, double h, const assembly::Assembler& assembler)
    : rims_(std::move(rims)), h_(h), assembler_(assembler) {}

RimConditionError RimField::condition_error(const assembly::State& s) const {
  RimConditionError r;
  for (const auto& a : rims_) {
    double slope = 0.0, position = 0.0;
    for_each_boundary_edge(assembler_, s, a.edges, [&](int, const physics::ElementState& es) {
      if (a.slope) {
        slope = std::max(slope, std::abs(a.slope->edge_mismatch(es)));
        r.slope_pointwise = std::max(r.slope_pointwise, a.slope->point_mismatch(es));
      }
      if (a.position) position = std::max(position, a.position->condition_error(es));
    });
    r.slope = std::max(r.slope, slope);
    r.position = std::max(r.position, position);
    r.met = r.met && slope <= a.tolerance && position <= a.tolerance * h_;
  }
  return r;
}

double RimField::error(const assembly::State& s) const {
  const RimConditionError r = condition_error(s);
  return std::max(r.slope, r.position / h_);
}

void RimField::update(const assembly::State& s) {
  for (auto& a : rims_)
    for_each_boundary_edge(assembler_, s, a.edges, [&](int, const physics::ElementState& es) {
      if (a.slope) a.slope->update_multipliers(es);
      if (a.position) a.position->update_multipliers(es);
    });
}

std::vector<physics::QuadratureField> RimField::fields() const {
  std::vector<physics::QuadratureField> l;
  for (const auto& a : rims_) {
    l.push_back(a.position ? a.position->multipliers() : physics::QuadratureField(0.0));
    l.push_back(a.slope ? a.slope->multipliers() : physics::QuadratureField(0.0));
  }
  return l;
}

void RimField::set_fields(const std::vector<physics::QuadratureField>& l) {
  if (l.size() != 2 * rims_.size())
    throw Error("rim multipliers: " + std::to_string(l.size()) + " fields for " +
                std::to_string(rims_.size()) + " augmented rims");
  for (std::size_t i = 0; i < rims_.size(); ++i) {
    if (rims_[i].position) rims_[i].position->set_multipliers(l[2 * i]);
    if (rims_[i].slope) rims_[i].slope->set_multipliers(l[2 * i + 1]);
  }
}

std::vector<double> RimField::values() const {
  std::vector<double> v;
  for (const auto& f : fields())
    for (int e = 0; e < f.element_count(); ++e)
      for (int q = 0; q < f.point_count(e); ++q) v.push_back(f(e, q));
  return v;
}

void RimField::set_values(const std::vector<double>& values) {
  std::vector<physics::QuadratureField> l = fields();
  std::size_t k = 0;
  for (auto& f : l)
    for (int e = 0; e < f.element_count(); ++e)
      for (int q = 0; q < f.point_count(e); ++q) {
        if (k >= values.size()) break;
        f.at(e, q) = values[k++];
      }
  const std::size_t expected = this->values().size();
  if (values.size() != expected)
    throw Error("rim multipliers: " + std::to_string(values.size()) + " values for " +
                std::to_string(expected) + " rim quadrature values");
  set_fields(l);
}

double RimField::max_slope_multiplier() const {
  double m = 0.0;
  for (const auto& a : rims_) {
    if (!a.slope) continue;
    const auto& l = a.slope->multipliers();
    for (int e : a.edges)
      for (int q = 0; q < l.point_count(e); ++q) m = std::max(m, std::abs(l(e, q)));
  }
  return m;
}

}  // namespace memshell::scene

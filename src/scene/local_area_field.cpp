#include "memshell/scene/local_area_field.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "memshell/assembly/gather_controls.h"
#include "memshell/core/error.h"
#include "memshell/physics/local_area.h"
#include "memshell/physics/weak_local_area.h"

namespace memshell::scene {

namespace {
// Calls f(element index, ElementState) for every surface element at state s.
template <class F>
void for_each_surface_element(const assembly::Assembler& A, const assembly::State& s, F&& f) {
  const auto& elems = A.surface_elements();
  Eigen::MatrixX3d x, X;
  for (std::size_t ei = 0; ei < elems.size(); ++ei) {
    const auto& e = elems[ei];
    assembly::gather_controls(e, s, x, X);
    f(static_cast<int>(ei), physics::ElementState{e, x, X, static_cast<int>(ei)});
  }
}

// Calls f(patch index, ElementState) for every node patch of the weak local area term.
template <class F>
void for_each_node_patch(const assembly::Assembler& A, const assembly::State& s, F&& f) {
  const auto& items = A.node_patches();
  Eigen::MatrixX3d x, X;
  for (std::size_t a = 0; a < items.size(); ++a) {
    assembly::gather_controls(items[a], s, x, X);
    f(static_cast<int>(a), physics::ElementState{items[a], x, X, static_cast<int>(a)});
  }
}
}  // namespace

LocalAreaField::LocalAreaField(LocalAreaTerms terms, const ReferenceQuadrature& qp,
                               const assembly::Assembler& assembler)
    : terms_(std::move(terms)), qp_(qp), assembler_(assembler) {}

double LocalAreaField::modulus() const {
  return terms_.pointwise ? terms_.pointwise->modulus() : terms_.weak->modulus();
}

double LocalAreaField::error(const assembly::State& s) const {
  double worst = 0.0;
  if (terms_.weak) {
    for_each_node_patch(assembler_, s, [&](int, const physics::ElementState& es) {
      double g = 0.0, m = 0.0;
      terms_.weak->constraint(es, g, m, nullptr, nullptr);
      worst = std::max(worst, std::abs(g) / m);
    });
    return worst;
  }
  Eigen::VectorXd J;
  for_each_surface_element(assembler_, s, [&](int, const physics::ElementState& es) {
    physics::LocalAreaTerm::area_ratios(es, J);
    worst = std::max(worst, (J.array() - 1.0).abs().maxCoeff());
  });
  return worst;
}

void LocalAreaField::update(const assembly::State& s) {
  if (terms_.weak) {
    for_each_node_patch(assembler_, s, [&](int, const physics::ElementState& es) {
      terms_.weak->update_multiplier(es);
    });
    return;
  }
  for_each_surface_element(assembler_, s, [&](int, const physics::ElementState& es) {
    terms_.pointwise->update_multipliers(es);
  });
}

void LocalAreaField::samples(std::vector<double>& value, std::vector<double>& weight) const {
  value.clear();
  weight.clear();
  if (terms_.weak) {
    const auto& l = terms_.weak->multipliers();
    value.assign(l.data(), l.data() + l.size());
    weight = terms_.node_mass;
    return;
  }
  std::size_t k = 0;
  for (std::size_t e = 0; e < qp_.counts.size(); ++e)
    for (int q = 0; q < qp_.counts[e]; ++q, ++k) {
      value.push_back(terms_.pointwise->multipliers()(static_cast<int>(e), q));
      weight.push_back(qp_.area[k]);
    }
}

double LocalAreaField::mean() const {
  std::vector<double> v, w;
  samples(v, w);
  double sum = 0.0, area = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    sum += w[k] * v[k];
    area += w[k];
  }
  return area > 0.0 ? sum / area : 0.0;
}

double LocalAreaField::spread() const {
  std::vector<double> v, w;
  samples(v, w);
  if (v.empty()) return 0.0;
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}

double LocalAreaField::rms_deviation() const {
  std::vector<double> v, w;
  samples(v, w);
  const double m = mean();
  double sum = 0.0, area = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    sum += w[k] * (v[k] - m) * (v[k] - m);
    area += w[k];
  }
  return area > 0.0 ? std::sqrt(sum / area) : 0.0;
}

std::vector<double> LocalAreaField::values() const {
  std::vector<double> v, w;
  samples(v, w);
  return v;
}

void LocalAreaField::set_values(const std::vector<double>& values) {
  if (terms_.weak) {
    auto& l = terms_.weak->multipliers();
    if (values.size() != static_cast<std::size_t>(l.size()))
      throw Error("local area multipliers: " + std::to_string(values.size()) + " values for " +
                  std::to_string(l.size()) + " nodes");
    for (std::size_t a = 0; a < values.size(); ++a) l[static_cast<Eigen::Index>(a)] = values[a];
    return;
  }
  if (values.size() != qp_.area.size())
    throw Error("local area multipliers: " + std::to_string(values.size()) + " values for " +
                std::to_string(qp_.area.size()) + " quadrature points");
  std::size_t k = 0;
  for (std::size_t e = 0; e < qp_.counts.size(); ++e)
    for (int q = 0; q < qp_.counts[e]; ++q)
      terms_.pointwise->multipliers().at(static_cast<int>(e), q) = values[k++];
}

}  // namespace memshell::scene

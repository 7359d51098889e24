// Shared basis tables per element kind (basis_tables.h).
#include "memshell/discretisation/basis_tables.h"

#include <utility>

#include "memshell/discretisation/element_patch.h"
#include "memshell/discretisation/loop_basis.h"

namespace memshell::discretisation {

Eigen::MatrixXd evaluate_basis(int valence, const Eigen::MatrixX2d& params) {
  const Eigen::Index np = params.rows();
  Eigen::MatrixXd values(patch_size(valence), 6 * np);
  Eigen::MatrixXd out;
  for (Eigen::Index q = 0; q < np; ++q) {
    loop_basis(valence, params(q, 0), params(q, 1), out);
    values.middleCols(6 * q, 6) = out;
  }
  return values;
}

namespace {

BasisTable make_table(int valence, Eigen::MatrixX2d params, std::vector<double> weights) {
  BasisTable t;
  t.values = std::make_shared<const Eigen::MatrixXd>(evaluate_basis(valence, params));
  t.parameters = std::move(params);
  t.weights = std::move(weights);
  return t;
}

}  // namespace

const BasisTable& BasisTables::face(int valence, const TriangleRule& rule, int depth) {
  const Key key{valence, rule.size(), rule.degree, depth};
  auto it = faces_.find(key);
  if (it != faces_.end()) return it->second;
  const TriangleRule r = ring_rule(rule, depth);
  Eigen::MatrixX2d params(r.size(), 2);
  for (int q = 0; q < r.size(); ++q) params.row(q) = r.points[q].transpose();
  return faces_.emplace(key, make_table(valence, std::move(params), r.weights)).first->second;
}

const BasisTable& BasisTables::edge(int valence, int local_edge, const LineRule& rule) {
  const Key key{valence, rule.size(), rule.degree, local_edge};
  auto it = edges_.find(key);
  if (it != edges_.end()) return it->second;
  const Eigen::Vector2d a = corner_parameter(local_edge), b = corner_parameter((local_edge + 1) % 3);
  Eigen::MatrixX2d params(rule.size(), 2);
  for (int q = 0; q < rule.size(); ++q)
    params.row(q) = ((1.0 - rule.points[q]) * a + rule.points[q] * b).transpose();
  return edges_.emplace(key, make_table(valence, std::move(params), rule.weights)).first->second;
}

}  // namespace memshell::discretisation

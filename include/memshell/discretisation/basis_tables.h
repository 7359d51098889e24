#pragma once
// The Loop basis columns of each kind of element, evaluated once and shared by every element
// of that kind (element_basis.h). The columns at a quadrature point depend on the valence n
// of the patch's v0 (loop_basis.h: the patch layout fixes the local ordering), the point's
// parameters and nothing of the face's geometry. The parameters of a face are those of its
// rule, ring_rule(rule, depth) (quadrature.h), so a face's kind is (n, rule, depth); a
// boundary edge's kind is (n, local edge, line rule). At an extraordinary vertex the exact
// evaluation subdivides until regular for each point (k - 1 products with the subdivision
// matrix on ring k, loop_subdivision_matrix.h), so evaluating per kind and not per face also
// removes that work from the set-up.
//
// Built explicitly by its owner (LoopSurface) before any parallel region; the tables it
// hands out are immutable, so elements on every thread read them without locks. The cache
// itself (face(), edge()) is not thread-safe.

#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "memshell/discretisation/quadrature.h"

namespace memshell::discretisation {

/// One kind's quadrature: the shared basis columns with the points and weights they belong to.
struct BasisTable {
  std::shared_ptr<const Eigen::MatrixXd> values;  ///< (n + 6) x 6 nq, columns as ElementBasis
  Eigen::MatrixX2d parameters;                    ///< nq x 2: (xi1, xi2) of each point
  std::vector<double> weights;                    ///< nq
};

class BasisTables {
 public:
  /// The table of faces whose v0 has this valence, at the points of ring_rule(rule, depth)
  /// (depth 0: the rule itself), evaluated on the first request.
  /// @param[in] valence  3 .. max_valence (loop_basis.h)
  /// @param[in] depth    0 .. max_ring_depth
  const BasisTable& face(int valence, const TriangleRule& rule, int depth);
  /// The table of local edge k (corner k to corner k + 1 of the rotated face, parameter
  /// t in [0, 1] of `rule`) of faces whose v0 has this valence.
  const BasisTable& edge(int valence, int local_edge, const LineRule& rule);
  /// Number of tables built so far.
  int size() const { return static_cast<int>(faces_.size() + edges_.size()); }

 private:
  // Keys: (valence, rule points, rule degree, depth or local edge). The rule's size and degree
  // name it among triangle_rule()'s and gauss_legendre()'s.
  using Key = std::tuple<int, int, int, int>;
  std::map<Key, BasisTable> faces_;
  std::map<Key, BasisTable> edges_;
};

/// The basis columns of a patch of valence n at the given parameters, one loop_basis() call
/// per point: (n + 6) x 6 np.
Eigen::MatrixXd evaluate_basis(int valence, const Eigen::MatrixX2d& params);

}  // namespace memshell::discretisation

#pragma once
// A pre-tensioned spring net (rest length 0.7 x reference) on the unit square under a dead
// load normal to it, rim clamped: a smooth, nonlinear (geometrically stiffening) problem
// with a known well-posed equilibrium, shared by the Newton and subspace-Newton tests.

#include <memory>
#include <optional>
#include <vector>

#include "assembly/toy_terms.h"
#include "memshell/assembly/assembler.h"

namespace memshell::solver::test {

struct SpringNet {
  toy::Grid grid;
  toy::SpringTerm springs{1.0, 0.7};
  toy::LoadTerm load{Eigen::Vector3d(0.0, 0.0, -0.02)};
  std::unique_ptr<assembly::Assembler> assembler;
  /// @param n             grid vertices per side
  /// @param extra         more terms (e.g. a barrier)
  /// @param fix_in_plane  also hold the x and y components of every vertex
  explicit SpringNet(int n, std::vector<assembly::TermBinding> extra = {}, bool fix_in_plane = false)
      : grid(toy::make_grid(n, n)) {
    std::vector<assembly::TermBinding> terms{{&springs, std::nullopt}, {&load, std::nullopt}};
    terms.insert(terms.end(), extra.begin(), extra.end());
    std::vector<char> rim(grid.x.rows(), 0);
    for (int v : grid.boundary_vertices) rim[v] = 1;
    std::vector<assembly::FixedDof> fixed;
    for (int v = 0; v < grid.x.rows(); ++v)
      for (int k = 0; k < 3; ++k)
        if (rim[v] || (fix_in_plane && k < 2))
          fixed.push_back({discretisation::ControlId(v), k, grid.x(v, k)});
    assembler = std::make_unique<assembly::Assembler>(
        static_cast<int>(grid.x.rows()), grid.triangles,
        std::vector<discretisation::ElementBasis>{}, terms, fixed);
  }
};

}  // namespace memshell::solver::test

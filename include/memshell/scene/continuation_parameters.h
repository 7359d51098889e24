#pragma once
// The numbers of a case that a continuation may change, one entry each: its name, how it is
// read from a case, how it is applied to the scene's terms, and how it is compared along a
// path (scene_parameters.h: every entry moves linearly between two steps; `scalar` entries
// are compared together, relative to the largest of them, a `list` on its own). The entries
// are the one list of continuation_parameters(): a new continuation parameter is an entry
// there (src/scene/continuation_parameters.cpp) and its test.

#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/assembler.h"
#include "memshell/scene/case.h"
#include "memshell/scene/load_terms.h"
#include "memshell/scene/membrane_terms.h"
#include "memshell/scene/rim_terms.h"
#include "memshell/scene/scene_context.h"

namespace memshell::scene {

/// What an entry reads besides the case: the scene's numbers that are not the case's.
struct ParameterSources {
  /// H0 (1/nm) of case c at every surface quadrature point (flat, element by element).
  std::vector<double> H0;
  double initial_area = 0.0;    ///< nm^2 of the reference limit surface
  double initial_volume = 0.0;  ///< nm^3 (closed surfaces)
};

/// What an entry sets: the scene's handles to the terms a continuation changes.
struct ParameterTargets {
  const Case& built;  ///< the case the scene was built from (loads, fixed values)
  const ReferenceQuadrature& qp;
  MembraneTerms& membrane;
  FrameTension& frame_tension;
  RimTerms& rims;
  LoadTerms& loads;
  assembly::Assembler& assembler;
  const std::vector<assembly::FixedDof>& fixed;
  const Eigen::MatrixX3d& X0;  ///< initial control points (nm)
  int area_constraint = -1;
  int volume_constraint = -1;
};

struct ContinuationParameter {
  const char* name;  ///< e.g. "pressure": for messages and tests
  /// One number, compared with the other scalars (kB, tension, ...), or a list (a field or
  /// one number per entry), compared on its own.
  bool scalar = true;
  std::vector<double> (*read)(const Case& c, const ParameterSources& s) = nullptr;
  void (*apply)(const std::vector<double>& values, ParameterTargets& t) = nullptr;
};

/// Every entry, in the order of SceneParameters::values.
std::vector<ContinuationParameter> continuation_parameters();

}  // namespace memshell::scene

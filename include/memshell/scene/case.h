#pragma once
// The scene reads the case model (memshell::model, model/case.h) under its own namespace:
// these declarations let scene code name Case, Load, ... without qualification.

#include "memshell/model/case.h"

namespace memshell::scene {

using model::BoundaryCondition;
using model::Case;
using model::Constraints;
using model::Continuation;
using model::H0Field;
using model::Load;
using model::Material;
using model::Measure;
using model::MeshSpec;
using model::OutputSettings;
using model::RegionSelector;
using model::SolverSettings;
using model::Stabilisation;
using model::region_contains;
using model::to_string;

}  // namespace memshell::scene

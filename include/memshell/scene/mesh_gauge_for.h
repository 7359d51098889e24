#pragma once
// The mesh gauge of a scene whose in-plane scheme (Scene::update) resolved to the gauge: one
// place that builds it, for the driver and for code that drives a Scene and a NewtonSolver
// by hand, so both solve the same problem (docs/solver.md "The mesh gauge").

#include <memory>

#include "memshell/assembly/mesh_gauge.h"
#include "memshell/scene/scene.h"

namespace memshell::scene {

/// The gauge at the scene's initial state with the default weights, or null when
/// scene.update() is not SolverSettings::Update::gauge (the stabilisation or the normal
/// update places the points then). The scene must outlive it.
std::unique_ptr<assembly::MeshGauge> make_mesh_gauge(const Scene& scene);

}  // namespace memshell::scene

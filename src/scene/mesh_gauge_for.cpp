#include "memshell/scene/mesh_gauge_for.h"

namespace memshell::scene {

std::unique_ptr<assembly::MeshGauge> make_mesh_gauge(const Scene& scene) {
  if (scene.update() != model::SolverSettings::Update::gauge) return nullptr;
  const auto& control = scene.surface().control_mesh();
  return std::make_unique<assembly::MeshGauge>(control, scene.assembler(),
                                               scene.initial_state().x,
                                               assembly::MeshGauge::default_weights(control));
}

}  // namespace memshell::scene

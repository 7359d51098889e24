#pragma once
// A Scene built from a case file's text (for tests that drive Newton on it directly).

#include <memory>
#include <string>
#include <vector>

#include "memshell/core/log.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/scene.h"

namespace memshell::scene::testing {

struct SceneFromText {
  LoadedCase loaded;
  mesh::TriangleMesh mesh;
  std::unique_ptr<Scene> scene;
  /// @param[in] name  the case's file name in messages
  SceneFromText(const std::string& text, const std::string& name)
      : loaded(load_case_from_string(text, name)),
        mesh(build_case_mesh(loaded.model, Log())),
        scene(std::make_unique<Scene>(loaded.model, mesh, std::vector<Case>{loaded.model},
                                      Log())) {}
};

}  // namespace memshell::scene::testing

#pragma once
// The checkpointer: out_dir/checkpoint.bin after every converged step (scene/checkpoint.h:
// the state, the records, the multiplier fields) and, for --resume, the checkpoint of the
// earlier run, refused before any work if it comes from another case or does not fit the
// scene.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "memshell/assembly/state.h"
#include "memshell/model/case_file.h"
#include "memshell/output/run_writer.h"
#include "memshell/scene/checkpoint.h"
#include "memshell/scene/scene.h"

namespace memshell::driver {

class Checkpointer {
 public:
  /// loaded: the case of this run (its overridden table is what a checkpoint must match).
  Checkpointer(const model::LoadedCase& loaded, std::filesystem::path out_dir);

  /// The checkpoint in resume_dir ("" = fresh start: nothing).
  /// @throws InputError  another case, more steps than the case, or a corrupt file
  std::optional<scene::Checkpoint> read(const std::filesystem::path& resume_dir) const;
  /// Check that `checkpoint` fits `scene` and give the scene its multiplier fields.
  /// @throws InputError  naming the checkpoint file
  static void restore(scene::Scene& scene, const scene::Checkpoint& checkpoint,
                      const std::filesystem::path& file);
  /// The checkpoint after `next_step` converged steps.
  void write(std::size_t next_step, const assembly::State& state,
             const output::RunSummary& summary, const scene::Scene& scene) const;
  /// A checkpoint as it is (a resumed run's directory is complete from the start).
  void write(const scene::Checkpoint& checkpoint) const;

 private:
  const model::LoadedCase& loaded_;
  std::filesystem::path out_dir_;
  std::string case_text_;
};

}  // namespace memshell::driver

#pragma once
// The step writer: what a converged step leaves in the run directory besides its history
// row: steps/step_NNNN.vtp (every output.every-th step and the last; fields displacement,
// H, K, H0, normal and the stability modes), result.pvd listing them, and the final mesh in
// the formats asked. A resumed run carries the earlier steps' files over (hard links where
// the file system allows), so its directory is complete from the start.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/state.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/model/case.h"
#include "memshell/output/run_writer.h"
#include "memshell/output/vtk_writer.h"
#include "memshell/scene/scene.h"
#include "memshell/scene/step_stability.h"

namespace memshell::driver {

class StepWriter {
 public:
  /// X0: the start, the reference of the displacement field (also when resuming).
  StepWriter(scene::Scene& scene, const model::Case& c, std::filesystem::path out_dir,
             const Eigen::MatrixX3d& X0);
  /// Whether step i (the last one or not) gets a .vtp.
  bool writes_vtp(std::size_t i, bool last) const;
  /// The files of the first `steps` steps of the run in `from` (resume), and result.pvd.
  void carry_over_steps(const std::filesystem::path& from, std::size_t steps);
  /// The final meshes of the run in `from` (a resumed run that had converged already).
  void carry_over_final(const std::filesystem::path& from);
  /// The step's .vtp (if writes_vtp), result.pvd, and on the last step the final meshes.
  /// @param[in] index  the record's index (the file name); time: its time in the series
  void write(std::size_t i, const assembly::State& state,
             const std::optional<scene::StateStability>& stability, int index, double time,
             bool last);

 private:
  std::vector<output::VtkField> fields(const discretisation::LimitMesh& lm,
                                       const assembly::State& state,
                                       const std::optional<scene::StateStability>& stability);

  scene::Scene& scene_;
  const model::Case& c_;
  std::filesystem::path out_dir_;
  int splits_ = 1;
  discretisation::LimitMesh reference_;
  std::vector<std::pair<double, std::string>> pvd_;
};

/// summary.json and history.csv (atomic writes), wall time since t0 into the summary first.
void write_summary(const std::filesystem::path& out_dir, output::RunSummary& summary,
                   double wall_time_s);

/// A file of the resumed run directory into the new one: a hard link where the file system
/// allows (no copy of large .vtp files), else a copy; a missing file is left missing.
void carry_over(const std::filesystem::path& from_dir, const std::filesystem::path& to_dir,
                const std::string& name);

}  // namespace memshell::driver

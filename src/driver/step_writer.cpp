// The step writer (step_writer.h).
#include "memshell/driver/step_writer.h"

#include <algorithm>
#include <cstdio>
#include <system_error>

#include "memshell/core/error.h"
#include "memshell/mesh/io/write_mesh.h"
#include "memshell/solver/eigen_analysis.h"

namespace memshell::driver {

namespace fs = std::filesystem;

namespace {

bool wants_field(const model::OutputSettings& o, const std::string& name) {
  if (o.fields.empty()) return true;
  for (const auto& f : o.fields)
    if (f == name) return true;
  return false;
}

std::string step_file(int index) {
  char name[64];
  std::snprintf(name, sizeof name, "steps/step_%04d.vtp", index);
  return name;
}

}  // namespace

void carry_over(const fs::path& from_dir, const fs::path& to_dir, const std::string& name) {
  const fs::path from = from_dir / name, to = to_dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(from, ec) || fs::equivalent(from_dir, to_dir, ec)) return;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw Error("cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
}

void write_summary(const fs::path& out_dir, output::RunSummary& summary, double wall_time_s) {
  summary.wall_time_s = wall_time_s;
  if (out_dir.empty()) return;  // (a process that writes nothing: RunSettings::out_dir)
  output::write_summary(out_dir / "summary.json", summary);
  output::write_history(out_dir / "history.csv", summary.steps);
}

StepWriter::StepWriter(scene::Scene& scene, const model::Case& c, fs::path out_dir,
                       const Eigen::MatrixX3d& X0)
    : scene_(scene), c_(c), out_dir_(std::move(out_dir)), splits_(std::max(1, c.output.refine)) {
  if (out_dir_.empty()) return;  // writes nothing (RunSettings::out_dir)
  reference_ = scene_.surface_at(X0).limit_mesh(splits_);
  fs::create_directories(out_dir_ / "steps");
}

bool StepWriter::writes_vtp(std::size_t i, bool last) const {
  return last || i % static_cast<std::size_t>(std::max(1, c_.output.every)) == 0;
}

void StepWriter::carry_over_steps(const fs::path& from, std::size_t steps) {
  if (out_dir_.empty()) return;
  const std::size_t n_steps = c_.continuation.values.size();
  for (std::size_t k = 0; k < steps; ++k)
    if (writes_vtp(k, k + 1 == n_steps)) {
      const std::string name = step_file(static_cast<int>(k));
      pvd_.emplace_back(c_.continuation.values[k], name);
      carry_over(from, out_dir_, name);
    }
  output::write_pvd(out_dir_ / "result.pvd", pvd_);
}

void StepWriter::carry_over_final(const fs::path& from) {
  if (out_dir_.empty()) return;
  for (const auto& format : c_.output.formats) carry_over(from, out_dir_, "final." + format);
}

std::vector<output::VtkField> StepWriter::fields(
    const discretisation::LimitMesh& lm, const assembly::State& state,
    const std::optional<scene::StateStability>& stability) {
  const std::size_t n_display = reference_.mesh.vertex_count();
  std::vector<output::VtkField> fields;
  if (wants_field(c_.output, "displacement")) {
    output::VtkField f{"displacement", 3, {}};
    for (std::size_t v = 0; v < n_display; ++v) {
      const auto id = lm.mesh.vertex(v);
      const Eigen::Vector3d u = lm.mesh.positions[id] - reference_.mesh.positions[id];
      f.values.insert(f.values.end(), {u.x(), u.y(), u.z()});
    }
    fields.push_back(std::move(f));
  }
  if (wants_field(c_.output, "H"))
    fields.push_back({"H", 1, std::vector<double>(lm.H.data(), lm.H.data() + lm.H.size())});
  if (wants_field(c_.output, "K"))
    fields.push_back({"K", 1, std::vector<double>(lm.K.data(), lm.K.data() + lm.K.size())});
  // H0 over the reference display points for the step written (the field may be ramped:
  // coat radius, H0 inside).
  if (scene_.has_H0() && wants_field(c_.output, "H0"))
    fields.push_back({"H0", 1, scene_.H0_at(reference_.mesh.positions.raw())});
  if (wants_field(c_.output, "normal")) {
    output::VtkField f{"normal", 3, {}};
    for (Eigen::Index v = 0; v < lm.normals.rows(); ++v)
      f.values.insert(f.values.end(), {lm.normals(v, 0), lm.normals(v, 1), lm.normals(v, 2)});
    fields.push_back(std::move(f));
  }
  if (c_.output.modes && stability && stability->pairs.ok) {
    // Mode k on the limit surface: the limit positions are linear in the control points, so
    // limit(x + U_k) - limit(x) is the mode's displacement; scaled to largest |component| 1.
    for (Eigen::Index k = 0; k < stability->pairs.vectors.cols(); ++k) {
      const Eigen::MatrixX3d u =
          solver::mode_displacement(scene_.assembler(), stability->pairs.vectors.col(k));
      const discretisation::LimitMesh lk = scene_.surface_at(state.x + u).limit_mesh(splits_);
      output::VtkField f{"mode_" + std::to_string(k), 3, {}};
      double umax = 0.0;
      for (std::size_t v = 0; v < n_display; ++v) {
        const auto id = lk.mesh.vertex(v);
        const Eigen::Vector3d d = lk.mesh.positions[id] - lm.mesh.positions[id];
        umax = std::max(umax, d.cwiseAbs().maxCoeff());
        f.values.insert(f.values.end(), {d.x(), d.y(), d.z()});
      }
      if (umax > 0.0)
        for (double& x : f.values) x /= umax;
      fields.push_back(std::move(f));
    }
    scene_.surface_at(state.x);  // the cached surface back at the state
  }
  return fields;
}

void StepWriter::write(std::size_t i, const assembly::State& state,
                       const std::optional<scene::StateStability>& stability, int index,
                       double time, bool last) {
  if (out_dir_.empty() || !writes_vtp(i, last)) return;
  const discretisation::LimitMesh lm = scene_.surface_at(state.x).limit_mesh(splits_);
  const std::string name = step_file(index);
  output::write_vtp(out_dir_ / name, lm.mesh, fields(lm, state, stability));
  pvd_.emplace_back(time, name);
  output::write_pvd(out_dir_ / "result.pvd", pvd_);
  if (last)
    for (const auto& format : c_.output.formats)
      mesh::io::write_mesh((out_dir_ / ("final." + format)).string(), lm.mesh);
}

}  // namespace memshell::driver

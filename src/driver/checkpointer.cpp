// The checkpointer (checkpointer.h).
#include "memshell/driver/checkpointer.h"

#include <exception>
#include <sstream>

#include "memshell/core/error.h"

namespace memshell::driver {

namespace fs = std::filesystem;

namespace {

std::string table_text(const toml::table& t) {
  std::ostringstream os;
  os << t;
  return os.str();
}

std::string node_text(const toml::node& n) {
  std::ostringstream os;
  os << toml::node_view<const toml::node>{&n};
  return os.str();
}

// First dotted key whose value differs between two case tables ("" if none found).
std::string first_difference(const toml::table& a, const toml::table& b, const std::string& at) {
  auto check = [&](const toml::table& x, const toml::table& y) -> std::string {
    for (const auto& [k, node] : x) {
      const std::string key = at.empty() ? std::string(k.str()) : at + "." + std::string(k.str());
      const toml::node* other = y.get(k.str());
      if (other == nullptr) return key;
      if (node.is_table() && other->is_table()) {
        const std::string d = first_difference(*node.as_table(), *other->as_table(), key);
        if (!d.empty()) return d;
      } else if (node_text(node) != node_text(*other)) {
        return key;
      }
    }
    return {};
  };
  std::string d = check(a, b);
  return d.empty() ? check(b, a) : d;
}

}  // namespace

Checkpointer::Checkpointer(const model::LoadedCase& loaded, fs::path out_dir)
    : loaded_(loaded), out_dir_(std::move(out_dir)), case_text_(table_text(loaded.table)) {}

std::optional<scene::Checkpoint> Checkpointer::read(const fs::path& resume_dir) const {
  if (resume_dir.empty()) return std::nullopt;
  const fs::path file = resume_dir / scene::kCheckpointFile;
  scene::Checkpoint resume = scene::read_checkpoint(file);
  if (resume.case_text != case_text_) {
    std::string key;
    try {
      key = first_difference(loaded_.table, toml::parse(resume.case_text), "");
    } catch (const std::exception&) {
    }
    throw InputError("case changed since the checkpoint was written" +
                         (key.empty() ? std::string() : " (" + key + " differs)") +
                         "; resume with the same case and --set arguments",
                     file.string(), key.empty() ? "--resume" : key);
  }
  if (resume.next_step > loaded_.model.continuation.values.size())
    throw InputError("checkpoint has more steps than the case", file.string(), "--resume");
  return resume;
}

namespace {
/// A multiplier field's values for the checkpoint (empty where the scene has none).
std::vector<double> values_of(const scene::AugmentedField* field) {
  return field ? field->values() : std::vector<double>{};
}
}  // namespace

void Checkpointer::restore(scene::Scene& scene, const scene::Checkpoint& checkpoint,
                           const fs::path& file) {
  const auto controls = static_cast<Eigen::Index>(scene.surface().control_count());
  const std::size_t local_area_points = values_of(scene.local_area_field()).size();
  if (checkpoint.state.x.rows() != controls ||
      checkpoint.state.multipliers.size() != scene.assembler().constraint_count() ||
      checkpoint.local_area_multipliers.size() != local_area_points ||
      checkpoint.rim_multipliers.size() != values_of(scene.rim_field()).size())
    throw InputError("checkpoint state does not fit the scene of this case", file.string(),
                     "--resume");
  // Local area and augmented rims: continue with the converged multiplier fields.
  if (local_area_points > 0)
    scene.local_area_field()->set_values(checkpoint.local_area_multipliers);
  if (scene.has_rim_multipliers()) scene.rim_field()->set_values(checkpoint.rim_multipliers);
}

void Checkpointer::write(std::size_t next_step, const assembly::State& state,
                         const output::RunSummary& summary, const scene::Scene& scene) const {
  write(scene::Checkpoint{case_text_, next_step, state, summary.steps, summary.critical_points,
                          values_of(scene.local_area_field()), values_of(scene.rim_field())});
}

void Checkpointer::write(const scene::Checkpoint& checkpoint) const {
  if (out_dir_.empty()) return;  // writes nothing (RunSettings::out_dir)
  scene::write_checkpoint(out_dir_ / scene::kCheckpointFile, checkpoint);
}

}  // namespace memshell::driver

// libFuzzer target: TOML text -> validated case model (model::load_case_from_string, then
// the case of the first and the last continuation step, as a run builds them). Bad text
// must end in memshell::InputError; anything else (another exception, a crash, a sanitizer
// report, a hang, unbounded memory) is a finding. tools/fuzz builds and runs it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "memshell/core/error.h"
#include "memshell/model/case_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // The file name resolves mesh.file against the working directory, as a case file
    // there would.
    const memshell::model::LoadedCase loaded =
        memshell::model::load_case_from_string(text, "fuzz.toml");
    const std::size_t steps = loaded.model.continuation.values.size();
    if (steps > 0) {
      (void)memshell::model::case_at_step(loaded, 0);
      (void)memshell::model::case_at_step(loaded, steps - 1);
    }
  } catch (const memshell::InputError&) {
  }
  return 0;
}

// libFuzzer target: the bytes of a mesh file -> TriangleMesh or MeshError/InputError
// (mesh::io::import_mesh, as `memshell mesh info` reads a file). The readers take a path
// (assimp opens the file itself), so each input is written to a file with the extension
// MEMSHELL_FUZZ_EXTENSION (".obj", ".stl", ".off", ".ply": one target per format, so each
// format's seeds stay with its reader). Any other exception, a crash, a sanitizer report,
// a hang or unbounded memory is a finding. tools/fuzz builds and runs it.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/mesh/io/read_mesh.h"

#ifndef MEMSHELL_FUZZ_EXTENSION
#error "MEMSHELL_FUZZ_EXTENSION (e.g. \".obj\") must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  // One file per process: libFuzzer's -jobs/-workers run several processes at once.
  const fs::path path = fs::temp_directory_path() /
                        ("memshell-fuzz-" + std::to_string(::getpid()) + MEMSHELL_FUZZ_EXTENSION);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)memshell::mesh::io::import_mesh(path.string(), memshell::Log());
  } catch (const memshell::MeshError&) {
  } catch (const memshell::InputError&) {
  }
  std::error_code ec;
  fs::remove(path, ec);
  return 0;
}

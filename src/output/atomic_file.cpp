// Temp file "<name>.tmp.<pid>.<nonce>" beside the target, then std::filesystem::rename.
// The nonce comes from std::random_device (no global counter), so that two
// threads or processes writing the same target never share a temp file.

#include "memshell/output/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "memshell/core/error.h"

namespace memshell::output {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(path.string() + ": cannot write: directory " + dir.string() + " does not exist");
  std::ostringstream name;
  name << "." << path.filename().string() << ".tmp." << ::getpid() << "." << std::hex
       << std::random_device{}();
  const fs::path temp = dir / name.str();
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path.string() + ": cannot create temporary file " + temp.string());
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temp, ec);
      throw Error(path.string() + ": write failed (disk full?)");
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw Error(path.string() + ": cannot replace file: " + ec.message());
  }
}

}  // namespace memshell::output

#pragma once
// Atomic file replacement (docs/design.md: "Files are written atomically (temp + rename)"):
// readers such as ParaView or a plotting script polling history.csv see either the old
// file or the complete new one, never a half-written file.

#include <filesystem>
#include <string_view>

namespace memshell::output {

/// Writes contents to a temporary file in path's directory, flushes it, and renames it
/// over path (rename within one directory is atomic on POSIX). The directory must exist.
/// On failure the temporary file is removed and memshell::Error names path.
/// @param[in] path      target file
/// @param[in] contents  bytes to write
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace memshell::output

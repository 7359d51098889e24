#pragma once
// Restart files of `memshell run CASE --resume DIR`: run_case writes
// DIR/checkpoint.bin after every converged continuation step (atomically, output/atomic_file.h),
// and a resumed run continues at the next step from exactly that state.
//
// Format (version 5; native byte order, doubles as IEEE 754 binary64; u64/i32 fixed width):
//   8 bytes magic "MSHCKPT\0", u32 version, u64 body size (the bytes up to the checksum),
// then the body:
//   string case_text            (u64 length + bytes: the overridden case table as TOML text;
//                                a resume with a different case is refused),
//   u64 next_step               (continuation steps converged so far = index of the next),
//   matrix x, matrix X          (u64 rows, u64 cols, rows*cols doubles, column-major),
//   vector multipliers          (u64 n, n doubles),
//   u64 n_records, per record:  i32 step, f64 parameter, f64 bending/gaussian/tension/
//                               constraint/total, f64 area, opt volume, f64 residual,
//                               i32 newton_iterations, opt<i32> negative_eigenvalues,
//                               opt min_eigenvalue, u64 n + n f64 smallest_eigenvalues,
//                               u64 n_measures x (string name, f64 value)
//                               (opt = u8 flag, then the value if the flag is 1),
//   u64 n_critical, per point:  i32 step, f64 parameter, string type, f64 eigenvalue,
//                               i32 index, f64 cosine, u8 located,
//   vector local_area_multipliers (u64 n, n doubles: the local-area multiplier field at the
//                               surface quadrature points, flat; n = 0 without local area),
//   vector rim_multipliers      (u64 n, n doubles: the augmented rims' multiplier fields,
//                               RimField::values; n = 0 without them),
// and last a u32 CRC-32 (IEEE 802.3, as zlib's crc32) of every byte before it.
// Only version 5 is read (earlier versions had no checksum). A file whose size differs from
// the header's (checked before the body is read), whose checksum does not match, which is
// not a regular file, or whose state holds a non-finite number is refused as a "corrupt
// checkpoint" naming it.
// The stabilisation reference needs no field of its own: with the "previous_step" reference
// it is the converged x (run_case re-references after every step), with "initial" the start.
// Every size is also checked against the remaining bytes on read.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/assembly/state.h"
#include "memshell/output/run_writer.h"

namespace memshell::scene {

struct Checkpoint {
  std::string case_text;                   ///< overridden case table, TOML text
  std::size_t next_step = 0;               ///< converged continuation steps so far
  assembly::State state;                   ///< state after the last converged step
  std::vector<output::StepRecord> records; ///< the steps written so far (summary.json)
  std::vector<output::CriticalPointRecord> critical_points;  ///< found so far
  /// constraints.area = "local": the multiplier field (pN/nm) at the surface quadrature
  /// points, flat (LocalAreaField::values); empty otherwise.
  std::vector<double> local_area_multipliers;
  /// boundary.N.enforcement = "augmented": the rim multipliers, flat
  /// (RimField::values); empty otherwise.
  std::vector<double> rim_multipliers;
};

/// The file name inside a run directory.
inline constexpr const char* kCheckpointFile = "checkpoint.bin";

/// Serialise to the version-5 byte format above.
std::string checkpoint_bytes(const Checkpoint& c);
/// Parse the version-5 byte format. @param[in] file  names the source in errors
/// @throws InputError "corrupt checkpoint" naming file if the magic, version, a size or the
///         checksum is wrong, or a state value is not finite
Checkpoint parse_checkpoint(const std::string& bytes, const std::string& file);

/// Write atomically (temp + rename). @throws Error naming the file on I/O failure.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);
/// Read and parse, reading no more than the header announces and the file holds.
/// @throws InputError naming the file if it is missing, not a regular file, truncated or corrupt
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace memshell::scene

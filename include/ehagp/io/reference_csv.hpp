#pragma once
// The file of trajectory.kind = "csv": header t,xd (s, m), or
// t,xd,xd_dot,xd_ddot,xd_dddot (s, m, m/s, m/s^2, m/s^3: the names of log.csv,
// whose columns these are), then one row per sample, t strictly increasing.
// Without the derivative columns they are estimated as sampled_reference.hpp
// describes (trajectory.smoothing_s).

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "ehagp/control/sampled_reference.hpp"
#include "ehagp/control/trajectory.hpp"

namespace ehagp {

// Most data rows (each holds about 100 B in memory: 100 MB).
inline constexpr std::size_t kMaxReferenceRows = 1'000'000;
// Most knots of the interpolation (one every smoothing_s / 2; 4 values each: 32 MB).
inline constexpr std::size_t kMaxReferenceKnots = 1'000'000;

// Reads and interpolates the file. InputError naming path:line for what is not a
// regular readable file, an empty file, another header, a row of the wrong length,
// a cell that is not a finite number, t not strictly increasing, too many rows;
// naming the path for too few rows (2, or 4 without derivatives); a FIFO or a
// device is refused before it is opened. The messages never quote the file's
// text (line number and what was expected). FieldError (trajectory.smoothing_s)
// for a window too narrow for the file's rate, or one that needs more than
// kMaxReferenceKnots knots. Allocates.
std::shared_ptr<const SampledReference> read_reference_csv(const std::string& path, double smoothing_s);

// The scenario loader's step for kind = "csv": trajectory.file made absolute (a
// relative path taken from base_dir, the scenario file's folder, or the working
// directory for an empty base_dir), then read into trajectory.samples unless they
// already hold that file with this smoothing_s. Nothing for other kinds, or an empty file.
// Throws as read_reference_csv.
void load_reference_file(TrajectoryParams& trajectory, const std::filesystem::path& base_dir);

}  // namespace ehagp

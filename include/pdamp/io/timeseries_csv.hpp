#pragma once
// timeseries.csv (docs/interface.md, "Outputs"): a header line, then one row an output interval
// from the impact on. Columns: t_s, w_center_m, v_center_m_s, impactor_height_m,
// impactor_speed_m_s, container_w_m, particle_kinetic_j, impact_force_n (the ball's normal
// contact force on the plate, >= 0; a file without it reads as 0), then q1, q2, ... (the modal
// coordinates of the modal model's lowest modes). Numbers are written in their shortest
// round-trip form, so a file read back gives the doubles that were written.

#include <filesystem>
#include <string>
#include <string_view>

#include "pdamp/sim/impact_run.hpp"

namespace pdamp {

[[nodiscard]] std::string timeseries_csv(const RunSeries& series);

/// Writes the file atomically.
void write_timeseries_csv(const std::filesystem::path& path, const RunSeries& series);

/// Reads a timeseries.csv back (the columns it knows; modal columns too). InputError naming the
/// file and line for a malformed file.
[[nodiscard]] RunSeries read_timeseries_csv(const std::filesystem::path& path);

/// The same from the file's text; `name` stands for the file in messages.
[[nodiscard]] RunSeries parse_timeseries_csv(std::string_view text, const std::string& name);

}  // namespace pdamp

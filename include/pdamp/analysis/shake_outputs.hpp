#pragma once
// The results folder of `pdamp shake` (sim/shake_run.hpp):
//
//   shake.csv           one row per point and seed: the drive, M' and M'' (kg and over the
//                       bed's mass M_p), the loss factor, the energy dissipated per cycle both
//                       ways and their relative difference, the flight fraction, the step
//   shake_summary.csv   one row per point (frequency, Gamma): n, n_failed, and per quantity
//                       its mean over the seeds, sd, sem and the 95 % Student-t interval
//   shake_waveform.csv  the drive force averaged over the measured cycles, per phase bin
//   shake.json          how it was made (config, beds, step, times), the status, the
//                       definitions of M*, eta and the flight fraction
//
// Each file is written atomically; a run with failed points still writes all four, the
// failures as rows with their status and error.
//
//     ShakeFiles files = write_shake_outputs("results/fig8b-shake", config, run_shake(config));

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "pdamp/config/case_config.hpp"
#include "pdamp/sim/shake_run.hpp"

namespace pdamp {

[[nodiscard]] std::string shake_csv_text(const ShakeRunResult& result);
[[nodiscard]] std::string shake_summary_csv_text(const ShakeRunResult& result);
[[nodiscard]] std::string shake_waveform_csv_text(const ShakeRunResult& result);
[[nodiscard]] nlohmann::json shake_summary_json(const CaseConfig& config,
                                                const ShakeRunResult& result);

struct ShakeFiles {
    std::filesystem::path csv, summary, waveform, json;
};

ShakeFiles write_shake_outputs(const std::filesystem::path& folder, const CaseConfig& config,
                               const ShakeRunResult& result);

}  // namespace pdamp

#include "pdamp/analysis/shake_outputs.hpp"

#include <cmath>
#include <functional>
#include <vector>

#include <fmt/format.h>

#include "pdamp/analysis/sample_statistics.hpp"
#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/io/modes_output.hpp"

namespace pdamp {
namespace {

std::string number(Real value) {
    return std::isfinite(value) ? fmt::format("{:.12g}", value) : std::string("nan");
}

/// A quoted CSV cell (RFC 4180) for free text.
std::string text_cell(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return out + "\"";
}

/// The per-seed quantities of shake.csv that shake_summary.csv summarises, in column order.
struct Quantity {
    const char* name;
    std::function<Real(const ShakeMeasurement&)> value;
};

const std::vector<Quantity>& quantities() {
    static const std::vector<Quantity> list{
        {"apparent_mass_real_over_mp",
         [](const ShakeMeasurement& m) { return m.apparent_mass_kg.real() / m.particle_mass_kg; }},
        {"apparent_mass_imag_over_mp",
         [](const ShakeMeasurement& m) { return m.apparent_mass_kg.imag() / m.particle_mass_kg; }},
        {"apparent_mass_real_kg",
         [](const ShakeMeasurement& m) { return m.apparent_mass_kg.real(); }},
        {"apparent_mass_imag_kg",
         [](const ShakeMeasurement& m) { return m.apparent_mass_kg.imag(); }},
        {"loss_factor", [](const ShakeMeasurement& m) { return m.loss_factor(); }},
        {"loss_tangent", [](const ShakeMeasurement& m) { return m.loss_tangent(); }},
        {"dissipated_per_cycle_j", [](const ShakeMeasurement& m) { return m.dissipated_drive_j; }},
        {"dissipated_per_cycle_ledger_j",
         [](const ShakeMeasurement& m) { return m.dissipated_ledger_j; }},
        {"drive_ledger_relative_difference",
         [](const ShakeMeasurement& m) { return m.drive_ledger_relative_difference(); }},
        {"energy_balance_relative_error",
         [](const ShakeMeasurement& m) { return m.energy_balance_relative_error(); }},
        {"flight_fraction", [](const ShakeMeasurement& m) { return m.flight_fraction; }},
        {"mechanical_change_j", [](const ShakeMeasurement& m) { return m.mechanical_change_j; }},
        {"ledger_residual_j", [](const ShakeMeasurement& m) { return m.ledger_residual_j; }},
    };
    return list;
}

Real amplitude_m(Real frequency_hz, Real gamma) {
    const Real omega = 2.0 * pi * frequency_hz;
    return gamma * standard_gravity / (omega * omega);
}

}  // namespace

std::string shake_csv_text(const ShakeRunResult& result) {
    std::string out = "frequency_hz,gamma,seed,amplitude_m";
    for (const Quantity& q : quantities()) {
        out += std::string(",") + q.name;
    }
    out +=
        ",particle_count,particle_mass_total_kg,dt_s,steps_per_cycle,cycles,discard_cycles,"
        "wall_time_s,status,error\n";
    for (const ShakeRow& row : result.rows) {
        out += fmt::format("{},{},{},{}", number(row.frequency_hz), number(row.gamma), row.seed,
                           number(amplitude_m(row.frequency_hz, row.gamma)));
        const ShakeMeasurement* m = row.measurement ? &*row.measurement : nullptr;
        for (const Quantity& q : quantities()) {
            out += "," + (m ? number(q.value(*m)) : std::string());
        }
        out += fmt::format(",{},{},{},{},{},{},{},{},{}\n", result.particle_count,
                           number(bed_mass_kg(result)), m ? number(m->dt_s) : "",
                           m ? std::to_string(m->steps_per_cycle) : "",
                           m ? std::to_string(m->cycles) : "",
                           m ? std::to_string(m->discard_cycles) : "", number(row.wall_time_s),
                           to_string(row.status), row.error.empty() ? "" : text_cell(row.error));
    }
    return out;
}

std::string shake_summary_csv_text(const ShakeRunResult& result) {
    std::string out = "frequency_hz,gamma,amplitude_m,n,n_failed";
    for (const Quantity& q : quantities()) {
        for (const char* suffix : {"_mean", "_sd", "_sem", "_ci95_low", "_ci95_high"}) {
            out += std::string(",") + q.name + suffix;
        }
    }
    out += "\n";
    // Rows are grouped by point, the seeds of a point consecutive (shake_run.hpp).
    for (std::size_t begin = 0; begin < result.rows.size();) {
        const ShakeRow& first = result.rows[begin];
        std::size_t end = begin;
        std::vector<const ShakeMeasurement*> completed;
        while (end < result.rows.size() && result.rows[end].frequency_hz == first.frequency_hz &&
               result.rows[end].gamma == first.gamma) {
            if (result.rows[end].measurement) {
                completed.push_back(&*result.rows[end].measurement);
            }
            ++end;
        }
        out += fmt::format("{},{},{},{},{}", number(first.frequency_hz), number(first.gamma),
                           number(amplitude_m(first.frequency_hz, first.gamma)), completed.size(),
                           end - begin - completed.size());
        for (const Quantity& q : quantities()) {
            std::vector<Real> values;
            for (const ShakeMeasurement* m : completed) {
                values.push_back(q.value(*m));
            }
            const SampleSummary s = summarize(values, 0.95);
            out += fmt::format(",{},{},{},{},{}", number(s.mean), number(s.sd), number(s.sem),
                               number(s.ci_low), number(s.ci_high));
        }
        out += "\n";
        begin = end;
    }
    return out;
}

std::string shake_waveform_csv_text(const ShakeRunResult& result) {
    std::string out = "frequency_hz,gamma,seed,phase_rad,force_n,force_over_weight\n";
    const Real weight = bed_mass_kg(result) * standard_gravity;
    for (const ShakeRow& row : result.rows) {
        if (!row.measurement) {
            continue;
        }
        const std::vector<Real>& force = row.measurement->waveform_n;
        const auto bins = static_cast<Real>(force.size());
        for (std::size_t b = 0; b < force.size(); ++b) {
            out += fmt::format("{},{},{},{},{},{}\n", number(row.frequency_hz), number(row.gamma),
                               row.seed, number(2.0 * pi * (static_cast<Real>(b) + 0.5) / bins),
                               number(force[b]), number(force[b] / weight));
        }
    }
    return out;
}

nlohmann::json shake_summary_json(const CaseConfig& config, const ShakeRunResult& result) {
    nlohmann::json j;
    j["command"] = "shake";
    j["status"] = to_string(result.status);
    if (!result.error.empty()) {
        j["error"] = result.error;
    }
    j["direction"] = std::string(to_string(result.direction));
    j["particle_count"] = result.particle_count;
    j["particle_mass_each_kg"] = result.particle_mass_kg;
    j["particle_mass_total_kg"] = bed_mass_kg(result);
    j["mass_ratio"] = result.mass_ratio;
    j["m1_kg"] = result.m1_kg ? nlohmann::json(*result.m1_kg) : nlohmann::json(nullptr);
    j["f1_hz"] = result.f1_hz ? nlohmann::json(*result.f1_hz) : nlohmann::json(nullptr);
    j["frequencies_hz"] = result.frequencies_hz;
    j["accelerations"] = result.accelerations;
    j["cycles"] = config.shake.cycles;
    j["discard_cycles"] = config.shake.discard_cycles;
    nlohmann::json beds = nlohmann::json::array();
    for (const ShakeBed& bed : result.beds) {
        beds.push_back({{"seed", bed.seed},
                        {"from_cache", bed.from_cache},
                        {"settle_time_s", bed.settle_time_s},
                        {"settled", bed.at_rest}});
    }
    j["beds"] = beds;
    int completed = 0;
    for (const ShakeRow& row : result.rows) {
        completed += row.measurement ? 1 : 0;
    }
    j["points"] = result.rows.size();
    j["points_completed"] = completed;
    j["definitions"] = {
        {"apparent_mass",
         "M* = M' + i M'' = F_1 / a_1: the first harmonics (e^{-i w t} convention) of the drive "
         "force F, the container's force on the particles along the drive, and of the "
         "container's acceleration; M'' > 0 takes energy from the drive"},
        {"loss_factor",
         "eta = E_d / (2 pi E_s) with E_s = M_p (A w)^2 / 2, i.e. M'' / M_p (Masmoudi et al. "
         "2016); loss_tangent is M'' / M'"},
        {"dissipated_per_cycle_j",
         "the drive force's work per cycle (= pi w^2 A^2 M''); dissipated_per_cycle_ledger_j: "
         "the DEM ledger's dissipation per cycle over the same cycles; they differ by "
         "mechanical_change_j (the bed's kinetic, potential and elastic energy at the end of the "
         "measured cycles less at their start) over the cycles: "
         "drive_ledger_relative_difference is the raw difference, "
         "energy_balance_relative_error the one with that change taken out"},
        {"flight_fraction", "the share of the measured steps with |F| < 1 % of M_p g"}};
    j["jobs"] = result.jobs;
    j["wall_time_s"] = result.wall_time_s;
    j["phase_times_s"] = result.phase_times_s;
    j["config"] = config_json(config);
    return j;
}

ShakeFiles write_shake_outputs(const std::filesystem::path& folder, const CaseConfig& config,
                               const ShakeRunResult& result) {
    ShakeFiles files{folder / "shake.csv", folder / "shake_summary.csv",
                     folder / "shake_waveform.csv", folder / "shake.json"};
    write_file_atomically(files.csv, shake_csv_text(result));
    write_file_atomically(files.summary, shake_summary_csv_text(result));
    write_file_atomically(files.waveform, shake_waveform_csv_text(result));
    write_file_atomically(files.json, shake_summary_json(config, result).dump(2) + "\n");
    return files;
}

}  // namespace pdamp

#include "pdamp/analysis/run_outputs.hpp"

#include <cmath>

#include <fmt/format.h>

#include "pdamp/analysis/amplitude_damping.hpp"
#include "pdamp/config/case_hash.hpp"
#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/hash.hpp"
#include "pdamp/core/process.hpp"
#include "pdamp/io/modes_output.hpp"
#include "pdamp/io/timeseries_csv.hpp"
#include "pdamp/sim/settled_bed.hpp"

namespace pdamp {
namespace {

/// JSON has no infinity: a quantity that does not exist (a run that never settled) is null.
nlohmann::json finite_or_null(Real value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

/// The hash of the bed the run started from: the members of two ensembles that share it (the
/// same seed, and nothing before the impact differs) can be compared pair by pair.
nlohmann::json settled_bed_of(const CaseConfig& config, const RunResult& result) {
    if (!config.container || result.particle_count == 0 || !(result.dt_s > 0.0)) {
        return nullptr;
    }
    try {
        return hash_hex(settled_bed_hash(config, result.particle_count, result.dt_s));
    } catch (const std::exception&) {
        return nullptr;
    }
}

/// One object per contact of the ball with the plate (sim/impact_contacts.hpp); speeds along
/// +z, a contact still in progress at the run's end without speed_after_m_s.
nlohmann::json impact_contacts_json(const std::vector<ImpactContact>& contacts) {
    nlohmann::json list = nlohmann::json::array();
    for (const ImpactContact& c : contacts) {
        list.push_back({{"start_s", c.start_s},
                        {"duration_s", c.duration_s},
                        {"peak_force_n", c.peak_force_n},
                        {"impulse_n_s", c.impulse_n_s},
                        {"speed_before_m_s", c.speed_before_m_s},
                        {"speed_after_m_s", finite_or_null(c.speed_after_m_s)}});
    }
    return list;
}

}  // namespace

RunMetrics run_metrics(const RunResult& result) {
    RunMetrics out;
    ResponseMetricsOptions options;
    if (result.impact_times_s.size() > 1) {
        options.window_end_limit_s = result.impact_times_s[1];
    }
    try {
        out.metrics = analyse_response(result.series.t_s, result.series.w_center_m, options);
    } catch (const RunError& error) {
        out.unavailable = error.what();
    }
    return out;
}

nlohmann::json run_summary_json(const CaseConfig& config, const RunResult& result,
                                const RunMetrics& metrics, const Provenance& provenance) {
    nlohmann::json j;
    j["model"] = result.model;
    j["status"] = to_string(result.status);
    if (!result.error.empty()) {
        j["error"] = result.error;
    }
    j["particle_count"] = result.particle_count;
    // particle_mass_kg (one sphere) and settle_time_s (the bed's settling) keep their old
    // names beside names that say what they are.
    j["particle_mass_kg"] = result.particle_mass_kg;
    j["particle_mass_each_kg"] = result.particle_mass_kg;
    j["particle_mass_total_kg"] = result.particle_mass_kg * result.particle_count;
    j["mass_ratio"] = result.mass_ratio;
    j["m1_kg"] = result.m1_kg;
    j["f1_hz"] = result.f1_hz;
    j["mode_count"] = result.mode_count;
    j["modes_left_out_hz"] = result.modes_left_out_hz;
    j["left_out_compliance_share"] = result.left_out_compliance_share;
    j["rayleigh_alpha"] = result.rayleigh_alpha;
    j["rayleigh_beta"] = result.rayleigh_beta;
    j["rayleigh_alpha_per_s"] = result.rayleigh_alpha;
    j["rayleigh_beta_s"] = result.rayleigh_beta;
    j["dt_s"] = result.dt_s;
    j["plate_substeps"] = result.plate_substeps;
    j["plate_dt_s"] = result.plate_substeps * result.dt_s;
    if (result.full_plate) {
        const PlateSolverStats& full = *result.full_plate;
        j["full_plate"] = {{"fem_dt_s", full.fem_dt_s},
                           {"substeps", full.substeps},
                           {"dofs", full.dofs},
                           {"nnz_factor", full.nnz_factor},
                           {"fem_steps", full.fem_steps},
                           {"factorise_s", full.factorise_s},
                           {"impact_fem_dt_s", full.impact_fem_dt_s},
                           {"impact_fem_steps", full.impact_fem_steps},
                           {"solve_s", full.solve_s},
                           {"matrix_vector_s", full.matrix_vector_s}};
    }
    if (result.surrogate) {
        const SurrogateInfo& field = *result.surrogate;
        j["surrogate"] = {{"table_path", field.table_path},
                          {"table_from_cache", field.table_from_cache},
                          {"table_build_s", field.table_build_s},
                          {"frequencies_hz", field.frequencies_hz},
                          {"gammas", field.gammas},
                          {"largest_gamma", field.largest_gamma},
                          {"share_beyond_table", field.share_beyond_table},
                          {"lowest_frequency_hz", field.lowest_frequency_hz},
                          {"highest_frequency_hz", field.highest_frequency_hz},
                          {"share_frequency_clamped", field.share_frequency_clamped},
                          {"bed_dissipated_j", field.bed_dissipated_j}};
    }
    j["steps"] = result.steps;
    j["impact_speed_m_s"] = result.impact_speed_m_s;
    j["rebound_speed_m_s"] = result.rebound_speed_m_s ? nlohmann::json(*result.rebound_speed_m_s)
                                                      : nlohmann::json(nullptr);
    j["impact_times_s"] = result.impact_times_s;
    j["basis_from_cache"] = result.basis_from_cache;
    j["bed_from_cache"] = result.bed_from_cache;
    j["impact_contacts"] = impact_contacts_json(result.impact_contacts);
    if (!result.damping_model.empty()) {
        j["damping_model"] = result.damping_model;
        if (result.damping_model == "modal") {
            j["modal_damping_ratio"] = result.modal_damping_ratio;
        }
    }
    j["settle_time_s"] = result.settle_time_s;
    j["bed_settle_time_s"] = result.settle_time_s;
    j["settled"] = result.settled;
    // The settled bed's mean wrench on the container (its weight, mostly): the static load the
    // plate carries before the impact (the preload).
    j["preload_force_n"] = {result.preload.force.x(), result.preload.force.y(),
                            result.preload.force.z()};
    j["preload_moment_n_m"] = {result.preload.moment.x(), result.preload.moment.y(),
                               result.preload.moment.z()};

    const std::string metric_keys[] = {"peak_displacement_m", "equivalent_damping_ratio",
                                       "log_decrement",       "settling_time_s",
                                       "rms_displacement_m",  "dominant_frequency_hz"};
    if (metrics.metrics) {
        const ResponseMetrics& m = *metrics.metrics;
        j["peak_displacement_m"] = m.peak_displacement_m;
        j["first_peak_m"] = m.first_peak_m;
        j["first_peak_time_s"] = m.first_peak_time_s;
        j["equivalent_damping_ratio"] = finite_or_null(m.equivalent_damping_ratio);
        j["log_decrement"] = finite_or_null(m.log_decrement);
        if (!m.fit_unavailable.empty()) {
            j["fit_unavailable"] = m.fit_unavailable;
        }
        j["settling_time_s"] = finite_or_null(m.settling_time_s);
        j["rms_displacement_m"] = m.rms_displacement_m;
        j["dominant_frequency_hz"] = m.dominant_frequency_hz;
        j["fit_window_s"] = {m.window_begin_s, m.window_end_s};
        j["fit_window"] =
            "from the first peak to where the envelope falls below 5 % of it, or to the ball's "
            "next impact; every metric is of the free decay before that impact; the damping "
            "ratio is fitted to the cycle amplitude sqrt(2) rms(w) over one dominant period "
            "about each envelope peak of that window";
    } else {
        for (const std::string& key : metric_keys) {
            j[key] = nullptr;
        }
        j["metrics_unavailable"] = metrics.unavailable;
    }

    const RunEnergy& e = result.energy;
    j["energy"] = {{"input_j", e.input_j},
                   {"kinetic_j", e.kinetic_j},
                   {"potential_j", e.potential_j},
                   {"strain_j", e.strain_j},
                   {"dissipated_contact_j", e.dissipated_contact_j},
                   {"dissipated_friction_j", e.dissipated_friction_j},
                   {"dissipated_rayleigh_j", e.dissipated_rayleigh_j},
                   {"truncated_band_j", e.truncated_band_j},
                   {"balance_relative_error", e.balance_relative_error}};
    const ProcessRole& role = process_role();
    j["run_by"] = {{"rank", role.rank}, {"ranks", role.ranks}, {"host", role.host}};
    j["wall_time_s"] = result.wall_time_s;
    j["phase_times_s"] = result.phase_times_s;
    j["plate_time_s"] = result.plate_time_s;
    const auto impact = result.phase_times_s.find("impact");
    j["plate_time_share"] = impact != result.phase_times_s.end() && impact->second > 0.0
                                ? result.plate_time_s / impact->second
                                : 0.0;
    j["particle_steps_per_s"] = result.particle_steps_per_s;
    j["fewest_steps_per_contact"] = std::isfinite(result.fewest_steps_per_contact)
                                        ? nlohmann::json(result.fewest_steps_per_contact)
                                        : nlohmann::json(nullptr);
    j["warnings"] = result.warnings;
    j["ensemble_hash"] = hash_hex(ensemble_config_hash(config));
    j["settled_bed_hash"] = settled_bed_of(config, result);
    j["config"] = config_json(config);
    add_provenance(j, config, provenance);
    return j;
}

RunFiles write_run_outputs(const std::filesystem::path& folder, const CaseConfig& config,
                           const RunResult& result, const Provenance& provenance) {
    RunFiles files;
    write_case_toml(folder, config, provenance);
    files.metrics = run_metrics(result);
    files.timeseries = folder / "timeseries.csv";
    write_timeseries_csv(files.timeseries, result.series);

    files.damping_per_cycle = folder / "damping_per_cycle.csv";
    fmt::memory_buffer cycles;
    fmt::format_to(std::back_inserter(cycles), "time_s,amplitude_m,damping_ratio\n");
    if (files.metrics.metrics) {
        for (const CycleDamping& cycle : files.metrics.metrics->cycles) {
            fmt::format_to(std::back_inserter(cycles), "{},{},{}\n", cycle.time_s, cycle.amplitude,
                           cycle.damping_ratio);
        }
    }
    write_file_atomically(files.damping_per_cycle, fmt::to_string(cycles));

    files.damping_vs_amplitude = folder / "damping_vs_amplitude.csv";
    write_file_atomically(
        files.damping_vs_amplitude,
        amplitude_damping_csv(
            files.metrics.metrics
                ? damping_against_amplitude(files.metrics.metrics->cycle_amplitudes,
                                            files.metrics.metrics->dominant_frequency_hz)
                : std::vector<AmplitudeDamping>{}));

    files.summary = folder / "summary.json";
    write_file_atomically(
        files.summary, run_summary_json(config, result, files.metrics, provenance).dump(2) + "\n");
    return files;
}

}  // namespace pdamp

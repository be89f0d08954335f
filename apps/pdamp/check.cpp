// pdamp check CONFIG: validates a case and prints the resolved values, the derived quantities
// and the time step; runs nothing.

#include <cmath>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "pdamp/config/load.hpp"
#include "pdamp/modal/equivalent_mass.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/case_checks.hpp"
#include "pdamp/sim/case_estimates.hpp"
#include "pdamp/sim/time_step_choice.hpp"

namespace pdamp::app {
namespace {

void print_derived(const CaseConfig& config) {
    const Material& plate_material = config.materials.material(config.plate.material);
    fmt::print("\n# Derived quantities\n");
    fmt::print("plate mass                 {:.4f} kg\n", plate_mass(config.plate, plate_material));
    if (config.container) {
        fmt::print("container mass             {:.4f} kg\n", config.container->mass);
    }

    const auto estimate = thin_plate_estimate(config.plate, plate_material);
    Real m1_estimate = 0.0;
    if (estimate) {
        // A rigid mass at the centre adds itself to the equivalent mass k1 / w1^2 of the
        // first mode, whose shape it hardly changes.
        m1_estimate = estimate->m1_kg + (config.container ? config.container->mass : 0.0);
        fmt::print(
            "thin-plate estimates of the clamped square plate (pdamp modes computes the "
            "FEM values):\n");
        fmt::print("  flexural rigidity D      {:.4g} N m\n", estimate->flexural_rigidity);
        fmt::print("  f1 (bare plate)          {:.2f} Hz   (Leissa, lambda^2 = 35.985)\n",
                   estimate->f1_hz);
        fmt::print("  k1                       {:.4g} N/m  (Timoshenko, D / (0.00560 a^2))\n",
                   estimate->k1_n_per_m);
        fmt::print("  m1 = k1 / (2 pi f1)^2    {:.4f} kg bare, {:.4f} kg with the container\n",
                   estimate->m1_kg, m1_estimate);
    } else {
        fmt::print(
            "thin-plate estimates: only for a square plate; pdamp modes computes f1, k1, "
            "m1\n");
    }

    // The FEM values, when `pdamp modes` or `pdamp run` has cached this case's basis.
    const std::uint64_t hash = fnv1a64(basis_hash_key(config, OfflineOptions{}));
    const BasisReadResult cached = read_basis_file(basis_cache_path(hash), hash);
    if (cached.basis) {
        const ModalBasis& basis = *cached.basis;
        m1_estimate = basis.m1_kg;
        fmt::print("FEM (cached basis {}{}):\n", basis_cache_path(hash).filename().string(),
                   config.container
                       ? std::string(", ") + to_string(config.container->attachment) + " attachment"
                       : std::string());
        fmt::print("  f1                       {:.2f} Hz\n", basis.frequencies_hz(0));
        fmt::print("  k1                       {:.5g} N/m\n    {}\n", basis.k1_n_per_m,
                   k1_definition);
        fmt::print(
            "  k1, footprint mean       {:.5g} N/m  (the same load over the footprint's "
            "mean deflection)\n",
            basis.k1_footprint_mean_n_per_m);
        fmt::print(
            "  k1, centre point         {:.5g} N/m  (a load on the bare plate's impact "
            "patch over the centre's deflection)\n",
            basis.k1_centre_point_n_per_m);
        fmt::print("  m1 = k1 / (2 pi f1)^2    {:.4f} kg\n", basis.m1_kg);
    } else {
        fmt::print("FEM values: not computed yet (pdamp modes {} computes and caches them)\n",
                   config.source_file.string());
    }

    if (!config.particles.empty()) {
        const Real m_p = particle_load(config.particles, config.materials, 1.0).particle_mass_kg;
        fmt::print("particle mass              {:.4g} kg each ({} {:.2f} mm)\n", m_p,
                   config.particles.material, config.particles.diameter * 1e3);
        if (config.particles.count) {
            fmt::print("particles                  {} given", *config.particles.count);
            if (m1_estimate > 0.0) {
                fmt::print(", lambda ~ {:.1f} % at m1 = {:.4f} kg",
                           100.0 * *config.particles.count * m_p / m1_estimate, m1_estimate);
            }
            fmt::print("\n");
        } else if (m1_estimate > 0.0) {
            const int count = particle_load(config.particles, config.materials, m1_estimate).count;
            fmt::print(
                "particles for lambda       {} ({:.4f} kg) for lambda = {:.1f} % at m1 = "
                "{:.4f} kg{}\n",
                count, count * m_p, 100.0 * *config.particles.mass_ratio, m1_estimate,
                cached.basis ? "" : " (thin-plate estimate)");
        }
    } else {
        fmt::print("particles                  none\n");
    }
    if (config.impactor.enabled) {
        fmt::print("impact speed               {:.3f} m/s (sqrt(2 g H), H = {:.0f} mm)\n",
                   impact_speed(config.impactor), config.impactor.drop_height * 1e3);
    }

    const TimeStepChoice step = choose_time_step(config);
    fmt::print("\n# Time step\n");
    if (!step.pairs.empty()) {
        fmt::print("Hertz contacts at {:.3f} m/s (the largest expected contact speed):\n",
                   step.speed_m_s);
        for (const PairTiming& pair : step.pairs) {
            fmt::print("  {:<40} contact {:8.3f} us, max overlap {:7.3f} um, {:.0f} steps\n",
                       pair.name, pair.contact_time_s * 1e6, pair.max_overlap_m * 1e6,
                       pair.contact_time_s / step.dt_s);
        }
        fmt::print("largest accepted dt        {:.4g} s\n", step.largest_dt_s);
    }
    fmt::print("dt                         {:.4g} s ({})\n", step.dt_s,
               step.automatic ? "automatic" : "given");
    fmt::print("steps                      {:.0f} over the {:.3g} s impact phase\n",
               std::ceil(config.time.duration / step.dt_s), config.time.duration);
}

void print_estimate(const CaseEstimate& e, PlateModelKind model) {
    fmt::print("\n# Estimates (pdamp run, {} plate)\n", model == PlateModelKind::modal  ? "modal"
                                                        : model == PlateModelKind::full ? "full"
                                                                                        : "rigid");
    fmt::print("plate DOFs                 {}\n", e.dofs);
    fmt::print("particles                  {} ({} m1 = {:.4f} kg), at most {} fit\n",
               e.particle_count, e.m1_from_basis ? "basis" : "thin-plate estimate", e.m1_kg,
               e.particle_capacity);
    fmt::print(
        "DEM steps                  {} settling (at most), {} impact, {:.3g} particle-steps\n",
        e.settle_steps, e.impact_steps, e.particle_steps);
    fmt::print("memory                     {} offline stage, {} run, {} on this machine\n",
               memory_text(e.offline_memory_bytes), memory_text(e.run_memory_bytes),
               memory_text(machine_memory_bytes()));
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
    struct Options {
        std::string config;
        CommonOptions common;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "check",
        "Validate a config and print the resolved values, derived quantities and the "
        "time step; runs nothing");
    command->add_option("CONFIG", options->config, "Case file (TOML)")->required();
    add_common_options(*command, options->common, set_option | quiet_option | force_option);
    command->callback([options, &exit_code] {
        const CaseConfig config = load_case(options->config, options->common.overrides);
        // What `pdamp run` checks before it starts (sim/case_checks.hpp), the budget too.
        const CaseEstimate estimate = estimate_case(config, config.plate.model);
        if (!options->common.force) {
            check_budget(estimate, WorkBudget{}, "pdamp run");
        }
        fmt::print("# {}: valid{}\n", options->config,
                   config.description.empty() ? "" : " - " + config.description);
        if (!options->common.quiet) {
            fmt::print("# Resolved config (SI units)\n{}", config.resolved_toml);
            print_derived(config);
            print_estimate(estimate, config.plate.model);
        }
        exit_code = 0;
    });
}

}  // namespace pdamp::app

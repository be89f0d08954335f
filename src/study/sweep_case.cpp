#include "pdamp/study/sweep_case.hpp"

#include <map>

#include <fmt/format.h>

#include "pdamp/config/case_hash.hpp"
#include "pdamp/core/hash.hpp"
#include "pdamp/modal/equivalent_mass.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/settled_bed.hpp"
#include "pdamp/sim/time_step_choice.hpp"
#include "pdamp/study/case_run.hpp"

namespace pdamp {

namespace fs = std::filesystem;

namespace {

/// Bodies times DEM steps of the impact phase, and for the full model its DOFs times FEM steps.
Real estimated_cost(const CaseConfig& config, int particle_count, Real dt, Real dofs) {
    const Real steps = config.time.duration / dt;
    Real cost = steps * (1.0 + particle_count);
    if (config.plate.model == PlateModelKind::full) {
        cost += dofs * config.time.duration / config.time.full_dt;
    }
    return cost;
}

}  // namespace

std::vector<CasePreparation> prepare_cases(const std::vector<SweepCase>& cases,
                                           std::span<const int> indices,
                                           const std::function<void(const std::string&)>& note) {
    std::vector<CasePreparation> ready(cases.size());
    std::map<std::uint64_t, std::vector<int>> by_basis;
    for (const int i : indices) {
        try {
            by_basis[fnv1a64(basis_hash_key(cases[static_cast<std::size_t>(i)].config, {}))]
                .push_back(i);
        } catch (const std::exception& error) {
            ready[static_cast<std::size_t>(i)].error = error.what();
        }
    }
    int basis_number = 0;
    for (const auto& [hash, members] : by_basis) {
        const CaseConfig& first = cases[static_cast<std::size_t>(members.front())].config;
        if (note) {
            note(fmt::format("basis {}/{} (cases {}{}): {}", ++basis_number, by_basis.size(),
                             members.front(), members.size() > 1 ? ", ..." : "", hash_hex(hash)));
        }
        Real m1_kg = 0.0;
        Real dofs = 0.0;
        try {
            const CachedBasis cached = load_or_compute_basis(first);
            m1_kg = cached.basis.m1_kg;
            dofs = static_cast<Real>(cached.basis.dofs);
        } catch (const std::exception& error) {
            for (const int i : members) {
                ready[static_cast<std::size_t>(i)].error =
                    std::string("offline stage: ") + error.what();
            }
            continue;
        }
        for (const int i : members) {
            const CaseConfig& config = cases[static_cast<std::size_t>(i)].config;
            try {
                const int count = particle_load(config.particles, config.materials, m1_kg).count;
                const Real dt = choose_time_step(config).dt_s;
                ready[static_cast<std::size_t>(i)].cost = estimated_cost(config, count, dt, dofs);
                if (count > 0 && config.container) {
                    ready[static_cast<std::size_t>(i)].bed = settled_bed_hash(config, count, dt);
                }
            } catch (const std::exception&) {
                // The case's own run reports what it refuses.
            }
        }
    }
    return ready;
}

bool bed_ready(const CasePreparation& preparation) {
    return !preparation.bed || fs::exists(settled_bed_cache_path(*preparation.bed));
}

SweepRow execute_case(const SweepCase& sweep_case, const fs::path& sweep_dir,
                      const CasePreparation& preparation, const std::atomic<bool>* stop_requested) {
    const fs::path folder = case_folder(sweep_dir, sweep_case.index);
    try {
        const std::string config_hash = hash_hex(case_config_hash(sweep_case.config));
        clear_case_results(folder);
        if (!preparation.error.empty()) {
            write_case_failure(folder, preparation.error, config_hash);
        } else {
            try {
                RunOptions run_options;
                run_options.stop_requested = stop_requested;
                (void)run_case(sweep_case.config, folder, run_options);
            } catch (const std::exception& error) {
                write_case_failure(folder, error.what(), config_hash);
            }
        }
        if (std::optional<SweepRow> row = read_sweep_row(sweep_case, folder)) {
            return *row;
        }
        return failed_sweep_row(sweep_case, "no summary.json written in " + folder.string());
    } catch (const std::exception& error) {
        return failed_sweep_row(sweep_case, error.what());
    }
}

}  // namespace pdamp

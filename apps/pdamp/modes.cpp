// pdamp modes CONFIG: the offline stage. Meshes the plate, computes the lowest modes, k1, m1
// and the particle count for lambda, and writes modes.json, modes.basis and modes.vtu in the
// results folder (docs/interface.md). The basis also goes to the cache that `pdamp run` reads
// (modal/offline_stage.hpp).

#include <algorithm>
#include <memory>

#include <fmt/core.h>

#include "commands.hpp"
#include "pdamp/config/load.hpp"
#include "pdamp/core/staged_folder.hpp"
#include "pdamp/io/modes_output.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/case_checks.hpp"

namespace pdamp::app {
namespace {

void print_summary(const OfflineResult& offline, const CaseConfig& config,
                   const ModesFiles& files) {
    const ModalBasis& basis = offline.basis;
    fmt::print("{:>4}  {:>10}  {:>12}\n", "mode", "f (Hz)", "rel. resid.");
    const Index shown = std::min<Index>(basis.eigenmode_count(), 12);
    for (Index i = 0; i < shown; ++i) {
        fmt::print("{:>4}  {:>10.3f}  {:>12.2e}\n", i + 1, basis.frequencies_hz(i),
                   offline.eigen.residuals(i));
    }
    if (basis.eigenmode_count() > shown) {
        fmt::print("   ... {} modes up to {:.1f} Hz\n", basis.eigenmode_count(),
                   basis.frequencies_hz(basis.eigenmode_count() - 1));
    }
    if (basis.enrichment_count > 0) {
        fmt::print(
            "+ {} {} vectors, Ritz frequencies {:.4g} to {:.4g} Hz ({} of {} offered "
            "already in the span)\n",
            basis.enrichment_count, to_string(config.modes.enrichment),
            basis.frequencies_hz(basis.eigenmode_count()),
            basis.frequencies_hz(basis.mode_count() - 1), offline.enrichment.dropped,
            offline.enrichment.candidates);
    }
    fmt::print(
        "k1 = {:.5g} N/m (load on the {}, top-face centre read), m1 = k1 / (2 pi f1)^2 "
        "= {:.5g} kg\n",
        basis.k1_n_per_m, config.container ? "container" : "impact patch", basis.m1_kg);
    fmt::print(
        "   beside it: footprint mean {:.5g} N/m, centre point on the bare plate {:.5g} N/m\n",
        basis.k1_footprint_mean_n_per_m, basis.k1_centre_point_n_per_m);
    fmt::print("modal mass at the centre = {:.5g} kg, plate {:.4f} kg, container {:.4f} kg\n",
               basis.modal_mass_center_kg(0), basis.plate_mass_kg, basis.container_mass_kg);
    if (offline.particles.count > 0) {
        fmt::print("lambda = {:.2f} % -> N = {} particles, {:.5g} kg\n",
                   100.0 * offline.particles.mass_ratio, offline.particles.count,
                   offline.particles.total_mass_kg);
    } else {
        fmt::print("no particles\n");
    }
    const OfflineTimings& t = offline.timings;
    fmt::print(
        "{} nodes, {} elements, {} DOFs; {:.2f} s (mesh {:.2f}, assembly {:.2f}, factorisation "
        "{:.2f}, eigen-iterations {:.2f}, static {:.2f}, enrichment {:.2f}, output {:.2f})\n",
        basis.nodes, basis.elements, basis.dofs, t.total_s + files.write_s, t.mesh_s, t.assembly_s,
        t.factorise_s, t.iterate_s, t.static_s, t.enrichment_s, files.write_s);
    fmt::print("wrote {}, {}, {}\n", files.json.string(), files.basis.string(), files.vtu.string());
}

}  // namespace

void add_modes_command(CLI::App& app, int& exit_code) {
    struct Options {
        std::string config;
        CommonOptions common;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "modes",
        "Offline stage: mesh, K, M, eigenmodes, k1, m1 and the particle count for lambda; "
        "writes modes.json, modes.basis and modes.vtu");
    command->add_option("CONFIG", options->config, "Case file (TOML)")->required();
    add_common_options(*command, options->common,
                       set_option | out_option | quiet_option | force_option);
    command->callback([options, &exit_code] {
        const CaseConfig config = load_case(options->config, options->common.overrides);
        // Not the run's folder: a results folder holds one command's results.
        const std::filesystem::path folder = options->common.results_dir(options->config, "-modes");
        check_results_folder(folder, "--out");
        check_cache_dir();
        const CaseEstimate estimate = estimate_case(config, config.plate.model);
        if (!options->common.force) {
            check_budget(estimate, WorkBudget{}, "pdamp modes", true);
        }
        OfflineOptions offline_options;
        if (!options->common.quiet) {
            offline_options.progress = [](const std::string& line) {
                fmt::print("  {}\n", line);
                std::fflush(stdout);
            };
        }
        const OfflineResult offline = compute_modes(config, offline_options);
        StagedFolder staged(folder);
        ModesFiles files = write_modes_outputs(staged.path(), offline, config, invocation());
        staged.commit();
        for (std::filesystem::path* file : {&files.json, &files.basis, &files.vtu}) {
            *file = folder / file->filename();
        }
        write_basis_file(basis_cache_path(offline.basis.content_hash), offline.basis);
        if (!options->common.quiet) {
            print_summary(offline, config, files);
        }
        exit_code = 0;
    });
}

}  // namespace pdamp::app

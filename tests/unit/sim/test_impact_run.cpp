// The online stage on the study's cases with a coarse mesh and a short window: the physics a
// correct coupled run must show, and its invariants.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/analysis/response_metrics.hpp"
#include "pdamp/config/load.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/io/timeseries_csv.hpp"
#include "pdamp/sim/impact_run.hpp"
#include "pdamp/sim/settled_bed.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// A case of configs/ on its own mesh, with its basis cached in a test folder.
CaseConfig study_case(const std::string& name, const std::vector<std::string>& overrides) {
    static const bool cache_set = [] {
        const fs::path cache = fs::temp_directory_path() / "pdamp_test_sim_cache";
        ::setenv("PDAMP_CACHE_DIR", cache.c_str(), 1);
        return true;
    }();
    (void)cache_set;
    return load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / (name + ".toml"), overrides);
}

/// A coarse plate (a few seconds of offline work).
CaseConfig coarse_case(const std::string& name, std::vector<std::string> overrides) {
    overrides.insert(overrides.begin(),
                     {"mesh.nx=10", "mesh.ny=10", "mesh.nz=1", "modes.count=24"});
    return study_case(name, overrides);
}

TEST(ImpactRun, EmptyBoxRingsAtF1WithTheRayleighRatioOfModeOne) {
    // 0.3 s: the ball, rebounding at about 1.7 m/s, is back only after 2 v / g = 0.35 s.
    const CaseConfig config = coarse_case("fig8a_empty", {"time.duration=0.3"});
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    const ResponseMetrics m = analyse_response(run.series.t_s, run.series.w_center_m);
    const Real zeta1 = (*config.damping.zeta)[0];
    EXPECT_NEAR(m.equivalent_damping_ratio, zeta1, 0.03 * zeta1);
    EXPECT_NEAR(m.dominant_frequency_hz, run.f1_hz, 0.005 * run.f1_hz);
}

TEST(ImpactRun, FirstPeakFollowsTheImpulseOnTheEquivalentMass) {
    // Impulse-momentum: the ball hands the plate I = m_b (v_in + v_out); the first mode's
    // equivalent mass m1 then moves off at I / m1 and peaks at that speed over w1. A basis too
    // small stiffens the plate under the ball (docs/design.md, "How many modes the impact needs"):
    // measured +21 % with 24 modes of a 10 x 10 mesh, +10 % with 60 of 16 x 16, +14 % with 200
    // of the default mesh.
    const CaseConfig config = coarse_case(
        "fig8a_empty", {"time.duration=0.03", "mesh.nx=16", "mesh.ny=16", "modes.count=60"});
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    ASSERT_TRUE(run.rebound_speed_m_s.has_value());
    const Real ball_mass = config.materials.material("steel").density * pi / 6.0 *
                           std::pow(config.impactor.diameter, 3);
    const Real impulse = ball_mass * (run.impact_speed_m_s + *run.rebound_speed_m_s);
    const Real estimate = impulse / (run.m1_kg * 2.0 * pi * run.f1_hz);
    const ResponseMetrics m = analyse_response(run.series.t_s, run.series.w_center_m);
    EXPECT_LT(m.first_peak_m, 0.0) << "the struck plate moves down first";
    EXPECT_NEAR(std::abs(m.first_peak_m), estimate, 0.2 * estimate);
}

TEST(ImpactRun, PreloadedPlateIsAtRestBeforeTheImpact) {
    // Without the ball, the preloaded plate must stay where the bed's weight put it.
    const CaseConfig config =
        coarse_case("fig8b", {"impactor.enabled=false", "time.duration=0.01"});
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    ASSERT_GT(run.particle_count, 100);
    Real drift = 0.0;
    for (const Real w : run.series.w_center_m) {
        drift = std::max(drift, std::abs(w));
    }
    // A first peak is about 0.5 mm; the drift must stay under 1e-3 of it.
    EXPECT_LT(drift, 0.5e-3 * 1e-3);
}

TEST(ImpactRun, EnergyBalancesAndDampingRises) {
    const CaseConfig config = coarse_case("fig8b", {"time.duration=0.03"});
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    EXPECT_LT(run.energy.balance_relative_error, 0.01);
    EXPECT_GT(run.energy.dissipated_contact_j, 0.0);
    EXPECT_GT(run.energy.dissipated_rayleigh_j, 0.0);
    // Every joule is accounted for, and none comes from nowhere.
    const RunEnergy& e = run.energy;
    EXPECT_NEAR(e.kinetic_j + e.potential_j + e.strain_j + e.dissipated_contact_j +
                    e.dissipated_friction_j + e.dissipated_rayleigh_j + e.truncated_band_j,
                e.input_j, 0.01 * e.input_j);
    EXPECT_NEAR(run.mass_ratio, 0.188, 0.002);
    // At the automatic step every contact is resolved, and nothing leaves the models' validity.
    EXPECT_GT(run.fewest_steps_per_contact, min_steps_per_contact);
    EXPECT_TRUE(run.warnings.empty()) << run.warnings.front();
}

TEST(ImpactRun, SameSeedSameSeriesBitForBit) {
    const CaseConfig config = coarse_case("fig8b", {"time.duration=0.005"});
    const std::string first = timeseries_csv(run_impact(config).series);
    const std::string second = timeseries_csv(run_impact(config).series);
    EXPECT_EQ(first, second);
    const CaseConfig other_seed = coarse_case("fig8b", {"time.duration=0.005", "particles.seed=2"});
    EXPECT_NE(timeseries_csv(run_impact(other_seed).series), first);
}

TEST(ImpactRun, SettledBedCheckpointGivesTheSameRun) {
    // A bed of more than one layer (a mass ratio of 30 %): it rests on its contacts'
    // tangential springs.
    const CaseConfig config = coarse_case(
        "fig8b", {"time.duration=0.003", "particles.seed=7", "particles.mass_ratio=\"30 %\""});
    RunOptions fresh;
    fresh.reuse_settled_bed = false;
    const RunResult first = run_impact(config, fresh);
    ASSERT_FALSE(first.bed_from_cache);
    const RunResult second = run_impact(config);
    EXPECT_TRUE(second.bed_from_cache);
    EXPECT_EQ(timeseries_csv(first.series), timeseries_csv(second.series));
    EXPECT_EQ(first.preload.force, second.preload.force);
    // The checkpoint holds the bed's contacts with their tangential springs.
    const std::uint64_t hash = settled_bed_hash(config, first.particle_count, first.dt_s);
    const std::optional<SettledBed> bed = read_settled_bed(settled_bed_cache_path(hash), hash);
    ASSERT_TRUE(bed.has_value());
    // Two layers: the upper particles rest in the lower layer's pockets on two to four
    // contacts each, the lower ones on the floor.
    EXPECT_GT(bed->contacts.pairs.size(), bed->position.size() / 2);
    EXPECT_GT(bed->contacts.walls.size(), bed->position.size() / 2);
    Real longest = 0.0;
    for (const ContactRecord& r : bed->contacts.pairs) {
        longest = std::max(longest, r.history.spring.norm());
    }
    EXPECT_GT(longest, 0.0);
    // What happens after settling (the drop, the damping) does not change the bed. (The plate
    // does, through m1 and so the particle count of a mass ratio.)
    const RunResult later = run_impact(coarse_case(
        "fig8b", {"time.duration=0.003", "particles.seed=7", "particles.mass_ratio=\"30 %\"",
                  "impactor.drop_height=0.5", "damping.zeta=[0.02, 0.02]"}));
    EXPECT_TRUE(later.bed_from_cache);
}

TEST(SettledBed, KeyFollowsWhatTheBedDependsOn) {
    const CaseConfig base = coarse_case("fig8b", {});
    const std::string key = settled_bed_key(base, 140, 3e-7);
    EXPECT_NE(settled_bed_key(base, 141, 3e-7), key);
    EXPECT_NE(settled_bed_key(base, 140, 4e-7), key);
    for (const char* change :
         {"particles.seed=2", "particles.diameter=\"3.9 mm\"", "particles.material=\"copper\"",
          "container.inner_height=\"9 mm\"", "restitution.steel-steel=0.8",
          "container.wall_material=\"steel\""}) {
        EXPECT_NE(settled_bed_key(coarse_case("fig8b", {change}), 140, 3e-7), key) << change;
    }
    for (const char* same : {"plate.thickness=\"6 mm\"", "modes.count=12",
                             "impactor.drop_height=0.5", "damping.zeta=[0.02, 0.02]"}) {
        EXPECT_EQ(settled_bed_key(coarse_case("fig8b", {same}), 140, 3e-7), key) << same;
    }
}

TEST(SettledBed, FileRoundTripsAndRefusesDamage) {
    SettledBed bed;
    bed.position = {Vec3(1e-3, -2e-3, 3e-3), Vec3(0.1, 0.2, 0.3)};
    bed.velocity = {Vec3(1, 2, 3), Vec3(-1, -2, -3)};
    bed.angular_velocity = {Vec3(4, 5, 6), Vec3(7, 8, 9)};
    bed.mean_wrench.force = Vec3(0, 0, -0.37);
    bed.mean_wrench.moment = Vec3(1e-6, 0, 0);
    bed.settle_time_s = 0.045;
    bed.at_rest = true;
    bed.contacts.pairs = {{0, 1, {Vec3(1e-9, -2e-9, 0.0), 3e-7, true}}};
    bed.contacts.walls = {{1, 4, {Vec3(0.0, 5e-10, 0.0), 2e-7, false}}, {0, 5, {}}};
    const fs::path file = fs::temp_directory_path() / "pdamp_bed_test.bin";
    write_settled_bed(file, 42, bed);
    const auto back = read_settled_bed(file, 42);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->position, bed.position);
    EXPECT_EQ(back->angular_velocity, bed.angular_velocity);
    EXPECT_EQ(back->mean_wrench.force, bed.mean_wrench.force);
    EXPECT_EQ(back->settle_time_s, bed.settle_time_s);
    EXPECT_TRUE(back->at_rest);
    ASSERT_EQ(back->contacts.pairs.size(), 1u);
    ASSERT_EQ(back->contacts.walls.size(), 2u);
    EXPECT_EQ(back->contacts.pairs[0].history.spring, bed.contacts.pairs[0].history.spring);
    EXPECT_EQ(back->contacts.pairs[0].history.overlap, 3e-7);
    EXPECT_TRUE(back->contacts.pairs[0].history.sliding);
    EXPECT_EQ(back->contacts.walls[0].second, 4);
    EXPECT_EQ(back->contacts.walls[1].first, 0);
    EXPECT_FALSE(back->contacts.walls[0].history.sliding);
    EXPECT_FALSE(read_settled_bed(file, 43).has_value()) << "another hash";
    {
        std::fstream damage(file, std::ios::in | std::ios::out | std::ios::binary);
        damage.seekp(40);
        damage.put('x');
    }
    EXPECT_FALSE(read_settled_bed(file, 42).has_value()) << "a damaged file";
    EXPECT_FALSE(read_settled_bed(file.string() + ".absent", 42).has_value());
    fs::remove(file);
}

TEST(ImpactRun, RigidPlateHoldsStill) {
    const CaseConfig config = coarse_case("fig8b", {"time.duration=0.002"});
    RunOptions options;
    options.model = PlateModelKind::rigid;
    const RunResult run = run_impact(config, options);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    EXPECT_EQ(run.model, "rigid");
    for (const Real w : run.series.w_center_m) {
        EXPECT_EQ(w, 0.0);
    }
    // The ball still bounces off the rigid plate, at its restitution.
    ASSERT_TRUE(run.rebound_speed_m_s.has_value());
    EXPECT_NEAR(*run.rebound_speed_m_s / run.impact_speed_m_s,
                config.materials.pair("steel", "acrylic").restitution, 0.01);
}

TEST(ImpactRun, FullPlateIsPreloadedAtRestBeforeTheImpact) {
    // The full plate's preload u0 = K^-1 T^T W holds the bed's weight as the modal one does.
    const CaseConfig config = coarse_case(
        "fig8b", {"impactor.enabled=false", "time.duration=0.01", "plate.model=\"full\""});
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    EXPECT_EQ(run.model, "full");
    ASSERT_GT(run.particle_count, 100);
    Real drift = 0.0;
    for (const Real w : run.series.w_center_m) {
        drift = std::max(drift, std::abs(w));
    }
    EXPECT_LT(drift, 0.5e-3 * 1e-3);
}

TEST(ImpactRun, FullAndModalPlatesRunOneCase) {
    // Same particles, DEM step and phases; the run ends on a whole FEM step; on a coarse mesh
    // the full plate's first peak lies under the 24-mode basis's, which is too stiff under the
    // ball (docs/design.md, "How many modes the impact needs"), by about the 10 % the modal
    // convergence study gives there.
    // A usual FEM step longer than the impact's, so that both kinds of step are taken.
    const CaseConfig config = coarse_case("fig8b", {"time.duration=0.005", "time.full_dt=2.5e-5"});
    RunOptions full_model;
    full_model.model = PlateModelKind::full;
    const RunResult full = run_impact(config, full_model);
    const RunResult modal = run_impact(config);
    ASSERT_EQ(full.status, RunStatus::completed) << full.error;
    EXPECT_EQ(full.particle_count, modal.particle_count);
    EXPECT_EQ(full.dt_s, modal.dt_s);
    ASSERT_TRUE(full.full_plate.has_value());
    EXPECT_EQ(full.steps % full.full_plate->substeps, 0);
    const auto impact_substeps = std::llround(full.full_plate->impact_fem_dt_s / full.dt_s);
    EXPECT_EQ(full.full_plate->substeps % impact_substeps, 0);
    EXPECT_GT(full.full_plate->impact_fem_steps, 0);
    EXPECT_EQ((full.full_plate->fem_steps - full.full_plate->impact_fem_steps) *
                      full.full_plate->substeps +
                  full.full_plate->impact_fem_steps * impact_substeps,
              full.steps);
    EXPECT_NEAR(full.full_plate->fem_dt_s, config.time.full_dt,
                0.5 * full.full_plate->impact_fem_dt_s);
    const ResponseMetrics f = analyse_response(full.series.t_s, full.series.w_center_m);
    const ResponseMetrics m = analyse_response(modal.series.t_s, modal.series.w_center_m);
    EXPECT_GT(m.peak_displacement_m, f.peak_displacement_m);
    EXPECT_LT(m.peak_displacement_m, 1.25 * f.peak_displacement_m);
    EXPECT_LT(full.energy.balance_relative_error, 0.05);
}

// The rigid attachment (the footprint tied to the container by master-slave elimination) in
// the coupled run, undamped: the plate, the container and the ball exchange energy without
// creating or losing any beyond the contacts' own dissipation, in both plate models.
TEST(ImpactRun, RigidAttachmentConservesEnergyUndamped) {
    const CaseConfig config = coarse_case(
        "fig8a_empty",
        {"time.duration=0.01", "container.attachment=\"rigid\"", "damping.zeta=[0.0, 0.0]"});
    for (const PlateModelKind kind : {PlateModelKind::modal, PlateModelKind::full}) {
        RunOptions options;
        options.model = kind;
        const RunResult run = run_impact(config, options);
        ASSERT_EQ(run.status, RunStatus::completed) << run.error;
        const RunEnergy& e = run.energy;
        std::printf("%s: balance %.2e of the input, Rayleigh %.2e J\n", run.model.c_str(),
                    e.balance_relative_error, e.dissipated_rayleigh_j);
        EXPECT_LT(std::abs(e.dissipated_rayleigh_j), 1e-9 * e.input_j);
        EXPECT_LT(e.balance_relative_error, 2e-3) << run.model;
        // The ball has left the plate and most of its energy is in the plate's vibration.
        EXPECT_GT(e.kinetic_j + e.strain_j, 0.2 * e.input_j) << run.model;
    }
}

// The rigid attachment on the empty box's own mesh (44 x 44 x 1), undamped and with an
// elastic ball: the plate between the ball and the tied footprint is a layer on a rigid floor,
// whose compression and shear the basis holds as vectors of 97 and 138 kHz and a few tens of
// milligrams at the patch. The staggered coupling cannot follow them at the DEM step: kept,
// they created 10 times the ball's energy within the first contact. The modal plate leaves
// them out (plate/coupled_modes.hpp); kept on purpose, the run's energy check stops the run
// at the step where it blows up and names the vector. On the basis of 15 eigenmodes and Ritz
// vectors the layer's vectors are Ritz vectors; the study's basis (with the impact's modes
// and residual) is judged after it.
TEST(ImpactRun, RigidAttachmentOnTheCaseMeshConservesEnergyWithAnElasticBall) {
    const std::vector<std::string> elastic = {
        "container.attachment=\"rigid\"", "damping.zeta=[0.0, 0.0]",
        "restitution.acrylic-steel=1.0", "time.duration=0.004"};
    std::vector<std::string> ritz_basis = elastic;
    ritz_basis.insert(ritz_basis.end(), {"modes.enrichment=\"ritz\"", "modes.impact_modes=0",
                                         "modes.impact_residual=false"});
    const CaseConfig config = study_case("fig8a_empty", ritz_basis);
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    ASSERT_FALSE(run.modes_left_out_hz.empty());
    for (const Real f : run.modes_left_out_hz) {
        EXPECT_GT(f, 50e3);  // the layer's, not the plate's bending
    }
    EXPECT_LT(run.left_out_compliance_share, max_left_out_compliance_share);
    EXPECT_LT(run.energy.balance_relative_error, 2e-3);
    // Elastic: the ball keeps or hands the plate all its energy.
    EXPECT_LT(std::abs(run.energy.dissipated_contact_j), 2e-3 * run.energy.input_j);
    ASSERT_TRUE(run.rebound_speed_m_s.has_value());
    // The full model of the same case (dt 2.5 us, its FEM step 5 us at the impact) sends the
    // ball back at 3.686 m/s.
    EXPECT_NEAR(*run.rebound_speed_m_s, 3.686, 0.03 * 3.686);

    RunOptions every_vector;
    every_vector.coupling_rate_limit = std::numeric_limits<Real>::infinity();
    const RunResult unstable = run_impact(config, every_vector);
    EXPECT_EQ(unstable.status, RunStatus::failed);
    EXPECT_NE(unstable.error.find("energy balance is off by"), std::string::npos) << unstable.error;
    EXPECT_NE(unstable.error.find("(t = "), std::string::npos) << unstable.error;
    EXPECT_NE(unstable.error.find("basis vector 30 of 30 (137814 Hz)"), std::string::npos)
        << unstable.error;
    EXPECT_LT(unstable.steps, 200);  // stopped within the first contact

    // The study's basis: the same rebound. Its ledger closes to 5e-3 of the input at the
    // automatic step of 4.36 us (1.5e-3 without the impact residual; the full model's own
    // undamped run of the distributed case, 6e-3): the residual's stiff band under the tied
    // footprint, coupled explicitly at that step, is not yet as tight as the modes.
    const RunResult study = run_impact(study_case("fig8a_empty", elastic));
    ASSERT_EQ(study.status, RunStatus::completed) << study.error;
    EXPECT_LT(study.left_out_compliance_share, max_left_out_compliance_share);
    EXPECT_LT(study.energy.balance_relative_error, 6e-3);
    ASSERT_TRUE(study.rebound_speed_m_s.has_value());
    EXPECT_NEAR(*study.rebound_speed_m_s, 3.686, 0.03 * 3.686);
}

TEST(ImpactRun, FullPlateRefusesAFemStepOfOneDemStep) {
    // Rounded to whole DEM steps, 1.2 dt is one: an explicit coupling, unstable under the ball.
    const CaseConfig config =
        coarse_case("fig8b", {"time.duration=0.001", "time.dt=5e-7", "time.full_dt=6e-7"});
    RunOptions full_model;
    full_model.model = PlateModelKind::full;
    try {
        (void)run_impact(config, full_model);
        FAIL() << "a FEM step of one DEM step was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("time.full_dt"), std::string::npos)
            << error.what();
        EXPECT_NE(std::string(error.what()).find("0.750000 us"), std::string::npos) << error.what();
    }
}

TEST(ImpactRun, ModalDampingRingsAtItsRatioAndTheFullModelRefusesIt) {
    // damping.model = "modal": every vector at zeta_all, so the empty box's free decay at f1
    // has that ratio whatever the Rayleigh keys still say (zeta = 1.5 % at modes 1 and 2).
    const CaseConfig config = coarse_case(
        "fig8a_empty", {"time.duration=0.3", "damping.model=\"modal\"", "damping.zeta_all=0.03"});
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    EXPECT_EQ(run.damping_model, "modal");
    EXPECT_EQ(run.rayleigh_alpha, 0.0);
    const ResponseMetrics m = analyse_response(run.series.t_s, run.series.w_center_m);
    EXPECT_NEAR(m.equivalent_damping_ratio, 0.03, 0.03 * 0.03);
    // The full model has no sparse damping matrix for one ratio over all its modes.
    RunOptions full_model;
    full_model.model = PlateModelKind::full;
    try {
        (void)run_impact(config, full_model);
        FAIL() << "the full model took a constant modal ratio";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("damping.zeta_all"), std::string::npos)
            << error.what();
    }
}

TEST(ImpactRun, ContactsMatchTheForceSeriesAndTheBallsMomentum) {
    // Output every DEM step: impact_force_n is the ball's force on the plate, its largest value
    // within the first contact that contact's peak; impulse-momentum on the ball holds (to the
    // DEM's accuracy: 2e-5 of the impulse measured).
    const CaseConfig config = coarse_case(
        "plate_bare", {"time.duration=0.002", "time.output_interval=2.5e-6", "time.dt=2.5e-6"});
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    ASSERT_FALSE(run.impact_contacts.empty());
    const ImpactContact& first = run.impact_contacts.front();
    Real largest = 0.0;
    for (std::size_t k = 0; k < run.series.t_s.size(); ++k) {
        EXPECT_GE(run.series.impact_force_n[k], 0.0);
        if (run.series.t_s[k] <= first.start_s + first.duration_s + 1e-9) {
            largest = std::max(largest, run.series.impact_force_n[k]);
        }
    }
    EXPECT_EQ(largest, first.peak_force_n);
    const Real ball_mass = config.materials.material("steel").density * pi / 6.0 *
                           std::pow(config.impactor.diameter, 3);
    EXPECT_NEAR(first.speed_before_m_s, -run.impact_speed_m_s, 1e-3 * run.impact_speed_m_s);
    EXPECT_NEAR(first.impulse_n_s,
                ball_mass * (first.speed_after_m_s - first.speed_before_m_s) +
                    ball_mass * standard_gravity * (first.duration_s + run.dt_s),
                1e-4 * first.impulse_n_s);
}

TEST(ImpactRun, StopRequestKeepsWhatWasRecorded) {
    const CaseConfig config = coarse_case("fig8b", {"time.duration=0.01"});
    std::atomic<bool> stop{true};
    RunOptions options;
    options.stop_requested = &stop;
    const RunResult run = run_impact(config, options);
    EXPECT_EQ(run.status, RunStatus::interrupted);
    EXPECT_EQ(run.steps, 1);
    EXPECT_FALSE(run.series.t_s.empty());
}

}  // namespace
}  // namespace pdamp

// The sweep's runner on tiny sweeps of the coarse plate: results independent of the job count
// and equal to a lone run of the case, --resume skipping finished cases, sweep.csv rebuilt from
// the folders equal to the one written as the cases finished, a failing case kept as a row,
// the basis and the settled bed computed once each.

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pdamp/study/case_run.hpp"
#include "pdamp/study/sweep_results.hpp"
#include "pdamp/study/sweep_runner.hpp"
#include "pdamp/study/sweep_table.hpp"
#include "sweep_test_support.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// A plate coarse enough for seconds a case, a short ring-down and a short settling.
const std::vector<std::string> coarse = {"mesh.nx=10",
                                         "mesh.ny=10",
                                         "mesh.nz=1",
                                         "modes.count=12",
                                         "time.duration=0.03",
                                         "time.settle_time=0.05",
                                         "time.output_interval=1e-4"};

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    EXPECT_TRUE(in) << file;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// sweep.csv without its wall_time_s column (the one thing a rerun changes).
std::string without_wall_time(const std::string& csv) {
    std::istringstream lines(csv);
    std::string line, out;
    std::getline(lines, line);
    std::size_t column = 0;
    for (std::size_t at = 0; line.substr(at, line.find(',', at) - at) != "wall_time_s";
         at = line.find(',', at) + 1) {
        ++column;
    }
    lines.seekg(0);
    while (std::getline(lines, line)) {
        std::vector<std::string> cells;
        std::stringstream row(line);
        for (std::string cell; std::getline(row, cell, ',');) {
            cells.push_back(cell);
        }
        cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(column));
        for (const std::string& cell : cells) {
            out += cell + ",";
        }
        out += "\n";
    }
    return out;
}

/// Cache entries whose name starts with `prefix`, without their lock files (core/file_lock.hpp).
int files_named(const fs::path& folder, const std::string& prefix) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        count += name.rfind(prefix, 0) == 0 && entry.path().extension() != ".lock" ? 1 : 0;
    }
    return count;
}

class SweepRun : public ::testing::Test {
  protected:
    void SetUp() override {
        m_folder = test::test_folder();
        use_cache("cache");
    }
    void use_cache(const std::string& name) {
        ::setenv("PDAMP_CACHE_DIR", (m_folder / name).c_str(), 1);
    }

    SweepOutcome run(const std::string& out, int jobs, bool resume = false) {
        SweepRunOptions options;
        options.jobs = jobs;
        options.resume = resume;
        return run_sweep(m_sweep, m_cases, m_folder / out, options);
    }
    void make(const std::string& body, const std::vector<std::string>& overrides = coarse) {
        m_sweep = load_sweep(test::write_sweep(m_folder, body));
        m_cases = expand_sweep(m_sweep, overrides);
    }

    fs::path m_folder;
    SweepConfig m_sweep;
    std::vector<SweepCase> m_cases;
};

TEST_F(SweepRun, ResultsDoNotDependOnTheJobCountAndEqualALoneRun) {
    make("seeds = [1, 2]\n[vary]\n\"particles.mass_ratio\" = [0.05, 0.1]\n");
    ASSERT_EQ(m_cases.size(), 4u);
    const SweepOutcome one = run("one", 1);
    EXPECT_EQ(one.completed, 4);
    use_cache("cache2");  // the two-job sweep computes its basis and beds afresh
    const SweepOutcome two = run("two", 2);
    EXPECT_EQ(two.completed, 4);
    const std::string csv = read_text(m_folder / "one" / "sweep.csv");
    EXPECT_EQ(without_wall_time(csv), without_wall_time(read_text(m_folder / "two" / "sweep.csv")));
    EXPECT_NE(csv.find("\n0.1,2,"), std::string::npos) << csv;
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(read_text(case_folder(m_folder / "one", i) / "timeseries.csv"),
                  read_text(case_folder(m_folder / "two", i) / "timeseries.csv"))
            << "case " << i;
    }
    // A case's folder is what `pdamp run` writes for its config.
    const CaseRun lone = run_case(m_cases[3].config, m_folder / "lone", {});
    EXPECT_EQ(read_text(m_folder / "lone" / "timeseries.csv"),
              read_text(case_folder(m_folder / "two", 3) / "timeseries.csv"));
    EXPECT_EQ(lone.result.particle_count > 0, true);
}

TEST_F(SweepRun, ResumeSkipsTheCompletedCasesAndRunsTheRest) {
    make("[vary]\n\"particles.mass_ratio\" = [0.05, 0.1]\n");
    ASSERT_EQ(run("out", 2).completed, 2);
    const fs::path out = m_folder / "out";
    const std::string first_summary = read_text(case_folder(out, 0) / "summary.json");
    const std::string csv = read_text(out / "sweep.csv");
    fs::remove(case_folder(out, 1) / "summary.json");  // as if the sweep stopped during case 1

    const SweepOutcome resumed = run("out", 2, true);
    EXPECT_EQ(resumed.skipped, 1);
    EXPECT_EQ(resumed.run, 1);
    EXPECT_EQ(resumed.completed, 1);
    EXPECT_EQ(read_text(case_folder(out, 0) / "summary.json"), first_summary);
    EXPECT_EQ(without_wall_time(read_text(out / "sweep.csv")), without_wall_time(csv));

    const SweepOutcome again = run("out", 2, true);
    EXPECT_EQ(again.skipped, 2);
    EXPECT_EQ(again.run, 0);
}

TEST_F(SweepRun, AStoppedSweepKeepsItsRowsAndResumeFinishesIt) {
    make("seeds = [1, 2, 3]\n");
    std::atomic<bool> stop{false};
    SweepRunOptions options;
    options.jobs = 1;
    options.stop_requested = &stop;
    options.progress = [&stop](const SweepProgress& p) { stop = stop || p.done == 1; };
    const SweepOutcome stopped = run_sweep(m_sweep, m_cases, m_folder / "out", options);
    EXPECT_EQ(stopped.completed, 1);
    EXPECT_EQ(stopped.not_started, 2);
    const std::string csv = read_text(m_folder / "out" / "sweep.csv");
    EXPECT_NE(csv.find(",completed,0,\n"), std::string::npos) << csv;
    EXPECT_EQ(csv.find(",1,\n"), std::string::npos) << csv;

    const SweepOutcome resumed = run("out", 2, true);
    EXPECT_EQ(resumed.skipped, 1);
    EXPECT_EQ(resumed.completed, 2);
    EXPECT_EQ(collect_sweep(m_sweep, m_cases, m_folder / "out").tables.rows, 3);
}

TEST_F(SweepRun, TheCsvRebuiltFromTheFoldersIsTheOneWrittenAsCasesFinished) {
    make("seeds = [1, 2, 3]\n");
    ASSERT_EQ(run("out", 2).completed, 3);
    const fs::path out = m_folder / "out";
    const std::string incremental = read_text(out / "sweep.csv");
    fs::remove(out / "sweep.csv");
    EXPECT_EQ(collect_sweep(m_sweep, m_cases, out).tables.rows, 3);
    EXPECT_EQ(read_text(out / "sweep.csv"), incremental);

    // A job array: each case alone, sweep.csv left alone, then gathered.
    for (int i = 0; i < 3; ++i) {
        SweepRunOptions options;
        options.only_case = i;
        const SweepOutcome single = run_sweep(m_sweep, m_cases, m_folder / "array", options);
        EXPECT_EQ(single.completed, 1);
        EXPECT_TRUE(single.csv.empty());
    }
    EXPECT_FALSE(fs::exists(m_folder / "array" / "sweep.csv"));
    EXPECT_EQ(collect_sweep(m_sweep, m_cases, m_folder / "array").tables.rows, 3);
    EXPECT_EQ(without_wall_time(read_text(m_folder / "array" / "sweep.csv")),
              without_wall_time(incremental));
}

TEST_F(SweepRun, APrecisionDrivenSweepStoppedAndResumedRunsTheSameSeeds) {
    make("target_ci = \"10 %\"\nmin_seeds = 2\nmax_seeds = 6\n");
    ASSERT_EQ(m_cases.size(), 6u);
    const SweepOutcome whole = run("whole", 2);
    EXPECT_EQ(whole.points, 1);
    const PointPlan& point = whole.plan.points.front();
    EXPECT_TRUE(point.finished);
    EXPECT_EQ(point.seeds_planned, whole.completed);
    EXPECT_EQ(point.target_met, point.zeta.relative_half_width() <= 0.1);

    std::atomic<bool> stop{false};
    SweepRunOptions options;
    options.jobs = 1;
    options.stop_requested = &stop;
    options.progress = [&stop](const SweepProgress& p) { stop = stop || p.done == 1; };
    EXPECT_EQ(run_sweep(m_sweep, m_cases, m_folder / "parts", options).completed, 1);
    const SweepOutcome resumed = run("parts", 2, true);
    EXPECT_EQ(resumed.skipped, 1);
    EXPECT_EQ(without_wall_time(read_text(m_folder / "parts" / "sweep.csv")),
              without_wall_time(read_text(m_folder / "whole" / "sweep.csv")));
    EXPECT_EQ(read_text(m_folder / "parts" / "sweep_summary.csv"),
              read_text(m_folder / "whole" / "sweep_summary.csv"));
}

TEST_F(SweepRun, AFailingCaseIsARowAndTheOthersRunOn) {
    // 90 % of m1 in 4 mm spheres is more than the box holds: the run refuses it once m1 is known
    // (pdamp sweep refuses it before any case starts; the runner alone goes on).
    make("[vary]\n\"particles.mass_ratio\" = [0.9, 0.05]\n");
    const SweepOutcome outcome = run("out", 2);
    EXPECT_EQ(outcome.completed, 1);
    EXPECT_EQ(outcome.failed, 1);
    const std::string csv = read_text(m_folder / "out" / "sweep.csv");
    EXPECT_NE(csv.find("\n0.9,,,,,,,,failed,0,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("fit the container's cavity"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",completed,1,\n"), std::string::npos) << csv;
    EXPECT_TRUE(fs::exists(case_folder(m_folder / "out", 0) / "failure.json"));
}

TEST_F(SweepRun, TheBasisAndABedSharedByCasesAreComputedOnce) {
    // The drop height comes after the settling: one bed for the three cases, and one basis.
    make("[vary]\n\"impactor.drop_height\" = [\"0.5 m\", \"0.7 m\", \"0.99 m\"]\n");
    std::vector<std::string> notes;
    SweepRunOptions options;
    options.jobs = 2;
    options.note = [&notes](const std::string& line) { notes.push_back(line); };
    const SweepOutcome outcome = run_sweep(m_sweep, m_cases, m_folder / "out", options);
    EXPECT_EQ(outcome.completed, 3);
    EXPECT_EQ(notes.size(), 1u);
    EXPECT_EQ(files_named(m_folder / "cache", "basis-"), 1);
    EXPECT_EQ(files_named(m_folder / "cache", "bed-"), 1);
    EXPECT_EQ(files_named(m_folder / "cache", "."), 0) << "a temporary file was left";
}

TEST_F(SweepRun, CasesOnTwoPlatesHaveTwoBases) {
    make("combine = \"zip\"\n[vary]\n\"mesh.nx\" = [10, 12]\n\"mesh.ny\" = [10, 12]\n",
         {"mesh.nz=1", "modes.count=12", "time.duration=0.01", "time.settle_time=0.05"});
    EXPECT_EQ(run("out", 2).completed, 2);
    EXPECT_EQ(files_named(m_folder / "cache", "basis-"), 2);
}

/// The equivalent damping ratio of each case, from its summary.json.
std::vector<Real> damping_ratios(const std::vector<SweepCase>& cases, const fs::path& out) {
    std::vector<Real> zeta;
    for (const SweepCase& c : cases) {
        const nlohmann::json summary =
            nlohmann::json::parse(read_text(case_folder(out, c.index) / "summary.json"));
        zeta.push_back(summary.at("equivalent_damping_ratio").get<Real>());
    }
    return zeta;
}

// The study's first finding on a short version of fig5_mass_ratio (coarse plate, 0.15 s):
// damping grows with lambda, and the empty box rings with the plate's own Rayleigh ratio at
// mode 1 (1.5 %, the one damping it then has). Box against cylinder (fig4_shape, seeds 1-3)
// within 15 % holds here too (10 %); steel against copper does not on this coarse version
// (22 %, against 10 % on the full sweep, README "Findings"), so it is not asserted here.
TEST_F(SweepRun, FindingDampingGrowsWithTheMassRatioOnAShortVersion) {
    const fs::path base = fs::path(PDAMP_SOURCE_DIR) / "configs" / "fig5_lambda_15.toml";
    const fs::path file = m_folder / "short.toml";
    std::ofstream(file) << "base = \"" << base.string()
                        << "\"\n[vary]\n\"particles.mass_ratio\" = [0.0, 0.15, 0.3]\n";
    m_sweep = load_sweep(file);
    m_cases = expand_sweep(m_sweep, {"mesh.nx=10", "mesh.ny=10", "mesh.nz=1", "modes.count=12",
                                     "time.duration=0.15", "time.settle_time=0.1"});
    ASSERT_EQ(run("out", 2).completed, 3);
    const std::vector<Real> zeta = damping_ratios(m_cases, m_folder / "out");
    EXPECT_NEAR(zeta[0], 0.015, 0.1 * 0.015);
    EXPECT_GT(zeta[1], zeta[0]);
    EXPECT_GT(zeta[2], zeta[1]);
}

TEST_F(SweepRun, FindingBoxAndCylinderDampAlikeOnAShortVersion) {
    m_sweep = load_sweep(fs::path(PDAMP_SOURCE_DIR) / "configs" / "sweeps" / "fig4_shape.toml");
    // A plain basis of 12 modes, as this short version was sized: with the default enriched
    // basis the cylinder's seed 2 has its decay fit window closed at 12.6 ms (the envelope
    // falls that fast at zeta ~ 0.1) and no damping ratio; the other five fit 0.096 to 0.129.
    m_cases = expand_sweep(m_sweep,
                           {"mesh.nx=10", "mesh.ny=10", "mesh.nz=1", "modes.count=12",
                            "modes.enrichment=none", "time.duration=0.15", "time.settle_time=0.1"});
    ASSERT_EQ(run("out", 2).completed, 6);
    const std::vector<Real> zeta = damping_ratios(m_cases, m_folder / "out");
    const Real box = (zeta[0] + zeta[1] + zeta[2]) / 3.0;
    const Real cylinder = (zeta[3] + zeta[4] + zeta[5]) / 3.0;
    EXPECT_LT(std::abs(box - cylinder), 0.15 * std::max(box, cylinder));
}

}  // namespace
}  // namespace pdamp

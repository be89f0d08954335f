// Designs over ranges: a Latin hypercube puts one point in every stratum of every input, a
// Morris trajectory changes one input per step by the grid's Delta, both reproducible from
// their seed; and a sweep file's [ranges] become cases with the design's values.

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "pdamp/study/sweep_config.hpp"
#include "pdamp/study/sweep_design.hpp"
#include "sweep_test_support.hpp"

namespace pdamp {
namespace {

TEST(SweepDesign, ALatinHypercubeFillsEveryStratumOfEveryInputOnce) {
    const std::vector<std::vector<Real>> x = latin_hypercube(4, 10, 7);
    ASSERT_EQ(x.size(), 10u);
    for (int k = 0; k < 4; ++k) {
        std::set<int> strata;
        for (const std::vector<Real>& point : x) {
            ASSERT_GE(point[static_cast<std::size_t>(k)], 0.0);
            ASSERT_LT(point[static_cast<std::size_t>(k)], 1.0);
            strata.insert(static_cast<int>(point[static_cast<std::size_t>(k)] * 10.0));
        }
        EXPECT_EQ(strata.size(), 10u) << "input " << k;
    }
    EXPECT_EQ(latin_hypercube(4, 10, 7), x);
    EXPECT_NE(latin_hypercube(4, 10, 8), x);
}

TEST(SweepDesign, AMorrisTrajectoryChangesOneInputPerStepByDelta) {
    const MorrisDesign m = morris_trajectories(3, 5, 4, 11);
    EXPECT_NEAR(m.delta, 2.0 / 3.0, 1e-15);
    ASSERT_EQ(m.points.size(), 5u * 4u);
    for (int t = 0; t < 5; ++t) {
        std::set<int> changed;
        for (int step = 1; step <= 3; ++step) {
            const std::size_t at = static_cast<std::size_t>(t * 4 + step);
            const int k = m.changed[at];
            changed.insert(k);
            for (int j = 0; j < 3; ++j) {
                const Real d = m.points[at][static_cast<std::size_t>(j)] -
                               m.points[at - 1][static_cast<std::size_t>(j)];
                EXPECT_NEAR(d, j == k ? m.step[at] : 0.0, 1e-15);
            }
            EXPECT_NEAR(std::abs(m.step[at]), m.delta, 1e-15);
        }
        EXPECT_EQ(changed.size(), 3u) << "every input changes once per trajectory";
        for (const std::vector<Real>& point : m.points) {
            for (const Real v : point) {
                const Real level = v * 3.0;
                EXPECT_NEAR(level, std::round(level), 1e-12);  // on the grid
                EXPECT_GE(v, 0.0);
                EXPECT_LE(v, 1.0);
            }
        }
    }
    EXPECT_EQ(morris_trajectories(3, 5, 4, 11).points, m.points);
}

TEST(SweepDesign, ASweepsRangesBecomeCasesWithTheDesignsValues) {
    const std::filesystem::path file =
        test::write_sweep(test::test_folder(),
                          "combine = \"lhs\"\n"
                          "samples = 5\n"
                          "seeds = [1, 2]\n"
                          "[set]\n"
                          "\"time.duration\" = \"0.3 s\"\n"
                          "[ranges]\n"
                          "\"restitution.steel-steel\" = [0.6, 0.95]\n"
                          "\"container.mass\" = [\"40 g\", \"80 g\"]\n"
                          "[vary]\n"
                          "\"particles.material\" = [\"steel\", \"copper\"]\n");
    const SweepConfig sweep = load_sweep(file);
    ASSERT_TRUE(sweep.design);
    EXPECT_EQ(sweep_case_count(sweep), 5 * 2 * 2);
    EXPECT_EQ(point_columns(sweep),
              (std::vector<std::string>{"restitution.steel-steel", "container.mass",
                                        "particles.material"}));
    const std::vector<SweepCase> cases = expand_sweep(sweep);
    const std::vector<std::vector<Real>> unit = latin_hypercube(2, 5, 1);
    for (const SweepCase& c : cases) {
        SCOPED_TRACE(c.index);
        const std::size_t d = static_cast<std::size_t>(c.index / 4);
        EXPECT_DOUBLE_EQ(c.config.materials.pair("steel", "steel").restitution,
                         0.6 + unit[d][0] * 0.35);
        EXPECT_NEAR(c.config.container->mass, 1e-3 * (40.0 + unit[d][1] * 40.0), 1e-15);
        EXPECT_EQ(c.config.particles.material, (c.index / 2) % 2 ? "copper" : "steel");
        EXPECT_EQ(c.config.time.duration, 0.3);
        EXPECT_EQ(c.values.back(), std::to_string(1 + c.index % 2));
    }
    EXPECT_NE(cases[0].values[1].find(" g"), std::string::npos);
}

TEST(SweepDesign, AMorrisSweepsPointsChangeOneRangePerStepAcrossTheVaried) {
    // Two trajectories over three ranges, crossed with two materials: point d * 2 + c holds
    // design point d with material c, so within a material consecutive design points of a
    // trajectory differ in exactly one range, by Delta of its width.
    const std::filesystem::path file =
        test::write_sweep(test::test_folder(),
                          "combine = \"morris\"\n"
                          "trajectories = 2\n"
                          "design_seed = 5\n"
                          "[ranges]\n"
                          "\"restitution.steel-steel\" = [0.6, 0.9]\n"
                          "\"friction_kinetic.steel-steel\" = [0.1, 0.25]\n"
                          "\"container.mass\" = [\"40 g\", \"70 g\"]\n"
                          "[vary]\n"
                          "\"particles.material\" = [\"steel\", \"copper\"]\n");
    const SweepConfig sweep = load_sweep(file);
    ASSERT_TRUE(sweep.design);
    EXPECT_EQ(sweep.design->point_count(), 2 * 4);
    EXPECT_EQ(sweep_point_count(sweep), 2 * 4 * 2);
    const std::vector<SweepCase> cases = expand_sweep(sweep);
    ASSERT_EQ(cases.size(), 16u);
    const auto inputs = [](const SweepCase& c) {
        const ContactPair& pair = c.config.materials.pair("steel", "steel");
        return std::vector<Real>{(pair.restitution - 0.6) / 0.3,
                                 (pair.friction_kinetic - 0.1) / 0.15,
                                 (c.config.container->mass - 0.040) / 0.030};
    };
    for (int material = 0; material < 2; ++material) {
        EXPECT_EQ(cases[static_cast<std::size_t>(material)].config.particles.material,
                  material ? "copper" : "steel");
        for (int t = 0; t < 2; ++t) {
            for (int step = 1; step <= 3; ++step) {
                const int d = t * 4 + step;
                const std::vector<Real> now =
                    inputs(cases[static_cast<std::size_t>(d * 2 + material)]);
                const std::vector<Real> before =
                    inputs(cases[static_cast<std::size_t>((d - 1) * 2 + material)]);
                int changed = 0;
                for (std::size_t k = 0; k < 3; ++k) {
                    if (std::abs(now[k] - before[k]) > 1e-9) {
                        ++changed;
                        EXPECT_NEAR(std::abs(now[k] - before[k]), 2.0 / 3.0, 1e-9);
                    }
                }
                EXPECT_EQ(changed, 1) << "trajectory " << t << " step " << step;
            }
        }
    }
}

TEST(SweepDesign, ADesignsErrorsNameTheLineAndKey) {
    const auto error_of = [](const std::string& body) {
        try {
            (void)expand_sweep(load_sweep(test::write_sweep(test::test_folder(), body)));
        } catch (const InputError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error_of("combine = \"lhs\"\n[ranges]\n\"container.mass\" = [0.04, 0.08]\n")
                  .find("samples"),
              std::string::npos);
    EXPECT_NE(error_of("combine = \"lhs\"\nsamples = 3\n[ranges]\n\"container.mass\" = [0.08, "
                       "0.04]\n")
                  .find(":5:"),  // under the base line write_sweep adds
              std::string::npos);
    EXPECT_NE(error_of("combine = \"morris\"\ntrajectories = 2\nlevels = 3\n[ranges]\n"
                       "\"container.mass\" = [0.04, 0.08]\n")
                  .find("even"),
              std::string::npos);
    EXPECT_NE(error_of("samples = 3\n[vary]\n\"container.mass\" = [0.04]\n").find("lhs"),
              std::string::npos);
    // A value the case refuses points at its range.
    EXPECT_NE(error_of("combine = \"lhs\"\nsamples = 3\n[ranges]\n"
                       "\"restitution.steel-steel\" = [0.9, 1.5]\n")
                  .find("key 'ranges.restitution.steel-steel'"),
              std::string::npos);
}

}  // namespace
}  // namespace pdamp

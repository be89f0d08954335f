#include <fstream>

#include <fmt/core.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/dem/time_step.hpp"
#include "pdamp/sim/time_step_choice.hpp"

namespace pdamp {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path config_dir = std::filesystem::path(PDAMP_SOURCE_DIR) / "configs";

TEST(TimeStepChoice, AutomaticStepResolvesEveryPairsContact) {
    const CaseConfig config = load_case(config_dir / "fig8b.toml");
    const TimeStepChoice choice = choose_time_step(config);
    ASSERT_EQ(choice.pairs.size(), 3u);
    EXPECT_TRUE(choice.automatic);
    EXPECT_NEAR(choice.speed_m_s, 4.407, 1e-3);
    for (const PairTiming& pair : choice.pairs) {
        EXPECT_GE(pair.contact_time_s / choice.dt_s, pair.steps_per_contact * (1.0 - 1e-12))
            << pair.name;
        EXPECT_GE(pair.steps_per_contact, 30.0);
    }
    // Steel spheres of 4 mm on each other are the stiffest, lightest pair: about 9 us at 4.4 m/s.
    EXPECT_THAT(choice.pairs.front().name, HasSubstr("particle-particle (steel-steel)"));
    EXPECT_NEAR(choice.shortest_contact_time_s, choice.pairs.front().contact_time_s, 0.0);
    EXPECT_NEAR(choice.shortest_contact_time_s, 8.9e-6, 0.3e-6);
    // The 12.7 mm ball on acrylic is a long, soft contact.
    EXPECT_GT(choice.pairs.back().contact_time_s, 10.0 * choice.shortest_contact_time_s);
}

TEST(TimeStepChoice, GivenStepWithinTheLimitIsKept) {
    const CaseConfig config = load_case(config_dir / "fig8b.toml", {"time.dt=1e-7"});
    const TimeStepChoice choice = choose_time_step(config);
    EXPECT_FALSE(choice.automatic);
    EXPECT_EQ(choice.dt_s, 1e-7);
}

TEST(TimeStepChoice, TooLargeAStepIsRefusedWithTheLimit) {
    const CaseConfig config = load_case(config_dir / "fig8b.toml", {"time.dt=5e-6"});
    try {
        (void)choose_time_step(config);
        FAIL() << "a step of half the contact time was accepted";
    } catch (const InputError& error) {
        EXPECT_THAT(error.what(),
                    HasSubstr("--set time.dt=5e-6: key 'time.dt': time step 5e-06 s is too large"));
        EXPECT_THAT(
            error.what(),
            HasSubstr(fmt::format(
                "{:.4g}", choose_time_step(load_case(config_dir / "fig8b.toml")).largest_dt_s)));
    }
    const CaseConfig in_file = load_case(config_dir / "fig8b.toml");
    // Without a --set, the error points at the line of the file.
    CaseConfig edited = in_file;
    edited.time.dt = 5e-6;
    try {
        (void)choose_time_step(edited);
        FAIL();
    } catch (const InputError& error) {
        std::ifstream file(config_dir / "fig8b.toml");
        int line = 1;
        for (std::string text; std::getline(file, text) && text.rfind("dt = ", 0) != 0;) {
            ++line;
        }
        EXPECT_THAT(error.what(), HasSubstr("fig8b.toml:" + std::to_string(line) + ":"));
    }
}

TEST(TimeStepChoice, SlowerContactsAllowLongerSteps) {
    const CaseConfig fast = load_case(config_dir / "fig8b.toml");
    const CaseConfig slow = load_case(config_dir / "fig8b.toml", {"time.max_contact_speed=0.5"});
    // t_c ~ v^{-1/5}.
    EXPECT_NEAR(choose_time_step(slow).dt_s / choose_time_step(fast).dt_s,
                std::pow(4.4072 / 0.5, 0.2), 1e-3);
}

TEST(TimeStepChoice, BarePlateHasOnlyTheImpactorContact) {
    const TimeStepChoice choice = choose_time_step(load_case(config_dir / "plate_bare.toml"));
    ASSERT_EQ(choice.pairs.size(), 1u);
    EXPECT_THAT(choice.pairs[0].name, HasSubstr("impactor-plate (steel-acrylic)"));
}

}  // namespace
}  // namespace pdamp

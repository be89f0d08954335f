// The sweep file and its expansion to cases: grid against zip, seeds, exact values, the varied
// base, and the strict errors, each naming the sweep file, the line and the key.

#include <functional>
#include <initializer_list>

#include <gtest/gtest.h>

#include "pdamp/study/sweep_config.hpp"
#include "sweep_test_support.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;
using test::test_folder;
using test::write_sweep;

/// Expects an InputError whose message holds every one of `parts`.
void expect_input_error(const std::function<void()>& action,
                        std::initializer_list<std::string> parts) {
    try {
        action();
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
        const std::string what = error.what();
        for (const std::string& part : parts) {
            EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
        }
    }
}

void expect_sweep_error(const std::string& body, std::initializer_list<std::string> parts) {
    const fs::path file = write_sweep(test_folder(), body);
    expect_input_error([&] { (void)expand_sweep(load_sweep(file)); }, parts);
}

TEST(SweepConfig, GridCrossesTheListsFirstKeySlowestSeedsFastest) {
    const fs::path file = write_sweep(test_folder(),
                                      "seeds = [1, 2]\n"
                                      "[vary]\n"
                                      "\"particles.mass_ratio\" = [0.05, 0.1, 0.15]\n"
                                      "\"particles.material\" = [\"steel\", \"copper\"]\n");
    const SweepConfig sweep = load_sweep(file);
    EXPECT_EQ(sweep_case_count(sweep), 12);
    EXPECT_EQ(
        sweep_columns(sweep),
        (std::vector<std::string>{"particles.mass_ratio", "particles.material", "particles.seed"}));
    const std::vector<SweepCase> cases = expand_sweep(sweep);
    ASSERT_EQ(cases.size(), 12u);
    const Real ratios[] = {0.05, 0.1, 0.15};
    const char* materials[] = {"steel", "copper"};
    for (int i = 0; i < 12; ++i) {
        SCOPED_TRACE(i);
        const SweepCase& c = cases[static_cast<std::size_t>(i)];
        EXPECT_EQ(c.index, i);
        EXPECT_EQ(*c.config.particles.mass_ratio, ratios[i / 4]);
        EXPECT_EQ(c.config.particles.material, materials[(i / 2) % 2]);
        EXPECT_EQ(c.config.particles.seed, static_cast<std::uint64_t>(1 + i % 2));
        EXPECT_EQ(c.values.size(), 3u);
    }
    EXPECT_EQ(cases[7].values, (std::vector<std::string>{"0.1", "copper", "2"}));
}

TEST(SweepConfig, ZipPairsTheIthValuesAndSeedsRepeatEachPair) {
    const fs::path file = write_sweep(test_folder(),
                                      "combine = \"zip\"\n"
                                      "seeds = [7, 3, 5]\n"
                                      "[vary]\n"
                                      "\"particles.mass_ratio\" = [0.05, 0.1]\n"
                                      "\"particles.diameter\" = [\"4 mm\", \"6.35 mm\"]\n");
    const std::vector<SweepCase> cases = expand_sweep(load_sweep(file));
    ASSERT_EQ(cases.size(), 6u);
    const std::uint64_t seeds[] = {7, 3, 5};
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const ParticlesConfig& p = cases[i].config.particles;
        EXPECT_EQ(*p.mass_ratio, i < 3 ? 0.05 : 0.1);
        EXPECT_DOUBLE_EQ(p.diameter, i < 3 ? 4.0e-3 : 6.35e-3);
        EXPECT_EQ(p.seed, seeds[i % 3]);
    }
    EXPECT_EQ(cases[4].values, (std::vector<std::string>{"0.1", "6.35 mm", "3"}));
}

TEST(SweepConfig, ColumnsKeepTheFilesOrderAndDottedKeysMayBeTables) {
    const fs::path file = write_sweep(test_folder(),
                                      "[vary]\n"
                                      "particles.material = [\"copper\"]\n"
                                      "\"impactor.drop_height\" = [0.5, 1.0]\n");
    const SweepConfig sweep = load_sweep(file);
    EXPECT_EQ(sweep_columns(sweep),
              (std::vector<std::string>{"particles.material", "impactor.drop_height"}));
    const std::vector<SweepCase> cases = expand_sweep(sweep);
    ASSERT_EQ(cases.size(), 2u);
    EXPECT_EQ(cases[1].config.particles.material, "copper");
    EXPECT_EQ(cases[1].config.impactor.drop_height, 1.0);
    // A real that happens to be whole stays a real on its way to the case.
    EXPECT_EQ(cases[1].overrides.back(), "impactor.drop_height=1.0");
    EXPECT_EQ(cases[1].values.back(), "1.0");
}

TEST(SweepConfig, ValuesReachTheCaseExactly) {
    const fs::path file = write_sweep(test_folder(),
                                      "[vary]\n"
                                      "\"particles.mass_ratio\" = [0.146, 0.1 , 3e-2]\n");
    const std::vector<SweepCase> cases = expand_sweep(load_sweep(file));
    EXPECT_EQ(*cases[0].config.particles.mass_ratio, 0.146);
    EXPECT_EQ(*cases[1].config.particles.mass_ratio, 0.1);
    EXPECT_EQ(*cases[2].config.particles.mass_ratio, 3e-2);
    EXPECT_EQ(cases[2].values[0], "0.03");
}

TEST(SweepConfig, TheBaseMayBeVariedForCasesWithOtherKeys) {
    const fs::path folder = test_folder();
    const fs::path file = folder / "sweep.toml";
    const fs::path configs = fs::path(PDAMP_SOURCE_DIR) / "configs";
    std::ofstream(file) << "[vary]\nbase = [\"" << (configs / "fig4_box.toml").string() << "\", \""
                        << (configs / "fig4_cylinder.toml").string() << "\"]\n";
    const std::vector<SweepCase> cases = expand_sweep(load_sweep(file));
    ASSERT_EQ(cases.size(), 2u);
    EXPECT_EQ(cases[0].config.container->shape, ContainerShape::box);
    EXPECT_EQ(cases[1].config.container->shape, ContainerShape::cylinder);
    EXPECT_EQ(cases[1].values[0], (configs / "fig4_cylinder.toml").string());
}

TEST(SweepConfig, TheCommandLinesOverridesApplyToEveryCaseButNotToAVariedKey) {
    const fs::path file = write_sweep(test_folder(), "seeds = [1, 2]\n");
    const std::vector<SweepCase> cases = expand_sweep(load_sweep(file), {"mesh.nx=10"});
    ASSERT_EQ(cases.size(), 2u);
    EXPECT_EQ(cases[0].config.mesh.nx, 10);
    EXPECT_EQ(cases[1].config.mesh.nx, 10);
    expect_input_error([&] { (void)expand_sweep(load_sweep(file), {"particles.seed=4"}); },
                       {"--set particles.seed=4", "varied by the sweep"});
}

TEST(SweepConfig, StrictErrorsNameTheFileLineAndKey) {
    expect_sweep_error("seed = [1]\n[vary]\n\"particles.mass_ratio\" = [0.1]\n",
                       {"sweep.toml:2:", "key 'seed'", "unknown key"});
    expect_sweep_error("[vary]\n\"particles.mass_ratio\" = []\n",
                       {"sweep.toml:3:", "key 'vary.particles.mass_ratio'", "empty list"});
    expect_sweep_error(
        "combine = \"zip\"\n[vary]\n\"particles.mass_ratio\" = [0.1, 0.2]\n"
        "\"particles.material\" = [\"copper\"]\n",
        {"sweep.toml:5:", "key 'vary.particles.material'", "1 values",
         "'particles.mass_ratio' has 2"});
    expect_sweep_error("combine = \"cross\"\n[vary]\n\"particles.mass_ratio\" = [0.1]\n",
                       {"sweep.toml:2:", "key 'combine'", "\"grid\""});
    expect_sweep_error("[vary]\n\"particles.mass_ratio\" = 0.1\n",
                       {"sweep.toml:3:", "key 'vary.particles.mass_ratio'", "list of values"});
    expect_sweep_error("seeds = [1, 2, 1]\n", {"sweep.toml:2:", "key 'seeds'", "twice"});
    expect_sweep_error("seeds = [1]\n[vary]\n\"particles.seed\" = [2]\n",
                       {"sweep.toml:2:", "key 'seeds'", "same key"});
    expect_sweep_error("description = \"nothing\"\n", {"sweep.toml", "nothing to sweep"});
}

TEST(SweepConfig, AValueTheCaseRefusesIsAnErrorAtItsLineInTheSweep) {
    expect_sweep_error(
        "[vary]\n\"particles.mass_ratio\" = [0.1, 1.5]\n",
        {"sweep.toml:3:", "key 'vary.particles.mass_ratio'", "value 1.5, case 1", "< 1"});
    expect_sweep_error("[vary]\n\"particles.mas_ratio\" = [0.1]\n",
                       {"sweep.toml:3:", "key 'vary.particles.mas_ratio'", "did you mean"});
    expect_sweep_error("[vary]\n\"particles.material\" = [\"unobtainium\"]\n",
                       {"sweep.toml:3:", "key 'vary.particles.material'", "unobtainium"});
}

TEST(SweepConfig, TheBaseIsRequiredAndMustExist) {
    const fs::path folder = test_folder();
    std::ofstream(folder / "none.toml") << "seeds = [1]\n";
    expect_input_error([&] { (void)load_sweep(folder / "none.toml"); },
                       {"none.toml", "key 'base'", "missing"});
    std::ofstream(folder / "absent.toml") << "base = \"absent_case.toml\"\nseeds = [1]\n";
    expect_input_error([&] { (void)expand_sweep(load_sweep(folder / "absent.toml")); },
                       {"absent.toml:1:", "key 'base'", "cannot open case file",
                        (folder / "absent_case.toml").string()});
    expect_input_error([&] { (void)load_sweep(folder / "no_such_sweep.toml"); },
                       {"no_such_sweep.toml"});
}

}  // namespace
}  // namespace pdamp

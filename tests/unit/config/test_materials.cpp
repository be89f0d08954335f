#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config_test_support.hpp"
#include "pdamp/config/load.hpp"

namespace pdamp {
namespace {

using test::input_error;
using test::minimal_case;
using test::virtual_case_file;
using ::testing::HasSubstr;

const MaterialTable& library() {
    static const MaterialTable table =
        load_materials(std::filesystem::path(PDAMP_SOURCE_DIR) / "configs" / "materials.toml");
    return table;
}

TEST(Materials, LibraryHoldsTheStudysSolids) {
    for (const char* name : {"steel", "copper", "acrylic", "aluminium"}) {
        ASSERT_TRUE(library().contains(name)) << name;
        const Material& material = library().material(name);
        EXPECT_GT(material.density, 1000.0);
        EXPECT_GT(material.youngs_modulus, 1e9);
        EXPECT_GT(material.poisson_ratio, 0.2);
        EXPECT_LT(material.poisson_ratio, 0.5);
    }
    EXPECT_DOUBLE_EQ(library().material("steel").density, 7850.0);
    EXPECT_DOUBLE_EQ(library().material("steel").youngs_modulus, 210e9);
}

TEST(Materials, EveryPairHasAllThreeProperties) {
    for (const auto& [a, ma] : library().materials()) {
        for (const auto& [b, mb] : library().materials()) {
            const ContactPair pair = library().pair(a, b);
            EXPECT_GT(pair.restitution, 0.0);
            EXPECT_LE(pair.restitution, 1.0);
            EXPECT_LE(pair.friction_kinetic, pair.friction_static);
        }
    }
}

TEST(Materials, PairsAreSymmetric) {
    const ContactPair ab = library().pair("copper", "steel");
    const ContactPair ba = library().pair("steel", "copper");
    EXPECT_EQ(ab.restitution, ba.restitution);
    EXPECT_EQ(ab.friction_static, ba.friction_static);
    EXPECT_EQ(MaterialTable::pair_key("steel", "copper"), "copper-steel");
}

TEST(Materials, UnknownMaterialListsTheKnownOnes) {
    try {
        (void)library().material("brass");
        FAIL();
    } catch (const InputError& error) {
        EXPECT_THAT(error.what(), HasSubstr("unknown material 'brass'; known: acrylic, aluminium"));
    }
}

TEST(Materials, MissingPairSaysWhereToAddIt) {
    MaterialTable table;
    table.add_material({"a", 1.0, 1.0, 0.3});
    table.add_material({"b", 1.0, 1.0, 0.3});
    table.set_restitution("a", "b", 0.5);
    EXPECT_THROW((void)table.pair("a", "a"), InputError);
    try {
        (void)table.pair("b", "a");
        FAIL();
    } catch (const InputError& error) {
        EXPECT_THAT(error.what(), HasSubstr("no friction_static for the material pair 'a-b'"));
    }
}

TEST(Materials, CaseOverridesAPairAndAMaterialValue) {
    const CaseConfig config =
        parse_case(std::string(minimal_case) +
                       "[restitution]\nsteel-steel = 0.5\n"
                       "[materials.steel]\nyoungs_modulus = \"200 GPa\"\n"
                       "[materials.brass]\ndensity = 8500\nyoungs_modulus = 1e11\n"
                       "poisson_ratio = 0.34\n",
                   virtual_case_file());
    EXPECT_DOUBLE_EQ(config.materials.pair("steel", "steel").restitution, 0.5);
    EXPECT_DOUBLE_EQ(config.materials.pair("steel", "steel").friction_static,
                     library().pair("steel", "steel").friction_static);
    EXPECT_DOUBLE_EQ(config.materials.material("steel").youngs_modulus, 200e9);
    EXPECT_DOUBLE_EQ(config.materials.material("steel").density, 7850.0);
    EXPECT_DOUBLE_EQ(config.materials.material("brass").density, 8500.0);
}

TEST(Materials, BadValuesAreRefused) {
    EXPECT_THAT(input_error(std::string(minimal_case) + "[restitution]\nsteel-steel = 1.5\n"),
                HasSubstr("key 'restitution.steel-steel': expected a value > 0 and <= 1"));
    EXPECT_THAT(input_error(std::string(minimal_case) + "[friction_kinetic]\nsteel-steel = 0.9\n"),
                HasSubstr("sliding friction cannot exceed static friction"));
    EXPECT_THAT(input_error(std::string(minimal_case) + "[restitution]\nsteel = 0.5\n"),
                HasSubstr("expected a pair of material names joined by '-'"));
    EXPECT_THAT(input_error(std::string(minimal_case) + "[restitution]\nsteel-brass = 0.5\n"),
                HasSubstr("the pair names the unknown material 'brass'"));
    EXPECT_THAT(input_error(std::string(minimal_case) + "[materials.brass]\ndensity = 8500\n"),
                HasSubstr("key 'materials.brass.youngs_modulus': missing"));
    EXPECT_THAT(input_error(std::string(minimal_case) + "[materials.steel]\npoisson_ratio = 0.5\n"),
                HasSubstr("key 'materials.steel.poisson_ratio': expected a value > -1 and < 0.5"));
}

TEST(Materials, CaseMaterialsFileMustExist) {
    EXPECT_THAT(input_error(std::string("materials_file = \"nope.toml\"\n") + minimal_case),
                HasSubstr("key 'materials_file': cannot open materials file"));
}

}  // namespace
}  // namespace pdamp

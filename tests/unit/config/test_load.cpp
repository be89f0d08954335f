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

const std::string file_name = virtual_case_file().string();

TEST(LoadCase, MinimalCaseTakesTheDefaults) {
    const CaseConfig config = parse_case(minimal_case, virtual_case_file());
    EXPECT_DOUBLE_EQ(config.plate.length, 0.4);
    EXPECT_DOUBLE_EQ(config.plate.width, 0.4);
    EXPECT_DOUBLE_EQ(config.plate.thickness, 0.005);
    EXPECT_EQ(config.plate.material, "acrylic");
    EXPECT_EQ(config.plate.model, PlateModelKind::modal);
    EXPECT_EQ(config.mesh.source, MeshSource::structured);
    EXPECT_FALSE(config.container.has_value());
    EXPECT_TRUE(config.particles.empty());
    EXPECT_FALSE(config.impactor.enabled);
    EXPECT_DOUBLE_EQ(config.time.dt, 0.0);
    EXPECT_DOUBLE_EQ(config.damping.alpha, 0.0);
    EXPECT_DOUBLE_EQ(config.materials.material("acrylic").youngs_modulus, 3.2e9);
}

TEST(LoadCase, ResolvedConfigHoldsEveryValueInSi) {
    const CaseConfig config = parse_case(minimal_case, virtual_case_file());
    EXPECT_THAT(config.resolved_toml, HasSubstr("length = 0.4"));
    EXPECT_THAT(config.resolved_toml, HasSubstr("thickness = 0.005"));
    EXPECT_THAT(config.resolved_toml, HasSubstr("[time]"));
    EXPECT_THAT(config.resolved_toml, HasSubstr("output_interval = 5e-05"));
    // The resolved text is itself a valid case that resolves to itself.
    const CaseConfig again = parse_case(config.resolved_toml, virtual_case_file());
    EXPECT_EQ(again.resolved_toml, config.resolved_toml);
}

TEST(LoadCase, TypoInAKeyNamesFileLineAndSuggestion) {
    const std::string message = input_error(std::string(minimal_case) + "settle_tme = 0.2\n");
    EXPECT_THAT(message, HasSubstr(file_name + ":10:1: key 'time.settle_tme': unknown key"));
    EXPECT_THAT(message, HasSubstr("did you mean 'time.settle_time'?"));
}

TEST(LoadCase, TypoInARequiredKeyIsReportedAtTheTypo) {
    const std::string message = input_error(R"(
[plate]
length = 0.4
width = 0.4
thicknes = 0.005
material = "acrylic"
[time]
duration = 0.1
)");
    EXPECT_THAT(message, HasSubstr(file_name + ":5:1: key 'plate.thicknes': unknown key (did you "
                                               "mean 'plate.thickness'?)"));
}

TEST(LoadCase, UnknownTableIsAnError) {
    const std::string message = input_error(std::string(minimal_case) + "[plaet]\nx = 1\n");
    EXPECT_THAT(message, HasSubstr(":10:2: key 'plaet': unknown key (did you mean 'plate'?)"));
}

TEST(LoadCase, WrongTypeSaysWhatWasExpected) {
    const std::string message = input_error(R"(
[plate]
length = true
width = 0.4
thickness = 0.005
material = "acrylic"
[time]
duration = 0.1
)");
    EXPECT_THAT(message, HasSubstr(file_name + ":3:10: key 'plate.length': expected a length"));
    EXPECT_THAT(message, HasSubstr("got true"));
}

TEST(LoadCase, IntegerKeyRefusesAFloat) {
    const std::string message = input_error(std::string(minimal_case) + "[mesh]\nnx = 2.5\n");
    EXPECT_THAT(message, HasSubstr("key 'mesh.nx': expected an integer; got the number 2.5"));
}

TEST(LoadCase, MissingValueNamesTheKeyAndItsTable) {
    const std::string message = input_error(R"(
[plate]
length = 0.4
width = 0.4
material = "acrylic"
[time]
duration = 0.1
)");
    EXPECT_THAT(message, HasSubstr(file_name +
                                   ":2:1: key 'plate.thickness': missing; expected a length > 0"));
}

TEST(LoadCase, MissingTableNamesTheFile) {
    const std::string message = input_error("[time]\nduration = 0.1\n");
    EXPECT_THAT(message, HasSubstr(file_name + ": key 'plate.length': missing"));
}

TEST(LoadCase, OutOfRangeValues) {
    EXPECT_THAT(input_error(std::string(minimal_case) + "dt = -1e-6\n"),
                HasSubstr("key 'time.dt': expected a value >= 0; got -1e-06"));
    EXPECT_THAT(input_error(R"(
[plate]
length = "-400 mm"
width = 0.4
thickness = 0.005
material = "acrylic"
[time]
duration = 0.1
)"),
                HasSubstr("key 'plate.length': expected a value > 0; got -0.4"));
}

TEST(LoadCase, UnknownUnitIsAnError) {
    const std::string message =
        input_error(std::string(minimal_case) + "settle_time = \"2 fortnights\"\n");
    EXPECT_THAT(message, HasSubstr("key 'time.settle_time': unknown unit 'fortnights' for a time"));
    EXPECT_THAT(message, HasSubstr("accepted: s, ms, us"));
}

TEST(LoadCase, TomlSyntaxErrorHasItsLine) {
    const std::string message = input_error("[plate]\nlength = = 3\n");
    EXPECT_THAT(message, HasSubstr(file_name + ":2:"));
    EXPECT_THAT(message, HasSubstr("TOML syntax error"));
}

TEST(LoadCase, UnknownMaterial) {
    const std::string message = input_error(std::string(minimal_case) +
                                            "[impactor]\n"
                                            "material = \"unobtainium\"\ndiameter = 0.0127\n"
                                            "drop_height = 0.99\n");
    EXPECT_THAT(message, HasSubstr("key 'impactor.material': unknown material 'unobtainium'"));
}

const std::string box_case = std::string(minimal_case) + R"(
[container]
shape = "box"
inner_length = "60 mm"
inner_width = "60 mm"
inner_height = "8 mm"
mass = "60 g"
[particles]
material = "steel"
diameter = "4 mm"
)";

TEST(LoadCase, ParticlesNeedAMassRatioOrACount) {
    EXPECT_THAT(input_error(box_case), HasSubstr("key 'particles.mass_ratio': missing"));
    EXPECT_THAT(input_error(box_case + "mass_ratio = 0.1\ncount = 10\n"),
                HasSubstr("key 'particles.count': give either mass_ratio or count, not both"));
    EXPECT_THAT(input_error(box_case + "mass_ratio = 1.2\n"),
                HasSubstr("key 'particles.mass_ratio': expected a value >= 0 and < 1; got 1.2"));
    const CaseConfig config =
        parse_case(box_case + "mass_ratio = \"14.6 %\"\n", virtual_case_file());
    EXPECT_DOUBLE_EQ(*config.particles.mass_ratio, 0.146);
    EXPECT_FALSE(config.particles.empty());
}

TEST(LoadCase, ParticlesLargerThanTheCavity) {
    EXPECT_THAT(input_error(box_case + "count = 1\n", {"particles.diameter=\"9 mm\""}),
                HasSubstr("key 'particles.diameter': the particles must be smaller"));
}

TEST(LoadCase, ParticlesWithoutContainer) {
    EXPECT_THAT(input_error(std::string(minimal_case) +
                            "[particles]\nmaterial = \"steel\"\ndiameter = 0.004\ncount = 3\n"),
                HasSubstr("particles need a container"));
}

TEST(LoadCase, BoxRefusesCylinderKeys) {
    EXPECT_THAT(input_error(box_case + "count = 1\n", {"container.inner_diameter=0.05"}),
                HasSubstr("key 'container.inner_diameter': not used by a box container"));
}

TEST(LoadCase, ContainerLargerThanThePlate) {
    EXPECT_THAT(input_error(box_case + "count = 1\n", {"container.inner_length=0.398"}),
                HasSubstr("footprint (inner size plus two walls) must lie within the plate"));
}

TEST(LoadCase, ContainerAttachmentIsOneOfTheModels) {
    const CaseConfig distributed = parse_case(box_case + "count = 1\n", virtual_case_file());
    EXPECT_EQ(distributed.container->attachment, ContainerAttachment::distributed);
    EXPECT_NE(distributed.resolved_toml.find("attachment = \"distributed\""), std::string::npos);
    const CaseConfig rigid =
        parse_case(box_case + "count = 1\n", virtual_case_file(), {"container.attachment=rigid"});
    EXPECT_EQ(rigid.container->attachment, ContainerAttachment::rigid);
    EXPECT_THAT(input_error(box_case + "count = 1\n", {"container.attachment=glued"}),
                HasSubstr("key 'container.attachment': expected one of \"distributed\", "
                          "\"rigid\""));
}

TEST(LoadCase, DampingEitherRayleighOrRatios) {
    EXPECT_THAT(
        input_error(std::string(minimal_case) + "[damping]\nalpha = 1\nzeta = [0.01, 0.01]\n"),
        HasSubstr("give either alpha and beta, or zeta and zeta_modes, not both"));
    EXPECT_THAT(input_error(std::string(minimal_case) + "[damping]\nzeta = [0.01]\n"),
                HasSubstr("key 'damping.zeta': expected an array of 2 values"));
    EXPECT_THAT(input_error(std::string(minimal_case) +
                            "[damping]\nzeta = [0.01, 0.02]\nzeta_modes = [2, 2]\n"),
                HasSubstr("expected two different modes"));
    const CaseConfig config = parse_case(
        std::string(minimal_case) + "[damping]\nzeta = [\"1 %\", 0.02]\nzeta_modes = [1, 6]\n",
        virtual_case_file());
    ASSERT_TRUE(config.damping.zeta.has_value());
    EXPECT_DOUBLE_EQ((*config.damping.zeta)[0], 0.01);
    EXPECT_EQ(config.damping.zeta_modes[1], 6);
}

TEST(Overrides, ReplaceAndAddValues) {
    const CaseConfig config =
        parse_case(box_case + "count = 10\n", virtual_case_file(),
                   {"particles.material=copper", "plate.thickness=\"6 mm\"", "time.dt=1e-7",
                    "impactor.enabled=false", "particles.count=12"});
    EXPECT_EQ(config.particles.material, "copper");
    EXPECT_DOUBLE_EQ(config.plate.thickness, 0.006);
    EXPECT_DOUBLE_EQ(config.time.dt, 1e-7);
    EXPECT_EQ(*config.particles.count, 12);
    EXPECT_EQ(config.location_of("particles.material").file, "--set particles.material=copper");
}

TEST(Overrides, DisabledImpactorKeepsItsCheckedKeys) {
    const std::string with_ball = std::string(minimal_case) +
                                  "[impactor]\nmaterial = \"steel\"\ndiameter = 0.0127\n"
                                  "drop_height = 0.99\n";
    const CaseConfig config =
        parse_case(with_ball, virtual_case_file(), {"impactor.enabled=false"});
    EXPECT_FALSE(config.impactor.enabled);
    EXPECT_DOUBLE_EQ(config.impactor.drop_height, 0.99);
    EXPECT_THAT(input_error(with_ball, {"impactor.enabled=false", "impactor.diameter=-1"}),
                HasSubstr("key 'impactor.diameter': expected a value > 0"));
}

TEST(Overrides, BareWordWithSpacesIsAString) {
    const CaseConfig config = parse_case(minimal_case, virtual_case_file(), {"plate.width=350 mm"});
    EXPECT_DOUBLE_EQ(config.plate.width, 0.35);
}

TEST(Overrides, AreCheckedLikeTheFile) {
    EXPECT_THAT(input_error(minimal_case, {"plate.lenght=0.5"}),
                HasSubstr("--set plate.lenght=0.5: key 'plate.lenght': unknown key (did you mean "
                          "'plate.length'?)"));
    EXPECT_THAT(input_error(minimal_case, {"plate.length=-1"}),
                HasSubstr("--set plate.length=-1: key 'plate.length': expected a value > 0"));
    EXPECT_THAT(input_error(minimal_case, {"plate.length"}), HasSubstr("expected KEY=VALUE"));
    EXPECT_THAT(input_error(minimal_case, {"plate..length=1"}), HasSubstr("is not a dotted key"));
    EXPECT_THAT(input_error(minimal_case, {"plate.length.x=1"}),
                HasSubstr("'length' is a value, not a table"));
}

TEST(Overrides, LastOneWins) {
    const CaseConfig config =
        parse_case(minimal_case, virtual_case_file(), {"plate.length=0.5", "plate.length=0.6"});
    EXPECT_DOUBLE_EQ(config.plate.length, 0.6);
}

TEST(LoadCase, KeyLocationsPointAtTheLine) {
    const CaseConfig config = parse_case(minimal_case, virtual_case_file());
    EXPECT_EQ(config.location_of("plate.thickness").line, 5);
    EXPECT_EQ(config.location_of("time.duration").line, 9);
    // A default points at its table, an absent table at the file.
    EXPECT_EQ(config.location_of("time.dt").line, 8);
    EXPECT_EQ(config.location_of("output.vtk_interval").line, 0);
}

TEST(ShakeTable, DefaultsAndLists) {
    const CaseConfig defaults =
        parse_case(minimal_case, virtual_case_file(), {"particles.count=0", "particles.seed=4"});
    EXPECT_EQ(defaults.shake.direction, ShakeDirection::z);
    EXPECT_TRUE(defaults.shake.frequency_hz.empty());  // f1 of the basis
    EXPECT_EQ(defaults.shake.acceleration.size(), 8u);
    EXPECT_EQ(defaults.shake.seeds, (std::vector<std::uint64_t>{4, 5, 6}));
    EXPECT_THAT(defaults.resolved_toml, HasSubstr("seeds = [4, 5, 6]"));
    const CaseConfig set = parse_case(
        std::string(minimal_case) +
            "[shake]\ndirection = \"x\"\nfrequency = [\"50 Hz\", 0.1e3]\nacceleration = [2]\n"
            "cycles = 5\ndiscard_cycles = 0\nseeds = [9]\n",
        virtual_case_file());
    EXPECT_EQ(set.shake.direction, ShakeDirection::x);
    EXPECT_EQ(set.shake.frequency_hz, (std::vector<Real>{50.0, 100.0}));
    EXPECT_EQ(set.shake.acceleration, (std::vector<Real>{2.0}));
    EXPECT_EQ(set.shake.cycles, 5);
    EXPECT_EQ(set.shake.discard_cycles, 0);
    EXPECT_EQ(set.shake.seeds, (std::vector<std::uint64_t>{9}));
}

TEST(ShakeTable, BadListsNameTheKey) {
    EXPECT_THAT(input_error(minimal_case, {"shake.acceleration=[]"}),
                HasSubstr("key 'shake.acceleration': expected a non-empty array of values"));
    EXPECT_THAT(input_error(minimal_case, {"shake.frequency=[-1.0]"}),
                HasSubstr("key 'shake.frequency'"));
    EXPECT_THAT(input_error(minimal_case, {"shake.seeds=[1, 2, 1]"}),
                HasSubstr("seed 1 is repeated"));
    EXPECT_THAT(input_error(minimal_case, {"shake.direction=w"}),
                HasSubstr("expected one of \"x\", \"y\", \"z\""));
    EXPECT_THAT(input_error(minimal_case, {"shake.cycles=0"}), HasSubstr("shake.cycles"));
}

TEST(LoadCase, MissingFileIsAnInputError) {
    EXPECT_THROW((void)load_case("/nonexistent/case.toml"), InputError);
}

}  // namespace
}  // namespace pdamp

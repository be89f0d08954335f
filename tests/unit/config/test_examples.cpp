// Every example in configs/ is documentation: each must load, and say what it reproduces.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const fs::path config_dir = fs::path(PDAMP_SOURCE_DIR) / "configs";

std::vector<fs::path> case_files() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(config_dir)) {
        if (entry.path().extension() == ".toml" && entry.path().filename() != "materials.toml") {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(Examples, EveryCaseFileLoadsAndOpensWithADescription) {
    const std::vector<fs::path> files = case_files();
    ASSERT_GE(files.size(), 10u);
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        CaseConfig config;
        ASSERT_NO_THROW(config = load_case(file));
        EXPECT_FALSE(config.description.empty());
        std::ifstream in(file);
        std::string first_line;
        std::getline(in, first_line);
        EXPECT_EQ(first_line.rfind("# " + file.stem().string() + ":", 0), 0u)
            << "the file should open with a comment naming what it reproduces";
    }
}

TEST(Examples, TheStudysCasesHaveTheStudysValues) {
    const CaseConfig fig8b = load_case(config_dir / "fig8b.toml");
    EXPECT_DOUBLE_EQ(fig8b.container->inner_height, 8.5e-3);
    EXPECT_DOUBLE_EQ(*fig8b.particles.mass_ratio, 0.188);
    EXPECT_DOUBLE_EQ(fig8b.particles.diameter, 4.0e-3);
    EXPECT_EQ(fig8b.particles.material, "steel");
    EXPECT_EQ(fig8b.container->shape, ContainerShape::box);
    EXPECT_DOUBLE_EQ(fig8b.impactor.diameter, 12.7e-3);
    EXPECT_DOUBLE_EQ(fig8b.impactor.drop_height, 0.99);

    const CaseConfig fig4 = load_case(config_dir / "fig4_cylinder.toml");
    EXPECT_EQ(fig4.container->shape, ContainerShape::cylinder);
    EXPECT_DOUBLE_EQ(fig4.container->inner_height, 8.0e-3);
    EXPECT_DOUBLE_EQ(*fig4.particles.mass_ratio, 0.146);
    EXPECT_DOUBLE_EQ(fig4.particles.diameter, 6.35e-3);
    EXPECT_EQ(fig4.particles.material, "copper");

    EXPECT_TRUE(load_case(config_dir / "fig8a_empty.toml").particles.empty());
    EXPECT_FALSE(load_case(config_dir / "plate_bare.toml").container.has_value());
}

TEST(Examples, DefaultIsFig8b) {
    EXPECT_EQ(load_case(config_dir / "default.toml").resolved_toml,
              load_case(config_dir / "fig8b.toml").resolved_toml);
}

}  // namespace
}  // namespace pdamp

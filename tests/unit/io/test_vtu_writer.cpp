#include <cstdint>
#include <cstring>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/core/error.hpp"
#include "pdamp/io/vtu_writer.hpp"
#include "pdamp/mesh/structured_plate.hpp"

namespace pdamp {
namespace {

// Reads back the appended block at `offset` of a raw-appended .vtu.
template <typename T>
std::vector<T> block(const std::string& bytes, std::uint64_t offset) {
    const std::size_t start = bytes.find("<AppendedData encoding=\"raw\">");
    const std::size_t data = bytes.find('_', start) + 1;
    std::uint64_t size = 0;
    std::memcpy(&size, bytes.data() + data + offset, sizeof(size));
    std::vector<T> values(size / sizeof(T));
    std::memcpy(values.data(), bytes.data() + data + offset + sizeof(size), size);
    return values;
}

std::uint64_t offset_of(const std::string& bytes, const std::string& name) {
    const std::regex pattern("Name=\"" + name + "\"[^>]*offset=\"([0-9]+)\"");
    std::smatch match;
    const std::string header = bytes.substr(0, bytes.find("<AppendedData"));
    EXPECT_TRUE(std::regex_search(header, match, pattern)) << name;
    return std::stoull(match[1]);
}

TEST(VtuWriter, WritesQuadraticTetrahedraAndPointDataThatReadBack) {
    PlateMeshSpec spec;
    spec.length = 0.4;
    spec.width = 0.3;
    spec.thickness = 0.01;
    spec.nx = 2;
    spec.ny = 3;
    spec.nz = 1;
    const Tet10Mesh mesh = make_plate_mesh(spec);
    PointField shape{"mode_1_12.50Hz", MatX::Random(3, mesh.node_count()), true};
    PointField exact{"exact", MatX::Random(1, mesh.node_count()), false};
    const std::string bytes = vtu_bytes(mesh, {shape, exact});

    EXPECT_NE(bytes.find("NumberOfPoints=\"" + std::to_string(mesh.node_count()) + "\""),
              std::string::npos);
    EXPECT_NE(bytes.find("NumberOfCells=\"" + std::to_string(mesh.element_count()) + "\""),
              std::string::npos);

    const auto types = block<std::uint8_t>(bytes, offset_of(bytes, "types"));
    ASSERT_EQ(static_cast<Index>(types.size()), mesh.element_count());
    for (const auto t : types) {
        EXPECT_EQ(t, 24);
    }
    const auto connectivity = block<std::int64_t>(bytes, offset_of(bytes, "connectivity"));
    ASSERT_EQ(static_cast<Index>(connectivity.size()), 10 * mesh.element_count());
    for (Index e = 0; e < mesh.element_count(); ++e) {
        for (int a = 0; a < 10; ++a) {
            EXPECT_EQ(connectivity[static_cast<std::size_t>(10 * e + a)], mesh.elements(a, e));
        }
    }
    const auto offsets = block<std::int64_t>(bytes, offset_of(bytes, "offsets"));
    EXPECT_EQ(offsets.back(), 10 * mesh.element_count());

    const auto mode = block<float>(bytes, offset_of(bytes, "mode_1_12.50Hz"));
    ASSERT_EQ(static_cast<Index>(mode.size()), 3 * mesh.node_count());
    for (Index i = 0; i < 3 * mesh.node_count(); ++i) {
        EXPECT_EQ(mode[static_cast<std::size_t>(i)], static_cast<float>(shape.values.data()[i]));
    }
    const auto doubles = block<double>(bytes, offset_of(bytes, "exact"));
    ASSERT_EQ(static_cast<Index>(doubles.size()), mesh.node_count());
    EXPECT_EQ(doubles.back(), exact.values(0, mesh.node_count() - 1));

    // The points block is the one DataArray without a name, in <Points>.
    const std::regex points("<Points>\\s*<DataArray[^>]*offset=\"([0-9]+)\"");
    std::smatch match;
    const std::string header = bytes.substr(0, bytes.find("<AppendedData"));
    ASSERT_TRUE(std::regex_search(header, match, points));
    const auto xyz = block<double>(bytes, std::stoull(match[1]));
    ASSERT_EQ(static_cast<Index>(xyz.size()), 3 * mesh.node_count());
    EXPECT_EQ(xyz[3 * 5 + 2], mesh.nodes(2, 5));
}

TEST(VtuWriter, FieldOfTheWrongSizeIsRefused) {
    PlateMeshSpec spec{0.1, 0.1, 0.01, 1, 1, 1, 0.0, 0.0};
    const Tet10Mesh mesh = make_plate_mesh(spec);
    EXPECT_THROW((void)vtu_bytes(mesh, {{"bad", MatX::Zero(3, mesh.node_count() - 1), true}}),
                 RunError);
}

}  // namespace
}  // namespace pdamp

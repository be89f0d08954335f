#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "mesh_checks.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/mesh/gmsh_reader.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

fs::path write_temp(const std::string& name, const std::string& text) {
    const fs::path path = fs::path(::testing::TempDir()) / name;
    std::ofstream(path) << text;
    return path;
}

// One reference tetrahedron in Gmsh's order: vertices 1-4, then edges 0-1, 1-2, 2-0, 3-0,
// 2-3 (tag 9) and 1-3 (tag 10); its face x = 0 (vertices 0, 2, 3) in the group "clamped".
std::string single_tet(const std::string& version = "4.1", const std::string& names = "\"clamped\"",
                       const std::string& vertex_order = "1 2 3 4 5 6 7 8 9 10") {
    return "$MeshFormat\n" + version +
           " 0 8\n$EndMeshFormat\n"
           "$PhysicalNames\n2\n2 1 " +
           names +
           "\n3 2 \"solid\"\n$EndPhysicalNames\n"
           "$Entities\n0 0 1 1\n"
           "1 0 0 0 0 1 1 1 1 0\n"
           "1 0 0 0 1 1 1 1 2 1 1\n"
           "$EndEntities\n"
           "$Nodes\n1 10 1 10\n3 1 0 10\n1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n"
           "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 0 0\n0.5 0.5 0\n0 0.5 0\n0 0 0.5\n"
           "0 0.5 0.5\n0.5 0 0.5\n$EndNodes\n"
           "$Elements\n2 2 1 2\n"
           "2 1 9 1\n1 1 3 4 7 9 8\n"
           "3 1 11 1\n2 " +
           vertex_order +
           "\n"
           "$EndElements\n";
}

TEST(GmshReader, MapsGmshOrderToPdampOrder) {
    const Tet10Mesh mesh = read_gmsh_mesh(write_temp("one.msh", single_tet()));
    ASSERT_EQ(mesh.node_count(), 10);
    ASSERT_EQ(mesh.element_count(), 1);
    testing::expect_valid_tet10_geometry(mesh, 1.0);
    // pdamp node 8 is edge 1-3 (Gmsh's node 9, tag 10 here, at (0.5, 0, 0.5)).
    EXPECT_EQ(mesh.nodes.col(mesh.elements(8, 0)), Vec3(0.5, 0.0, 0.5));
    EXPECT_EQ(mesh.nodes.col(mesh.elements(9, 0)), Vec3(0.0, 0.5, 0.5));
    EXPECT_EQ(mesh.node_set("clamped"), (std::vector<Index>{0, 2, 3, 6, 7, 8}));
    EXPECT_EQ(mesh.node_set("top"), (std::vector<Index>{3}));
    EXPECT_EQ(mesh.node_set("bottom").size(), 6u);
}

TEST(GmshReader, ReorientsInvertedElements) {
    // Vertices 1 and 2 swapped (with their edges): negative volume as written.
    const Tet10Mesh mesh = read_gmsh_mesh(
        write_temp("inverted.msh", single_tet("4.1", "\"clamped\"", "1 3 2 4 7 6 5 8 10 9")));
    testing::expect_valid_tet10_geometry(mesh, 1.0);
    EXPECT_NEAR(testing::vertex_volume_sum(mesh), 1.0 / 6.0, 1e-15);
}

void expect_input_error(const std::string& text, const std::string& needle) {
    const fs::path path = write_temp("bad.msh", text);
    try {
        (void)read_gmsh_mesh(path);
        FAIL() << "no error; expected one containing '" << needle << "'";
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(needle), std::string::npos) << message;
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    }
}

TEST(GmshReader, ErrorsNameTheFileAndLine) {
    expect_input_error(single_tet("2.2"), "bad.msh:2: MSH version 2.2 is not supported");
    expect_input_error(single_tet("4.1", "\"walls\""),
                       "no physical surface group named \"clamped\"");
    const std::string good = single_tet();
    expect_input_error(good.substr(0, good.find("0 0 0.5")), "unexpected end of file");
    std::string bad_number = good;
    bad_number.replace(bad_number.find("0.5 0.5 0"), 9, "0.5 x 0");
    expect_input_error(bad_number, "bad.msh:32: expected a node coordinate, found 'x'");
    std::string bad_tag = good;
    bad_tag.replace(bad_tag.find("2 1 2 3 4"), 9, "2 1 2 3 99");
    expect_input_error(bad_tag, "node 99, which $Nodes does not define");
    std::string unused_group = good;
    unused_group.replace(unused_group.find("1 0 0 0 0 1 1 1 1 0"), 19, "1 0 0 0 0 1 1 1 5 0");
    expect_input_error(unused_group, "the physical group \"clamped\" has no surface elements");
    expect_input_error("hello\n", "bad.msh:1: expected a section header");
    expect_input_error("", "empty file");
    EXPECT_THROW((void)read_gmsh_mesh("/nonexistent/plate.msh"), InputError);
}

// A Gmsh mesh of the study's plate, meshed at test time.
TEST(GmshReader, ReadsAGmshMeshOfThePlate) {
    if (!fs::exists("/usr/bin/gmsh")) {
        GTEST_SKIP() << "gmsh is not installed";
    }
    const fs::path out = fs::path(::testing::TempDir()) / "plate_reader_test.msh";
    const std::string command = std::string("/usr/bin/gmsh -3 -order 2 -format msh41 ") +
                                PDAMP_SOURCE_DIR +
                                "/tests/unit/mesh/data/plate.geo -setnumber size 0.04 -o " +
                                out.string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const Tet10Mesh mesh = read_gmsh_mesh(out);

    // Node count: that of the file's $Nodes header (every node of a volume mesh is in a tet).
    std::ifstream in(out);
    std::string line;
    while (std::getline(in, line) && line != "$Nodes") {
    }
    long long blocks = 0, nodes = 0;
    in >> blocks >> nodes;
    EXPECT_EQ(mesh.node_count(), nodes);
    EXPECT_GT(mesh.element_count(), 100);

    const Real l = 0.4, h = 0.005;
    EXPECT_NEAR(testing::vertex_volume_sum(mesh), l * l * h, 1e-12 * l * l * h);
    testing::expect_valid_tet10_geometry(mesh, l);
    testing::expect_conforming_plate(mesh, l, l, h);

    Index side_nodes = 0;
    const auto on_side = [&](Index n) {
        return std::abs(std::abs(mesh.nodes(0, n)) - l / 2) < 1e-9 ||
               std::abs(std::abs(mesh.nodes(1, n)) - l / 2) < 1e-9;
    };
    for (Index n = 0; n < mesh.node_count(); ++n) {
        side_nodes += on_side(n) ? 1 : 0;
    }
    const auto& clamped = mesh.node_set("clamped");
    EXPECT_EQ(static_cast<Index>(clamped.size()), side_nodes);
    for (const Index n : clamped) {
        EXPECT_TRUE(on_side(n)) << "clamped node " << n << " off the side faces";
    }
    for (const Index n : mesh.node_set("top")) {
        EXPECT_NEAR(mesh.nodes(2, n), h / 2, 1e-12);
    }
    for (const Index n : mesh.node_set("bottom")) {
        EXPECT_NEAR(mesh.nodes(2, n), -h / 2, 1e-12);
    }
    EXPECT_GT(mesh.node_set("top").size(), 50u);
}

}  // namespace
}  // namespace pdamp

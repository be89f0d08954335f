#include <gtest/gtest.h>

#include "pdamp/mesh/node_selection.hpp"
#include "pdamp/mesh/structured_plate.hpp"

namespace pdamp {
namespace {

TEST(NodeSelection, RectangleAndCircleOnTheFaces) {
    // 8 x 8 boxes over 0.4 m: a node every 25 mm on the bottom face (vertices and mid-edges).
    const Tet10Mesh mesh = make_plate_mesh(PlateMeshSpec{0.4, 0.4, 0.005, 8, 8, 1});
    // A 100 mm x 50 mm rectangle whose outline passes through nodes: 5 x 3 nodes inside or on.
    const auto rect = select_nodes(mesh, "bottom", PlanarRegion::rectangle({0.0, 0.0}, 0.1, 0.05));
    EXPECT_EQ(rect.size(), 5u * 3u);
    for (const Index n : rect) {
        EXPECT_DOUBLE_EQ(mesh.nodes(2, n), -0.0025);
    }
    // Radius 25 mm: the centre and its four neighbours on the grid (the diagonal ones are at
    // 35 mm).
    const auto disc = select_nodes(mesh, "top", PlanarRegion::circle({0.0, 0.0}, 0.025));
    EXPECT_EQ(disc.size(), 5u);
    const auto off_centre = select_nodes(mesh, "top", PlanarRegion::circle({0.05, 0.025}, 0.001));
    ASSERT_EQ(off_centre.size(), 1u);
    EXPECT_NEAR(mesh.nodes(0, off_centre[0]), 0.05, 1e-15);
    EXPECT_EQ(nearest_node(mesh, "top", Vec3(0.051, 0.024, 0.0)), off_centre[0]);
    const auto custom = select_nodes(mesh, mesh.node_set("top"),
                                     [](Index, const Vec3& x) { return x.x() > 0.199; });
    EXPECT_EQ(custom.size(), 17u);
}

TEST(NodeSelection, RegionContains) {
    const auto r = PlanarRegion::rectangle({1.0, 2.0}, 2.0, 1.0);
    EXPECT_TRUE(r.contains({2.0, 2.5}, 0.0));
    EXPECT_FALSE(r.contains({2.01, 2.0}, 0.0));
    EXPECT_TRUE(r.contains({2.01, 2.0}, 0.02));
    const auto c = PlanarRegion::circle({0.0, 0.0}, 1.0);
    EXPECT_TRUE(c.contains({0.6, 0.8}, 1e-12));
    EXPECT_FALSE(c.contains({0.7, 0.8}, 0.0));
}

}  // namespace
}  // namespace pdamp

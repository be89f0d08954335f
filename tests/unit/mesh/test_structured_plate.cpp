#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "mesh_checks.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/mesh/structured_plate.hpp"

namespace pdamp {
namespace {

constexpr Real L = 0.4, W = 0.3, H = 0.005;

PlateMeshSpec spec(int nx, int ny, int nz, Real edge = 0.0, Real centre = 0.0) {
    return PlateMeshSpec{L, W, H, nx, ny, nz, edge, centre};
}

TEST(StructuredPlate, CountsAndVolume) {
    const Tet10Mesh mesh = make_plate_mesh(spec(5, 4, 2));
    EXPECT_EQ(mesh.node_count(), 11 * 9 * 5);
    EXPECT_EQ(mesh.element_count(), 6 * 5 * 4 * 2);
    EXPECT_NEAR(testing::vertex_volume_sum(mesh), L * W * H, 1e-14);
    testing::expect_valid_tet10_geometry(mesh, L);
}

TEST(StructuredPlate, ConformingUniformOddAndEvenCounts) {
    for (const auto& s : {spec(1, 1, 1), spec(4, 4, 2), spec(5, 3, 3)}) {
        const Tet10Mesh mesh = make_plate_mesh(s);
        testing::expect_conforming_plate(mesh, L, W, H);
        // Each box face on the outer surface is split into two triangles.
        const FaceCensus census = face_census(mesh);
        EXPECT_EQ(census.boundary_faces, 4 * (s.nx * s.ny + s.ny * s.nz + s.nx * s.nz));
    }
}

TEST(StructuredPlate, GradedMeshConformingAndFinerAtEdgesAndCentre) {
    const auto s = spec(12, 10, 2, 0.6, 0.4);
    const Tet10Mesh mesh = make_plate_mesh(s);
    testing::expect_conforming_plate(mesh, L, W, H);
    testing::expect_valid_tet10_geometry(mesh, L);
    EXPECT_NEAR(testing::vertex_volume_sum(mesh), L * W * H, 1e-14);

    const VecX x = graded_axis(L, 12, 0.6, 0.4);
    ASSERT_EQ(x.size(), 13);
    EXPECT_DOUBLE_EQ(x[0], -L / 2);
    EXPECT_DOUBLE_EQ(x[12], L / 2);
    EXPECT_EQ(x[6], 0.0);
    for (int i = 0; i < 12; ++i) {
        EXPECT_GT(x[i + 1], x[i]);
        EXPECT_DOUBLE_EQ(x[i], -x[12 - i]);
    }
    const Real edge = x[12] - x[11];
    const Real middle = x[9] - x[8];
    const Real centre = x[7] - x[6];
    // Element sizes follow g'(s) = 1 - 0.4 (1 - s)^2 - 0.6 s^2 at the element midpoints
    // (s = 11/12 at the edge, 5/12 half-way, 1/12 at the centre), up to the midpoint rule's
    // error.
    const auto g = [](Real t) { return 1.0 - 0.4 * (1 - t) * (1 - t) - 0.6 * t * t; };
    EXPECT_NEAR(edge / middle, g(11.0 / 12) / g(5.0 / 12), 0.01);
    EXPECT_NEAR(centre / middle, g(1.0 / 12) / g(5.0 / 12), 0.01);
    EXPECT_LT(edge / middle, 0.7);
    EXPECT_LT(centre / middle, 0.9);
}

TEST(StructuredPlate, UniformAxisIsEquallySpaced) {
    const VecX x = graded_axis(2.0, 4, 0.0, 0.0);
    for (int i = 0; i <= 4; ++i) {
        EXPECT_NEAR(x[i], -1.0 + 0.5 * i, 1e-15);
    }
}

// The mirrored split keeps the plate's symmetries: reflecting every element in x = 0 (and, for
// a square plate, swapping x and y) gives the same set of elements.
TEST(StructuredPlate, MeshHasThePlateSymmetries) {
    const Tet10Mesh mesh = make_plate_mesh(PlateMeshSpec{0.4, 0.4, H, 6, 6, 2, 0.5, 0.3});
    const auto element_set = [&](const Mat3& map) {
        std::set<std::vector<long long>> set;
        for (Index e = 0; e < mesh.element_count(); ++e) {
            std::vector<long long> key;
            for (int a = 0; a < 4; ++a) {
                const Vec3 p = map * mesh.nodes.col(mesh.elements(a, e));
                for (int d = 0; d < 3; ++d) {
                    key.push_back(std::llround(p[d] * 1e9));
                }
            }
            // Order-independent key: sort the vertices.
            std::vector<std::array<long long, 3>> v(4);
            for (int a = 0; a < 4; ++a) {
                v[a] = {key[3 * a], key[3 * a + 1], key[3 * a + 2]};
            }
            std::sort(v.begin(), v.end());
            std::vector<long long> sorted;
            for (const auto& p : v) {
                sorted.insert(sorted.end(), p.begin(), p.end());
            }
            set.insert(sorted);
        }
        return set;
    };
    const auto identity = element_set(Mat3::Identity());
    Mat3 mirror_x = Mat3::Identity();
    mirror_x(0, 0) = -1.0;
    Mat3 swap_xy;
    swap_xy << 0, 1, 0, 1, 0, 0, 0, 0, 1;
    Mat3 mirror_z = Mat3::Identity();
    mirror_z(2, 2) = -1.0;
    EXPECT_EQ(element_set(mirror_x), identity);
    EXPECT_EQ(element_set(swap_xy), identity);
    EXPECT_EQ(element_set(mirror_z), identity);
}

TEST(StructuredPlate, NodeSetsAreTheFaces) {
    const Tet10Mesh mesh = make_plate_mesh(spec(4, 3, 2, 0.3, 0.0));
    const Real tol = 1e-12;
    const auto on_side = [&](Index n) {
        return std::abs(std::abs(mesh.nodes(0, n)) - L / 2) < tol ||
               std::abs(std::abs(mesh.nodes(1, n)) - W / 2) < tol;
    };
    Index sides = 0, tops = 0, bottoms = 0;
    for (Index n = 0; n < mesh.node_count(); ++n) {
        sides += on_side(n) ? 1 : 0;
        tops += std::abs(mesh.nodes(2, n) - H / 2) < tol ? 1 : 0;
        bottoms += std::abs(mesh.nodes(2, n) + H / 2) < tol ? 1 : 0;
    }
    const auto& clamped = mesh.node_set("clamped");
    EXPECT_EQ(static_cast<Index>(clamped.size()), sides);
    EXPECT_TRUE(std::all_of(clamped.begin(), clamped.end(), on_side));
    EXPECT_TRUE(std::is_sorted(clamped.begin(), clamped.end()));
    EXPECT_EQ(static_cast<Index>(mesh.node_set("top").size()), tops);
    EXPECT_EQ(static_cast<Index>(mesh.node_set("bottom").size()), bottoms);
    EXPECT_EQ(tops, 9 * 7);
    for (const Index n : mesh.node_set("top")) {
        EXPECT_DOUBLE_EQ(mesh.nodes(2, n), H / 2);
    }
    EXPECT_THROW((void)mesh.node_set("nonexistent"), RunError);
}

// Grid lines: the vertices reach each line on both sides, the axis stays symmetric and
// monotone, and no cell away from two close lines is thinner than a quarter of the graded
// spacing there.
TEST(StructuredPlate, GridLinesFallOnVertices) {
    const VecX graded = graded_axis(L, 24, 0.6, 0.0);
    const std::vector<Real> lines{0.030, 0.032, 0.1};
    const VecX axis = axis_through_lines(graded, lines);
    for (const Real line : lines) {
        for (const Real side : {-1.0, 1.0}) {
            EXPECT_TRUE(((axis.array() - side * line).abs() < 1e-15).any()) << side * line;
        }
    }
    const Index n = axis.size() - 1;
    EXPECT_DOUBLE_EQ(axis(0), -L / 2);
    EXPECT_DOUBLE_EQ(axis(n), L / 2);
    for (Index i = 0; i < n; ++i) {
        EXPECT_EQ(axis(i), -axis(n - i));
        const Real cell = axis(i + 1) - axis(i);
        EXPECT_GT(cell, 0.0);
        const bool wall = std::abs(std::abs(axis(i) + 0.5 * cell) - 0.031) < 1e-12;
        if (!wall) {
            EXPECT_GT(cell, 0.25 * (L / 24) * (1.0 - 0.6)) << "cell " << i;
        }
    }
    EXPECT_EQ(axis_through_lines(graded, {}), graded);
    EXPECT_THROW(
        (void)make_plate_mesh(PlateMeshSpec{
            .length = L, .width = W, .thickness = H, .nx = 4, .ny = 4, .nz = 1, .x_lines = {L}}),
        InputError);
}

// A box meshed with the plate: one conforming mesh (no face in three elements, none
// mismatched), the box's volume its walls', lid's and floor's, its lid's top face the plate's
// bottom nodes (bonded by sharing them), the plate's elements and the clamped set as without
// the box.
TEST(StructuredPlate, ContainerBoxIsBondedByItsSharedNodes) {
    const ContainerBoxSpec box{.inner_length = 0.06,
                               .inner_width = 0.05,
                               .inner_height = 0.008,
                               .wall_thickness = 0.002,
                               .wall_layers = 2};
    PlateMeshSpec with_box = spec(10, 8, 1, 0.5, 0.0);
    with_box.box = box;
    PlateMeshSpec lines_only = with_box;
    lines_only.box.reset();
    lines_only.x_lines = {0.03, 0.032};
    lines_only.y_lines = {0.025, 0.027};
    const Tet10Mesh mesh = make_plate_mesh(with_box);
    const Tet10Mesh plate = make_plate_mesh(lines_only);
    testing::expect_valid_tet10_geometry(mesh, L);
    const FaceCensus census = face_census(mesh);
    EXPECT_EQ(census.overshared_faces, 0);
    EXPECT_EQ(census.mismatched_faces, 0);
    EXPECT_EQ(census.inconsistent_pairs, 0);

    const auto& box_elements = mesh.element_sets.at("container_box");
    ASSERT_FALSE(box_elements.empty());
    EXPECT_EQ(mesh.element_count() - static_cast<Index>(box_elements.size()),
              plate.element_count());
    const Real outer_x = 0.064, outer_y = 0.054, outer_z = 0.008 + 0.004;
    const Real box_volume = outer_x * outer_y * outer_z - 0.06 * 0.05 * 0.008;
    EXPECT_NEAR(testing::vertex_volume_sum(mesh.with_elements(box_elements)), box_volume,
                1e-12 * box_volume);
    EXPECT_NEAR(testing::vertex_volume_sum(mesh.without_elements(box_elements)), L * W * H, 1e-14);
    EXPECT_EQ(mesh.node_set("clamped").size(), plate.node_set("clamped").size());
    EXPECT_EQ(mesh.node_set("bottom").size(), plate.node_set("bottom").size());

    // The box's nodes at the plate's bottom face are plate nodes: every one is in "bottom".
    const auto& bottom = mesh.node_set("bottom");
    Index shared = 0;
    for (const Index n : mesh.node_set("container_box")) {
        if (std::abs(mesh.nodes(2, n) + H / 2) < 1e-12) {
            EXPECT_TRUE(std::binary_search(bottom.begin(), bottom.end(), n));
            EXPECT_LE(std::abs(mesh.nodes(0, n)), outer_x / 2 + 1e-12);
            ++shared;
        }
    }
    EXPECT_GT(shared, 0);
    for (const Index n : mesh.node_set("container_floor")) {
        EXPECT_NEAR(mesh.nodes(2, n), -H / 2 - outer_z, 1e-12);
    }
    // The cavity is empty: no element's centroid inside it.
    for (const Index e : box_elements) {
        const Vec3 c = mesh.element_coordinates(e).leftCols<4>().rowwise().mean();
        const bool in_cavity = std::abs(c.x()) < 0.03 && std::abs(c.y()) < 0.025 &&
                               c.z() < -H / 2 - 0.002 && c.z() > -H / 2 - 0.010;
        EXPECT_FALSE(in_cavity) << "element " << e;
    }
}

TEST(StructuredPlate, BadSpecIsAnInputError) {
    EXPECT_THROW((void)make_plate_mesh(spec(0, 4, 2)), InputError);
    EXPECT_THROW((void)make_plate_mesh(spec(4, 4, 2, 1.0)), InputError);
    EXPECT_THROW((void)make_plate_mesh(PlateMeshSpec{-1.0, W, H, 2, 2, 1}), InputError);
    try {
        (void)make_plate_mesh(spec(4, 4, 0));
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("mesh.nz"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace pdamp

namespace pdamp {
namespace {

// The checks above can fail: each defect is seen by the census.
TEST(FaceCensus, DetectsDefects) {
    const Tet10Mesh good = make_plate_mesh(PlateMeshSpec{1.0, 1.0, 1.0, 2, 2, 2, 0.0, 0.0});
    const FaceCensus clean = face_census(good);
    EXPECT_EQ(clean.mismatched_faces + clean.inconsistent_pairs + clean.overshared_faces, 0);

    // An element turned inside out (vertices 1, 2 swapped with their edges).
    Tet10Mesh inverted = good;
    const Index e = good.element_count() / 2;
    std::swap(inverted.elements(1, e), inverted.elements(2, e));
    std::swap(inverted.elements(4, e), inverted.elements(6, e));
    std::swap(inverted.elements(8, e), inverted.elements(9, e));
    EXPECT_GT(face_census(inverted).inconsistent_pairs, 0);
    EXPECT_LT(vertex_volume(inverted.element_coordinates(e)), 0.0);

    // A mid-edge node not shared with the neighbours.
    Tet10Mesh split = good;
    split.nodes.conservativeResize(3, good.node_count() + 1);
    split.nodes.col(good.node_count()) = good.nodes.col(good.elements(4, e));
    split.elements(4, e) = good.node_count();
    EXPECT_GT(face_census(split).mismatched_faces, 0);
    EXPECT_EQ(count_duplicate_nodes(split, 1e-9), 1);

    // The same element twice: its faces are in three elements or more.
    Tet10Mesh doubled = good;
    doubled.elements.conservativeResize(10, good.element_count() + 1);
    doubled.elements.col(good.element_count()) = good.elements.col(e);
    EXPECT_GT(face_census(doubled).overshared_faces, 0);
}

}  // namespace
}  // namespace pdamp

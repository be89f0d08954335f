#pragma once
// Invariants every TET10 plate mesh must satisfy, shared by the generator and reader tests.

#include <cmath>

#include <gtest/gtest.h>

#include "pdamp/mesh/tet10_mesh.hpp"
#include "pdamp/mesh/topology.hpp"

namespace pdamp::testing {

/// Every mid-edge node at the midpoint of the edge tet10_edges names, every element of
/// positive volume.
inline void expect_valid_tet10_geometry(const Tet10Mesh& mesh, Real length_scale) {
    Index bad_midpoints = 0;
    Index inverted = 0;
    for (Index e = 0; e < mesh.element_count(); ++e) {
        const Tet10Coordinates x = mesh.element_coordinates(e);
        for (int m = 0; m < 6; ++m) {
            const Vec3 mid = 0.5 * (x.col(tet10_edges[m][0]) + x.col(tet10_edges[m][1]));
            if ((mid - x.col(4 + m)).norm() > 1e-9 * length_scale) {
                ++bad_midpoints;
            }
        }
        if (vertex_volume(x) <= 0.0) {
            ++inverted;
        }
    }
    EXPECT_EQ(bad_midpoints, 0);
    EXPECT_EQ(inverted, 0);
}

/// Conforming: faces shared by at most two elements, with the same mid-edge nodes and opposite
/// orientations; no duplicate nodes; every boundary face on the plate's outer box.
inline void expect_conforming_plate(const Tet10Mesh& mesh, Real length, Real width,
                                    Real thickness) {
    const FaceCensus census = face_census(mesh);
    EXPECT_EQ(census.overshared_faces, 0);
    EXPECT_EQ(census.mismatched_faces, 0);
    EXPECT_EQ(census.inconsistent_pairs, 0);
    EXPECT_EQ(4 * mesh.element_count(), census.boundary_faces + 2 * census.interior_faces);
    EXPECT_EQ(count_duplicate_nodes(mesh, 1e-9 * thickness), 0);
    const Vec3 half(0.5 * length, 0.5 * width, 0.5 * thickness);
    const Real tol = 1e-9 * length;
    Index off_box = 0;
    for (const Tri6& f : boundary_faces(mesh)) {
        bool on_some_plane = false;
        for (int d = 0; d < 3; ++d) {
            for (const Real side : {-1.0, 1.0}) {
                bool all = true;
                for (const Index n : f) {
                    all = all && std::abs(mesh.nodes(d, n) - side * half[d]) < tol;
                }
                on_some_plane = on_some_plane || all;
            }
        }
        if (!on_some_plane) {
            ++off_box;
        }
    }
    EXPECT_EQ(off_box, 0) << "boundary faces inside the plate: the mesh has a crack";
}

inline Real vertex_volume_sum(const Tet10Mesh& mesh) {
    Real v = 0.0;
    for (Index e = 0; e < mesh.element_count(); ++e) {
        v += vertex_volume(mesh.element_coordinates(e));
    }
    return v;
}

}  // namespace pdamp::testing

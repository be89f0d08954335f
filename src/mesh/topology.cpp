#include "pdamp/mesh/topology.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

namespace pdamp {
namespace {

struct FaceRecord {
    std::array<Index, 3> key;   // vertices, ascending
    std::array<Index, 3> mids;  // mid-edge nodes of the key's edges (k0-k1, k1-k2, k0-k2)
    bool even = true;           // the face's cyclic order is an even permutation of the key
    Index element = 0;
    int face = 0;
};

std::vector<FaceRecord> collect_faces(const Tet10Mesh& mesh) {
    std::vector<FaceRecord> faces;
    faces.reserve(static_cast<std::size_t>(4 * mesh.element_count()));
    for (Index e = 0; e < mesh.element_count(); ++e) {
        for (int f = 0; f < 4; ++f) {
            const auto& local = tet10_faces[static_cast<std::size_t>(f)];
            const std::array<Index, 3> v{mesh.elements(local[0], e), mesh.elements(local[1], e),
                                         mesh.elements(local[2], e)};
            // Mid-edge node of face edge (i, i+1 mod 3) is local[3 + i].
            const auto mid_of = [&](Index a, Index b) {
                for (int i = 0; i < 3; ++i) {
                    const Index p = v[static_cast<std::size_t>(i)];
                    const Index q = v[static_cast<std::size_t>((i + 1) % 3)];
                    if ((p == a && q == b) || (p == b && q == a)) {
                        return mesh.elements(local[static_cast<std::size_t>(3 + i)], e);
                    }
                }
                return Index{-1};
            };
            FaceRecord r;
            r.key = v;
            std::sort(r.key.begin(), r.key.end());
            r.mids = {mid_of(r.key[0], r.key[1]), mid_of(r.key[1], r.key[2]),
                      mid_of(r.key[0], r.key[2])};
            // The cyclic order (v0, v1, v2) is even iff it is a rotation of the sorted key.
            const auto min_pos = std::min_element(v.begin(), v.end()) - v.begin();
            r.even = v[static_cast<std::size_t>((min_pos + 1) % 3)] == r.key[1];
            r.element = e;
            r.face = f;
            faces.push_back(r);
        }
    }
    std::sort(faces.begin(), faces.end(),
              [](const FaceRecord& a, const FaceRecord& b) { return a.key < b.key; });
    return faces;
}

}  // namespace

FaceCensus face_census(const Tet10Mesh& mesh) {
    const auto faces = collect_faces(mesh);
    FaceCensus census;
    for (std::size_t i = 0; i < faces.size();) {
        std::size_t j = i + 1;
        while (j < faces.size() && faces[j].key == faces[i].key) {
            ++j;
        }
        const std::size_t count = j - i;
        if (count == 1) {
            ++census.boundary_faces;
        } else if (count == 2) {
            ++census.interior_faces;
            if (faces[i].even == faces[i + 1].even) {
                ++census.inconsistent_pairs;
            }
        } else {
            ++census.overshared_faces;
        }
        for (std::size_t k = i + 1; k < j; ++k) {
            if (faces[k].mids != faces[i].mids) {
                ++census.mismatched_faces;
            }
        }
        i = j;
    }
    return census;
}

std::vector<Tri6> boundary_faces(const Tet10Mesh& mesh) {
    const auto faces = collect_faces(mesh);
    std::vector<Tri6> result;
    for (std::size_t i = 0; i < faces.size();) {
        std::size_t j = i + 1;
        while (j < faces.size() && faces[j].key == faces[i].key) {
            ++j;
        }
        if (j - i == 1) {
            const auto& local = tet10_faces[static_cast<std::size_t>(faces[i].face)];
            Tri6 tri{};
            for (std::size_t a = 0; a < 6; ++a) {
                tri[a] = mesh.elements(local[a], faces[i].element);
            }
            result.push_back(tri);
        }
        i = j;
    }
    return result;
}

Real vertex_volume(const Tet10Coordinates& x) {
    return (x.col(1) - x.col(0)).dot((x.col(2) - x.col(0)).cross(x.col(3) - x.col(0))) / 6.0;
}

Index count_duplicate_nodes(const Tet10Mesh& mesh, Real tolerance) {
    // Sort by x, then compare each node with the following ones within tolerance in x.
    std::vector<Index> order(static_cast<std::size_t>(mesh.node_count()));
    std::iota(order.begin(), order.end(), Index{0});
    std::sort(order.begin(), order.end(),
              [&](Index a, Index b) { return mesh.nodes(0, a) < mesh.nodes(0, b); });
    Index duplicates = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        for (std::size_t j = i + 1; j < order.size(); ++j) {
            if (mesh.nodes(0, order[j]) - mesh.nodes(0, order[i]) > tolerance) {
                break;
            }
            if ((mesh.nodes.col(order[j]) - mesh.nodes.col(order[i])).norm() <= tolerance) {
                ++duplicates;
            }
        }
    }
    return duplicates;
}

std::vector<Tri6> boundary_faces_in(const Tet10Mesh& mesh, std::string_view set_name) {
    std::vector<bool> in_set(static_cast<std::size_t>(mesh.node_count()), false);
    for (const Index n : mesh.node_set(set_name)) {
        in_set[static_cast<std::size_t>(n)] = true;
    }
    std::vector<Tri6> faces;
    for (const Tri6& f : boundary_faces(mesh)) {
        bool on_set = true;
        for (const Index n : f) {
            on_set = on_set && in_set[static_cast<std::size_t>(n)];
        }
        if (on_set) {
            faces.push_back(f);
        }
    }
    return faces;
}

}  // namespace pdamp

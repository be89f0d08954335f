#include "pdamp/mesh/structured_plate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "pdamp/core/error.hpp"
#include "pdamp/mesh/topology.hpp"

namespace pdamp {
namespace {

void require(bool condition, const std::string& key, const std::string& what) {
    if (!condition) {
        throw InputError(SourceLocation{"structured plate mesh"}, key, what);
    }
}

// g(s) with g' ~ 1 - c (1 - s)^2 - e s^2, normalised to g(1) = 1.
Real grading_map(Real s, Real edge, Real centre) {
    const Real integral = s - centre * (1.0 - std::pow(1.0 - s, 3)) / 3.0 - edge * s * s * s / 3.0;
    return integral / (1.0 - centre / 3.0 - edge / 3.0);
}

}  // namespace

VecX graded_axis(Real extent, int n, Real edge_grading, Real centre_grading) {
    VecX x(n + 1);
    for (int i = 0; i <= n; ++i) {
        const Real t = -1.0 + 2.0 * i / n;
        const Real g = grading_map(std::abs(t), edge_grading, centre_grading);
        x[i] = 0.5 * extent * (t < 0.0 ? -g : g);
    }
    // Exact mirror symmetry, so the symmetric modes of the plate stay symmetric to round-off.
    for (int i = 0; i < n - i; ++i) {
        x[n - i] = -x[i];
    }
    if (n % 2 == 0) {
        x[n / 2] = 0.0;
    }
    return x;
}

Tet10Mesh make_plate_mesh(const PlateMeshSpec& spec) {
    require(spec.length > 0.0, "plate.length", "must be positive");
    require(spec.width > 0.0, "plate.width", "must be positive");
    require(spec.thickness > 0.0, "plate.thickness", "must be positive");
    require(spec.nx >= 1, "mesh.nx", "must be at least 1");
    require(spec.ny >= 1, "mesh.ny", "must be at least 1");
    require(spec.nz >= 1, "mesh.nz", "must be at least 1");
    require(spec.edge_grading >= 0.0 && spec.edge_grading < 1.0, "mesh.edge_grading",
            "must lie in [0, 1)");
    require(spec.centre_grading >= 0.0 && spec.centre_grading < 1.0, "mesh.centre_grading",
            "must lie in [0, 1)");

    const std::array<int, 3> boxes{spec.nx, spec.ny, spec.nz};
    const std::array<VecX, 3> vertex_axis{
        graded_axis(spec.length, spec.nx, spec.edge_grading, spec.centre_grading),
        graded_axis(spec.width, spec.ny, spec.edge_grading, spec.centre_grading),
        graded_axis(spec.thickness, spec.nz, 0.0, 0.0)};

    // Every vertex and edge midpoint lies on the grid of vertex coordinates and their midpoints.
    std::array<VecX, 3> grid;
    std::array<Index, 3> points{};
    for (int d = 0; d < 3; ++d) {
        points[d] = 2 * boxes[d] + 1;
        grid[d].resize(points[d]);
        for (int i = 0; i < boxes[d]; ++i) {
            grid[d][2 * i] = vertex_axis[d][i];
            grid[d][2 * i + 1] = 0.5 * (vertex_axis[d][i] + vertex_axis[d][i + 1]);
        }
        grid[d][2 * boxes[d]] = vertex_axis[d][boxes[d]];
    }
    const auto node_id = [&](const std::array<Index, 3>& g) {
        return g[0] + points[0] * (g[1] + points[1] * g[2]);
    };

    Tet10Mesh mesh;
    mesh.nodes.resize(3, points[0] * points[1] * points[2]);
    for (Index k = 0; k < points[2]; ++k) {
        for (Index j = 0; j < points[1]; ++j) {
            for (Index i = 0; i < points[0]; ++i) {
                mesh.nodes.col(node_id({i, j, k})) = Vec3(grid[0][i], grid[1][j], grid[2][k]);
            }
        }
    }

    // The six tetrahedra of the Kuhn split: vertex paths (0,0,0) -> +e_a -> +e_b -> (1,1,1).
    constexpr std::array<std::array<int, 3>, 6> permutations{
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    const Index box_count = Index{spec.nx} * spec.ny * spec.nz;
    mesh.elements.resize(10, 6 * box_count);
    Index e = 0;
    for (int bk = 0; bk < spec.nz; ++bk) {
        for (int bj = 0; bj < spec.ny; ++bj) {
            for (int bi = 0; bi < spec.nx; ++bi) {
                const std::array<int, 3> box{bi, bj, bk};
                // Mirror boxes on the negative side of each mid-plane (the middle box of an odd
                // count straddles the plane and keeps the unmirrored split).
                std::array<bool, 3> mirrored{};
                for (int d = 0; d < 3; ++d) {
                    mirrored[d] = 2 * box[d] + 1 < boxes[d];
                }
                for (const auto& perm : permutations) {
                    std::array<std::array<Index, 3>, 4> v{};
                    std::array<int, 3> local{0, 0, 0};
                    for (int step = 0; step <= 3; ++step) {
                        if (step > 0) {
                            local[perm[step - 1]] = 1;
                        }
                        for (int d = 0; d < 3; ++d) {
                            const int l = mirrored[d] ? 1 - local[d] : local[d];
                            v[step][d] = 2 * (box[d] + l);
                        }
                    }
                    const auto position = [&](const std::array<Index, 3>& g) {
                        return Vec3(grid[0][g[0]], grid[1][g[1]], grid[2][g[2]]);
                    };
                    const Vec3 x0 = position(v[0]);
                    const Real six_volume =
                        (position(v[1]) - x0).dot((position(v[2]) - x0).cross(position(v[3]) - x0));
                    if (six_volume < 0.0) {
                        std::swap(v[1], v[2]);
                    }
                    for (int a = 0; a < 4; ++a) {
                        mesh.elements(a, e) = node_id(v[a]);
                    }
                    for (int m = 0; m < 6; ++m) {
                        const auto& p = v[tet10_edges[m][0]];
                        const auto& q = v[tet10_edges[m][1]];
                        mesh.elements(4 + m, e) =
                            node_id({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
                    }
                    ++e;
                }
            }
        }
    }

    auto& clamped = mesh.node_sets["clamped"];
    auto& top = mesh.node_sets["top"];
    auto& bottom = mesh.node_sets["bottom"];
    for (Index k = 0; k < points[2]; ++k) {
        for (Index j = 0; j < points[1]; ++j) {
            for (Index i = 0; i < points[0]; ++i) {
                const Index n = node_id({i, j, k});
                if (i == 0 || i == points[0] - 1 || j == 0 || j == points[1] - 1) {
                    clamped.push_back(n);
                }
                if (k == points[2] - 1) {
                    top.push_back(n);
                }
                if (k == 0) {
                    bottom.push_back(n);
                }
            }
        }
    }
    return mesh;
}

}  // namespace pdamp

#include "pdamp/mesh/structured_plate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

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

VecX axis_through_lines(const VecX& axis, const std::vector<Real>& lines) {
    if (lines.empty()) {
        return axis;
    }
    const Index n = axis.size() - 1;
    const Real half = axis(n);
    std::vector<Real> positive;  // the half axis x > 0, ends included
    for (Index i = 1; i < n; ++i) {
        const Real x = axis(i);
        const Real spacing = 0.5 * (axis(i + 1) - axis(i - 1));
        const bool near_a_line = std::any_of(lines.begin(), lines.end(), [&](Real line) {
            return std::abs(x - line) < 0.5 * spacing;
        });
        if (x > 0.0 && !near_a_line) {
            positive.push_back(x);
        }
    }
    positive.push_back(half);
    positive.insert(positive.end(), lines.begin(), lines.end());
    std::sort(positive.begin(), positive.end());
    positive.erase(std::unique(positive.begin(), positive.end(),
                               [&](Real a, Real b) { return b - a < 1e-12 * half; }),
                   positive.end());
    std::vector<Real> full;
    for (auto x = positive.rbegin(); x != positive.rend(); ++x) {
        full.push_back(-*x);
    }
    if (n % 2 == 0) {
        full.push_back(0.0);
    }
    full.insert(full.end(), positive.begin(), positive.end());
    return Eigen::Map<const VecX>(full.data(), static_cast<Index>(full.size()));
}

namespace {

void require_lines(const std::vector<Real>& lines, Real extent, const std::string& key) {
    for (const Real line : lines) {
        require(line > 0.0 && line < 0.5 * extent, key,
                "grid lines must lie inside the plate, 0 < |x| < half its size");
    }
}

/// The vertex levels in z: the box's layers (bottom up: floor, walls, lid), then the plate's.
VecX z_levels(const PlateMeshSpec& spec, int& box_layers) {
    const VecX plate = graded_axis(spec.thickness, spec.nz, 0.0, 0.0);
    if (!spec.box) {
        box_layers = 0;
        return plate;
    }
    const ContainerBoxSpec& box = *spec.box;
    box_layers = 2 + box.wall_layers;
    VecX z(box_layers + plate.size());
    const Real bottom = plate(0);
    const Real t = box.wall_thickness;
    z(0) = bottom - 2.0 * t - box.inner_height;
    z(1) = z(0) + t;
    for (int k = 1; k < box.wall_layers; ++k) {
        z(1 + k) = z(1) + box.inner_height * k / box.wall_layers;
    }
    z(box_layers - 1) = bottom - t;
    z.tail(plate.size()) = plate;
    return z;
}

}  // namespace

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
    std::vector<Real> x_lines = spec.x_lines;
    std::vector<Real> y_lines = spec.y_lines;
    if (spec.box) {
        const ContainerBoxSpec& box = *spec.box;
        require(box.inner_length > 0.0 && box.inner_width > 0.0 && box.inner_height > 0.0 &&
                    box.wall_thickness > 0.0 && box.wall_layers >= 1,
                "container", "a meshed box needs positive sizes and at least one wall layer");
        x_lines.insert(x_lines.end(),
                       {0.5 * box.inner_length, 0.5 * box.inner_length + box.wall_thickness});
        y_lines.insert(y_lines.end(),
                       {0.5 * box.inner_width, 0.5 * box.inner_width + box.wall_thickness});
    }
    require_lines(x_lines, spec.length, "container.inner_length");
    require_lines(y_lines, spec.width, "container.inner_width");

    int box_layers = 0;
    const std::array<VecX, 3> vertex_axis{
        axis_through_lines(
            graded_axis(spec.length, spec.nx, spec.edge_grading, spec.centre_grading), x_lines),
        axis_through_lines(graded_axis(spec.width, spec.ny, spec.edge_grading, spec.centre_grading),
                           y_lines),
        z_levels(spec, box_layers)};
    std::array<int, 3> boxes{};
    for (int d = 0; d < 3; ++d) {
        boxes[d] = static_cast<int>(vertex_axis[d].size()) - 1;
    }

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
    const auto grid_id = [&](const std::array<Index, 3>& g) {
        return g[0] + points[0] * (g[1] + points[1] * g[2]);
    };

    // The boxes that hold material: all of the plate's; of the container's layers, those inside
    // the footprint, less the cavity's in the wall layers.
    const auto holds_material = [&](const std::array<int, 3>& box) {
        if (box[2] >= box_layers) {
            return true;
        }
        const ContainerBoxSpec& b = *spec.box;
        const Real xc = 0.5 * (vertex_axis[0][box[0]] + vertex_axis[0][box[0] + 1]);
        const Real yc = 0.5 * (vertex_axis[1][box[1]] + vertex_axis[1][box[1] + 1]);
        const bool in_footprint = std::abs(xc) < 0.5 * b.inner_length + b.wall_thickness &&
                                  std::abs(yc) < 0.5 * b.inner_width + b.wall_thickness;
        const bool in_cavity = std::abs(xc) < 0.5 * b.inner_length &&
                               std::abs(yc) < 0.5 * b.inner_width && box[2] >= 1 &&
                               box[2] < box_layers - 1;
        return in_footprint && !in_cavity;
    };

    // The six tetrahedra of the Kuhn split: vertex paths (0,0,0) -> +e_a -> +e_b -> (1,1,1).
    constexpr std::array<std::array<int, 3>, 6> permutations{
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    std::vector<std::array<Index, 10>> elements;  // on grid ids
    elements.reserve(static_cast<std::size_t>(6 * boxes[0] * boxes[1] * (spec.nz + box_layers)));
    const auto split_box = [&](const std::array<int, 3>& box) {
        // Mirror boxes on the negative side of each mid-plane (the middle box of an odd count
        // straddles the plane and keeps the unmirrored split); the container's, under the
        // plate, as the plate's lower half.
        std::array<bool, 3> mirrored{};
        for (int d = 0; d < 2; ++d) {
            mirrored[d] = 2 * box[d] + 1 < boxes[d];
        }
        mirrored[2] = box[2] < box_layers || 2 * (box[2] - box_layers) + 1 < spec.nz;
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
            std::array<Index, 10> element{};
            for (int a = 0; a < 4; ++a) {
                element[a] = grid_id(v[a]);
            }
            for (int m = 0; m < 6; ++m) {
                const auto& p = v[tet10_edges[m][0]];
                const auto& q = v[tet10_edges[m][1]];
                element[4 + m] = grid_id({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
            }
            elements.push_back(element);
        }
    };
    // The plate's boxes first (its elements are numbered as without a container), then the
    // container's.
    for (int bk = box_layers; bk < boxes[2]; ++bk) {
        for (int bj = 0; bj < boxes[1]; ++bj) {
            for (int bi = 0; bi < boxes[0]; ++bi) {
                split_box({bi, bj, bk});
            }
        }
    }
    const auto plate_elements = static_cast<Index>(elements.size());
    for (int bk = 0; bk < box_layers; ++bk) {
        for (int bj = 0; bj < boxes[1]; ++bj) {
            for (int bi = 0; bi < boxes[0]; ++bi) {
                if (holds_material({bi, bj, bk})) {
                    split_box({bi, bj, bk});
                }
            }
        }
    }

    // Nodes: the grid points the elements use, numbered in grid order (every point, without a
    // container).
    std::vector<Index> node_of(static_cast<std::size_t>(points[0] * points[1] * points[2]), -1);
    for (const auto& element : elements) {
        for (const Index g : element) {
            node_of[static_cast<std::size_t>(g)] = 0;
        }
    }
    Index node_count = 0;
    for (Index& n : node_of) {
        if (n == 0) {
            n = node_count++;
        }
    }
    Tet10Mesh mesh;
    mesh.nodes.resize(3, node_count);
    mesh.elements.resize(10, static_cast<Index>(elements.size()));
    for (std::size_t e = 0; e < elements.size(); ++e) {
        for (int a = 0; a < 10; ++a) {
            mesh.elements(a, static_cast<Index>(e)) =
                node_of[static_cast<std::size_t>(elements[e][static_cast<std::size_t>(a)])];
        }
    }

    auto& clamped = mesh.node_sets["clamped"];
    auto& top = mesh.node_sets["top"];
    auto& bottom = mesh.node_sets["bottom"];
    std::vector<Index> floor;
    const Index plate_bottom = 2 * box_layers;
    for (Index k = 0; k < points[2]; ++k) {
        for (Index j = 0; j < points[1]; ++j) {
            for (Index i = 0; i < points[0]; ++i) {
                const Index n = node_of[static_cast<std::size_t>(grid_id({i, j, k}))];
                if (n < 0) {
                    continue;
                }
                mesh.nodes.col(n) = Vec3(grid[0][i], grid[1][j], grid[2][k]);
                const bool side = i == 0 || i == points[0] - 1 || j == 0 || j == points[1] - 1;
                if (side && k >= plate_bottom) {
                    clamped.push_back(n);
                }
                if (k == points[2] - 1) {
                    top.push_back(n);
                }
                if (k == plate_bottom) {
                    bottom.push_back(n);
                }
                if (k == 0) {
                    floor.push_back(n);
                }
            }
        }
    }
    if (spec.box) {
        auto& box_elements = mesh.element_sets["container_box"];
        std::vector<Index> box_nodes;
        for (Index e = plate_elements; e < mesh.element_count(); ++e) {
            box_elements.push_back(e);
            for (int a = 0; a < 10; ++a) {
                box_nodes.push_back(mesh.elements(a, e));
            }
        }
        std::sort(box_nodes.begin(), box_nodes.end());
        box_nodes.erase(std::unique(box_nodes.begin(), box_nodes.end()), box_nodes.end());
        mesh.node_sets["container_box"] = std::move(box_nodes);
        mesh.node_sets["container_floor"] = std::move(floor);
    }
    return mesh;
}

}  // namespace pdamp

#include "pdamp/dem/fill.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "pdamp/core/error.hpp"
#include "pdamp/dem/random.hpp"

namespace pdamp {
namespace {

/// Lattice sites, layer by layer from the floor; `layer_start[k]` is where layer k begins.
struct Lattice {
    std::vector<Vec3> sites;
    std::vector<std::size_t> layer_start;
};

/// Calls visit(site, layer) for every lattice site in the cavity, layer by layer from the floor.
template <class Visit>
void for_each_site(const ContainerGeometry& g, Real radius, const FillOptions& options,
                   Visit&& visit) {
    PDAMP_VERIFY(radius > 0.0, "filling: the particle radius must be positive");
    const Real a = 2.0 * radius * (1.0 + options.gap);
    // The jitter keeps each centre within (a - d)/2 of its site, so the centre must keep that
    // much plus a radius from every wall.
    const Real margin = radius + 0.5 * (a - 2.0 * radius);
    const Real row = a * std::sqrt(3.0) / 2.0;
    const Real layer = a * std::sqrt(2.0 / 3.0);
    const Real z_lo = -0.5 * g.height + margin;
    const Real z_hi = 0.5 * g.height - margin;
    if (z_hi < z_lo) {
        return;
    }
    const Real half_x = g.shape == ContainerShape::box ? 0.5 * g.length : 0.5 * g.diameter;
    const Real half_y = g.shape == ContainerShape::box ? 0.5 * g.width : 0.5 * g.diameter;
    const auto layers = static_cast<int>(std::floor((z_hi - z_lo) / layer)) + 1;
    for (int k = 0; k < layers; ++k) {
        const Real z = z_lo + k * layer;
        // ABC stacking: each layer's triangular lattice shifted by a third of the cell diagonal.
        const Real shift_x = (k % 3) * 0.5 * a;
        const Real shift_y = (k % 3) * row / 3.0;
        const Real x0 = -half_x + margin;
        const Real y0 = -half_y + margin;
        for (int r = 0;; ++r) {
            const Real y = y0 + std::fmod(shift_y, row) + r * row;
            if (y > half_y - margin) {
                break;
            }
            const Real offset = std::fmod(shift_x + ((r % 2) ? 0.5 * a : 0.0), a);
            for (int c = 0;; ++c) {
                const Real x = x0 + offset + c * a;
                if (x > half_x - margin) {
                    break;
                }
                const Vec3 site(x, y, z);
                if (g.contains(site, radius, margin - radius)) {
                    visit(site, k);
                }
            }
        }
    }
}

Lattice lattice(const ContainerGeometry& g, Real radius, const FillOptions& options) {
    Lattice out;
    for_each_site(g, radius, options, [&](const Vec3& site, int layer) {
        while (out.layer_start.size() <= static_cast<std::size_t>(layer)) {
            out.layer_start.push_back(out.sites.size());
        }
        out.sites.push_back(site);
    });
    out.layer_start.push_back(out.sites.size());
    return out;
}

}  // namespace

Index fill_capacity(const ContainerGeometry& geometry, Real radius, const FillOptions& options) {
    // Counted, not stored: a case of tiny spheres asks this of tens of millions of sites.
    Index count = 0;
    for_each_site(geometry, radius, options, [&](const Vec3&, int) { ++count; });
    return count;
}

std::vector<Vec3> fill_container(const ContainerGeometry& geometry, Index count, Real radius,
                                 std::uint64_t seed, const FillOptions& options) {
    PDAMP_VERIFY(count >= 0, "filling: the particle count must not be negative");
    const Lattice grid = lattice(geometry, radius, options);
    const auto capacity = static_cast<Index>(grid.sites.size());
    // A case's count is checked against fill_capacity before anything runs
    // (sim/case_checks.hpp).
    PDAMP_VERIFY(count <= capacity,
                 "filling: " + std::to_string(count) + " particles of diameter " +
                     std::to_string(2e3 * radius) + " mm do not fit the container; at most " +
                     std::to_string(capacity) + " fit (a close-packed lattice with gap " +
                     std::to_string(options.gap) + " d)");
    Random random(seed);
    std::vector<Vec3> centres;
    centres.reserve(static_cast<std::size_t>(count));
    const auto n = static_cast<std::size_t>(count);
    for (std::size_t k = 0; k + 1 < grid.layer_start.size() && centres.size() < n; ++k) {
        const std::size_t begin = grid.layer_start[k];
        const std::size_t end = grid.layer_start[k + 1];
        std::vector<Vec3> layer(grid.sites.begin() + static_cast<std::ptrdiff_t>(begin),
                                grid.sites.begin() + static_cast<std::ptrdiff_t>(end));
        const std::size_t wanted = std::min(n - centres.size(), layer.size());
        if (wanted < layer.size()) {
            // Partial Fisher-Yates: the first `wanted` entries become a uniform random subset.
            for (std::size_t s = 0; s < wanted; ++s) {
                const std::size_t pick = s + random.below(layer.size() - s);
                std::swap(layer[s], layer[pick]);
            }
        }
        for (std::size_t s = 0; s < wanted; ++s) {
            centres.push_back(layer[s]);
        }
    }
    const Real jitter = radius * options.gap;  // (a - d)/2
    for (Vec3& c : centres) {
        c += (0.999 * jitter) * random.in_unit_ball();
    }
    // Number the particles column by column (rows of one diameter in y, then x, then z), so
    // that neighbours in a bed of few layers have nearby indices: the contact loop then finds
    // both particles of a pair in cache (layer-by-layer numbering puts the particles above and
    // below each other N/layers apart).
    const Real cell = 2.0 * radius;
    auto row = [&](const Vec3& c) { return std::floor(c.y() / cell); };
    std::sort(centres.begin(), centres.end(), [&](const Vec3& a, const Vec3& b) {
        const Real ra = row(a);
        const Real rb = row(b);
        if (ra != rb) {
            return ra < rb;
        }
        return a.x() != b.x() ? a.x() < b.x() : a.z() < b.z();
    });
    return centres;
}

}  // namespace pdamp

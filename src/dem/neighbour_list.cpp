#include "pdamp/dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pdamp/core/error.hpp"

namespace pdamp {

NeighbourList::NeighbourList(Real skin) {
    set_skin(skin);
}

void NeighbourList::set_skin(Real skin) {
    PDAMP_VERIFY(skin > 0.0 && std::isfinite(skin),
                 "neighbour list: the skin distance must be positive");
    m_skin = skin;
    m_stale = true;
}

namespace detail {

// One clone per vector width (the widest the processor has is chosen at load time).
#if defined(__GNUC__) && defined(__x86_64__) && defined(__ELF__)
#define PDAMP_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PDAMP_VECTOR_CLONES
#endif

namespace {

/// The exact test for particles [k0, k1): some |x - x0|^2 > limit2.
inline bool any_beyond(std::size_t k0, std::size_t k1, const Real* x, const Real* x0, Real limit2) {
    for (std::size_t k = k0; k < k1; ++k) {
        const Real dx = x[3 * k] - x0[3 * k];
        const Real dy = x[3 * k + 1] - x0[3 * k + 1];
        const Real dz = x[3 * k + 2] - x0[3 * k + 2];
        if ((dx * dx + dy * dy) + dz * dz > limit2) {
            return true;
        }
    }
    return false;
}

}  // namespace

PDAMP_VECTOR_CLONES bool moved_beyond(std::size_t n, const Real* __restrict x,
                                      const Real* __restrict x0, Real limit2) {
    // A particle that moved more than the limit moved more than limit/sqrt(3) along some axis.
    // Blocks of 8 particles are screened for such a component by a flat pass over their 24
    // components (contiguous, SIMD without the shuffles of a stride of 3); only a block that
    // has one takes the exact test, particle by particle. Where particles fly (the study's
    // hopping layer) a few fast ones are near the limit for most of a list's life, the rest
    // far from it. The factor just under 1/3 keeps the screen conservative through the
    // rounding of the exact test's sum of three squares.
    const Real axis_limit2 = limit2 * 0.3333;
    constexpr std::size_t block = 8;
    const std::size_t whole = n - n % block;
    for (std::size_t k0 = 0; k0 < whole; k0 += block) {
        int along_axis = 0;
        for (std::size_t e = 0; e < 3 * block; ++e) {
            const Real d = x[3 * k0 + e] - x0[3 * k0 + e];
            along_axis |= d * d > axis_limit2 ? 1 : 0;
        }
        if (along_axis != 0 && any_beyond(k0, k0 + block, x, x0, limit2)) {
            return true;
        }
    }
    return any_beyond(whole, n, x, x0, limit2);
}

}  // namespace detail

bool NeighbourList::update(const Particles& particles, Real reserve) {
    const Index n = particles.size();
    if (m_stale || static_cast<Index>(m_built_position.size()) != n) {
        build(particles);
        return true;
    }
    PDAMP_ASSERT(reserve >= 0.0 && reserve < m_skin);
    const Real limit = 0.5 * (m_skin - reserve);
    if (n > 0 &&
        detail::moved_beyond(static_cast<std::size_t>(n), particles.position.front().data(),
                             m_built_position.front().data(), limit * limit)) {
        build(particles);
        return true;
    }
    return false;
}

void NeighbourList::build(const Particles& particles) {
    const Index n = particles.size();
    // The case's reader bounds particles.count far below this.
    PDAMP_VERIFY(n <= std::numeric_limits<std::int32_t>::max() / 2,
                 "neighbour list: too many particles for 32-bit indices");
    m_old_pairs.swap(m_pairs);
    m_pairs.clear();
    m_built_position.assign(particles.position.begin(), particles.position.end());
    ++m_builds;
    m_stale = false;

    if (n > 1) {
        Vec3 lo = particles.position[0];
        Vec3 hi = lo;
        for (const Vec3& x : particles.position) {
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        const Real cell = 2.0 * particles.max_radius() + m_skin;
        // Bounded grid: a cloud spread far (an escaped particle) must not blow up the cell
        // count, so cap the cells per axis; larger cells only cost more candidate checks.
        const Real cells_cap = std::cbrt(static_cast<Real>(8 * n)) + 1.0;
        std::int64_t dims[3];
        Real size[3];
        for (int a = 0; a < 3; ++a) {
            const Real extent = hi[a] - lo[a];
            Real cells = std::max(1.0, std::floor(extent / cell));
            cells = std::min(cells, cells_cap);
            dims[a] = static_cast<std::int64_t>(cells);
            size[a] = std::max(cell, extent / cells);
        }
        const std::int64_t total = dims[0] * dims[1] * dims[2];
        auto cell_of = [&](const Vec3& x, std::int64_t c[3]) {
            for (int a = 0; a < 3; ++a) {
                c[a] = std::min<std::int64_t>(dims[a] - 1,
                                              static_cast<std::int64_t>((x[a] - lo[a]) / size[a]));
            }
        };
        // Counting sort of the particles by cell: particles of a cell stay in index order.
        m_cell_start.assign(static_cast<std::size_t>(total + 1), 0);
        m_particle_cell.resize(static_cast<std::size_t>(n));
        for (Index k = 0; k < n; ++k) {
            std::int64_t c[3];
            cell_of(particles.position[k], c);
            const auto id = static_cast<std::int32_t>((c[2] * dims[1] + c[1]) * dims[0] + c[0]);
            m_particle_cell[k] = id;
            ++m_cell_start[id + 1];
        }
        for (std::int64_t c = 0; c < total; ++c) {
            m_cell_start[c + 1] += m_cell_start[c];
        }
        m_cell_particles.resize(static_cast<std::size_t>(n));
        {
            std::vector<std::int32_t>& fill = m_candidates;
            fill.assign(m_cell_start.begin(), m_cell_start.end() - 1);
            for (Index k = 0; k < n; ++k) {
                m_cell_particles[fill[m_particle_cell[k]]++] = static_cast<std::int32_t>(k);
            }
        }
        for (Index i = 0; i < n; ++i) {
            const Vec3 xi = particles.position[i];
            const Real ri = particles.radius[i];
            const std::int64_t id = m_particle_cell[i];
            const std::int64_t c0 = id % dims[0];
            const std::int64_t c1 = (id / dims[0]) % dims[1];
            const std::int64_t c2 = id / (dims[0] * dims[1]);
            m_candidates.clear();
            for (std::int64_t z = std::max<std::int64_t>(0, c2 - 1);
                 z <= std::min(dims[2] - 1, c2 + 1); ++z) {
                for (std::int64_t y = std::max<std::int64_t>(0, c1 - 1);
                     y <= std::min(dims[1] - 1, c1 + 1); ++y) {
                    for (std::int64_t x = std::max<std::int64_t>(0, c0 - 1);
                         x <= std::min(dims[0] - 1, c0 + 1); ++x) {
                        const std::int64_t other = (z * dims[1] + y) * dims[0] + x;
                        for (std::int32_t s = m_cell_start[other]; s < m_cell_start[other + 1];
                             ++s) {
                            const std::int32_t j = m_cell_particles[s];
                            if (j <= i) {
                                continue;
                            }
                            const Real reach = ri + particles.radius[j] + m_skin;
                            if ((particles.position[j] - xi).squaredNorm() < reach * reach) {
                                m_candidates.push_back(j);
                            }
                        }
                    }
                }
            }
            std::sort(m_candidates.begin(), m_candidates.end());
            for (const std::int32_t j : m_candidates) {
                m_pairs.push_back({static_cast<std::int32_t>(i), j});
            }
        }
    }

    // Merge of two (i, j)-sorted lists: where each new pair was in the old one.
    m_previous.resize(m_pairs.size());
    std::size_t k_old = 0;
    for (std::size_t k = 0; k < m_pairs.size(); ++k) {
        const NeighbourPair p = m_pairs[k];
        auto before = [](NeighbourPair a, NeighbourPair b) {
            return a.i < b.i || (a.i == b.i && a.j < b.j);
        };
        while (k_old < m_old_pairs.size() && before(m_old_pairs[k_old], p)) {
            ++k_old;
        }
        const bool found = k_old < m_old_pairs.size() && m_old_pairs[k_old].i == p.i &&
                           m_old_pairs[k_old].j == p.j;
        m_previous[k] = found ? static_cast<std::int32_t>(k_old) : -1;
    }
}

std::vector<NeighbourPair> brute_force_pairs(const Particles& particles, Real skin) {
    std::vector<NeighbourPair> pairs;
    const Index n = particles.size();
    for (Index i = 0; i < n; ++i) {
        for (Index j = i + 1; j < n; ++j) {
            const Real reach = particles.radius[i] + particles.radius[j] + skin;
            if ((particles.position[j] - particles.position[i]).squaredNorm() < reach * reach) {
                pairs.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)});
            }
        }
    }
    return pairs;
}

}  // namespace pdamp

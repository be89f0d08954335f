#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/dem/neighbour_list.hpp"
#include "pdamp/dem/random.hpp"
#include "random_cloud.hpp"

namespace pdamp {
namespace {

using PairSet = std::set<std::pair<int, int>>;

using test_support::random_cloud;

/// Pairs whose spheres overlap now, from a candidate list.
PairSet touching(const Particles& p, std::span<const NeighbourPair> candidates) {
    PairSet out;
    for (const NeighbourPair& c : candidates) {
        const Real reach = p.radius[c.i] + p.radius[c.j];
        if ((p.position[c.i] - p.position[c.j]).squaredNorm() < reach * reach) {
            out.emplace(c.i, c.j);
        }
    }
    return out;
}

// moved_beyond() skips its exact pass when no component moved more than the limit over
// sqrt(3): it must give the answer of the exact test whatever the displacements, those along a
// diagonal (where the shortcut is tightest) and those a rounding away from the limit included.
TEST(NeighbourList, MovedBeyondGivesTheExactDisplacementTest) {
    const Real limit = 1e-4;
    const Real limit2 = limit * limit;
    Random random(7);
    const std::size_t n = 37;
    std::vector<Real> x0(3 * n);
    for (Real& c : x0) {
        c = random.uniform(-0.01, 0.01);
    }
    const auto exact = [&](const std::vector<Real>& x) {
        for (std::size_t k = 0; k < n; ++k) {
            const Real dx = x[3 * k] - x0[3 * k];
            const Real dy = x[3 * k + 1] - x0[3 * k + 1];
            const Real dz = x[3 * k + 2] - x0[3 * k + 2];
            if ((dx * dx + dy * dy) + dz * dz > limit2) {
                return true;
            }
        }
        return false;
    };
    int beyond = 0;
    int within = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        std::vector<Real> x = x0;
        // Every particle a little, one of them close to the limit: along a random direction,
        // or a diagonal, scaled by a factor within a few roundings of 1 or within 10 %.
        for (Real& c : x) {
            c += random.uniform(-0.3, 0.3) * limit / std::sqrt(3.0);
        }
        const auto k = static_cast<std::size_t>(random.uniform() * static_cast<Real>(n));
        Vec3 direction = trial % 2 == 0 ? random.in_unit_ball().normalized()
                                        : Vec3(trial % 3 == 0 ? -1.0 : 1.0, 1.0, 1.0).normalized();
        const Real scale = trial % 4 < 2 ? 1.0 + (trial % 9 - 4) * 1e-16 : random.uniform(0.9, 1.1);
        for (int a = 0; a < 3; ++a) {
            x[3 * k + static_cast<std::size_t>(a)] =
                x0[3 * k + static_cast<std::size_t>(a)] + scale * limit * direction[a];
        }
        const bool expected = exact(x);
        (expected ? beyond : within) += 1;
        ASSERT_EQ(detail::moved_beyond(n, x.data(), x0.data(), limit2), expected)
            << "trial " << trial;
    }
    EXPECT_GT(beyond, 1000);
    EXPECT_GT(within, 1000);
}

TEST(NeighbourList, MatchesBruteForceOnRandomClouds) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const int n = 50 + static_cast<int>(seed) * 37;
        const Particles p = random_cloud(seed, n, 0.002, 0.004 * std::cbrt(n));
        NeighbourList list(0.0004);
        list.build(p);
        const std::vector<NeighbourPair> reference = brute_force_pairs(p, 0.0004);
        ASSERT_EQ(list.pairs().size(), reference.size()) << "seed " << seed;
        for (std::size_t k = 0; k < reference.size(); ++k) {
            EXPECT_EQ(list.pairs()[k].i, reference[k].i);
            EXPECT_EQ(list.pairs()[k].j, reference[k].j);
        }
        EXPECT_GT(touching(p, list.pairs()).size(), static_cast<std::size_t>(n / 4))
            << "the cloud should be dense enough to test contacts";
    }
}

TEST(NeighbourList, KeepsFindingEveryContactWhileParticlesMove) {
    Particles p = random_cloud(7, 400, 0.002, 0.03);
    Random random(99);
    std::vector<Vec3> drift(static_cast<std::size_t>(p.size()));
    for (Vec3& v : drift) {
        v = 2e-5 * random.in_unit_ball();  // up to a tenth of the skin per step
    }
    NeighbourList list(0.0004);
    Index rebuilds = 0;
    for (int step = 0; step < 600; ++step) {
        for (Index k = 0; k < p.size(); ++k) {
            p.position[k] += drift[k] + 5e-6 * random.in_unit_ball();
        }
        rebuilds += list.update(p) ? 1 : 0;
        const PairSet found = touching(p, list.pairs());
        const std::vector<NeighbourPair> all = brute_force_pairs(p, 0.0);
        const PairSet reference = touching(p, all);
        ASSERT_EQ(found, reference) << "step " << step;
    }
    // Rebuilt when needed, not every step: a particle moves at most 2.5e-5 a step, so at least
    // 8 steps pass between builds.
    EXPECT_GT(rebuilds, 5);
    EXPECT_LT(rebuilds, 600 / 8 + 2);
}

TEST(NeighbourList, PreviousIndexMapsEachPairToItselfInTheOldList) {
    Particles p = random_cloud(3, 300, 0.002, 0.025);
    NeighbourList list(0.0005);
    list.build(p);
    std::vector<NeighbourPair> old(list.pairs().begin(), list.pairs().end());
    Random random(5);
    for (Index k = 0; k < p.size(); ++k) {
        p.position[k] += 4e-4 * random.in_unit_ball();
    }
    list.build(p);
    const PairSet old_set = [&] {
        PairSet s;
        for (auto q : old) {
            s.emplace(q.i, q.j);
        }
        return s;
    }();
    int carried = 0;
    for (std::size_t k = 0; k < list.pairs().size(); ++k) {
        const NeighbourPair q = list.pairs()[k];
        const std::int32_t before = list.previous_index()[k];
        if (before >= 0) {
            EXPECT_EQ(old[static_cast<std::size_t>(before)].i, q.i);
            EXPECT_EQ(old[static_cast<std::size_t>(before)].j, q.j);
            ++carried;
        } else {
            EXPECT_EQ(old_set.count({q.i, q.j}), 0U);
        }
    }
    EXPECT_GT(carried, 0);
    EXPECT_LT(carried, static_cast<int>(list.pairs().size()));
}

TEST(NeighbourList, FarOutlierDoesNotBreakTheGrid) {
    Particles p = random_cloud(11, 200, 0.002, 0.02);
    p.add(Vec3(50.0, -30.0, 10.0), 0.002, 7800.0, 0);  // an escaped particle, far away
    NeighbourList list(0.0004);
    list.build(p);
    EXPECT_EQ(list.pairs().size(), brute_force_pairs(p, 0.0004).size());
}

}  // namespace
}  // namespace pdamp

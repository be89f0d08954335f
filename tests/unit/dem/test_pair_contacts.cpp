#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "pdamp/dem/neighbour_list.hpp"
#include "pdamp/dem/pair_contacts.hpp"
#include "pdamp/dem/random.hpp"
#include "random_cloud.hpp"

namespace pdamp {
namespace {

using PairSet = std::set<std::pair<int, int>>;

using test_support::random_cloud;

/// Every pair i < j whose spheres overlap now, O(N^2).
PairSet touching_pairs(const Particles& p) {
    PairSet out;
    for (const NeighbourPair& q : brute_force_pairs(p, 0.0)) {
        out.emplace(q.i, q.j);
    }
    return out;
}

/// The contact list's entries whose spheres overlap now.
PairSet touching_entries(const Particles& p, const PairContacts& contacts) {
    PairSet out;
    for (std::size_t c = 0; c < contacts.size(); ++c) {
        const int i = contacts.first()[c];
        const int j = contacts.second()[c];
        const Real reach = contacts.reach()[c];
        if ((p.position[i] - p.position[j]).squaredNorm() < reach * reach) {
            out.emplace(i, j);
        }
    }
    return out;
}

const ContactParameters parameters{.normal_stiffness = 1e10,
                                   .normal_damping = 1e3,
                                   .tangential_stiffness = 2e10,
                                   .tangential_damping = 1e3,
                                   .friction_static = 0.3,
                                   .friction_kinetic = 0.2};

/// The two lists updated as DemWorld does: the contact list's displacement check each step,
/// the neighbour list's (with the contact list's skin in reserve) only when that fires.
struct TwoLevel {
    NeighbourList neighbours{0.0004};
    PairContacts contacts;
    std::vector<std::int32_t> species;

    Real update(const Particles& p) {
        species.assign(static_cast<std::size_t>(p.size()), 0);
        if (!neighbours.stale() && !contacts.stale(p)) {
            return 0.0;
        }
        const Real skin = PairContacts::skin_fraction * neighbours.skin();
        neighbours.update(p, skin);
        return contacts.build(p, neighbours.pairs(), skin, species, 1,
                              std::span<const ContactParameters>(&parameters, 1));
    }
};

TEST(PairContacts, KeepsFindingEveryContactWhileParticlesMove) {
    Particles p = random_cloud(7, 400, 0.002, 0.03);
    Random random(99);
    std::vector<Vec3> drift(static_cast<std::size_t>(p.size()));
    for (Vec3& v : drift) {
        v = 2e-6 * random.in_unit_ball();
    }
    TwoLevel lists;
    for (int step = 0; step < 800; ++step) {
        for (Index k = 0; k < p.size(); ++k) {
            p.position[k] += drift[k] + 5e-7 * random.in_unit_ball();
        }
        EXPECT_EQ(lists.update(p), 0.0);  // no history set: nothing to lose
        ASSERT_EQ(touching_entries(p, lists.contacts), touching_pairs(p)) << "step " << step;
        for (std::size_t c = 1; c < lists.contacts.size(); ++c) {
            const auto before =
                std::make_pair(lists.contacts.first()[c - 1], lists.contacts.second()[c - 1]);
            ASSERT_LT(before,
                      std::make_pair(lists.contacts.first()[c], lists.contacts.second()[c]));
        }
        // Each entry's radii (the spheres are of different sizes), as the contact pass streams
        // them into its lanes.
        for (std::size_t c = 0; c < lists.contacts.size(); ++c) {
            const Real ri = p.radius[lists.contacts.first()[c]];
            const Real rj = p.radius[lists.contacts.second()[c]];
            ASSERT_EQ(lists.contacts.radius_first()[c], ri);
            ASSERT_EQ(lists.contacts.radius_second()[c], rj);
            ASSERT_EQ(lists.contacts.reach()[c], ri + rj);
        }
    }
    // The thin list is rebuilt more often than the neighbour list and holds fewer pairs.
    EXPECT_GT(lists.contacts.builds(), 2 * lists.neighbours.builds());
    EXPECT_GT(lists.neighbours.builds(), 2);
    EXPECT_LT(lists.contacts.size(), lists.neighbours.pairs().size());
}

TEST(PairContacts, RebuildsCarryEachContactsHistoryAndBookTheDroppedOnes) {
    Particles p = random_cloud(3, 300, 0.002, 0.025);
    TwoLevel lists;
    lists.update(p);
    // Give every touching entry a history that names its pair, the others the default one.
    auto mark = [](int i, int j) {
        return ContactHistory{Vec3(1e-7 * i, 1e-7 * j, 0.0), 1e-6 + 1e-9 * i, (i + j) % 2 == 0};
    };
    const auto set_touching = [&]() {
        ContactHistories& h = lists.contacts.history();
        for (std::size_t c = 0; c < lists.contacts.size(); ++c) {
            const int i = lists.contacts.first()[c];
            const int j = lists.contacts.second()[c];
            const Real reach = lists.contacts.reach()[c];
            if (!((p.position[i] - p.position[j]).squaredNorm() < reach * reach)) {
                h.reset(c);  // as the contact pass does when a contact ends
            } else {
                const ContactHistory m = mark(i, j);
                h.spring_x[c] = m.spring.x();
                h.spring_y[c] = m.spring.y();
                h.spring_z[c] = m.spring.z();
                h.overlap[c] = m.overlap;
                h.sliding[c] = m.sliding ? 1.0 : 0.0;
            }
        }
    };
    set_touching();
    Random random(5);
    int carried = 0;
    for (int round = 0; round < 20; ++round) {
        for (Index k = 0; k < p.size(); ++k) {
            p.position[k] += 4e-5 * random.in_unit_ball();
        }
        PairSet active;
        for (std::size_t c = 0; c < lists.contacts.size(); ++c) {
            if (lists.contacts.history().active(c)) {
                active.emplace(lists.contacts.first()[c], lists.contacts.second()[c]);
            }
        }
        EXPECT_EQ(lists.update(p), 0.0);
        // Each active contact is still listed, whatever its gap now, with its own history;
        // every other entry has the default one.
        PairSet kept;
        for (std::size_t c = 0; c < lists.contacts.size(); ++c) {
            const int i = lists.contacts.first()[c];
            const int j = lists.contacts.second()[c];
            const ContactHistory h = lists.contacts.history().get(c);
            if (active.count({i, j}) != 0) {
                const ContactHistory m = mark(i, j);
                EXPECT_EQ(h.spring, m.spring);
                EXPECT_EQ(h.overlap, m.overlap);
                EXPECT_EQ(h.sliding, m.sliding);
                kept.emplace(i, j);
                ++carried;
            } else {
                EXPECT_EQ(h.spring, Vec3::Zero());
                EXPECT_EQ(h.overlap, 0.0);
                EXPECT_FALSE(h.sliding);
            }
        }
        EXPECT_EQ(kept, active);
        set_touching();
    }
    EXPECT_GT(carried, 100);
    EXPECT_GT(lists.neighbours.builds(), 1);  // histories also crossed neighbour-list builds

    // A contact no longer listed (only after a jump beyond the skin in one step) loses what its
    // springs held: with no listed pairs, every active one.
    Real expected = 0.0;
    for (std::size_t c = 0; c < lists.contacts.size(); ++c) {
        if (lists.contacts.history().active(c)) {
            const ContactHistory h = lists.contacts.history().get(c);
            expected += elastic_energy(parameters, h.overlap, h.spring);
        }
    }
    ASSERT_GT(expected, 0.0);
    const std::vector<std::int32_t> species(static_cast<std::size_t>(p.size()), 0);
    EXPECT_DOUBLE_EQ(lists.contacts.build(p, {}, 1e-5, species, 1,
                                          std::span<const ContactParameters>(&parameters, 1)),
                     expected);
    EXPECT_EQ(lists.contacts.size(), 0U);
}

TEST(NeighbourList, UpdateWithAReserveHoldsEveryPairWithinIt) {
    Particles p = random_cloud(17, 400, 0.002, 0.03);
    Random random(23);
    const Real reserve = 1e-4;
    NeighbourList list(0.0004);
    Index rebuilds = 0;
    for (int step = 0; step < 300; ++step) {
        for (Index k = 0; k < p.size(); ++k) {
            p.position[k] += 2e-5 * random.in_unit_ball();
        }
        rebuilds += list.update(p, reserve) ? 1 : 0;
        PairSet listed;
        for (const NeighbourPair& q : list.pairs()) {
            listed.emplace(q.i, q.j);
        }
        for (const NeighbourPair& q : brute_force_pairs(p, reserve)) {
            ASSERT_EQ(listed.count({q.i, q.j}), 1U) << "step " << step;
        }
    }
    EXPECT_GE(rebuilds, 3);
}

}  // namespace
}  // namespace pdamp

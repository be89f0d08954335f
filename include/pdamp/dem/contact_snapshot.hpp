#pragma once
// The contact state of a DEM world at the end of a step, apart from the particles: every
// contact that touches, with the two bodies it joins and what its history keeps (the
// tangential spring, the last overlap, whether it slides). A checkpoint of a settled bed
// (sim/settled_bed.hpp) keeps it so that the impact phase starts with the friction the bed
// took up while settling, not with springs at zero that the bed takes up again in its first
// steps, and so that a run from the checkpoint and one that settles the same bed anew start
// from the same state.
//
//     ContactSnapshot s = world.contact_snapshot();   // springs in world axes
//     other.restore_contacts(s);                      // same particles, same container
//
// Pair records are in (i, j) order with i < j, wall records in (feature, particle) order: the
// orders of the contact lists (dem/pair_contacts.hpp, dem/wall_candidates.hpp), so that their
// next build carries each history over by the same merge that carries it over a rebuild.

#include <cstdint>
#include <vector>

#include "pdamp/dem/contact_law.hpp"

namespace pdamp {

/// One touching contact: particles (first, second) = (i, j) with i < j, or particle `first`
/// and wall feature `second` (dem/container.hpp's feature index).
struct ContactRecord {
    std::int32_t first = 0;
    std::int32_t second = 0;
    ContactHistory history;
};

struct ContactSnapshot {
    std::vector<ContactRecord> pairs;  ///< particle-particle, (i, j) order
    std::vector<ContactRecord> walls;  ///< particle-wall, (feature, particle) order
};

}  // namespace pdamp

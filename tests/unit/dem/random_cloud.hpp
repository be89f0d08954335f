#pragma once
// A random cloud of spheres for the neighbour-search tests (test_neighbour_list.cpp,
// test_pair_contacts.cpp).

#include <cstdint>

#include "pdamp/dem/particles.hpp"
#include "pdamp/dem/random.hpp"

namespace pdamp::test_support {

/// Random spheres of radius r to 1.5 r in a cube, at a density where many are close.
inline Particles random_cloud(std::uint64_t seed, int n, Real r, Real side) {
    Random random(seed);
    Particles p;
    for (int k = 0; k < n; ++k) {
        const Vec3 x(random.uniform(0.0, side), random.uniform(0.0, side),
                     random.uniform(0.0, side));
        p.add(x, r * random.uniform(1.0, 1.5), 7800.0, 0);
    }
    return p;
}

}  // namespace pdamp::test_support

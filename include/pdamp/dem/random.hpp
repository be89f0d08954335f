#pragma once
// Reproducible random numbers. std::mt19937_64's output sequence is fixed by the C++ standard,
// but the std:: distributions are not (each standard library maps the bits its own way), so
// pdamp maps the raw 64-bit words itself.

#include <cstdint>
#include <random>

#include "pdamp/core/types.hpp"

namespace pdamp {

class Random {
  public:
    explicit Random(std::uint64_t seed) : m_engine(seed) {}

    /// Uniform on [0, 1): the top 53 bits of one word, times 2^-53 (exact in a double).
    Real uniform() { return static_cast<Real>(m_engine() >> 11) * 0x1.0p-53; }

    /// Uniform on [lo, hi).
    Real uniform(Real lo, Real hi) { return lo + (hi - lo) * uniform(); }

    /// Uniform integer in [0, n), n > 0, without modulo bias (Lemire's rejection would need
    /// 128-bit products; plain rejection of the top remainder is enough here).
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
        std::uint64_t x = m_engine();
        while (x >= limit) {
            x = m_engine();
        }
        return x % n;
    }

    /// A point uniform in the unit ball, by rejection from the cube.
    Vec3 in_unit_ball() {
        for (;;) {
            const Vec3 p(uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0));
            if (p.squaredNorm() <= 1.0) {
                return p;
            }
        }
    }

  private:
    std::mt19937_64 m_engine;
};

}  // namespace pdamp

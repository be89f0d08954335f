#pragma once
// Verlet neighbour list built on a uniform cell grid.
//
//     NeighbourList list(skin);
//     if (list.update(particles)) { /* rebuilt: carry history over with previous_index() */ }
//     for (const NeighbourPair& pair : list.pairs()) { ... }
//
// The list holds every pair i < j whose gap |x_i - x_j| - r_i - r_j is under the skin at the
// last build. Any pair in contact now was in the list as long as no particle has moved more
// than skin/2 since the build (two particles closing from both sides cover at most the skin),
// so the list is rebuilt only then: O(N) per build by the cell grid (cell edge >= largest
// diameter + skin, so all candidates lie in the 27 cells around a particle), and between
// builds the step costs O(pairs).
//
// Pairs are sorted by (i, j): the order, and so every floating-point sum over pairs, is a
// function of the particle state alone (determinism), and the history of a contact (its
// tangential spring) is carried across a rebuild by a linear merge of the old and new lists.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pdamp/core/types.hpp"
#include "pdamp/dem/particles.hpp"

namespace pdamp {

struct NeighbourPair {
    std::int32_t i;  ///< i < j
    std::int32_t j;
};

class NeighbourList {
  public:
    /// `skin` > 0: the extra gap a pair may have and still be listed, m.
    explicit NeighbourList(Real skin);

    /// Rebuilds when the list is empty-and-unbuilt, the particle count changed, or some
    /// particle moved more than (skin - reserve)/2 since the last build. Returns true when it
    /// rebuilt. After it, the list holds every pair whose gap is under `reserve` now, 0 <=
    /// reserve < skin (the gap at the build was under reserve plus the two displacements):
    /// with reserve 0 every pair in contact, with reserve > 0 what a thinner list built from
    /// this one needs (dem/pair_contacts.hpp).
    bool update(const Particles& particles, Real reserve = 0.0);

    /// Rebuilds unconditionally.
    void build(const Particles& particles);

    [[nodiscard]] std::span<const NeighbourPair> pairs() const { return m_pairs; }

    /// After a rebuild: for each new pair, its index in the list before the rebuild, or -1 for
    /// a pair new to the list. Empty before the first build.
    [[nodiscard]] std::span<const std::int32_t> previous_index() const { return m_previous; }

    /// Changes the skin (> 0); the next update() rebuilds.
    void set_skin(Real skin);

    /// The next update() rebuilds.
    void invalidate() { m_stale = true; }
    /// Whether the next update() rebuilds whatever the particles' displacements.
    [[nodiscard]] bool stale() const { return m_stale; }

    [[nodiscard]] Real skin() const { return m_skin; }
    [[nodiscard]] Index builds() const { return m_builds; }

  private:
    Real m_skin = 0.0;
    Index m_builds = 0;
    bool m_stale = true;
    std::vector<NeighbourPair> m_pairs;
    std::vector<NeighbourPair> m_old_pairs;
    std::vector<std::int32_t> m_previous;
    std::vector<Vec3> m_built_position;
    // Cell grid scratch, kept to avoid allocation per build.
    std::vector<std::int32_t> m_cell_start;
    std::vector<std::int32_t> m_cell_particles;
    std::vector<std::int32_t> m_particle_cell;
    std::vector<std::int32_t> m_candidates;
};

namespace detail {
/// Whether some particle moved more than sqrt(limit2) from where it was (x, x0: flat x, y, z of
/// n particles): a screen of the components in SIMD lanes, block by block, and the exact test
/// for a block the screen does not clear (the check runs every step and almost always finds
/// none); cloned per vector width without FMA contraction, so that it gives the same answer on
/// every processor.
[[nodiscard]] bool moved_beyond(std::size_t n, const Real* x, const Real* x0, Real limit2);
}  // namespace detail

/// Every pair i < j with gap under `skin` by brute force, O(N^2), sorted by (i, j): the reference
/// the cell grid is tested against.
[[nodiscard]] std::vector<NeighbourPair> brute_force_pairs(const Particles& particles, Real skin);

}  // namespace pdamp

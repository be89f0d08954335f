#pragma once
// The particle pairs that can touch before the next rebuild, with their contact history, as
// structure of arrays in (i, j) order: the second level of a two-level Verlet list.
//
//     PairContacts contacts;
//     if (neighbours.stale() || contacts.stale(particles)) {
//         const Real skin = PairContacts::skin_fraction * neighbours.skin();
//         neighbours.update(particles, skin);
//         separation += contacts.build(particles, neighbours.pairs(), skin, species,
//                                      species_count, parameters);
//     }
//     for (std::size_t c = 0; c < contacts.size(); ++c) { /* contacts.first()[c], ... */ }
//
// Why. The neighbour list (skin s) is rebuilt when some particle has moved s/2; a settled bed
// keeps it for thousands of steps, but most of its pairs are apart and each step would test
// them all (a bed of 150: 3.4 listed pairs a particle, 1.4 in contact). This list holds the
// listed pairs whose gap was under a thinner skin s_c at its build, and every pair in contact
// then: a pair in contact now was in it while no particle has moved more than s_c/2 since (its
// gap closed by at most the two displacements), which stale() checks each step.
//
// Built from the neighbour list, it needs that list to hold every pair with gap under s_c at the
// build: NeighbourList::update(particles, s_c) sees to that (rebuild when a particle moved more
// than (s - s_c)/2). Between builds of this list no particle then moves more than
// (s - s_c)/2 + s_c/2 = s/2 from the neighbour list's build, so what relies on the neighbour
// list's own guarantee (the world's wall candidates) still holds with the neighbour list
// checked only here.
//
// Each entry keeps its contact's history (ContactHistories): in a settled bed nearly every
// entry is a contact, so the contact pass streams over the arrays in order with no index into a
// history kept per listed pair. The order is (i, j), that of the neighbour list, whatever the
// skins: so are every sum over contacts (determinism) and the merge that carries the history
// of each contact over a rebuild.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pdamp/core/types.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/contact_snapshot.hpp"
#include "pdamp/dem/neighbour_list.hpp"
#include "pdamp/dem/particles.hpp"

namespace pdamp {

class PairContacts {
  public:
    /// The thinnest skin s_c, as a fraction of the neighbour list's skin s (DemWorld thickens it
    /// while its lists last only a few steps). Measured: a settled bed of 150 spheres
    /// (s = 0.4 mm) lists 233 entries for its 204 contacts at s/16, 212 at s/200 (rebuilt every
    /// 200 steps or so), and steps 5 % faster at s/200; the default run (a sparse layer in
    /// motion) is 13 % faster at s/200 than at s/16 and 6 % slower at s/1000, where the
    /// rebuilds start to cost more than the entries saved.
    static constexpr Real skin_fraction = 0.005;

    /// Whether build() is due: never built, invalidated, the particle count changed, or some
    /// particle moved more than skin/2 since the last build.
    [[nodiscard]] bool stale(const Particles& particles) const;
    /// The next stale() is true.
    void invalidate() { m_stale = true; }

    /// Rebuilds from the neighbour list's pairs (which must hold every pair with gap under
    /// `skin` now): each listed pair whose gap is under `skin`, and each that touched at the
    /// last evaluation (so that the contact pass books its end), with the history it had.
    /// Pair (i, j) has the parameters parameters[species[i] * species_count + species[j]].
    /// Returns the elastic energy of contacts that touched and are no longer listed (lost, as
    /// at a separation; only possible if a pair moved apart by more than skin in one step).
    Real build(const Particles& particles, std::span<const NeighbourPair> listed, Real skin,
               std::span<const std::int32_t> species, std::size_t species_count,
               std::span<const ContactParameters> parameters);

    /// The entries that touched at the last evaluation, in list order (ContactSnapshot::pairs).
    [[nodiscard]] std::vector<ContactRecord> touching() const;
    /// Replaces the list by `records` (touching contacts, (i, j) order, i < j) with their
    /// histories and makes it stale: the next build() carries them over as over a rebuild.
    /// The other arguments as build()'s.
    void restore(const Particles& particles, std::span<const ContactRecord> records,
                 std::span<const std::int32_t> species, std::size_t species_count);

    [[nodiscard]] std::size_t size() const { return m_first.size(); }
    [[nodiscard]] const std::int32_t* first() const { return m_first.data(); }    ///< i < j
    [[nodiscard]] const std::int32_t* second() const { return m_second.data(); }  ///< j
    /// r_i + r_j.
    [[nodiscard]] const Real* reach() const { return m_reach.data(); }
    /// r_i and r_j, for the contact pass's lanes (streamed, not gathered by particle).
    [[nodiscard]] const Real* radius_first() const { return m_radius_first.data(); }
    [[nodiscard]] const Real* radius_second() const { return m_radius_second.data(); }
    /// Index into the parameter table: species[i] * species_count + species[j].
    [[nodiscard]] const std::int32_t* kind() const { return m_kind.data(); }
    [[nodiscard]] ContactHistories& history() { return m_history; }
    [[nodiscard]] const ContactHistories& history() const { return m_history; }

    [[nodiscard]] Real skin() const { return m_skin; }
    [[nodiscard]] Index builds() const { return m_builds; }

  private:
    void append(const Particles& particles, std::int32_t i, std::int32_t j,
                std::span<const std::int32_t> species, std::size_t species_count,
                const ContactHistory& history);

    std::vector<std::int32_t> m_first, m_second, m_kind;
    std::vector<Real> m_reach, m_radius_first, m_radius_second;
    ContactHistories m_history;
    // The previous build's lists, kept for the merge.
    std::vector<std::int32_t> m_old_first, m_old_second;
    ContactHistories m_old_history;
    std::vector<Vec3> m_built_position;
    Real m_skin = 0.0;
    Index m_builds = 0;
    bool m_stale = true;
};

}  // namespace pdamp

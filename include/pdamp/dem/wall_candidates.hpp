#pragma once
// The (particle, wall feature) pairs that can touch before the next rebuild, with their contact
// history: the wall counterpart of PairContacts (dem/pair_contacts.hpp).
//
//     WallCandidates walls;
//     if (walls.container_moved(motion, skin)) { neighbours.invalidate(); }
//     ...  // when the neighbour list is rebuilt:
//     walls.build(particles, container, motion, skin);
//     for (int f = 0; f < container.feature_count(); ++f) {
//         for (std::size_t c = walls.begin(f); c < walls.end(f); ++c) { /* walls.particle(c) */ }
//     }
//
// A candidate is a particle whose gap to a feature was under the neighbour list's skin at the
// build, with the container where it was then; and every pair that touched at the last
// evaluation, whatever its gap (so that the wall pass books its end). The candidates hold while
// no particle has moved more than skin/2 since the build (the neighbour and contact lists see
// to that) and no point of the container within reach of a particle more than skin/4
// (container_moved()): a gap then shrank by less than the skin.
//
// The order is feature by feature, and by particle within a feature, so that the wall pass
// takes each feature's geometry once for its run, and each contact's history is carried over a
// rebuild by a linear merge.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pdamp/core/types.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/contact_snapshot.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/particles.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp {

class WallCandidates {
  public:
    /// Whether the container has moved, since the last build, by more than skin/4 at any point
    /// within reach of a particle then: |p - p0| + |R - R0|_F max |x0 - p0| bounds how far a
    /// body-frame centre moved.
    [[nodiscard]] bool container_moved(const RigidMotion& now, Real skin) const;

    /// Rebuilds for the particles as they are and the container at `motion`: the pairs with a
    /// gap under `skin`, and those that touched at the last evaluation with the history they had.
    void build(const Particles& particles, const ContainerGeometry& container,
               const RigidMotion& motion, Real skin);

    /// The candidates that touched at the last evaluation, in list order
    /// (ContactSnapshot::walls: first the particle, second the feature).
    [[nodiscard]] std::vector<ContactRecord> touching() const;
    /// Replaces the candidates by `records` (touching contacts, (feature, particle) order) with
    /// their histories; the next build() carries them over as over a rebuild.
    void restore(std::span<const ContactRecord> records);

    [[nodiscard]] std::size_t size() const { return m_particle.size(); }
    /// Feature f's candidates are [begin(f), end(f)).
    [[nodiscard]] std::size_t begin(int feature) const {
        return m_feature_begin[static_cast<std::size_t>(feature)];
    }
    [[nodiscard]] std::size_t end(int feature) const {
        return m_feature_begin[static_cast<std::size_t>(feature) + 1];
    }
    [[nodiscard]] const std::int32_t* particle() const { return m_particle.data(); }
    [[nodiscard]] std::int32_t particle(std::size_t c) const { return m_particle[c]; }
    [[nodiscard]] ContactHistories& history() { return m_history; }
    [[nodiscard]] const ContactHistories& history() const { return m_history; }

  private:
    std::vector<std::int32_t> m_particle, m_feature;
    ContactHistories m_history;
    std::array<std::size_t, 7> m_feature_begin{};  // feature f's run; [6]: the end
    // The previous build's lists, kept for the merge.
    std::vector<std::int32_t> m_old_particle, m_old_feature;
    ContactHistories m_old_history;
    std::vector<Vec3> m_body_centre;  // build()'s scratch
    RigidMotion m_built_motion;       // the container at the build
    Real m_built_reach = 0.0;         // largest distance of a particle from its origin then
};

}  // namespace pdamp

#include "pdamp/dem/wall_candidates.hpp"

#include <algorithm>

namespace pdamp {

bool WallCandidates::container_moved(const RigidMotion& now, Real skin) const {
    const Real shift = (now.position - m_built_motion.position).norm() +
                       (now.rotation - m_built_motion.rotation).norm() * m_built_reach;
    return !(shift <= 0.25 * skin);
}

std::vector<ContactRecord> WallCandidates::touching() const {
    std::vector<ContactRecord> records;
    for (std::size_t c = 0; c < size(); ++c) {
        if (m_history.active(c)) {
            records.push_back({m_particle[c], m_feature[c], m_history.get(c)});
        }
    }
    return records;
}

void WallCandidates::restore(std::span<const ContactRecord> records) {
    m_particle.clear();
    m_feature.clear();
    m_history.clear();
    m_feature_begin.fill(0);
    for (const ContactRecord& r : records) {
        m_particle.push_back(r.first);
        m_feature.push_back(r.second);
        m_history.push_back(r.history);
    }
    // Feature f's run starts after every record of a lower feature.
    for (std::size_t f = 0; f < m_feature_begin.size(); ++f) {
        m_feature_begin[f] = static_cast<std::size_t>(
            std::count_if(m_feature.begin(), m_feature.end(),
                          [&](std::int32_t g) { return static_cast<std::size_t>(g) < f; }));
    }
}

void WallCandidates::build(const Particles& particles, const ContainerGeometry& container,
                           const RigidMotion& motion, Real skin) {
    const int features = container.feature_count();
    const Index n = particles.size();
    m_built_motion = motion;
    m_built_reach = 0.0;
    m_body_centre.resize(static_cast<std::size_t>(n));
    for (Index k = 0; k < n; ++k) {
        const Vec3& x = particles.position[k];
        m_built_reach = std::max(m_built_reach, (x - motion.position).norm());
        m_body_centre[static_cast<std::size_t>(k)] = motion.to_body(x);
    }
    // The old lists, (feature, particle)-ordered: a contact that touched keeps its history
    // (and stays a candidate whatever its gap, so that its end is booked).
    m_particle.swap(m_old_particle);
    m_feature.swap(m_old_feature);
    m_history.swap(m_old_history);
    m_particle.clear();
    m_feature.clear();
    m_history.clear();
    const std::size_t old_count = m_old_particle.size();
    std::size_t old = 0;
    m_feature_begin.fill(0);
    for (std::int32_t f = 0; f < features; ++f) {
        m_feature_begin[static_cast<std::size_t>(f)] = m_particle.size();
        for (Index k = 0; k < n; ++k) {
            const auto particle = static_cast<std::int32_t>(k);
            while (old < old_count &&
                   (m_old_feature[old] < f ||
                    (m_old_feature[old] == f && m_old_particle[old] < particle))) {
                ++old;
            }
            const bool touched = old < old_count && m_old_particle[old] == particle &&
                                 m_old_feature[old] == f && m_old_history.active(old);
            const Vec3& centre = m_body_centre[static_cast<std::size_t>(k)];
            if (touched || container.wall_distance(centre, f) < particles.radius[k] + skin) {
                m_particle.push_back(particle);
                m_feature.push_back(f);
                m_history.push_back(touched ? m_old_history.get(old) : ContactHistory{});
            }
        }
    }
    for (std::size_t f = static_cast<std::size_t>(features); f < m_feature_begin.size(); ++f) {
        m_feature_begin[f] = m_particle.size();
    }
}

}  // namespace pdamp

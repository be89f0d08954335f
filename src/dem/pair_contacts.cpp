#include "pdamp/dem/pair_contacts.hpp"

namespace pdamp {

bool PairContacts::stale(const Particles& particles) const {
    const auto n = static_cast<std::size_t>(particles.size());
    if (m_stale || m_built_position.size() != n) {
        return true;
    }
    const Real limit = 0.5 * m_skin;
    return n > 0 && detail::moved_beyond(n, particles.position.front().data(),
                                         m_built_position.front().data(), limit * limit);
}

void PairContacts::append(const Particles& particles, std::int32_t i, std::int32_t j,
                          std::span<const std::int32_t> species, std::size_t species_count,
                          const ContactHistory& history) {
    m_first.push_back(i);
    m_second.push_back(j);
    m_reach.push_back(particles.radius[i] + particles.radius[j]);
    m_radius_first.push_back(particles.radius[i]);
    m_radius_second.push_back(particles.radius[j]);
    m_kind.push_back(static_cast<std::int32_t>(
        static_cast<std::size_t>(species[static_cast<std::size_t>(i)]) * species_count +
        static_cast<std::size_t>(species[static_cast<std::size_t>(j)])));
    m_history.push_back(history);
}

std::vector<ContactRecord> PairContacts::touching() const {
    std::vector<ContactRecord> records;
    for (std::size_t c = 0; c < size(); ++c) {
        if (m_history.active(c)) {
            records.push_back({m_first[c], m_second[c], m_history.get(c)});
        }
    }
    return records;
}

void PairContacts::restore(const Particles& particles, std::span<const ContactRecord> records,
                           std::span<const std::int32_t> species, std::size_t species_count) {
    for (std::vector<std::int32_t>* a : {&m_first, &m_second, &m_kind}) {
        a->clear();
    }
    for (std::vector<Real>* a : {&m_reach, &m_radius_first, &m_radius_second}) {
        a->clear();
    }
    m_history.clear();
    for (const ContactRecord& r : records) {
        append(particles, r.first, r.second, species, species_count, r.history);
    }
    m_stale = true;
}

Real PairContacts::build(const Particles& particles, std::span<const NeighbourPair> listed,
                         Real skin, std::span<const std::int32_t> species,
                         std::size_t species_count, std::span<const ContactParameters> parameters) {
    m_first.swap(m_old_first);
    m_second.swap(m_old_second);
    m_history.swap(m_old_history);
    m_first.clear();
    m_second.clear();
    m_kind.clear();
    m_reach.clear();
    m_radius_first.clear();
    m_radius_second.clear();
    m_history.clear();
    m_built_position.assign(particles.position.begin(), particles.position.end());
    m_skin = skin;
    m_stale = false;
    ++m_builds;

    const std::size_t old_count = m_old_first.size();
    std::size_t old = 0;
    Real lost = 0.0;
    // A contact of the old list that the new one does not hold: its springs' energy is lost.
    const auto drop = [&](std::size_t k) {
        if (m_old_history.active(k)) {
            const std::size_t kind =
                static_cast<std::size_t>(species[static_cast<std::size_t>(m_old_first[k])]) *
                    species_count +
                static_cast<std::size_t>(species[static_cast<std::size_t>(m_old_second[k])]);
            lost += m_old_history.stored_energy(parameters[kind], k);
        }
    };
    for (const NeighbourPair& p : listed) {
        // Both lists are (i, j)-sorted: a linear merge finds each pair's old entry.
        while (old < old_count &&
               (m_old_first[old] < p.i || (m_old_first[old] == p.i && m_old_second[old] < p.j))) {
            drop(old++);
        }
        const bool found = old < old_count && m_old_first[old] == p.i && m_old_second[old] == p.j;
        const bool touched = found && m_old_history.active(old);
        const Vec3& xi = particles.position[p.i];
        const Vec3& xj = particles.position[p.j];
        const Real reach = particles.radius[p.i] + particles.radius[p.j];
        const Real dx = xi.x() - xj.x();
        const Real dy = xi.y() - xj.y();
        const Real dz = xi.z() - xj.z();
        const Real near = reach + skin;
        if (touched || (dx * dx + dy * dy) + dz * dz < near * near) {
            append(particles, p.i, p.j, species, species_count,
                   touched ? m_old_history.get(old) : ContactHistory{});
        }
        if (found) {
            ++old;
        }
    }
    while (old < old_count) {
        drop(old++);
    }
    return lost;
}

}  // namespace pdamp

#include "pdamp/sim/impact_contacts.hpp"

#include <algorithm>
#include <limits>

namespace pdamp {

void ImpactContacts::observe(Real t_s, Real dt, Real force_n, Real ball_velocity_z) {
    const bool touching = force_n > 0.0;
    if (touching && !m_in_contact) {
        ImpactContact contact;
        contact.start_s = t_s - dt;
        contact.speed_before_m_s = m_seen ? m_last_velocity : ball_velocity_z;
        contact.speed_after_m_s = std::numeric_limits<Real>::quiet_NaN();
        m_records.push_back(contact);
    }
    if (touching) {
        ImpactContact& contact = m_records.back();
        contact.peak_force_n = std::max(contact.peak_force_n, force_n);
        contact.impulse_n_s += force_n * dt;
        contact.duration_s += dt;
    } else if (m_in_contact) {
        // The DEM's last contact force kicks the ball over half of this step too (velocity
        // Verlet): its velocity now is the one the contact left it with.
        m_records.back().speed_after_m_s = ball_velocity_z;
    }
    m_in_contact = touching;
    m_last_velocity = ball_velocity_z;
    m_seen = true;
}

}  // namespace pdamp

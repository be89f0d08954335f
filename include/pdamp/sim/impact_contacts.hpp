#pragma once
// The ball's contacts with the plate, one record per contact (from first touch to separation):
// what summary.json lists as impact_contacts. The coupling loop reports every DEM step's
// normal contact force and the ball's vertical velocity; a contact's impulse is the force
// integrated over its steps (each held over its step, as the DEM applies it), so that
// m (v_after - v_before) = impulse - m g duration to the DEM's accuracy.
//
//     ImpactContacts contacts;
//     contacts.observe(t_s, dt, force_n, ball_velocity_z);  // every DEM step, after it
//     contacts.records();

#include <vector>

#include "pdamp/core/types.hpp"

namespace pdamp {

struct ImpactContact {
    Real start_s = 0.0;           ///< the start of the first DEM step that ended in contact
    Real duration_s = 0.0;        ///< the DEM steps that ended in contact, times dt
    Real peak_force_n = 0.0;      ///< largest normal force on the plate
    Real impulse_n_s = 0.0;       ///< its integral over the contact
    Real speed_before_m_s = 0.0;  ///< the ball's velocity along +z before the contact
    Real speed_after_m_s = 0.0;   ///< and after it, at the first step out of contact (nan
                                  ///< while it lasts)
};

class ImpactContacts {
  public:
    /// After a DEM step of dt ending at t_s: the normal force the ball exerts on the plate over
    /// the step (>= 0; 0 out of contact) and the ball's vertical velocity at its end.
    void observe(Real t_s, Real dt, Real force_n, Real ball_velocity_z);

    /// Every contact so far; the last one may be in progress (in_contact()).
    [[nodiscard]] const std::vector<ImpactContact>& records() const { return m_records; }
    [[nodiscard]] bool in_contact() const { return m_in_contact; }

  private:
    std::vector<ImpactContact> m_records;
    bool m_in_contact = false;
    Real m_last_velocity = 0.0;  ///< the ball's, at the end of the step before
    bool m_seen = false;
};

}  // namespace pdamp

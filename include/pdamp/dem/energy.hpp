#pragma once
// The DEM's energy ledger (J). Stored terms describe the current state; the others are sums
// over the run of the contact law's per-contact, per-step increments (dem/contact_law.hpp) and
// of the work the moving walls and the plate surface did on the bodies.
//
//   balance residual = (kinetic + potential + elastic + loss) - (their initial sum)
//                      - wall_work - plate_work
// which an exact integration would keep at zero; velocity Verlet keeps it at O(dt^2) of the
// energies exchanged in contacts.

#include "pdamp/core/types.hpp"

namespace pdamp {

struct EnergyLedger {
    Real kinetic_translational = 0.0;  ///< particles and impactor
    Real kinetic_rotational = 0.0;
    Real potential = 0.0;  ///< gravity, -m g . x (zero at the world origin)
    Real elastic = 0.0;    ///< stored in contacts: (2/5) k_N d^{5/2} + (1/2) k_T d^{1/2} |s|^2

    Real normal_damping = 0.0;         ///< dissipated by the normal dashpots
    Real tangential_damping = 0.0;     ///< dissipated by the tangential dashpots
    Real friction = 0.0;               ///< dissipated by Coulomb sliding
    Real tangential_stiffening = 0.0;  ///< gained by the Mindlin springs' stiffening (not work)
    Real rolling = 0.0;                ///< taken by rolling resistance (work of its torques)
    /// Elastic energy a contact still held at its last step when it broke (contact_law.hpp).
    Real separation = 0.0;

    Real wall_work = 0.0;   ///< done by the container walls on the particles
    Real plate_work = 0.0;  ///< done by the plate surface on the impactor

    Real initial = 0.0;  ///< kinetic + potential + elastic when the ledger was started

    [[nodiscard]] Real kinetic() const { return kinetic_translational + kinetic_rotational; }
    [[nodiscard]] Real dissipated() const {
        return normal_damping + tangential_damping + friction - tangential_stiffening + rolling +
               separation;
    }
    [[nodiscard]] Real mechanical() const { return kinetic() + potential + elastic; }
    /// What should be zero.
    [[nodiscard]] Real residual() const {
        return mechanical() + dissipated() - initial - wall_work - plate_work;
    }
    /// |residual| over the energy in play: what was dissipated plus the kinetic and elastic
    /// energy now plus the work of walls and plate (in a settling run, about the potential
    /// energy released; in a conservative run, the energy of the motion).
    [[nodiscard]] Real relative_residual() const;
};

}  // namespace pdamp

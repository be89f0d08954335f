#pragma once
// The `surrogate` plate model: the reduced modal plate (plate/modal_plate.hpp) with the damper's
// particles replaced by their effective field (plate/effective_field.hpp). No particle is
// simulated; the bed's force on the container along z is
//
//     D = -M_p g - M'(f, Gamma) z_c'' - M''(f, Gamma) w z_c',
//
// M* read off the shaker's table at the describing function's operating point (the container's
// dominant frequency and Gamma = w^2 A / g, A the amplitude of z_c - z_c0 about the rest
// position under the bed's weight, released once per half cycle). Each step
// solves for D implicitly against the plate: the modal step is exact for a load held over it,
// so the container's end velocity is affine in D, v = v_0 + gamma D (gamma its velocity
// response to a unit force over the step), and with z_c'' = (v - v_start) / dt
//
//     D = (-M_p g - M' (v_0 - v_start) / dt - M'' w v_0) / (1 + (M' / dt + M'' w) gamma),
//
// which stays stable whatever M' against the container's local mass (an explicit, lagged
// apparent mass would not once M' exceeds it). Only the axial (z) field is modelled: the
// table is a vertical shaker's.
//
// Energy: the bed is no ledger here. Its kinetic energy is taken as M' z_c'^2 / 2, its
// potential as M_p g (z_c - z_c0), and what it dissipates as the work it took from the plate
// less those: the run's balance then checks the plate and the ball, and the bed's share is its
// definition.
//
//     SurrogatePlate plate(ModalPlate(basis, damping, geometry), table, DescribingFunction(...));
//     plate.set_static_state(weight);   // the bed's weight on the container
//     plate.advance(loads, dt);         // loads: the ball's only

#include <complex>

#include "pdamp/plate/effective_field.hpp"
#include "pdamp/plate/modal_plate.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

/// The bed's share of the energy under the surrogate, J (see above).
struct EffectiveBedEnergy {
    Real kinetic = 0.0;
    Real potential = 0.0;  ///< M_p g (z_c - z_c0), from the static state
    Real dissipated = 0.0;
};

class SurrogatePlate final : public PlateModel {
  public:
    /// `plate` must step with the DEM (no sub-cycling). RunError for a sub-cycled plate or a
    /// table that fails EffectiveFieldTable::check.
    SurrogatePlate(ModalPlate plate, EffectiveFieldTable table, DescribingFunction describing);

    [[nodiscard]] std::string_view name() const override { return "surrogate"; }
    [[nodiscard]] Real time() const override { return m_plate.time(); }
    [[nodiscard]] const PlateKinematics& kinematics() const override {
        return m_plate.kinematics();
    }
    [[nodiscard]] PlateSensors sensors() const override { return m_plate.sensors(); }
    [[nodiscard]] PlateEnergy energy() const override { return m_plate.energy(); }

    /// `loads` are the DEM's (the ball's); the bed's field is added to them.
    void advance(const PlateLoads& loads, Real dt) override;

    /// The equilibrium under `loads` plus the bed's weight; the ledgers restart from it.
    void set_static_state(const PlateLoads& loads) override;

    [[nodiscard]] std::span<const Real> reduced_coordinates() const override {
        return m_plate.reduced_coordinates();
    }

    [[nodiscard]] const ModalPlate& modal_plate() const { return m_plate; }
    [[nodiscard]] const DescribingFunction& describing_function() const { return m_describing; }
    /// M* (kg) in force now.
    [[nodiscard]] std::complex<Real> apparent_mass_kg() const { return m_apparent_mass_kg; }
    /// The bed's force on the container along z over the last step, N.
    [[nodiscard]] Real bed_force_n() const { return m_bed_force_n; }
    [[nodiscard]] EffectiveBedEnergy bed_energy() const;
    /// The largest Gamma the describing function reached, and the share of steps spent above
    /// the table's largest Gamma (where M* is held at its edge).
    [[nodiscard]] Real largest_gamma() const { return m_largest_gamma; }
    [[nodiscard]] Real share_beyond_table() const;

  private:
    void update_field();
    [[nodiscard]] Real container_height() const {
        return m_plate.kinematics().container.position.z();
    }

    ModalPlate m_plate;
    EffectiveFieldTable m_table;
    DescribingFunction m_describing;
    std::complex<Real> m_apparent_mass_kg;
    Real m_operating_frequency_hz = 0.0, m_operating_gamma = -1.0;
    Real m_bed_force_n = 0.0;
    /// The container's end velocity per unit force over a step of m_gain_dt.
    Real m_velocity_gain = 0.0, m_gain_dt = 0.0;
    // The bed's ledger since the static state.
    Real m_rest_height = 0.0;
    Real m_dynamic_work_j = 0.0;  ///< of D + M_p g on the plate
    Index m_steps = 0, m_steps_beyond_table = 0;
    Real m_largest_gamma = 0.0;
};

}  // namespace pdamp

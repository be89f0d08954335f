#include "pdamp/plate/surrogate_plate.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {

SurrogatePlate::SurrogatePlate(ModalPlate plate, EffectiveFieldTable table,
                               DescribingFunction describing)
    : m_plate(std::move(plate)), m_table(std::move(table)), m_describing(describing) {
    if (m_plate.substeps() != 1) {
        throw RunError("surrogate plate: the modal plate must step with the DEM (no sub-cycling)");
    }
    m_table.check();
    update_field();
}

void SurrogatePlate::update_field() {
    const Real f = m_describing.frequency_hz();
    const Real gamma = m_describing.gamma();
    if (f == m_operating_frequency_hz && gamma == m_operating_gamma) {
        return;
    }
    m_operating_frequency_hz = f;
    m_operating_gamma = gamma;
    m_apparent_mass_kg = m_table.bed_mass_kg * m_table.at(f, gamma);
    m_largest_gamma = std::max(m_largest_gamma, gamma);
}

void SurrogatePlate::advance(const PlateLoads& loads, Real dt) {
    const Real weight = m_table.bed_mass_kg * standard_gravity;
    const Real m_real = m_apparent_mass_kg.real();
    const Real damping = m_apparent_mass_kg.imag() * 2.0 * pi * m_operating_frequency_hz;
    const Real v_start = m_plate.kinematics().container.velocity.z();
    const Real v_free = m_plate.predicted_patch_velocity(loads, dt).z();
    if (dt != m_gain_dt) {
        // The end velocity is affine in the held load: its slope, once per step size.
        PlateLoads unit = loads;
        unit.container.force.z() += 1.0;
        m_velocity_gain = m_plate.predicted_patch_velocity(unit, dt).z() - v_free;
        m_gain_dt = dt;
    }
    const Real inertia = m_real / dt;
    m_bed_force_n = (-weight - inertia * (v_free - v_start) - damping * v_free) /
                    (1.0 + (inertia + damping) * m_velocity_gain);
    PlateLoads total = loads;
    total.container.force.z() += m_bed_force_n;
    const Real height_before = container_height();
    m_plate.advance(total, dt);
    m_dynamic_work_j += (m_bed_force_n + weight) * (container_height() - height_before);

    ++m_steps;
    m_steps_beyond_table += m_describing.gamma() > m_table.gammas.back() ? 1 : 0;
    m_describing.observe(m_plate.time(), container_height() - m_rest_height,
                         m_plate.kinematics().container.velocity.z());
    update_field();
}

void SurrogatePlate::set_static_state(const PlateLoads& loads) {
    PlateLoads weighed = loads;
    weighed.container.force.z() -= m_table.bed_mass_kg * standard_gravity;
    m_plate.set_static_state(weighed);
    m_rest_height = container_height();
    m_dynamic_work_j = 0.0;
}

EffectiveBedEnergy SurrogatePlate::bed_energy() const {
    const Real v = m_plate.kinematics().container.velocity.z();
    EffectiveBedEnergy energy;
    energy.kinetic = 0.5 * m_apparent_mass_kg.real() * v * v;
    energy.potential =
        m_table.bed_mass_kg * standard_gravity * (container_height() - m_rest_height);
    energy.dissipated = -m_dynamic_work_j - energy.kinetic;
    return energy;
}

Real SurrogatePlate::share_beyond_table() const {
    return m_steps > 0 ? static_cast<Real>(m_steps_beyond_table) / static_cast<Real>(m_steps) : 0.0;
}

}  // namespace pdamp

#include "pdamp/plate/modal_plate.hpp"

#include <cmath>
#include <string>

#include "pdamp/core/error.hpp"

namespace pdamp {

RayleighDamping RayleighDamping::from_ratios(Real omega1, Real zeta1, Real omega2, Real zeta2) {
    if (!(omega1 > 0.0 && omega2 > 0.0) || omega1 == omega2) {
        throw InputError(
            "Rayleigh damping from two ratios needs two distinct positive "
            "frequencies");
    }
    // Solve [1/(2 w1)  w1/2; 1/(2 w2)  w2/2] (alpha, beta) = (zeta1, zeta2).
    const Real determinant = (omega2 / omega1 - omega1 / omega2) / 4.0;
    return {(zeta1 * omega2 / 2.0 - zeta2 * omega1 / 2.0) / determinant,
            (zeta2 / (2.0 * omega1) - zeta1 / (2.0 * omega2)) / determinant};
}

ModalPlate::ModalPlate(const ModalBasis& basis, const RayleighDamping& damping,
                       const ModalPlateGeometry& geometry, int substeps)
    : m_geometry(geometry), m_substeps(substeps) {
    if (substeps < 1) {
        throw InputError("modal plate: " + std::to_string(substeps) +
                         " DEM steps a plate step; it needs at least one");
    }
    const Index n = basis.mode_count();
    if (n == 0) {
        throw RunError("modal plate: the basis has no modes");
    }
    if (basis.impact.cols() != n || basis.sensor.cols() != n || basis.impact.rows() != 3 ||
        basis.sensor.rows() != 3 ||
        (basis.container.size() > 0 &&
         (basis.container.rows() != 6 || basis.container.cols() != n))) {
        throw RunError("modal plate: the basis's coupling blocks do not match its " +
                       std::to_string(n) + " modes");
    }
    m_coupling.setZero(9, n);
    if (basis.container.size() > 0) {
        m_coupling.topRows<6>() = basis.container;
    }
    m_coupling.bottomRows<3>() = basis.impact;
    m_sensor_z = basis.sensor.row(2).transpose();
    m_omega2 = basis.eigenvalues;
    // Multiplying by 1 / w^2 each step, not dividing: a hundred divisions cost more than the
    // rest of the modal update.
    m_inv_omega2 = m_omega2.cwiseInverse();
    m_zeta.resize(n);
    for (Index i = 0; i < n; ++i) {
        if (!(m_omega2(i) > 0.0)) {
            throw RunError("modal plate: mode " + std::to_string(i + 1) +
                           " has a non-positive eigenvalue " + std::to_string(m_omega2(i)) +
                           " (the plate is not fully clamped)");
        }
        m_zeta(i) = damping.ratio(std::sqrt(m_omega2(i)));
        if (!(m_zeta(i) >= 0.0)) {
            throw InputError("modal plate: Rayleigh damping gives mode " + std::to_string(i + 1) +
                             " a negative damping ratio " + std::to_string(m_zeta(i)));
        }
    }
    m_q = VecX::Zero(n);
    m_qdot = VecX::Zero(n);
    m_force = VecX::Zero(n);
    m_dissipated_per_mode = VecX::Zero(n);
    m_work_per_mode = VecX::Zero(n);
    m_x = VecX::Zero(n);
    m_x_next = VecX::Zero(n);
    update_kinematics();
}

void ModalPlate::prepare_propagator(Real plate_dt) {
    const Real dt = plate_dt;  // the propagator below is over one plate step
    const Index n = mode_count();
    m_e11.resize(n);
    m_e12.resize(n);
    m_e21.resize(n);
    m_e22.resize(n);
    for (Index i = 0; i < n; ++i) {
        const Real omega = std::sqrt(m_omega2(i));
        const Real zeta = m_zeta(i);
        const Real decay = std::exp(-zeta * omega * dt);
        // exp(A dt) = e^{-zeta w dt} [C + zeta w S, S; -w^2 S, C - zeta w S] with C, S the
        // cos/sin (under-damped), cosh/sinh (over-damped) pair over the (pseudo-)frequency:
        // C = cos(w_d dt), S = sin(w_d dt) / w_d; at critical damping C = 1, S = dt.
        Real c = 1.0, s = dt;
        const Real detuning = 1.0 - zeta * zeta;
        if (std::abs(detuning) > 1e-10) {
            const Real omega_d = omega * std::sqrt(std::abs(detuning));
            if (detuning > 0.0) {
                c = std::cos(omega_d * dt);
                s = std::sin(omega_d * dt) / omega_d;
            } else {
                c = std::cosh(omega_d * dt);
                s = std::sinh(omega_d * dt) / omega_d;
            }
        }
        m_e11(i) = decay * (c + zeta * omega * s);
        m_e12(i) = decay * s;
        m_e21(i) = -decay * m_omega2(i) * s;
        m_e22(i) = decay * (c - zeta * omega * s);
    }
    if (m_substeps > 1) {
        m_gain_q = (1.0 - m_e11.array()) * m_inv_omega2.array();
        m_gain_v = -m_e21.array() * m_inv_omega2.array();
        m_gain_displacement.noalias() = m_coupling * m_gain_q.asDiagonal() * m_coupling.transpose();
        m_gain_velocity.noalias() = m_coupling * m_gain_v.asDiagonal() * m_coupling.transpose();
    }
}

ModalPlate::CouplingVector ModalPlate::coupling_load(const PlateLoads& loads) const {
    return pdamp::coupling_load(loads, m_geometry.container_patch_point + m_patch_displacement,
                                m_kinematics.container.position);
}

VecX ModalPlate::generalised_forces(const PlateLoads& loads) const {
    return m_coupling.transpose() * coupling_load(loads);
}

void ModalPlate::advance(const PlateLoads& loads, Real dt) {
    if (!(dt > 0.0)) {
        throw RunError("modal plate: time step " + std::to_string(dt) + " is not positive");
    }
    if (dt != m_dt) {
        if (m_substep != 0) {
            throw RunError("modal plate: the DEM step changed from " + std::to_string(m_dt) +
                           " s to " + std::to_string(dt) + " s within a plate step");
        }
        prepare_propagator(m_substeps * dt);
        m_dt = dt;
    }
    m_time += dt;
    const CouplingVector load = coupling_load(loads);
    if (m_substeps == 1) {
        propagate(load);
        update_kinematics();
        return;
    }
    if (m_substep == 0) {
        start_plate_step();
        m_load_sum.setZero();
    }
    ++m_substep;
    m_load_sum += load;
    if (m_substep < m_substeps) {
        interpolate_interface(m_substep,
                              predicted_mean_load(m_load_sum, load, m_substep, m_substeps));
        return;
    }
    propagate(m_load_sum / static_cast<Real>(m_substeps));
    m_substep = 0;
    update_kinematics();
}

void ModalPlate::propagate(const CouplingVector& load) {
    m_force.noalias() = m_coupling.transpose() * load;
    const auto f = m_force.array();
    const auto q_static = f * m_inv_omega2.array();
    m_x = m_q - q_static.matrix();
    const auto x = m_x.array();
    const auto v = m_qdot.array();
    m_x_next = (m_e11.array() * x + m_e12.array() * v).matrix();
    const auto x_next = m_x_next.array();
    // Rayleigh dissipation, exact: about the static deflection under the held force the mode
    // is free, so what it loses over the step is the drop of its energy there. The work of a
    // force held over the step is exact too: f (q_{n+1} - q_n). Both read v before it moves.
    const auto v_next = m_e21.array() * x + m_e22.array() * v;
    m_dissipated_per_mode.array() += 0.5 * (v.square() - v_next.square()) +
                                     0.5 * m_omega2.array() * (x.square() - x_next.square());
    m_work_per_mode.array() += f * (x_next - x);
    m_qdot = v_next.matrix();
    m_q = (x_next + q_static).matrix();
}

void ModalPlate::start_plate_step() {
    // The start's interface motion is the last update_kinematics()'s.
    m_x = m_e11.cwiseProduct(m_q) + m_e12.cwiseProduct(m_qdot);       // q at H, unloaded
    m_x_next = m_e21.cwiseProduct(m_q) + m_e22.cwiseProduct(m_qdot);  // q' at H, unloaded
    m_free_displacement.noalias() = m_coupling * m_x;
    m_free_velocity.noalias() = m_coupling * m_x_next;
}

namespace {

/// Cubic Hermite on [0, h] through values a0, a1 and slopes b0, b1, at s = t / h: the value and
/// the slope there.
template <class V>
std::pair<V, V> hermite(const V& a0, const V& b0, const V& a1, const V& b1, Real h, Real s) {
    const Real s2 = s * s, s3 = s2 * s;
    V value = (2.0 * s3 - 3.0 * s2 + 1.0) * a0 + (s3 - 2.0 * s2 + s) * h * b0 +
              (3.0 * s2 - 2.0 * s3) * a1 + (s3 - s2) * h * b1;
    V slope = (6.0 * s2 - 6.0 * s) / h * (a0 - a1) + (3.0 * s2 - 4.0 * s + 1.0) * b0 +
              (3.0 * s2 - 2.0 * s) * b1;
    return {value, slope};
}

}  // namespace

void ModalPlate::interpolate_interface(int k, const CouplingVector& mean_load) {
    m_mean_load = mean_load;
    // Column by column: nine fixed-size axpys, vectorised and inlined, where a GEMV call or a
    // row-wise lazy product took 40 % of a sub-step.
    CouplingVector end_displacement = m_free_displacement;
    CouplingVector end_velocity = m_free_velocity;
    for (int j = 0; j < 9; ++j) {
        end_displacement += m_gain_displacement.col(j) * mean_load(j);
        end_velocity += m_gain_velocity.col(j) * mean_load(j);
    }
    const auto [displacement, velocity] = hermite(
        m_start_displacement, m_start_velocity, end_displacement, end_velocity,
        static_cast<Real>(m_substeps) * m_dt, static_cast<Real>(k) / static_cast<Real>(m_substeps));
    set_kinematics(displacement, velocity);
}

PlateSensors ModalPlate::interpolated_sensors() const {
    const VecX force = m_coupling.transpose() * m_mean_load;
    const Real force_response = m_sensor_z.dot(force.cwiseProduct(m_gain_q));
    const Real force_response_velocity = m_sensor_z.dot(force.cwiseProduct(m_gain_v));
    const auto [w, v] = hermite(
        m_sensor_z.dot(m_q), m_sensor_z.dot(m_qdot), m_sensor_z.dot(m_x) + force_response,
        m_sensor_z.dot(m_x_next) + force_response_velocity, static_cast<Real>(m_substeps) * m_dt,
        static_cast<Real>(m_substep) / static_cast<Real>(m_substeps));
    return {w, v};
}

void ModalPlate::set_static_state(const PlateLoads& loads) {
    // The load's generalised forces depend on where the container is (the moment arm), which
    // the static deflection moves: a second pass settles it to the plate's small-rotation
    // accuracy.
    for (int pass = 0; pass < 2; ++pass) {
        m_q = generalised_forces(loads).cwiseQuotient(m_omega2);
        m_qdot.setZero();
        update_kinematics();
    }
    m_dissipated_per_mode.setZero();
    m_work_per_mode.setZero();
    m_substep = 0;
}

void ModalPlate::update_kinematics() {
    m_start_displacement.noalias() = m_coupling * m_q;
    m_start_velocity.noalias() = m_coupling * m_qdot;
    set_kinematics(m_start_displacement, m_start_velocity);
}

void ModalPlate::set_kinematics(const CouplingVector& displacement,
                                const CouplingVector& velocity) {
    m_patch_displacement = displacement.head<3>();
    m_kinematics = coupling_kinematics(m_geometry, displacement, velocity);
}

PlateEnergy ModalPlate::energy() const {
    PlateEnergy energy;
    energy.dissipated_rayleigh = m_dissipated_per_mode.sum();
    energy.input_work = m_work_per_mode.sum();
    energy.kinetic = 0.5 * m_qdot.squaredNorm();
    energy.strain = 0.5 * m_q.dot(m_omega2.cwiseProduct(m_q));
    return energy;
}

PlateSensors ModalPlate::sensors() const {
    if (m_substep != 0) {
        return interpolated_sensors();
    }
    return {m_sensor_z.dot(m_q), m_sensor_z.dot(m_qdot)};
}

}  // namespace pdamp

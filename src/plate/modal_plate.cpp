#include "pdamp/plate/modal_plate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/plate/damped_oscillator.hpp"
#include "pdamp/plate/impact_residual_kernel.hpp"

namespace pdamp {

namespace detail {

/// What a sub-step reads of the plate step: the end motion's affine map, the step's start and
/// where the loads are taken (the patch point and the container origin now).
struct SubstepInterpolant {
    const Real* gain;
    const Real* free_end;
    const Real* start;  ///< the motion at the step's start, laid out as the end's
    const CouplingGeometry* geometry;
    const Vec3* patch_displacement;  ///< the container patch's translation now
    const Vec3* container_origin;    ///< where the container's origin is now
    int done;                        ///< sub-steps done in the plate step, this one included
    int substeps;
    Real plate_dt, inverse_plate_dt;
    Real fraction;  ///< where in the step the interpolant is read, a fraction of H
};

/// The per-mode data of the exact step (modal_plate.hpp): 1 / w^2, w^2, exp(A H).
struct ModalPropagator {
    const Real *inv_omega2, *omega2, *e11, *e12, *e21, *e22;
};

}  // namespace detail

namespace {

using detail::interface_motion_rows;
using detail::ModalPropagator;
using detail::padded_readout_rows;
using detail::SubstepInterpolant;

/// The cubic Hermite interpolant on [0, h] through the values a0, a1 with the slopes b0, b1,
/// at s = t / h: its value and its slope there.
class HermiteWeights {
  public:
    /// For the step h (and its reciprocal, so that no division waits in the sub-step).
    HermiteWeights(Real h, Real inverse_h, Real s) {
        const Real s2 = s * s, s3 = s2 * s;
        m_value_a0 = 2.0 * s3 - 3.0 * s2 + 1.0;
        m_value_b0 = (s3 - 2.0 * s2 + s) * h;
        m_value_a1 = 3.0 * s2 - 2.0 * s3;
        m_value_b1 = (s3 - s2) * h;
        m_slope_a = (6.0 * s2 - 6.0 * s) * inverse_h;
        m_slope_b0 = 3.0 * s2 - 4.0 * s + 1.0;
        m_slope_b1 = 3.0 * s2 - 2.0 * s;
    }

    template <class V>
    [[nodiscard]] V value(const V& a0, const V& b0, const V& a1, const V& b1) const {
        return a0 * m_value_a0 + b0 * m_value_b0 + a1 * m_value_a1 + b1 * m_value_b1;
    }
    template <class V>
    [[nodiscard]] V slope(const V& a0, const V& b0, const V& a1, const V& b1) const {
        return (a0 - a1) * m_slope_a + b0 * m_slope_b0 + b1 * m_slope_b1;
    }

  private:
    Real m_value_a0, m_value_b0, m_value_a1, m_value_b1;
    Real m_slope_a, m_slope_b0, m_slope_b1;
};

// AVX2 clones of the plate's loops, chosen at load time: the sub-step's 24-row columns are six
// AVX lanes against twelve SSE2 ones. It neither reassociates nor contracts (this file is
// built with -ffp-contract=off), so both clones give the same bits.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__ELF__)
#define PDAMP_PLATE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PDAMP_PLATE_CLONES
#endif

/// The end motion free_end + gain mean_load (24 x 9 column-major) into `end`. Without an
/// impact load (most of a run) its three columns are skipped.
[[gnu::always_inline]] inline void affine_end_motion(const Real* __restrict gain,
                                                     const Real* __restrict free_end,
                                                     const Real* __restrict mean_load,
                                                     Real* __restrict end) {
    constexpr int rows = interface_motion_rows;
    const Real* impact_load = mean_load + impact_patch_row;
    const int columns = impact_load[0] == 0.0 && impact_load[1] == 0.0 && impact_load[2] == 0.0
                            ? container_patch_dofs
                            : coupling_dofs;
    for (int r = 0; r < rows; ++r) {
        end[r] = free_end[r];
    }
    for (int j = 0; j < columns; ++j) {
        const Real load = mean_load[j];
        for (int r = 0; r < rows; ++r) {
            end[r] += gain[rows * j + r] * load;
        }
    }
}

/// The sub-step's coupling load added to the step's sum, the mean load predicted from them,
/// and the step's end motion under it (24 rows, into `end`).
[[gnu::always_inline]] inline void predicted_end_motion(const SubstepInterpolant& step,
                                                        const PlateLoads& loads,
                                                        Real* __restrict load_sum,
                                                        Real* __restrict mean_load,
                                                        Real* __restrict end) {
    const CouplingReadout load =
        coupling_load(loads, step.geometry->container_patch_point + *step.patch_displacement,
                      *step.container_origin);
    for (int r = 0; r < coupling_dofs; ++r) {
        load_sum[r] += load[r];
        mean_load[r] = predicted_mean_load(load_sum[r], load[r], step.done, step.substeps);
    }
    affine_end_motion(step.gain, step.free_end, mean_load, end);
}

/// A sub-step, from the DEM's loads to the placed coupling points, in one cloned function: the
/// coupling load added to the step's sum, the predicted mean load, the end motion under it,
/// and the coupling points on the Hermite interpolant from the step's start to that end, plus
/// `dem_step_motion` (the vectors stepped with the DEM, 24 rows as the end's; null: none). Plain
/// loops each clone vectorises at its own width, and no value goes through memory between the
/// stages: a sub-step is a chain of short dependent stages, and a store read back at another
/// width stalls it.
PDAMP_PLATE_CLONES void interpolate_substep(const SubstepInterpolant& step, const PlateLoads& loads,
                                            Real* __restrict load_sum, Real* __restrict mean_load,
                                            Real* __restrict patch_translation,
                                            Real* __restrict patch_rotation,
                                            const Real* __restrict dem_step_motion,
                                            PlateKinematics& kinematics) {
    alignas(32) Real end[interface_motion_rows];
    predicted_end_motion(step, loads, load_sum, mean_load, end);
    alignas(32) Real displacement[padded_readout_rows], velocity[padded_readout_rows];
    const HermiteWeights w(step.plate_dt, step.inverse_plate_dt, step.fraction);
    const Real* __restrict start = step.start;
    for (int r = 0; r < padded_readout_rows; ++r) {
        const Real a0 = start[r], b0 = start[padded_readout_rows + r];
        const Real a1 = end[r], b1 = end[padded_readout_rows + r];
        displacement[r] = w.value(a0, b0, a1, b1);
        velocity[r] = w.slope(a0, b0, a1, b1);
    }
    if (dem_step_motion != nullptr) {
        for (int r = 0; r < padded_readout_rows; ++r) {
            displacement[r] += dem_step_motion[r];
            velocity[r] += dem_step_motion[padded_readout_rows + r];
        }
    }
    place_coupling_points(*step.geometry, displacement, velocity, kinematics);
    for (int r = 0; r < 3; ++r) {
        patch_translation[r] = displacement[r];
        patch_rotation[r] = displacement[3 + r];
    }
}

/// A pose node: the coupling points' displacements (rows 0-8) on the step's interpolant at
/// `step.fraction` under the predicted mean load, the sub-step's load added to the step's sum
/// first (the value half of interpolate_substep: the DEM takes the secant velocities).
PDAMP_PLATE_CLONES void interpolate_node(const SubstepInterpolant& step, const PlateLoads& loads,
                                         Real* __restrict load_sum, Real* __restrict mean_load,
                                         Real* __restrict node) {
    alignas(32) Real end[interface_motion_rows];
    predicted_end_motion(step, loads, load_sum, mean_load, end);
    const HermiteWeights w(step.plate_dt, step.inverse_plate_dt, step.fraction);
    const Real* __restrict start = step.start;
    for (int r = 0; r < padded_readout_rows; ++r) {
        node[r] =
            w.value(start[r], start[padded_readout_rows + r], end[r], end[padded_readout_rows + r]);
    }
}

PDAMP_PLATE_CLONES void end_of_step_motion(const Real* __restrict gain,
                                           const Real* __restrict free_end,
                                           const Real* __restrict mean_load, Real* __restrict end) {
    affine_end_motion(gain, free_end, mean_load, end);
}

/// f = C^T load for the 9 x n coupling block C stored row-major: nine axpys of its rows, in a
/// fixed order, vectorised across the modes at the clone's width.
PDAMP_PLATE_CLONES void generalised_forces_into(Index n, const Real* __restrict coupling,
                                                const Real* __restrict load,
                                                Real* __restrict force) {
    for (Index i = 0; i < n; ++i) {
        force[i] = coupling[i] * load[0];
    }
    for (int r = 1; r < coupling_dofs; ++r) {
        const Real* __restrict row = coupling + r * n;
        const Real l = load[r];
        for (Index i = 0; i < n; ++i) {
            force[i] += row[i] * l;
        }
    }
}

/// The exact step of n modes under their generalised force f = C^T load held over the step
/// (C the 9 x n coupling columns of a row-major block whose rows are `stride` apart; the sum
/// in generalised_forces_into's order, so the same bits), about the static deflection f / w^2,
/// and the energy it exchanged; one pass vectorised across the modes.
PDAMP_PLATE_CLONES void propagate_modes(Index n, Index stride, const ModalPropagator& p,
                                        const Real* __restrict coupling,
                                        const Real* __restrict load, Real* __restrict q,
                                        Real* __restrict qdot, Real* __restrict dissipated,
                                        Real* __restrict work) {
    const Real* __restrict inv_omega2 = p.inv_omega2;
    const Real* __restrict omega2 = p.omega2;
    const Real* __restrict e11 = p.e11;
    const Real* __restrict e12 = p.e12;
    const Real* __restrict e21 = p.e21;
    const Real* __restrict e22 = p.e22;
    const Real l0 = load[0], l1 = load[1], l2 = load[2], l3 = load[3], l4 = load[4];
    const Real l5 = load[5], l6 = load[6], l7 = load[7], l8 = load[8];
    for (Index i = 0; i < n; ++i) {
        const Real* __restrict c = coupling + i;
        const Real f = c[0] * l0 + c[stride] * l1 + c[2 * stride] * l2 + c[3 * stride] * l3 +
                       c[4 * stride] * l4 + c[5 * stride] * l5 + c[6 * stride] * l6 +
                       c[7 * stride] * l7 + c[8 * stride] * l8;
        const Real q_static = f * inv_omega2[i];
        const Real x = q[i] - q_static, v = qdot[i];
        const Real x_next = e11[i] * x + e12[i] * v;
        const Real v_next = e21[i] * x + e22[i] * v;
        // Rayleigh dissipation, exact: about the static deflection under the held force the
        // mode is free, so what it loses over the step is the drop of its energy there. The
        // work of a force held over the step is exact too: f (q_{n+1} - q_n).
        dissipated[i] +=
            0.5 * (v * v - v_next * v_next) + 0.5 * omega2[i] * (x * x - x_next * x_next);
        work[i] += f * (x_next - x);
        qdot[i] = v_next;
        q[i] = x_next + q_static;
    }
}

/// C a and C b (nine readouts each) for the 9 x n coupling block C stored column-major, twelve
/// rows a column (three AVX lanes; rows 9-11 zero): the interface motion of modal vectors. Two
/// partial sums over the even and odd modes halve the chain of dependent additions.
[[gnu::always_inline]] inline void accumulate_readouts(const Real* __restrict readout, Index n,
                                                       const Real* __restrict a,
                                                       const Real* __restrict b,
                                                       Real* __restrict readout_a,
                                                       Real* __restrict readout_b) {
    constexpr int rows = padded_readout_rows;
    alignas(32) Real even_a[rows] = {}, odd_a[rows] = {};
    alignas(32) Real even_b[rows] = {}, odd_b[rows] = {};
    Index i = 0;
    for (; i + 1 < n; i += 2) {
        const Real* __restrict even = readout + rows * i;
        const Real* __restrict odd = even + rows;
        for (int r = 0; r < rows; ++r) {
            even_a[r] += even[r] * a[i];
            even_b[r] += even[r] * b[i];
            odd_a[r] += odd[r] * a[i + 1];
            odd_b[r] += odd[r] * b[i + 1];
        }
    }
    if (i < n) {
        for (int r = 0; r < rows; ++r) {
            even_a[r] += readout[rows * i + r] * a[i];
            even_b[r] += readout[rows * i + r] * b[i];
        }
    }
    for (int r = 0; r < coupling_dofs; ++r) {
        readout_a[r] = even_a[r] + odd_a[r];
        readout_b[r] = even_b[r] + odd_b[r];
    }
}

PDAMP_PLATE_CLONES void coupling_readouts(const Real* __restrict readout, Index n,
                                          const Real* __restrict a, const Real* __restrict b,
                                          Real* __restrict readout_a, Real* __restrict readout_b) {
    accumulate_readouts(readout, n, a, b, readout_a, readout_b);
}

/// A plate step's unloaded end, x = E11 q + E12 q', x' = E21 q + E22 q' per mode, and its
/// readouts (T Phi) x, (T Phi) x', in one clone.
PDAMP_PLATE_CLONES void free_end_motion(Index n, const ModalPropagator& p, const Real* __restrict q,
                                        const Real* __restrict qdot, Real* __restrict x,
                                        Real* __restrict x_next, const Real* __restrict readout,
                                        Real* __restrict readout_x,
                                        Real* __restrict readout_x_next) {
    const Real* __restrict e11 = p.e11;
    const Real* __restrict e12 = p.e12;
    const Real* __restrict e21 = p.e21;
    const Real* __restrict e22 = p.e22;
    for (Index i = 0; i < n; ++i) {
        x[i] = e11[i] * q[i] + e12[i] * qdot[i];
        x_next[i] = e21[i] * q[i] + e22[i] * qdot[i];
    }
    accumulate_readouts(readout, n, x, x_next, readout_x, readout_x_next);
}

}  // namespace

ModalPlate::ModalPlate(const ModalBasis& basis, const PlateDamping& damping,
                       const CouplingGeometry& geometry, int substeps, int pose_interval)
    : m_geometry(geometry)
    , m_damping(damping)
    , m_substeps(substeps)
    , m_pose_interval(pose_interval) {
    PDAMP_VERIFY(substeps >= 1, "modal plate: " + std::to_string(substeps) +
                                    " DEM steps per plate step; it needs at least one");
    PDAMP_VERIFY(pose_interval >= 1, "modal plate: a pose node every " +
                                         std::to_string(pose_interval) +
                                         " DEM steps; it needs at least one");
    const Index n = basis.mode_count();
    if (n == 0) {
        throw RunError("modal plate: the basis has no modes");
    }
    if (basis.impact.cols() != n || basis.sensor.cols() != n ||
        basis.impact.rows() != impact_patch_dofs || basis.sensor.rows() != 3 ||
        (basis.container.size() > 0 &&
         (basis.container.rows() != container_patch_dofs || basis.container.cols() != n))) {
        throw RunError("modal plate: the basis's coupling blocks do not match its " +
                       std::to_string(n) + " modes");
    }
    m_coupling.setZero(coupling_dofs, n);
    if (basis.container.size() > 0) {
        m_coupling.topRows<container_patch_dofs>() = basis.container;
    }
    m_coupling.bottomRows<impact_patch_dofs>() = basis.impact;
    m_readout.setZero(padded_readout_rows, n);
    m_readout.topRows<coupling_dofs>() = m_coupling;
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
            throw InputError("modal plate: the damping law gives mode " + std::to_string(i + 1) +
                             " a negative damping ratio " + std::to_string(m_zeta(i)));
        }
    }
    m_q = VecX::Zero(n);
    m_qdot = VecX::Zero(n);
    m_dissipated_per_mode = VecX::Zero(n);
    m_work_per_mode = VecX::Zero(n);
    m_x = VecX::Zero(n);
    m_x_next = VecX::Zero(n);
    if (!basis.impact_residual.empty()) {
        // What the residual's kernel needs of the basis (impact_residual_kernel.hpp): the band
        // and the enrichment vectors' response at the patch and the sensor.
        m_residual_basis.eigenvalues = basis.eigenvalues;
        m_residual_basis.impact = basis.impact;
        m_residual_basis.sensor = basis.sensor;
        m_residual_basis.enrichment_count = basis.enrichment_count;
        m_residual_basis.impact_residual = basis.impact_residual;
        m_residual.emplace();
    }
    m_fast_begin = n;  // split by prepare_propagator, once the DEM step is known
    update_kinematics();
}

void ModalPlate::prepare_propagator(Real dt) {
    const Real plate_dt = m_substeps * dt;
    m_plate_dt = plate_dt;
    m_inverse_plate_dt = 1.0 / plate_dt;
    m_inverse_substeps = 1.0 / static_cast<Real>(m_substeps);
    const Index n = mode_count();
    // From the first vector past w H = 1 on, the vectors step with the DEM ("Vectors too fast
    // for the plate step"); a plate that steps with the DEM carries them all.
    Index fast_begin = n;
    if (m_substeps > 1) {
        for (Index i = 0; i < n && fast_begin == n; ++i) {
            fast_begin = std::sqrt(m_omega2(i)) * plate_dt > 1.0 ? i : n;
        }
    }
    if (fast_begin != m_fast_begin) {
        // At a plate step's end every vector is at the same time: split the interface motion.
        m_fast_begin = fast_begin;
        update_kinematics();
    }
    m_e11.resize(n);
    m_e12.resize(n);
    m_e21.resize(n);
    m_e22.resize(n);
    for (Index i = 0; i < n; ++i) {
        const OscillatorPropagator e =
            damped_oscillator_propagator(m_omega2(i), m_zeta(i), i < m_fast_begin ? plate_dt : dt);
        m_e11(i) = e.e11;
        m_e12(i) = e.e12;
        m_e21(i) = e.e21;
        m_e22(i) = e.e22;
    }
    if (m_residual) {
        prepare_residual(plate_dt);
    }
    if (m_substeps > 1) {
        // The end-motion gains of the vectors the plate step carries (zero for the others).
        m_gain_q = (1.0 - m_e11.array()) * m_inv_omega2.array();
        m_gain_v = -m_e21.array() * m_inv_omega2.array();
        m_gain_q.tail(n - m_fast_begin).setZero();
        m_gain_v.tail(n - m_fast_begin).setZero();
        m_end_gain.setZero();
        m_end_gain.topRows<coupling_dofs>().noalias() =
            m_coupling * m_gain_q.asDiagonal() * m_coupling.transpose();
        m_end_gain.middleRows<coupling_dofs>(velocity_row).noalias() =
            m_coupling * m_gain_v.asDiagonal() * m_coupling.transpose();
        if (m_residual) {
            // The residual's response to the step's own mean normal force.
            m_end_gain(impact_z, impact_z) += m_residual->kernel.displacement(0);
            m_end_gain(velocity_row + impact_z, impact_z) += m_residual->kernel.velocity(0);
        }
    }
}

VecX ModalPlate::generalised_forces(const PlateLoads& loads) const {
    return generalised_forces_of(coupling_load(loads));
}

VecX ModalPlate::generalised_forces_of(const CouplingVector& load) const {
    VecX force(mode_count());
    generalised_forces_into(mode_count(), m_coupling.data(), load.data(), force.data());
    return force;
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
        prepare_propagator(dt);
        m_dt = dt;
    }
    m_time += dt;
    if (m_substeps == 1) {
        const CouplingVector load = coupling_load(loads);
        if (m_residual) {
            residual_free_end();
        }
        propagate(load);
        update_kinematics();
        return;
    }
    if (m_substep == 0) {
        start_plate_step();
        m_load_sum.setZero();
    }
    ++m_substep;
    if (has_dem_step_vectors()) {
        step_dem_step_vectors(coupling_load(loads));
    }
    if (m_substep < m_substeps) {
        if (m_pose_interval > 1 && !m_impact_imminent && !has_dem_step_vectors()) {
            ramp_interface(loads);
        } else {
            interpolate_interface(loads);
        }
        return;
    }
    m_load_sum += coupling_load(loads);
    const CouplingVector mean_load = m_load_sum * (1.0 / static_cast<Real>(m_substeps));
    propagate(mean_load);
    m_substep = 0;
    // The coupling points' motion at the step's end is the affine map's at the true mean: the
    // same as (T Phi) q to rounding, without two O(modes) products.
    end_of_step_motion(m_end_gain.data(), m_free_end.data(), mean_load.data(), m_start.data());
    if (m_ramped) {
        // The last step of a ramp: the DEM moves the container onto the exact end at the
        // velocity that takes it there, so what it books as the walls' work is that of the
        // displacement the plate made (the secant; modal_plate.hpp, "Pose ramps").
        const Vec3 position_before = m_kinematics.container.position;
        const Vec3 rotation_before = m_patch_rotation;
        const Vec3 impact_before = m_kinematics.impact.displacement;
        place_interface();
        const Real per_second = 1.0 / m_dt;
        m_kinematics.container.velocity =
            (m_kinematics.container.position - position_before) * per_second;
        m_kinematics.container.angular_velocity = (m_patch_rotation - rotation_before) * per_second;
        m_kinematics.impact.velocity =
            (m_kinematics.impact.displacement - impact_before) * per_second;
        m_ramped = false;
        return;
    }
    place_interface();
}

Vec3 ModalPlate::predicted_patch_velocity(const PlateLoads& loads, Real dt) {
    if (m_substeps != 1) {
        throw RunError("modal plate: a predicted step needs a plate that steps with the DEM");
    }
    if (!(dt > 0.0)) {
        throw RunError("modal plate: time step " + std::to_string(dt) + " is not positive");
    }
    if (dt != m_dt) {
        prepare_propagator(dt);
        m_dt = dt;
    }
    const VecX force = generalised_forces(loads);
    Vec3 velocity = Vec3::Zero();
    for (Index i = 0; i < mode_count(); ++i) {
        const Real x = m_q(i) - force(i) * m_inv_omega2(i);
        const Real v_next = m_e21(i) * x + m_e22(i) * m_qdot(i);
        velocity += v_next * m_coupling.block<3, 1>(0, i);
    }
    return velocity;
}

void ModalPlate::propagate(const CouplingVector& load) {
    propagate_modes(m_fast_begin, mode_count(), propagator(), m_coupling.data(), load.data(),
                    m_q.data(), m_qdot.data(), m_dissipated_per_mode.data(),
                    m_work_per_mode.data());
    if (m_residual) {
        advance_residual(load(impact_z));
    }
}

void ModalPlate::prepare_residual(Real plate_dt) {
    ResidualState& r = *m_residual;
    r.kernel = make_impact_residual_kernel(m_residual_basis, m_damping, plate_dt);
    r.forces.assign(static_cast<std::size_t>(r.kernel.taps()), 0.0);
    r.newest = 0;
    r.quiet_steps = r.kernel.taps();
    r.start = r.free_end = Vec4::Zero();
}

void ModalPlate::residual_free_end() {
    ResidualState& r = *m_residual;
    r.free_end.setZero();
    const Index taps = r.kernel.taps();
    if (r.quiet_steps >= taps) {
        return;  // no force within the kernel's memory
    }
    // Tap m takes the force of the step m steps back; the newest stored is one step back.
    const auto size = static_cast<Index>(r.forces.size());
    for (Index m = 1; m < taps; ++m) {
        const Real force = r.forces[static_cast<std::size_t>((r.newest - (m - 1) + size) % size)];
        if (force != 0.0) {
            r.free_end += force * Vec4(r.kernel.displacement(m), r.kernel.velocity(m),
                                       r.kernel.sensor(m), r.kernel.sensor_velocity(m));
        }
    }
}

void ModalPlate::advance_residual(Real mean_force) {
    ResidualState& r = *m_residual;
    const Vec4 end =
        r.free_end + mean_force * Vec4(r.kernel.displacement(0), r.kernel.velocity(0),
                                       r.kernel.sensor(0), r.kernel.sensor_velocity(0));
    // The work of the force held over the step on the residual's displacement: what the
    // truncated band took (plate_model.hpp, PlateEnergy::truncated_band).
    r.work += mean_force * (end(0) - r.start(0));
    r.start = end;
    r.free_end.setZero();
    const auto size = static_cast<Index>(r.forces.size());
    r.newest = (r.newest + 1) % size;
    r.forces[static_cast<std::size_t>(r.newest)] = mean_force;
    r.quiet_steps = mean_force != 0.0 ? 0 : r.quiet_steps + 1;
}

void ModalPlate::step_dem_step_vectors(const CouplingVector& load) {
    const Index n = mode_count(), first = m_fast_begin, count = n - first;
    propagate_modes(count, n, propagator(first), m_coupling.data() + first, load.data(),
                    m_q.data() + first, m_qdot.data() + first, m_dissipated_per_mode.data() + first,
                    m_work_per_mode.data() + first);
    coupling_readouts(m_readout.data() + padded_readout_rows * first, count, m_q.data() + first,
                      m_qdot.data() + first, m_fast_motion.data(),
                      m_fast_motion.data() + velocity_row);
}

void ModalPlate::place_interface() {
    if (!has_dem_step_vectors()) {
        set_kinematics(m_start.data(), m_start.data() + velocity_row);
        return;
    }
    const InterfaceMotion motion = m_start + m_fast_motion;
    set_kinematics(motion.data(), motion.data() + velocity_row);
}

void ModalPlate::start_plate_step() {
    // The start's interface motion is the last update_kinematics()'s.
    free_end_motion(m_fast_begin, propagator(), m_q.data(), m_qdot.data(), m_x.data(),
                    m_x_next.data(), m_readout.data(), m_free_end.data(),
                    m_free_end.data() + velocity_row);
    if (m_residual) {
        residual_free_end();
        m_free_end(impact_z) += m_residual->free_end(0);
        m_free_end(velocity_row + impact_z) += m_residual->free_end(1);
    }
    m_ramp_steps_left = 0;
}

detail::ModalPropagator ModalPlate::propagator(Index first) const {
    return {m_inv_omega2.data() + first, m_omega2.data() + first, m_e11.data() + first,
            m_e12.data() + first,        m_e21.data() + first,    m_e22.data() + first};
}

detail::SubstepInterpolant ModalPlate::interpolant_at(int substep) const {
    // Pointers and scalars only: the sub-step builds what it needs from them in its clone.
    return {m_end_gain.data(),
            m_free_end.data(),
            m_start.data(),
            &m_geometry,
            &m_patch_displacement,
            &m_kinematics.container.position,
            m_substep,
            m_substeps,
            m_plate_dt,
            m_inverse_plate_dt,
            static_cast<Real>(substep) * m_inverse_substeps};
}

void ModalPlate::interpolate_interface(const PlateLoads& loads) {
    interpolate_substep(interpolant_at(m_substep), loads, m_load_sum.data(), m_mean_load.data(),
                        m_patch_displacement.data(), m_patch_rotation.data(),
                        has_dem_step_vectors() ? m_fast_motion.data() : nullptr, m_kinematics);
    m_ramp_steps_left = 0;
    m_ramped = false;
}

void ModalPlate::ramp_interface(const PlateLoads& loads) {
    RigidMotion& container = m_kinematics.container;
    if (m_ramp_steps_left > 0) {
        m_load_sum += coupling_load(loads);
        --m_ramp_steps_left;
    } else {
        // A node: the interpolant at the ramp's far end, under the mean load predicted now.
        const int node_substep = std::min(m_substep - 1 + m_pose_interval, m_substeps);
        const int steps = node_substep - (m_substep - 1);
        alignas(32) Real node[padded_readout_rows];
        interpolate_node(interpolant_at(node_substep), loads, m_load_sum.data(), m_mean_load.data(),
                         node);
        const Eigen::Map<const Vec3> translation(node), theta(node + 3),
            impact(node + impact_patch_row);
        const Mat3 rotation = rotation_from_vector(theta);
        const Vec3 position =
            m_geometry.container_patch_point + translation +
            rotation * (m_geometry.container_origin - m_geometry.container_patch_point);
        const Real per_step = 1.0 / static_cast<Real>(steps);
        m_ramp.position = (position - container.position) * per_step;
        m_ramp.rotation = (rotation - container.rotation) * per_step;
        m_ramp.impact = (impact - m_kinematics.impact.displacement) * per_step;
        m_ramp.translation = (translation - m_patch_displacement) * per_step;
        m_ramp.theta = (theta - m_patch_rotation) * per_step;
        const Real per_second = 1.0 / m_dt;
        container.velocity = m_ramp.position * per_second;
        container.angular_velocity = m_ramp.theta * per_second;
        m_kinematics.impact.velocity = m_ramp.impact * per_second;
        m_ramp_steps_left = steps - 1;
        m_ramped = true;
    }
    container.position += m_ramp.position;
    container.rotation += m_ramp.rotation;
    m_kinematics.impact.displacement += m_ramp.impact;
    m_patch_displacement += m_ramp.translation;
    m_patch_rotation += m_ramp.theta;
}

PlateSensors ModalPlate::interpolated_sensors() const {
    const VecX force = generalised_forces_of(m_mean_load);
    const Real force_response = m_sensor_z.dot(force.cwiseProduct(m_gain_q));
    const Real force_response_velocity = m_sensor_z.dot(force.cwiseProduct(m_gain_v));
    const HermiteWeights weights(m_plate_dt, m_inverse_plate_dt,
                                 static_cast<Real>(m_substep) * m_inverse_substeps);
    const Index carried = m_fast_begin, fast = mode_count() - m_fast_begin;
    const auto sensor = m_sensor_z.head(carried);
    Real start = sensor.dot(m_q.head(carried)), start_velocity = sensor.dot(m_qdot.head(carried));
    Real end = sensor.dot(m_x.head(carried)) + force_response;
    Real end_velocity = sensor.dot(m_x_next.head(carried)) + force_response_velocity;
    if (m_residual) {
        const ResidualState& r = *m_residual;
        const Real impact_force = m_mean_load(impact_z);
        start += r.start(2);
        start_velocity += r.start(3);
        end += r.free_end(2) + impact_force * r.kernel.sensor(0);
        end_velocity += r.free_end(3) + impact_force * r.kernel.sensor_velocity(0);
    }
    if (fast > 0) {
        // The plate step's vectors on its interpolant, the others where they are now.
        return {weights.value(start, start_velocity, end, end_velocity) +
                    m_sensor_z.tail(fast).dot(m_q.tail(fast)),
                weights.slope(start, start_velocity, end, end_velocity) +
                    m_sensor_z.tail(fast).dot(m_qdot.tail(fast))};
    }
    return {weights.value(start, start_velocity, end, end_velocity),
            weights.slope(start, start_velocity, end, end_velocity)};
}

void ModalPlate::set_static_state(const PlateLoads& loads) {
    if (m_residual && loads.impact_force.squaredNorm() > 0.0) {
        throw RunError(
            "modal plate: a static load on the impact patch with an impact residual (the "
            "residual's memory starts from rest)");
    }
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
    if (m_residual) {
        m_residual->work = 0.0;
    }
}

void ModalPlate::update_kinematics() {
    coupling_readouts(m_readout.data(), m_fast_begin, m_q.data(), m_qdot.data(), m_start.data(),
                      m_start.data() + velocity_row);
    if (m_residual) {
        m_start(impact_z) += m_residual->start(0);
        m_start(velocity_row + impact_z) += m_residual->start(1);
    }
    if (has_dem_step_vectors()) {
        const Index first = m_fast_begin;
        coupling_readouts(m_readout.data() + padded_readout_rows * first, mode_count() - first,
                          m_q.data() + first, m_qdot.data() + first, m_fast_motion.data(),
                          m_fast_motion.data() + velocity_row);
    }
    place_interface();
}

void ModalPlate::set_kinematics(const Real* displacement, const Real* velocity) {
    m_patch_displacement = Eigen::Map<const Vec3>(displacement);
    m_patch_rotation = Eigen::Map<const Vec3>(displacement + 3);
    place_coupling_points(m_geometry, displacement, velocity, m_kinematics);
}

PlateEnergy ModalPlate::energy() const {
    PlateEnergy energy;
    energy.dissipated_rayleigh = m_dissipated_per_mode.sum();
    energy.truncated_band = m_residual ? m_residual->work : 0.0;
    energy.input_work = m_work_per_mode.sum() + energy.truncated_band;
    energy.kinetic = 0.5 * m_qdot.squaredNorm();
    energy.strain = 0.5 * m_q.dot(m_omega2.cwiseProduct(m_q));
    return energy;
}

std::string ModalPlate::energy_holder() const {
    const VecX energy =
        0.5 * (m_qdot.array().square() + m_omega2.array() * m_q.array().square()).matrix();
    Index i = 0;
    energy.maxCoeff(&i);
    return "basis vector " + std::to_string(i + 1) + " of " + std::to_string(mode_count()) + " (" +
           std::to_string(std::lround(std::sqrt(m_omega2(i)) / (2.0 * pi))) + " Hz) holds " +
           std::to_string(energy(i)) + " J of the plate's " + std::to_string(energy.sum()) + " J";
}

PlateSensors ModalPlate::sensors() const {
    if (m_substep != 0) {
        return interpolated_sensors();
    }
    if (m_residual) {
        return {m_sensor_z.dot(m_q) + m_residual->start(2),
                m_sensor_z.dot(m_qdot) + m_residual->start(3)};
    }
    return {m_sensor_z.dot(m_q), m_sensor_z.dot(m_qdot)};
}

}  // namespace pdamp

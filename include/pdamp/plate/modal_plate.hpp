#pragma once
// The reduced plate: mass-normalised modal coordinates q with Rayleigh modal damping,
//
//     q_i'' + 2 zeta_i w_i q_i' + w_i^2 q_i = f_i,   f = (T_c Phi)^T W_c + (T_i Phi)^T F_i,
//     zeta_i = alpha / (2 w_i) + beta w_i / 2,
//
// each mode advanced by the exact propagator of its damped oscillator for a force held over
// the step: with x = (q - f / w^2, q'), x(t + dt) = exp(A dt) x(t), A = [0 1; -w^2 -2 zeta w],
// in closed form for under-, critically and over-damped modes. It is exact for the modal ODE
// and unconditionally stable, so the modal step is the DEM's whatever the highest mode kept.
// The coupling points move with (T Phi) q: the container patch as a rigid 6-DOF body
// (translation t and small rotation theta at the patch reference point c), the impact patch
// as a translation.
//
// Sub-cycling (the same scheme as the full plate's, full_plate.hpp): the plate step H may be a
// whole number n of DEM steps dt, so that the O(modes) update runs once every n DEM steps.
// advance() is still called every DEM step with that step's load. The end of a plate step is
// affine in its mean load c (the propagator is exact for a held load):
//     q(H) = q_free + g_q f,  q'(H) = q'_free + g_v f,  f = (T Phi)^T c,
//     g_q = (1 - E11) / w^2,  g_v = -E21 / w^2  (per mode, E = exp(A H)),
// so the coupling points' end motion is d_free + G c with G = (T Phi) diag(g) (T Phi)^T, a
// 9 x 9 block computed once. Each DEM sub-step k takes the loads seen so far with the current
// one held for the rest of the step as the mean, reads the end motion off the affine map, and
// places the coupling points (and the sensor) on the cubic Hermite interpolant between the
// step's start and that end, whose value and slope match both ends: 81-term products a
// sub-step instead of 27 n. At the last sub-step the mean is the true one and the state is the
// exact propagation over H, so the modal state, its energy and the input work are those of
// whole plate steps; modal_coordinates() and energy() describe the end of the last one.
//
// Vectors too fast for the plate step (w_i H > 1, from the first such vector of the basis on)
// step with the DEM instead, each DEM step under its own load, by the same exact propagator
// over dt: a two-rate partition of the uncoupled modal equations, so nothing couples the two
// groups but the coupling points, whose motion is the sum of both. The interpolant is then
// judged only on the vectors it carries (w_i H <= 1, (w H)^4 / 384 of their share), and the
// fast ones are exact at every DEM step, as with substeps = 1: what limits them is the coupling
// with the ball (coupled_modes.hpp), not the plate step. A rigid attachment's basis holds such
// vectors (the plate's thickness on the tied footprint, 97 and 138 kHz); with them the DEM
// sees the interpolant every DEM step (no pose ramps), and modal_coordinates() and energy()
// mix the fast vectors' present with the others' last plate step's end.
//
// Pose ramps (`pose_interval` p > 1, while the ball is away: set_impact_imminent(false)). The
// interpolant is then evaluated only at nodes, every p DEM steps (at the last DEM step of a
// node's span, under the mean predicted at its first), and the DEM sees the coupling points
// move linearly from node to node at the secant velocity; the step's last DEM step takes them
// onto the exact end, again at the secant velocity. So every DEM step the DEM's walls move by
// exactly the velocity it is given times dt, and over a plate step by exactly the plate's
// displacement: under a load held over the step the work the DEM books on the walls is the
// plate's input work (to rounding; a moment's, to second order in the small rotation), and
// what differs is second order in the load's variation within a node's span. A DEM step between
// nodes costs a few additions instead of the interpolant's 24 x 6 product, its Hermite and a
// rotation. The prediction is explicit over the span, so the ball's contact (stiff against the
// impact patch's small local mass) is followed on the interpolant every DEM step: the coupling
// loop's look-ahead switches the ramps off while the ball is on the plate or about to strike it. On
// the default case (one node a plate step) the plate's share of the run goes from 8 % to 4.3 % and
// the energy balance from 3.4e-5 to 1.1e-4 of the input.
//
//     ModalPlate plate(basis, {alpha, beta}, geometry);
//     plate.set_static_state(preload);  // equilibrium under a held load: no ringing
//     plate.advance(loads, dt);

#include <optional>
#include <vector>

#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/plate/coupling_points.hpp"
#include "pdamp/plate/impact_residual_kernel.hpp"
#include "pdamp/plate/plate_damping.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

namespace detail {
/// The modal plate's interface motion: the coupling readouts padded to three whole AVX lanes
/// (the rows past coupling_dofs zero), the displacements' block then the velocities'.
inline constexpr int padded_readout_rows = 12;
inline constexpr int interface_motion_rows = 2 * padded_readout_rows;

struct ModalPropagator;     // modal_plate.cpp: exp(A H) per mode, for the cloned loops
struct SubstepInterpolant;  // modal_plate.cpp: what a sub-step reads of its plate step
}  // namespace detail

class ModalPlate final : public PlateModel {
  public:
    /// `substeps`: DEM steps a plate step (1: the plate steps with the DEM); `pose_interval`:
    /// DEM steps between pose nodes ("Pose ramps"; 1: none, substeps or more: one a plate
    /// step). RunError for a basis without modes, with a non-positive eigenvalue, or whose
    /// coupling blocks do not match its mode count; InternalError for substeps or pose_interval
    /// below 1.
    ModalPlate(const ModalBasis& basis, const PlateDamping& damping,
               const CouplingGeometry& geometry, int substeps = 1, int pose_interval = 1);

    [[nodiscard]] std::string_view name() const override { return "modal"; }
    [[nodiscard]] Real time() const override { return m_time; }
    [[nodiscard]] const PlateKinematics& kinematics() const override { return m_kinematics; }
    [[nodiscard]] PlateSensors sensors() const override;
    [[nodiscard]] PlateEnergy energy() const override;
    /// The basis vector of the most energy, with its frequency.
    [[nodiscard]] std::string energy_holder() const override;

    /// RunError when dt changes within a plate step.
    void advance(const PlateLoads& loads, Real dt) override;

    /// While the impactor is on the plate or about to strike it, every sub-step is on the
    /// interpolant (no pose ramps): the ball's contact is too stiff for a predicted pose.
    void set_impact_imminent(bool imminent) override { m_impact_imminent = imminent; }

    [[nodiscard]] int substeps() const override { return m_substeps; }
    /// Two plate steps while pose ramps run, so that the step the ball lands in is already on
    /// the interpolant; none without them.
    [[nodiscard]] int impact_look_ahead_steps() const override {
        return m_pose_interval > 1 ? 2 * m_substeps : 0;
    }
    [[nodiscard]] int pose_interval() const { return m_pose_interval; }

    /// The static equilibrium under `loads` held for ever, q = f / w^2, q' = 0 (the modal form
    /// of u0 = K^-1 T^T W); the energy ledger restarts from it (input work and dissipation 0).
    void set_static_state(const PlateLoads& loads) override;

    [[nodiscard]] const VecX& modal_coordinates() const { return m_q; }
    [[nodiscard]] std::span<const Real> reduced_coordinates() const override {
        return {m_q.data(), static_cast<std::size_t>(m_q.size())};
    }
    [[nodiscard]] const VecX& modal_velocities() const { return m_qdot; }
    [[nodiscard]] const VecX& damping_ratios() const { return m_zeta; }
    [[nodiscard]] Index mode_count() const { return m_q.size(); }
    /// The basis vectors stepped with the DEM (w_i H > 1; "Vectors too fast for the plate
    /// step"): from this index on; mode_count() when none, or before the first advance().
    [[nodiscard]] Index first_dem_step_vector() const { return m_fast_begin; }

    /// The generalised forces f of a load (what advance() holds over a step).
    [[nodiscard]] VecX generalised_forces(const PlateLoads& loads) const;

    /// The container patch's translation velocity t' at the end of a step of `dt` under
    /// `loads` held, without taking the step: what advance(loads, dt) would give, for a caller
    /// that solves its own load implicitly against the plate (plate/surrogate_plate.hpp).
    /// RunError for a sub-cycled plate.
    [[nodiscard]] Vec3 predicted_patch_velocity(const PlateLoads& loads, Real dt);

  private:
    using CouplingVector = CouplingReadout;
    /// The coupling points' motion: the nine displacements in rows 0-8, the nine velocities in
    /// rows 12-20, each block padded to three whole AVX lanes; and a plate step's end motion
    /// as an affine map of its mean load.
    using InterfaceMotion = Eigen::Matrix<Real, detail::interface_motion_rows, 1>;
    using EndMotionGain = Eigen::Matrix<Real, detail::interface_motion_rows, coupling_dofs>;
    static constexpr int velocity_row = detail::padded_readout_rows;
    /// The impact patch's normal: its row and its load column.
    static constexpr int impact_z = impact_patch_row + 2;
    using Vec4 = Eigen::Matrix<Real, 4, 1>;

    /// (force, moment about the patch point, impact force): what (T Phi)^T multiplies.
    /// Inline: returned through memory, it stalled the sub-step on store forwarding.
    [[nodiscard]] CouplingVector coupling_load(const PlateLoads& loads) const {
        return pdamp::coupling_load(loads, m_geometry.container_patch_point + m_patch_displacement,
                                    m_kinematics.container.position);
    }
    /// (T Phi)^T load, the generalised forces of a coupling load (as the step computes them).
    [[nodiscard]] VecX generalised_forces_of(const CouplingVector& load) const;
    /// The per-mode propagator data from basis vector `first` on.
    [[nodiscard]] detail::ModalPropagator propagator(Index first = 0) const;
    [[nodiscard]] bool has_dem_step_vectors() const { return m_fast_begin < mode_count(); }
    /// The current plate step's interpolant, evaluated at the end of DEM step `substep`.
    [[nodiscard]] detail::SubstepInterpolant interpolant_at(int substep) const;
    /// For the DEM step `dt`: which vectors step with the DEM, exp(A H) for the others
    /// (H = substeps x dt) and exp(A dt) for those, and the end-motion gains of the others.
    void prepare_propagator(Real dt);
    /// The exact step over H of the vectors the plate step carries, f = (T Phi)^T load held.
    void propagate(const CouplingVector& load);
    /// The exact DEM step of the vectors stepped with the DEM under this step's load, and
    /// their coupling points' motion after it.
    void step_dem_step_vectors(const CouplingVector& load);
    /// The coupling points where the whole basis puts them: the plate step's motion m_start
    /// and the DEM-stepped vectors'.
    void place_interface();
    /// At the start of a plate step: the coupling points' motion there and, without load,
    /// at its end.
    void start_plate_step();
    /// A sub-step before the plate step's last: its load added to the step's sum, and the
    /// coupling points on the step's interpolant under the predicted mean load.
    void interpolate_interface(const PlateLoads& loads);
    void ramp_interface(const PlateLoads& loads);
    /// The sensor on the same interpolant (only when asked for: it costs O(modes)).
    [[nodiscard]] PlateSensors interpolated_sensors() const;
    void set_kinematics(const Real* displacement, const Real* velocity);
    void update_kinematics();
    /// The impact residual (impact_residual_kernel.hpp): its kernel for the plate step; at a
    /// step's start, its free end from the forces before; at the step's end, the step's mean
    /// normal force added.
    void prepare_residual(Real plate_dt);
    void residual_free_end();
    void advance_residual(Real mean_force);

    /// Rows 0-5: the container patch's (t, theta); rows 6-8: the impact patch, per unit q_i.
    /// Row-major, for the loads' product (T Phi)^T L: nine stride-1 updates over the modes,
    /// SIMD across them (the readouts (T Phi) q use m_readout below).
    Eigen::Matrix<Real, coupling_dofs, Eigen::Dynamic, Eigen::RowMajor> m_coupling;
    /// The same block column-major, twelve rows a column (rows 9-11 zero), for the readouts
    /// (T Phi) q: twelve-row axpys over the modes vectorise with no reduction to reorder.
    Eigen::Matrix<Real, detail::padded_readout_rows, Eigen::Dynamic> m_readout;
    VecX m_sensor_z;  ///< n: the vertical displacement at the sensor per unit q
    VecX m_omega2, m_inv_omega2, m_zeta;
    CouplingGeometry m_geometry;
    PlateDamping m_damping;

    // exp(A H) per mode for the current plate step H = substeps x dt, and the affine map
    // of a plate step's end motion on its mean load.
    Real m_dt = 0.0;  ///< the DEM step advance() is called with
    Real m_plate_dt = 0.0, m_inverse_plate_dt = 0.0, m_inverse_substeps = 1.0;
    VecX m_e11, m_e12, m_e21, m_e22;
    EndMotionGain m_end_gain = EndMotionGain::Zero();
    VecX m_gain_q, m_gain_v;  ///< g_q, g_v per mode

    // Sub-cycling state: sub-steps done in the current plate step (0: at a step's end), the
    // sum of their loads, the interface at the step's start and its free end.
    int m_substeps = 1;
    int m_pose_interval = 1;
    int m_substep = 0;
    bool m_impact_imminent = false;
    // The pose ramp (see "Pose ramps"): DEM steps left to its node, whether the last sub-step
    // was on one, and what each DEM step adds to the pose the DEM sees.
    int m_ramp_steps_left = 0;
    bool m_ramped = false;
    struct PoseRamp {
        Vec3 position = Vec3::Zero();  ///< the container origin
        Mat3 rotation = Mat3::Zero();
        Vec3 impact = Vec3::Zero();       ///< the impact patch's displacement
        Vec3 translation = Vec3::Zero();  ///< the container patch's t
        Vec3 theta = Vec3::Zero();        ///< and its theta
    } m_ramp;
    CouplingVector m_load_sum = CouplingVector::Zero();
    CouplingVector m_mean_load = CouplingVector::Zero();  ///< the current sub-step's estimate
    // (T Phi) q and (T Phi) q' at the last whole plate step (the current step's start), and
    // without load at the current step's end.
    InterfaceMotion m_start = InterfaceMotion::Zero();
    InterfaceMotion m_free_end = InterfaceMotion::Zero();
    // The vectors stepped with the DEM ("Vectors too fast for the plate step"): from
    // m_fast_begin on, their (T Phi) q and q' now (m_start holds the others' only).
    Index m_fast_begin = 0;
    InterfaceMotion m_fast_motion = InterfaceMotion::Zero();

    VecX m_q, m_qdot;
    // Per mode, so the step's update has no reduction across modes and vectorises; summed
    // when energy() is asked for.
    VecX m_dissipated_per_mode, m_work_per_mode;
    /// Within a sub-cycled step, the unloaded q and q' at its end.
    VecX m_x, m_x_next;
    Real m_time = 0.0;
    PlateKinematics m_kinematics;
    Vec3 m_patch_displacement = Vec3::Zero();  ///< t, the container patch's translation
    Vec3 m_patch_rotation = Vec3::Zero();      ///< theta, its rotation vector

    // The impact residual, when the basis has one: what its kernel is built from, and the
    // convolution's state. (u, u', s, s'): the patch's normal displacement and velocity and
    // the sensor's, at the current plate step's start and, without that step's force, at its
    // end; the mean normal force of the last taps() plate steps, newest at `newest`.
    ModalBasis m_residual_basis;
    struct ResidualState {
        ImpactResidualKernel kernel;
        std::vector<Real> forces;
        Index newest = 0;
        Index quiet_steps = 0;  ///< plate steps since the last nonzero force
        Vec4 start = Vec4::Zero();
        Vec4 free_end = Vec4::Zero();
        Real work = 0.0;  ///< J, what the truncated band took
    };
    std::optional<ResidualState> m_residual;
};

}  // namespace pdamp

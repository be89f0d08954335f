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
//     ModalPlate plate(basis, {alpha, beta}, geometry);
//     plate.set_static_state(preload);  // equilibrium under a held load: no ringing
//     plate.advance(loads, dt);

#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

struct RayleighDamping {
    Real alpha = 0.0;  ///< 1/s, the mass-proportional part
    Real beta = 0.0;   ///< s, the stiffness-proportional part

    /// zeta = alpha / (2 w) + beta w / 2.
    [[nodiscard]] Real ratio(Real omega) const {
        return alpha / (2.0 * omega) + beta * omega / 2.0;
    }

    /// The alpha, beta that give damping ratios zeta1, zeta2 at w1 != w2.
    [[nodiscard]] static RayleighDamping from_ratios(Real omega1, Real zeta1, Real omega2,
                                                     Real zeta2);
};

/// Where the coupling points sit on the undeformed plate, world frame.
struct ModalPlateGeometry {
    Vec3 container_patch_point = Vec3::Zero();  ///< c, where the basis's (t, theta) are taken
    Vec3 container_origin = Vec3::Zero();       ///< the container frame origin (cavity centre)
    Vec3 impact_rest_point = Vec3::Zero();      ///< impact patch centre on the top face
};

class ModalPlate final : public PlateModel {
  public:
    /// RunError for a basis without modes, with a non-positive eigenvalue, or whose coupling
    /// blocks do not match its mode count.
    ModalPlate(const ModalBasis& basis, const RayleighDamping& damping,
               const ModalPlateGeometry& geometry);

    [[nodiscard]] std::string_view name() const override { return "modal"; }
    [[nodiscard]] Real time() const override { return m_time; }
    [[nodiscard]] PlateKinematics kinematics() const override { return m_kinematics; }
    [[nodiscard]] PlateSensors sensors() const override;
    [[nodiscard]] PlateEnergy energy() const override;

    void advance(const PlateLoads& loads, Real dt) override;

    /// The static equilibrium under `loads` held for ever, q = f / w^2, q' = 0 (the modal form
    /// of u0 = K^-1 T^T W); the energy ledger restarts from it (input work and dissipation 0).
    void set_static_state(const PlateLoads& loads);

    [[nodiscard]] const VecX& modal_coordinates() const { return m_q; }
    [[nodiscard]] const VecX& modal_velocities() const { return m_qdot; }
    [[nodiscard]] const VecX& damping_ratios() const { return m_zeta; }
    [[nodiscard]] Index mode_count() const { return m_q.size(); }

    /// The generalised forces f of a load (what advance() holds over a step).
    [[nodiscard]] VecX generalised_forces(const PlateLoads& loads) const;

  private:
    using CouplingVector = Eigen::Matrix<Real, 9, 1>;

    /// (force, moment about the patch point, impact force): what (T Phi)^T multiplies.
    [[nodiscard]] CouplingVector coupling_load(const PlateLoads& loads) const;
    void prepare_propagator(Real dt);
    void update_kinematics();

    /// Rows 0-5: the container patch's (t, theta); rows 6-8: the impact patch, per unit q_i.
    /// One 9 x n block, so each step's kinematics and loads are one product each. Row-major:
    /// the loads' product (T Phi)^T L is then nine stride-1 updates over the modes and the
    /// kinematics (T Phi) q nine stride-1 dot products, both SIMD across modes (a column-major
    /// block makes them n short 9-vectors instead, 2.5 times slower at 100 modes).
    Eigen::Matrix<Real, 9, Eigen::Dynamic, Eigen::RowMajor> m_coupling;
    VecX m_sensor_z;  ///< n: the vertical displacement at the sensor per unit q
    VecX m_omega2, m_inv_omega2, m_zeta;
    VecX m_force;  ///< the generalised forces of the current step
    ModalPlateGeometry m_geometry;

    // exp(A dt) per mode for the current dt.
    Real m_dt = 0.0;
    VecX m_e11, m_e12, m_e21, m_e22;

    VecX m_q, m_qdot;
    // Per mode, so the step's update has no reduction across modes and vectorises; summed
    // when energy() is asked for.
    VecX m_dissipated_per_mode, m_work_per_mode;
    VecX m_x, m_x_next;  ///< the step's q - f / w^2 before and after (scratch)
    Real m_time = 0.0;
    PlateKinematics m_kinematics;
    Vec3 m_patch_displacement = Vec3::Zero();  ///< t, the container patch's translation
};

}  // namespace pdamp

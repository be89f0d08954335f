#pragma once
// The full plate: the whole TET10 mesh of the offline stage (the same K, M, container mass and
// coupling operators: modal/offline_stage.hpp, assemble_plate_system), with Rayleigh damping
// C = alpha M + beta K, M = M_plate + T_c^T M_c T_c, integrated by Newmark's average
// acceleration rule, written in its trapezoidal form (for a linear system the two are one
// scheme; Hughes, "The Finite Element Method", 9.1):
//
//     M (v1 - v0) / H = f - C (v0 + v1) / 2 - K (u0 + u1) / 2,   (u1 - u0) / H = (v0 + v1) / 2,
//     so  K_eff du = 2 (f - K u0) + (4 / H) M v0,   K_eff = K + (2 / H) C + (4 / H^2) M,
//
// with f = T^T c the coupling load averaged over the step. It is unconditionally stable,
// second order, without numerical dissipation, and its energy balance is exact:
// E1 - E0 = f . du - du^T C du / H, E = v^T M v / 2 + u^T K u / 2. K_eff is factorised once
// (CHOLMOD, METIS ordering) and reused every step. The container's rank-6 mass term would fill
// a dense block over the patch's DOFs in the factor; by default it is kept out of it and put
// back by the Sherman-Morrison-Woodbury identity (6 extra columns solved once).
//
// Sub-cycling: the FEM step H is a whole number n of DEM steps dt. advance() is called every
// DEM step with that step's load. The end of a FEM step is affine in its mean load,
// u1 = u_free + G c_mean with G = K_eff^-1 2 T^T (9 columns, solved once), so the first
// DEM sub-step of a FEM step solves the free response (one solve a FEM step), and every
// sub-step reads the coupling points off the affine map with the loads seen so far and the
// current one held for the rest of the step: velocity linear and displacement quadratic in
// time within the step (the trapezoidal rule's own interpolant). At the last sub-step the mean
// load is the true one and the state is the Newmark step's, exactly. energy() describes the
// end of the last whole FEM step.
//
// The impact. A ball's Hertz contact lasts some 60 us, two or three FEM steps of 25 us: the
// load the plate holds over a step then varies within it from nothing to its peak, and the work
// the DEM does on the moving patch (its load times the interpolant's velocity, sub-step by
// sub-step) is not the work of the step's mean load, by their covariance within the step. It
// is second order in H, and 2 % of the input at 25 us. So while the coupling loop says the
// ball is on the plate or about to strike (set_impact_imminent), the FEM steps are
// impact_substeps DEM steps (a second factor of K_eff for that step), until the next whole step
// of the usual length: the plate's own energy identity holds for each step whatever its
// length, and a run of whole usual steps still ends on a whole FEM step.
//
//     PlateSystem system = assemble_plate_system(config);
//     FullPlate plate(std::move(system), {alpha, beta}, geometry, {.dt = dt, .substeps = 40});
//     plate.set_static_state(preload);  // u0 = K^-1 T^T W: no ringing
//     plate.advance(loads, dt);         // every DEM step

#include <memory>

#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/modal/sparse_cholesky.hpp"
#include "pdamp/plate/coupling_points.hpp"
#include "pdamp/plate/modal_plate.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

struct FullPlateOptions {
    Real dt = 0.0;     ///< the DEM step advance() is called with, s
    int substeps = 1;  ///< DEM steps a FEM step: H = substeps x dt
    /// DEM steps a FEM step while an impact is imminent (0 or substeps: one step throughout);
    /// a divisor of substeps, so that the impact's steps end on the usual steps' grid.
    int impact_substeps = 0;
    /// Keep the container's rank-6 mass out of the factor (Woodbury) rather than factorise
    /// the dense block it makes over the patch's DOFs.
    bool woodbury = true;
    /// METIS: nested dissection fills a plate's factor least (offline_stage.hpp).
    CholeskyOrdering ordering = CholeskyOrdering::metis;
};

/// What the model's set-up and steps cost, and the factor's size.
struct FullPlateStats {
    Index dofs = 0;
    Index nnz_factor = 0;        ///< nnz(L) of K_eff (without the container term when Woodbury)
    Real factorise_s = 0.0;      ///< ordering + numeric factorisation of K_eff, wall seconds
    Real setup_s = 0.0;          ///< all of the constructor
    Real static_s = 0.0;         ///< set_static_state (its own factorisation of K)
    Index fem_steps = 0;         ///< Newmark steps taken
    Index impact_fem_steps = 0;  ///< of which at the impact's shorter step
    Real solve_s = 0.0;          ///< in the one solve a FEM step
    Real matrix_vector_s = 0.0;  ///< in the K du, M du products a FEM step
};

class FullPlate final : public PlateModel {
  public:
    /// InternalError for a step or sub-step count that is not positive; RunError when K_eff
    /// is not positive definite.
    FullPlate(PlateSystem system, const RayleighDamping& damping, const CouplingGeometry& geometry,
              const FullPlateOptions& options);
    ~FullPlate() override;
    FullPlate(const FullPlate&) = delete;
    FullPlate& operator=(const FullPlate&) = delete;

    [[nodiscard]] std::string_view name() const override { return "full"; }
    [[nodiscard]] Real time() const override { return m_time; }
    [[nodiscard]] const PlateKinematics& kinematics() const override { return m_kinematics; }
    [[nodiscard]] PlateSensors sensors() const override { return m_sensors; }
    [[nodiscard]] PlateEnergy energy() const override;

    /// RunError when dt is not the DEM step the model was built for (K_eff is factorised for
    /// one FEM step).
    void advance(const PlateLoads& loads, Real dt) override;

    /// The static equilibrium under `loads` held for ever, u = K^-1 T^T c, v = 0 (the
    /// container's moment arm settled by a second pass, as ModalPlate does); the energy
    /// ledger restarts from it. Only between whole FEM steps (RunError otherwise).
    void set_static_state(const PlateLoads& loads) override;

    [[nodiscard]] const VecX& displacement() const { return m_u; }
    [[nodiscard]] const VecX& velocity() const { return m_v; }
    [[nodiscard]] Index dof_count() const { return m_u.size(); }
    /// The FEM step away from impacts, and during them (the same without impact steps).
    [[nodiscard]] Real fem_dt() const { return m_coarse.h; }
    [[nodiscard]] Real impact_fem_dt() const { return m_fine ? m_fine->h : m_coarse.h; }
    [[nodiscard]] int substeps() const override { return m_coarse.substeps; }
    /// Two usual FEM steps, so that the step during which the ball lands is already the
    /// impact's.
    [[nodiscard]] int impact_look_ahead_steps() const override { return 2 * m_coarse.substeps; }
    /// True between whole FEM steps (the state and energy() are the Newmark step's).
    [[nodiscard]] bool at_fem_step() const { return m_substep == 0; }

    /// From the next FEM step on, the impact's step (when there is one) or the usual one.
    void set_impact_imminent(bool imminent) override { m_impact_imminent = imminent; }
    [[nodiscard]] const FullPlateStats& stats() const { return m_stats; }
    [[nodiscard]] std::optional<PlateSolverStats> solver_stats() const override;

  private:
    /// The readouts' row after the coupling points': the sensor's vertical displacement.
    static constexpr int sensor_row = coupling_dofs;
    /// Rows 0-5 container patch (t, theta) (zero without a container), 6-8 impact patch,
    /// 9 the sensor's vertical displacement.
    using Readout = Eigen::Matrix<Real, sensor_row + 1, 1>;
    using CouplingVector = CouplingReadout;

    /// What a FEM step of one length needs: K_eff's factor, its Woodbury correction for the
    /// container's mass, and the end motion's gains.
    struct Stepper {
        Real h = 0.0;
        int substeps = 1;
        std::unique_ptr<SparseCholesky> factor;
        MatX woodbury_z;                 ///< A^-1 T_c^T, n x 6
        Mat6 woodbury_w = Mat6::Zero();  ///< (C^-1 + T_c A^-1 T_c^T)^-1
        MatX gain;                       ///< G = K_eff^-1 2 T^T, n x 9
        Eigen::Matrix<Real, sensor_row + 1, coupling_dofs> readout_gain;  ///< R G
    };

    [[nodiscard]] CouplingVector coupling_load(const PlateLoads& loads) const;
    [[nodiscard]] VecX mass_times(const VecX& x) const;
    /// Factorises K_eff for a step of `substeps` DEM steps, and its gains.
    void build_stepper(Stepper& stepper, int substeps, CholeskyOrdering ordering);
    /// x = K_eff^-1 b (with the Woodbury correction when the container term is kept apart).
    void solve_effective(const Stepper& stepper, const VecX& b, VecX& x) const;
    void begin_fem_step();
    void end_fem_step();
    /// The kinematics and sensors of given readouts.
    void set_readouts(const Readout& displacement, const Readout& velocity);

    SpMat m_stiffness, m_mass;  ///< K and the plate's own M
    SpMat m_container_patch;    ///< T_c, 6 x n (empty without a container)
    Mat6 m_container_mass = Mat6::Zero();
    SpMat m_coupling;  ///< 9 x n: T_c; T_i (what the coupling vector multiplies)
    SpMat m_readout;   ///< 10 x n: T_c; T_i; sensor z
    RayleighDamping m_damping;
    CouplingGeometry m_geometry;
    bool m_has_container = false;
    bool m_shared_pattern = false;  ///< K and M share one pattern: one pass for both products

    Real m_dt = 0.0;
    bool m_woodbury = true;
    Stepper m_coarse;
    std::unique_ptr<Stepper> m_fine;    ///< the impact's step, when it differs
    const Stepper* m_step = &m_coarse;  ///< the FEM step in progress (or the next)
    bool m_impact_imminent = false;
    Index m_dem_steps = 0;  ///< advance() calls, so that impact steps end on the usual grid

    VecX m_u, m_v, m_ku, m_mv;  ///< the state at the last whole FEM step, and K u, M v
    // The FEM step in progress.
    int m_substep = 0;
    VecX m_du_free;  ///< du under the step's start state and no load
    Readout m_r0, m_rd0, m_r_free;
    CouplingVector m_load_sum = CouplingVector::Zero();

    Real m_time = 0.0;
    PlateKinematics m_kinematics;
    PlateSensors m_sensors;
    Vec3 m_patch_displacement = Vec3::Zero();
    PlateEnergy m_energy;  ///< the accumulated terms; kinetic and strain come from the state
    FullPlateStats m_stats;
};

}  // namespace pdamp

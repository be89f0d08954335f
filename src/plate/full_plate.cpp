#include "pdamp/plate/full_plate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "pdamp/core/error.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/fem/interface_operators.hpp"

namespace pdamp {
namespace {

using Clock = std::chrono::steady_clock;

/// The rows of the given operators stacked (all n columns).
SpMat stack_rows(const std::vector<const SpMat*>& blocks, Index columns) {
    std::vector<Triplet> triplets;
    Index row = 0;
    for (const SpMat* block : blocks) {
        for (Index c = 0; c < block->outerSize(); ++c) {
            for (SpMat::InnerIterator it(*block, c); it; ++it) {
                triplets.emplace_back(static_cast<int>(row + it.row()), static_cast<int>(it.col()),
                                      it.value());
            }
        }
        row += block->rows();
    }
    SpMat stacked(row, columns);
    stacked.setFromTriplets(triplets.begin(), triplets.end());
    stacked.makeCompressed();
    return stacked;
}

/// y_k = K x, y_m = M x for symmetric K and M of one pattern, in one pass: a column of a
/// symmetric matrix is its row, so each output entry is a gather (no scattered writes), and
/// the pattern is read once for both products.
void symmetric_products(const SpMat& k, const SpMat& m, const VecX& x, VecX& y_k, VecX& y_m) {
    const Index n = k.cols();
    const int* outer = k.outerIndexPtr();
    const int* inner = k.innerIndexPtr();
    const Real* kv = k.valuePtr();
    const Real* mv = m.valuePtr();
    const Real* xv = x.data();
    y_k.resize(n);
    y_m.resize(n);
    for (Index j = 0; j < n; ++j) {
        Real sk = 0.0, sm = 0.0;
        for (int p = outer[j]; p < outer[j + 1]; ++p) {
            const Real xi = xv[inner[p]];
            sk += kv[p] * xi;
            sm += mv[p] * xi;
        }
        y_k(j) = sk;
        y_m(j) = sm;
    }
}

bool same_pattern(const SpMat& a, const SpMat& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() && a.nonZeros() == b.nonZeros() &&
           a.isCompressed() && b.isCompressed() &&
           std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
           std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

}  // namespace

FullPlate::FullPlate(PlateSystem system, const RayleighDamping& damping,
                     const CouplingGeometry& geometry, const FullPlateOptions& options)
    : m_damping(damping), m_geometry(geometry), m_dt(options.dt), m_woodbury(options.woodbury) {
    const auto start = Clock::now();
    PDAMP_VERIFY(options.dt > 0.0,
                 "full plate: the DEM step " + std::to_string(options.dt) + " s is not positive");
    PDAMP_VERIFY(
        options.substeps >= 1 && options.impact_substeps >= 0 &&
            (options.impact_substeps == 0 || options.substeps % options.impact_substeps == 0),
        "full plate: " + std::to_string(options.substeps) + " (impact " +
            std::to_string(options.impact_substeps) +
            ") DEM steps per FEM step; expected at least 1, the impact's a divisor");
    m_stiffness = std::move(system.stiffness);
    m_mass = std::move(system.mass);
    m_stiffness.makeCompressed();
    m_mass.makeCompressed();
    m_shared_pattern = same_pattern(m_stiffness, m_mass);
    const Index n = m_stiffness.rows();
    m_has_container = system.io.container.has_value();
    const SpMat no_container(container_patch_dofs, n);
    if (m_has_container) {
        m_container_patch = system.io.container->operator_matrix;
        m_container_mass = system.container_mass;
    }
    const SpMat& container_rows = m_has_container ? m_container_patch : no_container;
    const SpMat sensor_z = system.io.sensor.middleRows(2, 1);
    m_coupling = stack_rows({&container_rows, &system.io.impact.operator_matrix}, n);
    m_readout = stack_rows({&container_rows, &system.io.impact.operator_matrix, &sensor_z}, n);

    build_stepper(m_coarse, options.substeps, options.ordering);
    m_stats.dofs = n;
    m_stats.nnz_factor = m_coarse.factor->stats().nnz_factor;
    if (options.impact_substeps > 0 && options.impact_substeps != options.substeps) {
        m_fine = std::make_unique<Stepper>();
        build_stepper(*m_fine, options.impact_substeps, options.ordering);
    }

    m_u = VecX::Zero(n);
    m_v = VecX::Zero(n);
    m_ku = VecX::Zero(n);
    m_mv = VecX::Zero(n);
    m_du_free = VecX::Zero(n);
    m_r0.setZero();
    m_rd0.setZero();
    m_r_free.setZero();
    set_readouts(m_r0, m_rd0);
    m_stats.setup_s = seconds_since(start);
}

void FullPlate::build_stepper(Stepper& stepper, int substeps, CholeskyOrdering ordering) {
    stepper.substeps = substeps;
    stepper.h = substeps * m_dt;
    const auto [k_coefficient, m_coefficient] = m_damping.trapezoidal_coefficients(stepper.h);
    if (!(k_coefficient > 0.0 && m_coefficient > 0.0)) {
        throw InputError("full plate: Rayleigh damping alpha = " + std::to_string(m_damping.alpha) +
                         ", beta = " + std::to_string(m_damping.beta) +
                         " makes the effective stiffness indefinite");
    }
    SpMat effective = k_coefficient * m_stiffness + m_coefficient * m_mass;
    if (m_has_container && !m_woodbury) {
        effective =
            add_rigid_body_mass(effective, m_container_patch, m_coefficient * m_container_mass);
    }
    effective.makeCompressed();
    stepper.factor = std::make_unique<SparseCholesky>(ordering);
    stepper.factor->compute(effective);
    m_stats.factorise_s += stepper.factor->stats().analyse_s + stepper.factor->stats().factorise_s;
    effective = SpMat();

    if (m_has_container && m_woodbury) {
        // (A + U C U^T)^-1 = A^-1 - Z (C^-1 + U^T Z)^-1 Z^T, Z = A^-1 U, U = T_c^T,
        // C = m_coefficient M_c (Woodbury; Golub & Van Loan 2.1.4).
        stepper.woodbury_z = stepper.factor->solve_many(MatX(m_container_patch.transpose()));
        const Mat6 capacitance = (m_coefficient * m_container_mass).inverse() +
                                 Mat6(m_container_patch * stepper.woodbury_z);
        stepper.woodbury_w = capacitance.inverse();
    }
    const MatX loads = 2.0 * MatX(m_coupling.transpose());
    const Index n = m_stiffness.rows();
    stepper.gain.resize(n, coupling_dofs);
    VecX column(n);
    for (Index j = 0; j < coupling_dofs; ++j) {
        solve_effective(stepper, loads.col(j), column);
        stepper.gain.col(j) = column;
    }
    stepper.readout_gain = m_readout * stepper.gain;
}

FullPlate::~FullPlate() = default;

VecX FullPlate::mass_times(const VecX& x) const {
    VecX y = m_mass * x;
    if (m_has_container) {
        y += m_container_patch.transpose() * (m_container_mass * (m_container_patch * x));
    }
    return y;
}

void FullPlate::solve_effective(const Stepper& stepper, const VecX& b, VecX& x) const {
    stepper.factor->solve(b.data(), x.data());
    if (m_has_container && m_woodbury && stepper.woodbury_z.size() > 0) {
        const Vec6 correction = stepper.woodbury_w * (m_container_patch * x);
        x.noalias() -= stepper.woodbury_z * correction;
    }
}

FullPlate::CouplingVector FullPlate::coupling_load(const PlateLoads& loads) const {
    CouplingVector load =
        pdamp::coupling_load(loads, m_geometry.container_patch_point + m_patch_displacement,
                             m_kinematics.container.position);
    if (!m_has_container) {
        load.head<container_patch_dofs>().setZero();
    }
    return load;
}

void FullPlate::begin_fem_step() {
    const auto start = Clock::now();
    const bool on_usual_grid = m_dem_steps % m_coarse.substeps == 0;
    m_step = m_fine && (m_impact_imminent || !on_usual_grid) ? m_fine.get() : &m_coarse;
    const Real h = m_step->h;
    VecX rhs = -2.0 * m_ku + (4.0 / h) * m_mv;
    solve_effective(*m_step, rhs, m_du_free);
    m_stats.solve_s += seconds_since(start);
    m_r_free = m_readout * m_du_free;
    m_load_sum.setZero();
}

void FullPlate::end_fem_step() {
    const Real h = m_step->h;
    const CouplingVector mean_load = m_load_sum / static_cast<Real>(m_step->substeps);
    VecX du = m_du_free;
    du.noalias() += m_step->gain * mean_load;
    const auto start = Clock::now();
    VecX k_du, m_du;
    if (m_shared_pattern) {
        symmetric_products(m_stiffness, m_mass, du, k_du, m_du);
        if (m_has_container) {
            m_du.noalias() +=
                m_container_patch.transpose() * (m_container_mass * (m_container_patch * du));
        }
    } else {
        k_du = m_stiffness * du;
        m_du = mass_times(du);
    }
    m_stats.matrix_vector_s += seconds_since(start);
    // E1 - E0 = f . du - du^T C du / H exactly (the trapezoidal rule's energy identity).
    m_energy.dissipated_rayleigh += m_damping.dissipated_over_step(du.dot(m_du), du.dot(k_du), h);
    m_energy.input_work += mean_load.dot(m_coupling * du);
    m_u += du;
    m_v = (2.0 / h) * du - m_v;
    m_ku += k_du;
    m_mv = (2.0 / h) * m_du - m_mv;
    ++m_stats.fem_steps;
    if (m_step != &m_coarse) {
        ++m_stats.impact_fem_steps;
    }
    m_r0 = m_readout * m_u;
    m_rd0 = m_readout * m_v;
    set_readouts(m_r0, m_rd0);
}

void FullPlate::advance(const PlateLoads& loads, Real dt) {
    if (std::abs(dt - m_dt) > 1e-12 * m_dt) {
        throw RunError("full plate: step " + std::to_string(dt) +
                       " s is not the DEM step the effective stiffness was factorised for (" +
                       std::to_string(m_dt) + " s)");
    }
    if (m_substep == 0) {
        begin_fem_step();
    }
    const CouplingVector load = coupling_load(loads);
    m_load_sum += load;
    const int k = m_substep;
    m_time += dt;
    ++m_dem_steps;
    const int substeps = m_step->substeps;
    if (k + 1 == substeps) {
        m_substep = 0;
        end_fem_step();
        return;
    }
    ++m_substep;
    // The rest of the step under the current load held: the end state it gives, and the
    // trapezoidal interpolant to the current time.
    const Real h = m_step->h;
    const CouplingVector predicted = predicted_mean_load(m_load_sum, load, k + 1, substeps);
    const Readout dr = m_r_free + m_step->readout_gain * predicted;
    const Readout rd1 = (2.0 / h) * dr - m_rd0;
    const Real tau = static_cast<Real>(k + 1) / static_cast<Real>(substeps);
    const Readout r = m_r0 + h * (tau * m_rd0 + 0.5 * tau * tau * (rd1 - m_rd0));
    const Readout rd = m_rd0 + tau * (rd1 - m_rd0);
    set_readouts(r, rd);
}

void FullPlate::set_static_state(const PlateLoads& loads) {
    if (m_substep != 0) {
        throw RunError("full plate: the static state can only be set between whole FEM steps");
    }
    const auto start = Clock::now();
    SparseCholesky static_factor(CholeskyOrdering::metis);
    static_factor.compute(m_stiffness);
    for (int pass = 0; pass < 2; ++pass) {
        const VecX force = m_coupling.transpose() * coupling_load(loads);
        m_u = static_factor.solve(force);
        m_v.setZero();
        m_r0 = m_readout * m_u;
        m_rd0.setZero();
        set_readouts(m_r0, m_rd0);
    }
    m_ku = m_stiffness * m_u;
    m_mv.setZero();
    m_energy = {};
    m_stats.static_s = seconds_since(start);
}

void FullPlate::set_readouts(const Readout& displacement, const Readout& velocity) {
    m_patch_displacement = displacement.head<3>();
    m_kinematics = coupling_kinematics(m_geometry, displacement.head<coupling_dofs>(),
                                       velocity.head<coupling_dofs>());
    m_sensors = {displacement(sensor_row), velocity(sensor_row)};
}

PlateEnergy FullPlate::energy() const {
    PlateEnergy energy = m_energy;
    energy.kinetic = 0.5 * m_v.dot(m_mv);
    energy.strain = 0.5 * m_u.dot(m_ku);
    return energy;
}

std::optional<PlateSolverStats> FullPlate::solver_stats() const {
    return PlateSolverStats{.dofs = m_stats.dofs,
                            .nnz_factor = m_stats.nnz_factor,
                            .fem_dt_s = fem_dt(),
                            .impact_fem_dt_s = impact_fem_dt(),
                            .substeps = substeps(),
                            .fem_steps = m_stats.fem_steps,
                            .impact_fem_steps = m_stats.impact_fem_steps,
                            .factorise_s = m_stats.factorise_s,
                            .solve_s = m_stats.solve_s,
                            .matrix_vector_s = m_stats.matrix_vector_s};
}

}  // namespace pdamp

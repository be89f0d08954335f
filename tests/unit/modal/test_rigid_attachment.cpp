// The rigid attachment (RBE2, master-slave elimination: fem/rigid_tie.hpp) in the offline
// stage: an analytic check of a tied rigid mass, and the footprint of a plate's basis moving
// rigidly where the distributing coupling leaves it flexible.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/rigid_tie.hpp"
#include "pdamp/mesh/node_selection.hpp"
#include "pdamp/mesh/structured_plate.hpp"
#include "pdamp/modal/eigensolver.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/modal/plate_interface.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

CaseConfig small_plate(const std::vector<std::string>& overrides = {}) {
    return load_case(fs::path(PDAMP_SOURCE_DIR) / "tests" / "data" / "modal_small_plate.toml",
                     overrides);
}

/// The nodes with coordinate `axis` within 1e-9 of `value`.
std::vector<Index> nodes_at(const Tet10Mesh& mesh, int axis, Real value) {
    std::vector<Index> nodes;
    for (Index n = 0; n < mesh.node_count(); ++n) {
        if (std::abs(mesh.nodes(axis, n) - value) < 1e-9) {
            nodes.push_back(n);
        }
    }
    return nodes;
}

// A bar clamped at one end carries a rigid mass M tied to its free end face. Its axial modes
// satisfy beta tan(beta) = m_bar / M, omega = beta c / L, c = sqrt(E / rho) (a bar with a tip
// mass; e.g. Rao, "Vibration of Continuous Systems", 9.4). The 3D bar (L / w = 40) also
// contracts laterally, which the clamp and the tie restrain over about a width at each end:
// a few tenths of a per cent.
TEST(RigidAttachment, BarWithATiedTipMassMatchesTheAnalyticAxialFrequency) {
    const Real length = 1.0, side = 0.025;
    const ElasticMaterial steel{2.0e11, 0.3, 7800.0};
    const Tet10Mesh mesh = make_plate_mesh({length, side, side, 40, 1, 1, 0.0, 0.0});
    const DofMap dofs(mesh.node_count(), nodes_at(mesh, 0, -0.5 * length));
    const RigidTie tie =
        make_rigid_tie(mesh, dofs, nodes_at(mesh, 0, 0.5 * length), Vec3(0.5 * length, 0, 0));
    const PlateMatrices km = assemble_stiffness_and_mass(mesh, steel, dofs);
    const Real bar_mass = steel.density * length * side * side;
    for (const Real mass_ratio : {0.5, 1.0, 4.0}) {
        const Real tip = bar_mass / mass_ratio;
        const SpMat k = tie.condense(km.stiffness);
        SpMat m = tie.condense(km.mass);
        for (int c = 0; c < 3; ++c) {
            m.coeffRef(tie.master_dof(c), tie.master_dof(c)) += tip;
        }
        EigenOptions options;
        options.count = 16;  // the axial mode lies above four bending pairs and a torsion
        const EigenResult eigen = solve_lowest_modes(k, m, options);
        // The lowest mode in which the tip moves along the bar.
        Real omega = 0.0;
        for (Index i = 0; i < eigen.eigenvalues.size() && omega == 0.0; ++i) {
            const Vec3 t = eigen.modes.col(i).segment<3>(tie.master_dof(0));
            if (std::abs(t.x()) > 0.99 * t.norm()) {
                omega = std::sqrt(eigen.eigenvalues(i));
            }
        }
        ASSERT_GT(omega, 0.0) << "no axial mode among the lowest " << options.count;
        // beta tan(beta) = m_bar / M on (0, pi / 2), by bisection.
        Real low = 0.0, high = 0.5 * pi;
        for (int it = 0; it < 200; ++it) {
            const Real mid = 0.5 * (low + high);
            (mid * std::tan(mid) < mass_ratio ? low : high) = mid;
        }
        const Real expected = low * std::sqrt(steel.youngs_modulus / steel.density) / length;
        std::printf("m_bar / M = %.1f: omega / analytic - 1 = %+.2e\n", mass_ratio,
                    omega / expected - 1.0);
        EXPECT_NEAR(omega / expected, 1.0, 4e-3) << "m_bar / M = " << mass_ratio;
    }
}

/// The largest distance of the footprint nodes' mode displacements from the container
/// patch's rigid motion q (t, theta at the patch reference c) of the same mode, over the
/// largest displacement of the mode.
Real footprint_rigidity_residual(const OfflineResult& offline, Index mode) {
    const ModalBasis& basis = offline.basis;
    const VecX u = basis.full.col(mode);
    const Vec3 t = basis.container.col(mode).head<3>();
    const Vec3 theta = basis.container.col(mode).tail<3>();
    const PlanarRegion footprint = container_footprint(*small_plate().container);
    Real residual = 0.0;
    for (const Index n : select_nodes(offline.mesh, "bottom", footprint)) {
        const Vec3 x = offline.mesh.nodes.col(n);
        const Vec3 rigid = t + theta.cross(x - basis.container_reference);
        for (int c = 0; c < 3; ++c) {
            residual = std::max(residual, std::abs(u(offline.dofs.free_dof(n, c)) - rigid(c)));
        }
    }
    return residual / u.cwiseAbs().maxCoeff();
}

TEST(RigidAttachment, FootprintMovesRigidlyInEveryBasisVector) {
    OfflineOptions options;
    options.full_modes_in_basis = true;
    const OfflineResult rigid = compute_modes(small_plate({"container.attachment=rigid"}), options);
    const OfflineResult distributed =
        compute_modes(small_plate({"container.attachment=distributed"}), options);
    ASSERT_TRUE(rigid.tie.has_value());
    EXPECT_FALSE(distributed.tie.has_value());
    for (Index mode = 0; mode < rigid.basis.mode_count(); ++mode) {
        EXPECT_LT(footprint_rigidity_residual(rigid, mode), 1e-12) << "mode " << mode;
    }
    // The distributing coupling leaves the footprint flexible: its nodes leave the fitted
    // motion by a share of the mode (the check can fail).
    EXPECT_GT(footprint_rigidity_residual(distributed, 0), 1e-3);
    // The rigid footprint makes the plate stiffer in every reading and raises f1; the bare
    // plate's reading does not depend on the attachment.
    EXPECT_GT(rigid.basis.frequencies_hz(0), 1.02 * distributed.basis.frequencies_hz(0));
    EXPECT_GT(rigid.basis.k1_n_per_m, distributed.basis.k1_n_per_m);
    EXPECT_GT(rigid.basis.k1_footprint_mean_n_per_m, distributed.basis.k1_footprint_mean_n_per_m);
    EXPECT_NEAR(rigid.basis.k1_centre_point_n_per_m / distributed.basis.k1_centre_point_n_per_m,
                1.0, 1e-9);
    // Same mesh, six DOFs for the footprint's nodes.
    EXPECT_EQ(rigid.basis.nodes, distributed.basis.nodes);
    EXPECT_EQ(rigid.basis.dofs,
              distributed.basis.dofs - 3 * static_cast<Index>(rigid.tie->nodes.size()) + 6);
    // The attachment is part of the basis hash.
    EXPECT_NE(rigid.basis.content_hash, distributed.basis.content_hash);
}

// k1 as the study measured it (a load on the container, read at the top-face centre) against
// the two other readings. A load spread over the footprint bends the plate less at the centre
// than one on the small impact patch, and the footprint's mean sags less than its centre:
// centre point < k1 < footprint mean on a flexible footprint. A rigid one moves as a whole,
// so the centre (on the top face, over the tied bottom) reads nearly its translation.
TEST(RigidAttachment, K1ReadingsOrderAsTheirLoadsAndReadings) {
    const OfflineResult distributed =
        compute_modes(small_plate({"container.attachment=distributed"}));
    const OfflineResult rigid = compute_modes(small_plate({"container.attachment=rigid"}));
    const ModalBasis& d = distributed.basis;
    const ModalBasis& r = rigid.basis;
    std::printf("k1 distributed %.5g, footprint %.5g, centre point %.5g; rigid %.5g, %.5g N/m\n",
                d.k1_n_per_m, d.k1_footprint_mean_n_per_m, d.k1_centre_point_n_per_m, r.k1_n_per_m,
                r.k1_footprint_mean_n_per_m);
    EXPECT_LT(d.k1_centre_point_n_per_m, d.k1_n_per_m);
    EXPECT_LT(d.k1_n_per_m, d.k1_footprint_mean_n_per_m);
    EXPECT_NEAR(r.k1_n_per_m / r.k1_footprint_mean_n_per_m, 1.0, 0.01);
    EXPECT_GT(r.k1_n_per_m, d.k1_footprint_mean_n_per_m);
    // m1 follows the study's k1.
    EXPECT_NEAR(d.m1_kg, d.k1_n_per_m / std::pow(2.0 * pi * d.frequencies_hz(0), 2), 1e-15);
    // Without a container the load is on the impact patch: k1 is the centre-point reading.
    const OfflineResult bare =
        compute_modes(load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "plate_bare.toml",
                                {"mesh.nx=12", "mesh.ny=12", "modes.count=4",
                                 "damping.zeta_modes=[1, 4]", "modes.enrichment=none"}));
    EXPECT_EQ(bare.basis.k1_n_per_m, bare.basis.k1_centre_point_n_per_m);
}

// The box meshed with the plate (the physical reference) is stiffer than the distributing
// coupling, which leaves the footprint as flexible as bare PMMA, and softer than the rigid
// tie, which makes it infinitely stiff: f1 and k1 lie between theirs, on one plate mesh (the
// grid through the box's walls). The box's mass is the container's: the plate's own mass is
// unchanged.
TEST(RigidAttachment, MeshedBoxLiesBetweenTheDistributedAndTheRigidAttachment) {
    const OfflineResult distributed = compute_modes(
        small_plate({"mesh.conform_to_container=true", "container.attachment=distributed"}));
    const OfflineResult rigid = compute_modes(
        small_plate({"mesh.conform_to_container=true", "container.attachment=rigid"}));
    const OfflineResult meshed = compute_modes(small_plate({"container.attachment=meshed"}));
    const ModalBasis& d = distributed.basis;
    const ModalBasis& r = rigid.basis;
    const ModalBasis& m = meshed.basis;
    std::printf("f1 distributed %.3f, meshed %.3f, rigid %.3f Hz; k1 %.5g, %.5g, %.5g N/m\n",
                d.frequencies_hz(0), m.frequencies_hz(0), r.frequencies_hz(0), d.k1_n_per_m,
                m.k1_n_per_m, r.k1_n_per_m);
    EXPECT_GT(m.frequencies_hz(0), d.frequencies_hz(0));
    EXPECT_LT(m.frequencies_hz(0), r.frequencies_hz(0));
    EXPECT_GT(m.k1_n_per_m, d.k1_n_per_m);
    EXPECT_LT(m.k1_n_per_m, r.k1_n_per_m);
    EXPECT_NEAR(m.plate_mass_kg, d.plate_mass_kg, 1e-12 * d.plate_mass_kg);
    // The bare plate's reading is the same plate's whatever is bonded under it.
    EXPECT_NEAR(m.k1_centre_point_n_per_m / d.k1_centre_point_n_per_m, 1.0, 1e-9);
    EXPECT_NEAR(r.k1_centre_point_n_per_m / d.k1_centre_point_n_per_m, 1.0, 1e-9);
    EXPECT_GT(meshed.mesh.element_count(), distributed.mesh.element_count());
    EXPECT_NE(m.content_hash, d.content_hash);
}

}  // namespace
}  // namespace pdamp

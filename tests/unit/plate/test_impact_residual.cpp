// The impact residual makes the modal plate's impact patch move as the full model's does under
// a held impact force, undamped and damped, where the basis alone is far off; its kernel
// holds the static residual K^-1 - sum phi^2 / w^2 of the patch (from an independent solve);
// and the modal plate's ledger books the work on it as the truncated band's. An enrichment
// vector the coupling leaves out goes back to the residual: the patch moves as before.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/modal/sparse_cholesky.hpp"
#include "pdamp/plate/coupled_modes.hpp"
#include "pdamp/plate/full_plate.hpp"
#include "pdamp/plate/impact_residual_kernel.hpp"
#include "pdamp/plate/modal_plate.hpp"
#include "small_plate.hpp"

namespace pdamp {
namespace {

struct PatchErrors {
    Real with_residual = 0.0;  ///< max |u - u_full| / max |u_full| over the window
    Real without = 0.0;
};

/// A unit downward force held on the impact patch from rest, stepped at the full model's
/// impact step, over the residual's window: the modal plate with and without its residual
/// against the full plate.
PatchErrors held_force_errors(const CaseConfig& config, const PlateDamping& damping) {
    const OfflineResult offline = compute_modes(config);
    EXPECT_FALSE(offline.basis.impact_residual.empty());
    ModalBasis plain_basis = offline.basis;
    plain_basis.impact_residual = {};
    PlateSystem system = assemble_plate_system(config);
    const CouplingGeometry geometry = geometry_of(system, config);
    const Real dt = offline.basis.impact_residual.step_s;
    FullPlate full(std::move(system), damping.rayleigh, geometry, {.dt = dt, .substeps = 1});
    ModalPlate modal(offline.basis, damping, geometry);
    ModalPlate plain(plain_basis, damping, geometry);
    const auto steps = static_cast<int>(std::lround(offline.basis.impact_residual.window_s / dt));
    Real largest = 0.0, error = 0.0, plain_error = 0.0;
    for (int s = 0; s < steps; ++s) {
        full.advance(impact_load(-1.0), dt);
        modal.advance(impact_load(-1.0), dt);
        plain.advance(impact_load(-1.0), dt);
        const Real reference = full.kinematics().impact.displacement.z();
        largest = std::max(largest, std::abs(reference));
        error = std::max(error, std::abs(modal.kinematics().impact.displacement.z() - reference));
        plain_error =
            std::max(plain_error, std::abs(plain.kinematics().impact.displacement.z() - reference));
        // The sensor is at the patch's centre: it moves with the full model's too.
        EXPECT_NEAR(modal.sensors().center_displacement, full.sensors().center_displacement,
                    0.05 * largest)
            << "step " << s;
    }
    const PlateEnergy e = modal.energy();
    EXPECT_GT(e.truncated_band, 0.0);
    EXPECT_NEAR(e.input_work, e.kinetic + e.strain + e.dissipated_rayleigh + e.truncated_band,
                1e-12 * std::abs(e.input_work));
    return {error / largest, plain_error / largest};
}

TEST(ImpactResidual, PatchMovesAsTheFullModelsUndamped) {
    // Four eigenmodes and the static and Ritz vectors: the patch's response over the window is
    // mostly in the band above them.
    const PatchErrors errors = held_force_errors(small_plate({}), PlateDamping{});
    EXPECT_LT(errors.with_residual, 0.03);
    EXPECT_GT(errors.without, 5.0 * errors.with_residual);
}

TEST(ImpactResidual, PatchMovesAsTheFullModelsUnderRayleighDamping) {
    // The residual's oscillators take Rayleigh's ratio at their own frequencies: 1 % at modes 1
    // and 2 is tens of per cent in the band of the contact.
    const CaseConfig config = small_plate({});
    const OfflineResult offline = compute_modes(config);
    const PlateDamping damping = plate_damping(config, offline.basis);
    ASSERT_GT(damping.ratio(2.0 * 3.14159 * 2e4), 0.2);
    const PatchErrors errors = held_force_errors(config, damping);
    EXPECT_LT(errors.with_residual, 0.03);
    EXPECT_GT(errors.without, 5.0 * errors.with_residual);
}

TEST(ImpactResidual, KernelEndsOnThePatchsStaticResidual) {
    // Without enrichment the basis misses part of the patch's static compliance; the kernel's
    // taps sum to it: T K^-1 T^T - sum phi^2 / w^2 at the patch (K^-1 from its own solve).
    const CaseConfig config = small_plate({"modes.enrichment=none", "modes.impact_modes=0"});
    const OfflineResult offline = compute_modes(config);
    const ModalBasis& basis = offline.basis;
    const PlateSystem system = assemble_plate_system(config);
    SparseCholesky k(CholeskyOrdering::metis);
    k.compute(system.stiffness);
    const VecX load = VecX(system.io.impact.operator_matrix.row(2).transpose());
    const Real compliance = (system.io.impact.operator_matrix * k.solve(load))(2);
    Real modal = 0.0;
    for (Index i = 0; i < basis.mode_count(); ++i) {
        modal += basis.impact(2, i) * basis.impact(2, i) / basis.eigenvalues(i);
    }
    const ImpactResidualKernel kernel = make_impact_residual_kernel(basis, RayleighDamping{}, 2e-6);
    EXPECT_GT(compliance - modal, 0.01 * compliance);
    EXPECT_NEAR(kernel.displacement.sum(), compliance - modal, 1e-6 * compliance);
    EXPECT_NEAR(kernel.static_compliance, compliance - modal, 1e-6 * compliance);
    // At rest before the force and at rest long after it: no velocity left.
    EXPECT_NEAR(kernel.velocity.sum(), 0.0, 1e-9 * kernel.velocity.cwiseAbs().maxCoeff());
}

/// The vertical static compliance phi_z^2 / w^2 of basis vector i at the impact patch.
Real patch_compliance(const ModalBasis& basis, Index i) {
    return basis.impact(2, i) * basis.impact(2, i) / basis.eigenvalues(i);
}

TEST(ImpactResidual, AnEnrichmentVectorLeftOutGoesBackToTheResidual) {
    // The plate under the ball is the kept vectors plus the residual (coupled_modes.hpp): with
    // the enrichment vector that holds most of the patch's compliance left out, the patch moves
    // as with the whole basis under a held force, damped, to round-off.
    const CaseConfig config = small_plate({});
    const OfflineResult offline = compute_modes(config);
    const ModalBasis& basis = offline.basis;
    ASSERT_GT(basis.enrichment_count, 0);
    Index stiffest = basis.eigenmode_count();
    Real total = 0.0;
    for (Index i = 0; i < basis.mode_count(); ++i) {
        total += patch_compliance(basis, i);
        if (i >= basis.eigenmode_count() &&
            patch_compliance(basis, i) > patch_compliance(basis, stiffest)) {
            stiffest = i;
        }
    }
    ASSERT_GT(patch_compliance(basis, stiffest), 1e-3 * total) << "the test could not fail";
    CoupledModes band;
    for (Index i = 0; i < basis.mode_count(); ++i) {
        (i == stiffest ? band.left_out : band.kept).push_back(i);
    }
    const ModalBasis coupled = coupled_basis(basis, band);
    ASSERT_EQ(coupled.enrichment_count, basis.enrichment_count - 1);

    const PlateSystem system = assemble_plate_system(config);
    const CouplingGeometry geometry = geometry_of(system, config);
    const PlateDamping damping = plate_damping(config, basis);
    ModalPlate whole(basis, damping, geometry);
    ModalPlate kept(coupled, damping, geometry);
    const Real dt = basis.impact_residual.step_s;
    const auto steps = static_cast<int>(std::lround(basis.impact_residual.window_s / dt));
    Real largest = 0.0, difference = 0.0;
    for (int s = 0; s < steps; ++s) {
        whole.advance(impact_load(-1.0), dt);
        kept.advance(impact_load(-1.0), dt);
        const Real reference = whole.kinematics().impact.displacement.z();
        largest = std::max(largest, std::abs(reference));
        difference =
            std::max(difference, std::abs(kept.kinematics().impact.displacement.z() - reference));
    }
    EXPECT_LT(difference, 1e-9 * largest);

    // So the run reports it as not lost; a left-out eigenmode is.
    const CoupledModes fast =
        coupled_modes(basis, 0.0, 1.0 / std::sqrt(basis.eigenvalues.minCoeff()));
    Real lost = 0.0;
    for (const Index i : fast.left_out) {
        lost += i < basis.eigenmode_count() ? patch_compliance(basis, i) : 0.0;
    }
    ASSERT_GT(fast.left_out.size(), 1u);
    EXPECT_NEAR(fast.static_compliance_share, lost / total, 1e-12);
}

}  // namespace
}  // namespace pdamp

// The enriched basis: the residual flexibility makes the reduced static response at
// the coupling patches that of the full model for any mode count, and the appended vectors
// keep the basis M-orthonormal and K-diagonal, so the modal plate works unchanged.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/interface_operators.hpp"
#include "pdamp/modal/basis_enrichment.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/modal/plate_interface.hpp"
#include "pdamp/modal/sparse_cholesky.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// The small plate with the enrichment alone: without the impact's modes and residual (their
/// own tests, test_impact_residual.cpp).
CaseConfig small_plate(const std::vector<std::string>& overrides = {}) {
    std::vector<std::string> all{"modes.impact_modes=0", "modes.impact_residual=false"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    return load_case(fs::path(PDAMP_SOURCE_DIR) / "tests" / "data" / "modal_small_plate.toml", all);
}

/// The small plate's full model: K, M (with the container) and T (container 6 rows, impact 3).
struct FullModel {
    SpMat k, m, t;
};

FullModel full_model(const CaseConfig& config) {
    const OfflineResult geometry = compute_modes(config);  // the mesh and DOFs it used
    PlateMatrices km = assemble_stiffness_and_mass(geometry.mesh, geometry.material, geometry.dofs);
    const PlateInterface io = make_plate_interface(geometry.mesh, geometry.dofs, config);
    km.mass = add_rigid_body_mass(
        km.mass, io.container->operator_matrix,
        rigid_body_mass_matrix(*io.container_body, io.container->reference_point));
    FullModel full;
    full.k = km.stiffness;
    full.m = km.mass;
    const SpMat& c = io.container->operator_matrix;
    const SpMat& i = io.impact.operator_matrix;
    MatX t(9, c.cols());
    t.topRows(6) = MatX(c);
    t.bottomRows(3) = MatX(i);
    full.t = t.sparseView();
    return full;
}

/// T K^-1 T^T: the patches' exact static flexibility.
MatX exact_flexibility(const FullModel& full) {
    SparseCholesky chol;
    chol.compute(full.k);
    return MatX(full.t) * chol.solve_many(MatX(full.t.transpose()));
}

/// T Phi W^-2 Phi^T T^T from the basis's coupling blocks: what the modal plate's static state
/// (q = f / w^2) gives at the patches.
MatX reduced_flexibility(const ModalBasis& basis) {
    MatX tp(9, basis.mode_count());
    tp.topRows(6) = basis.container;
    tp.bottomRows(3) = basis.impact;
    return tp * basis.eigenvalues.cwiseInverse().asDiagonal() * tp.transpose();
}

Real relative_difference(const MatX& a, const MatX& b) {
    return (a - b).norm() / b.norm();
}

TEST(BasisEnrichment, ResidualFlexibilityGivesTheExactStaticResponseAtThePatches) {
    const CaseConfig base = small_plate();
    const FullModel full = full_model(base);
    const MatX exact = exact_flexibility(full);
    for (const int count : {2, 4, 12}) {
        const std::string modes = "modes.count=" + std::to_string(count);
        const ModalBasis plain = compute_modes(small_plate({modes, "modes.enrichment=none"})).basis;
        const ModalBasis enriched =
            compute_modes(small_plate({modes, "modes.enrichment=residual_flexibility"})).basis;
        EXPECT_EQ(enriched.eigenmode_count(), count);
        EXPECT_EQ(enriched.enrichment_count, 9);
        // Truncation leaves out the local flexibility under the patches (measured: 3 % of
        // T K^-1 T^T with 12 modes, 6 % of the impact patch's own with 2).
        EXPECT_GT(relative_difference(reduced_flexibility(plain), exact), 0.01) << count;
        EXPECT_LT(relative_difference(reduced_flexibility(enriched), exact), 1e-9) << count;
        // The impact patch's own vertical flexibility, entry by entry.
        EXPECT_NEAR(reduced_flexibility(enriched)(8, 8) / exact(8, 8), 1.0, 1e-9) << count;
        EXPECT_LT(reduced_flexibility(plain)(8, 8) / exact(8, 8), 0.99) << count;
        // k1 is read from the same solve with and without enrichment.
        EXPECT_NEAR(enriched.k1_n_per_m / plain.k1_n_per_m, 1.0, 1e-12);
    }
}

TEST(BasisEnrichment, RitzBlocksKeepTheStaticResponseAndAddVectors) {
    const FullModel full = full_model(small_plate());
    const MatX exact = exact_flexibility(full);
    const ModalBasis ritz =
        compute_modes(small_plate({"modes.enrichment=ritz", "modes.ritz_blocks=3"})).basis;
    // 9 static vectors, then one a block: the impact's normal load continues the sequence.
    EXPECT_EQ(ritz.enrichment_count, 9 + 2);
    EXPECT_LT(relative_difference(reduced_flexibility(ritz), exact), 1e-9);
}

TEST(BasisEnrichment, AugmentedBasisIsMOrthonormalAndKDiagonalWithAscendingValues) {
    OfflineOptions options;
    options.full_modes_in_basis = true;
    for (const char* kind : {"modes.enrichment=residual_flexibility", "modes.enrichment=ritz"}) {
        const CaseConfig config = small_plate({"modes.count=6", kind});
        const ModalBasis basis = compute_modes(config, options).basis;
        const FullModel full = full_model(config);
        const MatX& v = basis.full;
        const MatX mass = v.transpose() * (full.m * v);
        EXPECT_LT((mass - MatX::Identity(v.cols(), v.cols())).cwiseAbs().maxCoeff(), 1e-9) << kind;
        // K-diagonal relative to sqrt(w_i^2 w_j^2), and the diagonal is the stored w^2.
        const MatX stiffness = v.transpose() * (full.k * v);
        const VecX scale = basis.eigenvalues.cwiseSqrt();
        const MatX relative =
            scale.cwiseInverse().asDiagonal() * stiffness * scale.cwiseInverse().asDiagonal();
        EXPECT_LT((relative - MatX::Identity(v.cols(), v.cols())).cwiseAbs().maxCoeff(), 1e-6)
            << kind;
        for (Index i = 1; i < basis.mode_count(); ++i) {
            EXPECT_GE(basis.eigenvalues(i), basis.eigenvalues(i - 1) * (1.0 - 1e-9)) << kind;
        }
        // The coupling blocks are the patches' operators on those vectors.
        EXPECT_EQ(basis.impact.cols(), basis.mode_count());
    }
}

TEST(BasisEnrichment, VectorsAlreadyInTheSpanAreDroppedNotDivided) {
    const CaseConfig config = small_plate({"modes.count=6", "modes.enrichment=none"});
    const FullModel full = full_model(config);
    OfflineOptions options;
    options.full_modes_in_basis = true;
    const ModalBasis basis = compute_modes(config, options).basis;
    const MatX phi = basis.full;
    SparseCholesky chol;
    chol.compute(full.k);
    const StaticSolver solve = [&](const MatX& f) { return chol.solve_many(f); };
    // Loads K phi_1 and K phi_3 have the static responses phi_1, phi_3 (in the span); the
    // impact load twice is one new direction; a zero load is none.
    MatX loads(phi.rows(), 5);
    loads.col(0) = full.k * phi.col(0);
    loads.col(1) = full.k * phi.col(2);
    loads.col(2) = MatX(full.t.transpose()).col(8);
    loads.col(3) = 2.0 * loads.col(2);
    loads.col(4).setZero();
    EnrichmentOptions enrichment;
    enrichment.kind = ModeEnrichment::residual_flexibility;
    const Enrichment extra = enrich_basis(full.k, full.m, phi, loads, solve, enrichment);
    EXPECT_EQ(extra.candidates, 5);
    EXPECT_EQ(extra.dropped, 4);
    ASSERT_EQ(extra.vectors.cols(), 1);
    EXPECT_TRUE(extra.vectors.allFinite());
    EXPECT_GE(extra.smallest_kept_fraction, enrichment.drop_tolerance);
    EXPECT_NEAR((extra.vectors.transpose() * (full.m * extra.vectors))(0, 0), 1.0, 1e-12);
    EXPECT_LT((phi.transpose() * (full.m * extra.vectors)).cwiseAbs().maxCoeff(), 1e-10);
    // Nothing new at all: no vectors, no error.
    const Enrichment none = enrich_basis(full.k, full.m, phi, loads.leftCols(2), solve, enrichment);
    EXPECT_EQ(none.vectors.cols(), 0);
    EXPECT_EQ(none.dropped, 2);
}

TEST(BasisEnrichment, ConfigKeyIsCheckedAndHashed) {
    const OfflineOptions options;
    const std::string plain = basis_hash_key(small_plate({"modes.enrichment=none"}), options);
    EXPECT_NE(plain.find("modes.enrichment=none"), std::string::npos);
    const std::string flexible =
        basis_hash_key(small_plate({"modes.enrichment=residual_flexibility"}), options);
    const std::string ritz2 =
        basis_hash_key(small_plate({"modes.enrichment=ritz", "modes.ritz_blocks=2"}), options);
    const std::string ritz3 =
        basis_hash_key(small_plate({"modes.enrichment=ritz", "modes.ritz_blocks=3"}), options);
    EXPECT_NE(plain, flexible);
    EXPECT_NE(flexible, ritz2);
    EXPECT_NE(ritz2, ritz3);
    EXPECT_THROW((void)small_plate({"modes.enrichment=static"}), InputError);
    EXPECT_NO_THROW(
        (void)small_plate({"modes.enrichment=none", "modes.ritz_blocks=2"}));  // without ritz
    EXPECT_THROW((void)small_plate({"modes.enrichment=ritz", "modes.ritz_blocks=0"}), InputError);
    // The default (from the basis study): ritz, 7 blocks, written back resolved.
    const CaseConfig resolved = small_plate();
    EXPECT_EQ(resolved.modes.enrichment, ModeEnrichment::ritz);
    EXPECT_NE(resolved.resolved_toml.find("enrichment = \"ritz\""), std::string::npos);
    EXPECT_NE(resolved.resolved_toml.find("ritz_blocks = 7"), std::string::npos);
}

}  // namespace
}  // namespace pdamp

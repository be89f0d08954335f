#include "pdamp/plate/coupled_modes.hpp"

#include <cmath>

#include "pdamp/core/constants.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/hertz.hpp"
#include "pdamp/dem/time_step.hpp"

namespace pdamp {

Real impact_contact_stiffness(const CaseConfig& config) {
    if (!config.impactor.enabled) {
        return 0.0;
    }
    const MaterialTable& materials = config.materials;
    const Material& ball = materials.material(config.impactor.material);
    const Material& plate = materials.material(config.plate.material);
    const HertzPair pair =
        hertz_pair(sphere_body(ball, config.impactor.diameter / 2.0), wall_body(plate),
                   materials.pair(ball.name, plate.name).restitution);
    // The stiffest the contact gets: at the largest overlap of an elastic impact at the drop's
    // speed on a rigid plate (the plate's give only lowers it).
    const Real speed = std::sqrt(2.0 * standard_gravity * config.impactor.drop_height);
    const Real overlap = hertz_max_overlap(pair.effective_mass, pair.effective_radius,
                                           pair.effective_modulus, speed);
    return 1.5 * hertz_stiffness(pair.effective_modulus, pair.effective_radius) *
           std::sqrt(overlap);
}

CoupledModes coupled_modes(const ModalBasis& basis, Real contact_stiffness_n_per_m, Real dt,
                           Real rate_limit) {
    CoupledModes band;
    const Index n = basis.mode_count();
    band.coupling_rate.resize(n);
    Real compliance = 0.0, left_out_compliance = 0.0;
    // An enrichment vector left out goes back to the impact residual, which the plate builds
    // against the vectors it keeps (impact_residual_kernel.hpp): only eigenmodes are lost.
    const bool residual = !basis.impact_residual.empty();
    for (Index i = 0; i < n; ++i) {
        const Real participation = basis.impact.col(i).squaredNorm();
        band.coupling_rate(i) =
            dt * std::sqrt(basis.eigenvalues(i) + contact_stiffness_n_per_m * participation);
        const Real share = basis.impact(2, i) * basis.impact(2, i) / basis.eigenvalues(i);
        compliance += share;
        if (band.coupling_rate(i) > rate_limit) {
            band.left_out.push_back(i);
            left_out_compliance += residual && i >= basis.eigenmode_count() ? 0.0 : share;
        } else {
            band.kept.push_back(i);
        }
    }
    band.static_compliance_share = compliance > 0.0 ? left_out_compliance / compliance : 0.0;
    return band;
}

ModalBasis coupled_basis(const ModalBasis& basis, const CoupledModes& band) {
    if (band.left_out.empty()) {
        return basis;
    }
    const auto pick = [&](const MatX& block) {
        if (block.cols() != basis.mode_count()) {
            return MatX(block);  // an absent block (no container, no full vectors)
        }
        MatX kept(block.rows(), static_cast<Index>(band.kept.size()));
        for (std::size_t j = 0; j < band.kept.size(); ++j) {
            kept.col(static_cast<Index>(j)) = block.col(band.kept[j]);
        }
        return kept;
    };
    const auto pick_entries = [&](const VecX& values) {
        if (values.size() != basis.mode_count()) {
            return VecX(values);
        }
        VecX kept(static_cast<Index>(band.kept.size()));
        for (std::size_t j = 0; j < band.kept.size(); ++j) {
            kept(static_cast<Index>(j)) = values(band.kept[j]);
        }
        return kept;
    };
    ModalBasis subset = basis;
    subset.eigenvalues = pick_entries(basis.eigenvalues);
    subset.frequencies_hz = pick_entries(basis.frequencies_hz);
    subset.modal_mass_center_kg = pick_entries(basis.modal_mass_center_kg);
    subset.container = pick(basis.container);
    subset.impact = pick(basis.impact);
    subset.sensor = pick(basis.sensor);
    subset.full = pick(basis.full);
    Index enrichment_kept = 0;
    for (const Index i : band.kept) {
        enrichment_kept += i >= basis.eigenmode_count() ? 1 : 0;
    }
    subset.enrichment_count = enrichment_kept;
    return subset;
}

}  // namespace pdamp

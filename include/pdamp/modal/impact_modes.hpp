#pragma once
// The plate's modes that the impact excites, up to a few kHz, from a Lanczos sequence on the
// impact patch's normal load: what the centre displacement of an undamped plate rings with
// for milliseconds after the ball has left, which a basis of the lowest 15 modes (three of
// them symmetric about the centre, all below 0.75 kHz) does not hold.
//
// The sequence is shift-invert Lanczos in the M inner product from the static response,
//     x_1 = K^-1 t,   x_{k+1} = (K - sigma M)^-1 M x_k,   t = T_impact,z^T,
// each vector M-orthogonalised against the eigenmodes and the vectors before it (twice,
// classical Gram-Schmidt twice is enough: Giraud, Langou & Rozloznik 2005), then a
// Rayleigh-Ritz on their span. The sequence stays in the part of the spectrum the load
// reaches (a centred load on a symmetric plate: the doubly symmetric modes alone), and its
// Ritz pairs converge from the bottom of that part up: only those whose relative residual
// ||K z - w^2 M z|| / ||K z|| is below `residual_tolerance` are kept, as modes (they ring at
// their eigenfrequencies); the unconverged top of the sequence, a few vectors lumping the
// band above, is dropped (it would ring where the plate has no mode; the band above is the
// impact residual's, impact_residual.hpp).
//
//     const ImpactModes modes = impact_modes(k, m, eigenmodes, load, solve, {.steps = 40});

#include <functional>

#include "pdamp/core/types.hpp"

namespace pdamp {

struct ImpactModesOptions {
    int steps = 40;                  ///< Lanczos vectors
    Real residual_tolerance = 1e-3;  ///< of a kept Ritz pair
    Real drop_tolerance = 1e-6;      ///< a new direction keeping less of its M-norm is in the span
};

struct ImpactModes {
    VecX eigenvalues;  ///< w^2 of the kept Ritz pairs, ascending
    MatX vectors;      ///< free DOFs x kept, M-orthonormal, M- and K-orthogonal to the eigenmodes
    VecX residuals;    ///< their relative residuals
    int offered = 0;   ///< Lanczos vectors made (before dropping the unconverged pairs)
};

/// x = (K - sigma M)^-1 b, the eigensolver's shifted factorisation (the first vector is K^-1 t
/// exactly, solved apart).
using ShiftedSolve = std::function<VecX(const VecX&)>;

/// The impact's modes for `load` (free DOFs) against the M-orthonormal eigenmodes: `statics`
/// is K^-1 load. K, M: symmetric, both triangles stored.
[[nodiscard]] ImpactModes impact_modes(const SpMat& k, const SpMat& m, const MatX& eigenmodes,
                                       const VecX& statics, const ShiftedSolve& solve,
                                       const ImpactModesOptions& options);

}  // namespace pdamp

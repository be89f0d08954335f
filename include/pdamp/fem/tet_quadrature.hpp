#pragma once
// Quadrature rules on the reference tetrahedron {xi, eta, zeta >= 0, xi + eta + zeta <= 1}
// (volume 1/6; the weights sum to 1/6).
//
// tet_rule_degree2: 4 points (Hammer, Marlowe & Stroud 1956), exact for polynomials of degree
//   2: the stiffness integrand B^T D B of a straight-sided TET10 (B linear).
// tet_rule_degree5: 14 points, all weights positive (Walkington 2000, "Quadrature on
//   simplices of arbitrary dimension", the degree-5 rule; also Jaskowiec & Sukumar 2020),
//   exact for degree 5, so for the degree-4 consistent mass integrand N^T N. Chosen over
//   Keast's 11-point degree-4 rule, whose negative centroid weight is harmless for M but makes
//   any lumped or diagonal use of the rule indefinite.

#include <array>

#include "pdamp/core/types.hpp"

namespace pdamp {

template <std::size_t N>
struct TetRule {
    static constexpr std::size_t size = N;
    std::array<Vec3, N> points;  ///< (xi, eta, zeta)
    std::array<Real, N> weights;
    int degree = 0;  ///< highest total degree integrated exactly
};

[[nodiscard]] const TetRule<4>& tet_rule_degree2();
[[nodiscard]] const TetRule<14>& tet_rule_degree5();

}  // namespace pdamp

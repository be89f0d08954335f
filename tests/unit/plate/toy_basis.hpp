#pragma once
// A hand-made modal basis for the plate models' tests.

#include <vector>

#include "pdamp/core/constants.hpp"
#include "pdamp/modal/modal_basis.hpp"

namespace pdamp {

/// A basis of independent modes, each moving the impact patch and the sensor vertically by
/// its unit coordinate, and the container patch by the given 6-vector.
inline ModalBasis toy_basis(const std::vector<Real>& frequencies_hz,
                            const Vec6& container_shape = Vec6::Zero()) {
    ModalBasis basis;
    const auto n = static_cast<Index>(frequencies_hz.size());
    basis.eigenvalues.resize(n);
    basis.frequencies_hz.resize(n);
    basis.impact = MatX::Zero(3, n);
    basis.sensor = MatX::Zero(3, n);
    basis.container = MatX::Zero(6, n);
    for (Index i = 0; i < n; ++i) {
        const Real omega = 2.0 * pi * frequencies_hz[static_cast<std::size_t>(i)];
        basis.eigenvalues(i) = omega * omega;
        basis.frequencies_hz(i) = frequencies_hz[static_cast<std::size_t>(i)];
        basis.impact(2, i) = 1.0;
        basis.sensor(2, i) = 1.0;
        basis.container.col(i) = container_shape;
    }
    return basis;
}

}  // namespace pdamp

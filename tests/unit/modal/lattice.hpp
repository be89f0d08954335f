#pragma once
// Test problems with known eigenvalues: the linear finite-element bar (fixed-fixed, n interior
// nodes, unit spacing, stiffness k, consistent mass m: K = k tridiag(-1, 2, -1),
// M = m / 6 tridiag(1, 4, 1)), whose modes are the sines sin(j i pi / (n + 1)) with
// w_j^2 = (6 k / m) (1 - cos t_j) / (2 + cos t_j), t_j = j pi / (n + 1); and the bilinear
// square membrane K2 = K (x) M + M (x) K, M2 = M (x) M, whose eigenvalues are w_i^2 + w_j^2,
// with the pairs (i, j), (j, i) repeated exactly.

#include <vector>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp::test {

inline SpMat tridiagonal(int n, Real diagonal, Real off) {
    std::vector<Triplet> entries;
    for (int i = 0; i < n; ++i) {
        entries.emplace_back(i, i, diagonal);
        if (i + 1 < n) {
            entries.emplace_back(i, i + 1, off);
            entries.emplace_back(i + 1, i, off);
        }
    }
    SpMat a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    return a;
}

struct Bar {
    int n;
    Real k, m;
    [[nodiscard]] SpMat stiffness() const { return tridiagonal(n, 2.0 * k, -k); }
    [[nodiscard]] SpMat mass() const { return tridiagonal(n, 4.0 * m / 6.0, m / 6.0); }
    /// w_j^2 of mode j (1-based).
    [[nodiscard]] Real eigenvalue(int j) const {
        const Real t = j * pi / (n + 1);
        return 6.0 * k / m * (1.0 - std::cos(t)) / (2.0 + std::cos(t));
    }
    /// Mode j (1-based), not normalised.
    [[nodiscard]] VecX mode(int j) const {
        VecX phi(n);
        for (int i = 0; i < n; ++i) {
            phi(i) = std::sin(j * (i + 1) * pi / (n + 1));
        }
        return phi;
    }
};

inline SpMat kron(const SpMat& a, const SpMat& b) {
    std::vector<Triplet> entries;
    for (int ja = 0; ja < a.outerSize(); ++ja) {
        for (SpMat::InnerIterator ea(a, ja); ea; ++ea) {
            for (int jb = 0; jb < b.outerSize(); ++jb) {
                for (SpMat::InnerIterator eb(b, jb); eb; ++eb) {
                    entries.emplace_back(static_cast<int>(ea.row() * b.rows() + eb.row()),
                                         static_cast<int>(ea.col() * b.cols() + eb.col()),
                                         ea.value() * eb.value());
                }
            }
        }
    }
    SpMat c(a.rows() * b.rows(), a.cols() * b.cols());
    c.setFromTriplets(entries.begin(), entries.end());
    return c;
}

struct Membrane {
    Bar bar;
    [[nodiscard]] SpMat stiffness() const {
        const SpMat k = bar.stiffness(), m = bar.mass();
        SpMat sum = kron(k, m) + kron(m, k);
        sum.makeCompressed();
        return sum;
    }
    [[nodiscard]] SpMat mass() const {
        SpMat mm = kron(bar.mass(), bar.mass());
        mm.makeCompressed();
        return mm;
    }
    /// Mode (i, j) (1-based), not normalised.
    [[nodiscard]] VecX mode(int i, int j) const {
        const VecX a = bar.mode(i), b = bar.mode(j);
        VecX phi(a.size() * b.size());
        for (Index p = 0; p < a.size(); ++p) {
            phi.segment(p * b.size(), b.size()) = a(p) * b;
        }
        return phi;
    }
};

}  // namespace pdamp::test

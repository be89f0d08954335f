#include <map>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fem_test_meshes.hpp"
#include "pdamp/fem/tet10_element.hpp"
#include "pdamp/fem/tet10_geometry.hpp"
#include "pdamp/fem/tet10_shape.hpp"
#include "pdamp/fem/tet_quadrature.hpp"
#include "pdamp/mesh/topology.hpp"

namespace pdamp {
namespace {

Real factorial(int n) {
    return n <= 1 ? 1.0 : n * factorial(n - 1);
}

// int_ref xi^a eta^b zeta^c = a! b! c! / (a + b + c + 3)!
Real exact_monomial(int a, int b, int c) {
    return factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + 3);
}

template <std::size_t N>
Real integrate_monomial(const TetRule<N>& rule, int a, int b, int c) {
    Real sum = 0.0;
    for (std::size_t q = 0; q < N; ++q) {
        const Vec3& p = rule.points[q];
        sum += rule.weights[q] * std::pow(p.x(), a) * std::pow(p.y(), b) * std::pow(p.z(), c);
    }
    return sum;
}

template <std::size_t N>
void expect_exact_to_degree(const TetRule<N>& rule) {
    Real worst_beyond = 0.0;
    for (int a = 0; a <= rule.degree + 1; ++a) {
        for (int b = 0; a + b <= rule.degree + 1; ++b) {
            for (int c = 0; a + b + c <= rule.degree + 1; ++c) {
                const Real error =
                    std::abs(integrate_monomial(rule, a, b, c) - exact_monomial(a, b, c)) /
                    exact_monomial(a, b, c);
                if (a + b + c <= rule.degree) {
                    EXPECT_LT(error, 1e-14) << a << " " << b << " " << c;
                } else {
                    worst_beyond = std::max(worst_beyond, error);
                }
            }
        }
    }
    EXPECT_GT(worst_beyond, 1e-6) << "the rule is exact beyond its stated degree";
}

TEST(TetQuadrature, ExactToTheStatedDegree) {
    expect_exact_to_degree(tet_rule_degree2());
    expect_exact_to_degree(tet_rule_degree5());
    for (const Real w : tet_rule_degree5().weights) {
        EXPECT_GT(w, 0.0);
    }
}

const std::array<Vec3, 10> node_points{
    Vec3(0, 0, 0),     Vec3(1, 0, 0),   Vec3(0, 1, 0),   Vec3(0, 0, 1),     Vec3(0.5, 0, 0),
    Vec3(0.5, 0.5, 0), Vec3(0, 0.5, 0), Vec3(0, 0, 0.5), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};

TEST(Tet10Shape, KroneckerPartitionOfUnityAndGradients) {
    for (int b = 0; b < 10; ++b) {
        const Tet10Values n = tet10_shape(node_points[static_cast<std::size_t>(b)]);
        for (int a = 0; a < 10; ++a) {
            EXPECT_NEAR(n[a], a == b ? 1.0 : 0.0, 1e-15);
        }
    }
    const Vec3 xi(0.17, 0.23, 0.31);
    EXPECT_NEAR(tet10_shape(xi).sum(), 1.0, 1e-15);
    const Tet10Gradients g = tet10_shape_gradients(xi);
    EXPECT_LT(g.colwise().sum().norm(), 1e-14);
    const Real h = 1e-6;
    for (int d = 0; d < 3; ++d) {
        Vec3 step = Vec3::Zero();
        step[d] = h;
        const Tet10Values fd = (tet10_shape(xi + step) - tet10_shape(xi - step)) / (2 * h);
        EXPECT_LT((fd - g.col(d)).norm(), 1e-9);
    }
}

// A general straight-sided element (positive orientation).
Tet10Coordinates sample_element() {
    Tet10Coordinates x;
    x.leftCols<4>() << 0.1, 1.2, 0.2, 0.3, 0.0, 0.1, 0.9, 0.2, -0.1, 0.0, 0.2, 1.1;
    for (int m = 0; m < 6; ++m) {
        x.col(4 + m) = 0.5 * (x.col(tet10_edges[m][0]) + x.col(tet10_edges[m][1]));
    }
    return x;
}

TEST(Tet10Element, StiffnessAndMassSymmetric) {
    const Tet10Coordinates x = sample_element();
    const Tet10Matrix k = tet10_stiffness(x, testing::acrylic_like);
    const Tet10Matrix m = tet10_mass(x, 1190.0);
    EXPECT_LT((k - k.transpose()).norm(), 1e-14 * k.norm());
    EXPECT_LT((m - m.transpose()).norm(), 1e-14 * m.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Tet10Matrix>(m).eigenvalues().minCoeff(), 0.0);
}

// Six zero-energy modes, the rigid ones, and no others.
TEST(Tet10Element, NullSpaceIsTheSixRigidModes) {
    const Tet10Coordinates x = sample_element();
    const Tet10Matrix k = tet10_stiffness(x, testing::acrylic_like);
    const MatX r = testing::rigid_modes(x);
    EXPECT_LT((k * r).norm(), 1e-12 * k.norm() * r.norm());
    const VecX eig = Eigen::SelfAdjointEigenSolver<Tet10Matrix>(k).eigenvalues();
    EXPECT_LT(std::abs(eig[5]), 1e-12 * eig[29]);
    EXPECT_GT(eig[6], 1e-3 * eig[29]);
}

// Patch test on one element: a linear displacement field has constant strain, strain energy
// V eps^T D eps / 2, and K u equals the consistent nodal loads of the constant traction
// sigma n on the faces (0 at vertices, A sigma n / 3 at mid-edge nodes).
TEST(Tet10Element, PatchTestConstantStrain) {
    const Tet10Coordinates x = sample_element();
    Mat3 grad;
    grad << 1e-3, 2e-4, -3e-4, 5e-4, -2e-3, 1e-4, -4e-4, 3e-4, 1.5e-3;
    const Vec3 shift(0.01, -0.02, 0.03);
    Tet10Vector u;
    for (int a = 0; a < 10; ++a) {
        u.segment<3>(3 * a) = grad * x.col(a) + shift;
    }
    const Mat3 strain = 0.5 * (grad + grad.transpose());
    Vec6 eps;
    eps << strain(0, 0), strain(1, 1), strain(2, 2), 2 * strain(1, 2), 2 * strain(0, 2),
        2 * strain(0, 1);
    const Mat6 d = isotropic_elasticity(testing::acrylic_like);
    const Vec6 s = d * eps;
    Mat3 sigma;
    sigma << s[0], s[5], s[4], s[5], s[1], s[3], s[4], s[3], s[2];
    const Real volume = vertex_volume(x);
    const Tet10Matrix k = tet10_stiffness(x, testing::acrylic_like);
    const Real energy = 0.5 * u.dot(k * u);
    EXPECT_NEAR(energy, 0.5 * volume * eps.dot(d * eps), 1e-12 * energy);

    Tet10Vector f = Tet10Vector::Zero();
    for (const auto& face : tet10_faces) {
        const Vec3 area_normal =
            0.5 * (x.col(face[1]) - x.col(face[0])).cross(x.col(face[2]) - x.col(face[0]));
        for (int k2 = 3; k2 < 6; ++k2) {
            f.segment<3>(3 * face[static_cast<std::size_t>(k2)]) += sigma * area_normal / 3.0;
        }
    }
    EXPECT_LT((k * u - f).norm(), 1e-12 * f.norm());
}

// The exact consistent mass of a straight-sided TET10 from int L0^a L1^b L2^c L3^d dV =
// 6 V a! b! c! d! / (a + b + c + d + 3)!, independent of any quadrature rule.
TEST(Tet10Element, MassMatchesExactIntegration) {
    using Poly = std::map<std::array<int, 4>, Real>;
    std::array<Poly, 10> n;
    for (int i = 0; i < 4; ++i) {
        std::array<int, 4> sq{}, lin{};
        sq[static_cast<std::size_t>(i)] = 2;
        lin[static_cast<std::size_t>(i)] = 1;
        n[static_cast<std::size_t>(i)] = {{sq, 2.0}, {lin, -1.0}};
    }
    for (int m = 0; m < 6; ++m) {
        std::array<int, 4> e{};
        e[static_cast<std::size_t>(tet10_edges[m][0])] = 1;
        e[static_cast<std::size_t>(tet10_edges[m][1])] = 1;
        n[static_cast<std::size_t>(4 + m)] = {{e, 4.0}};
    }
    const Tet10Coordinates x = sample_element();
    const Real rho = 1190.0;
    const Real volume = vertex_volume(x);
    const Tet10Matrix m = tet10_mass(x, rho);
    Real worst = 0.0;
    for (std::size_t a = 0; a < 10; ++a) {
        for (std::size_t b = 0; b < 10; ++b) {
            Real exact = 0.0;
            for (const auto& [ea, ca] : n[a]) {
                for (const auto& [eb, cb] : n[b]) {
                    Real term = ca * cb * 6.0 * volume;
                    int total = 0;
                    for (std::size_t i = 0; i < 4; ++i) {
                        term *= factorial(ea[i] + eb[i]);
                        total += ea[i] + eb[i];
                    }
                    exact += term / factorial(total + 3);
                }
            }
            worst = std::max(
                worst, std::abs(m(3 * static_cast<int>(a), 3 * static_cast<int>(b)) - rho * exact));
        }
    }
    EXPECT_LT(worst, 1e-14 * rho * volume);
    Tet10Vector ux = Tet10Vector::Zero();
    for (int a = 0; a < 10; ++a) {
        ux[3 * a] = 1.0;
    }
    EXPECT_NEAR(ux.dot(m * ux), rho * volume, 1e-13 * rho * volume);
}

TEST(Tet10Element, BodyForceShares) {
    const Tet10Coordinates x = sample_element();
    const Real rho = 2.0;
    const Vec3 g(0.0, 0.0, -9.81);
    const Tet10Vector f = tet10_body_force(x, rho, g);
    const Real weight = rho * vertex_volume(x) * 9.81;
    for (int a = 0; a < 10; ++a) {
        EXPECT_NEAR(f[3 * a + 2], (a < 4 ? 1.0 / 20.0 : -1.0 / 5.0) * weight, 1e-14 * weight);
        EXPECT_EQ(f[3 * a], 0.0);
    }
}

TEST(Tet10Geometry, VolumeAndJacobianChecks) {
    Tet10Coordinates x = sample_element();
    EXPECT_NEAR(tet10_volume(x), vertex_volume(x), 1e-15);
    EXPECT_NEAR(min_jacobian_ratio(x), 1.0, 1e-12);
    // A mid-edge node moved past the quarter point of its edge makes det J <= 0 at the vertex.
    x.col(4) = x.col(0) + 0.2 * (x.col(1) - x.col(0));
    EXPECT_LT(min_jacobian_ratio(x), 0.0);
    // Vertices 1 and 2 swapped (with their edges): reversed orientation reads -1.
    Tet10Coordinates y = sample_element();
    y.col(1).swap(y.col(2));
    y.col(4).swap(y.col(6));
    y.col(8).swap(y.col(9));
    EXPECT_NEAR(min_jacobian_ratio(y), -1.0, 1e-12);
    // A slightly curved edge: the isoparametric volume differs from the vertex volume (by
    // delta . (A n)_faces / 3), the Jacobian stays positive.
    Tet10Coordinates z = sample_element();
    z.col(4) += Vec3(0.0, -0.02, 0.0);
    EXPECT_GT(min_jacobian_ratio(z), 0.5);
    EXPECT_GT(std::abs(tet10_volume(z) - vertex_volume(z)), 1e-5);
}

}  // namespace
}  // namespace pdamp

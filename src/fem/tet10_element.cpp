#include "pdamp/fem/tet10_element.hpp"

#include <Eigen/Dense>

#include "pdamp/fem/tet10_shape.hpp"
#include "pdamp/fem/tet_quadrature.hpp"

namespace pdamp {
namespace {

using Mat3x10 = Eigen::Matrix<Real, 3, 10>;

// Jacobian J = dx/dxi = x * dN/dxi at a point; returns det J and fills the physical gradients
// dN/dx (3 x 10) = J^-T dN/dxi^T.
Real physical_gradients(const Tet10Coordinates& x, const Vec3& xi, Mat3x10& dn_dx) {
    const Tet10Gradients g = tet10_shape_gradients(xi);
    const Mat3 jac = x * g;
    dn_dx = jac.transpose().inverse() * g.transpose();
    return jac.determinant();
}

}  // namespace

Mat6 isotropic_elasticity(const ElasticMaterial& material) {
    const Real e = material.youngs_modulus;
    const Real nu = material.poisson_ratio;
    const Real lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    const Real mu = e / (2.0 * (1.0 + nu));
    Mat6 d = Mat6::Zero();
    d.topLeftCorner<3, 3>().setConstant(lambda);
    d.topLeftCorner<3, 3>().diagonal().array() += 2.0 * mu;
    d.bottomRightCorner<3, 3>().diagonal().setConstant(mu);
    return d;
}

Tet10Matrix tet10_stiffness(const Tet10Coordinates& x, const ElasticMaterial& material) {
    const Mat6 d = isotropic_elasticity(material);
    const auto& rule = tet_rule_degree2();
    Tet10Matrix k = Tet10Matrix::Zero();
    Eigen::Matrix<Real, 6, 30> b;
    for (std::size_t q = 0; q < rule.size; ++q) {
        Mat3x10 dn;
        const Real det = physical_gradients(x, rule.points[q], dn);
        // Strain-displacement matrix, Voigt order (xx, yy, zz, yz, xz, xy).
        b.setZero();
        for (int a = 0; a < 10; ++a) {
            const Real dx = dn(0, a), dy = dn(1, a), dz = dn(2, a);
            const int c = 3 * a;
            b(0, c) = dx;
            b(1, c + 1) = dy;
            b(2, c + 2) = dz;
            b(3, c + 1) = dz;
            b(3, c + 2) = dy;
            b(4, c) = dz;
            b(4, c + 2) = dx;
            b(5, c) = dy;
            b(5, c + 1) = dx;
        }
        k.noalias() += (rule.weights[q] * det) * (b.transpose() * (d * b));
    }
    return k;
}

Tet10Matrix tet10_mass(const Tet10Coordinates& x, Real density) {
    const auto& rule = tet_rule_degree5();
    Eigen::Matrix<Real, 10, 10> scalar = Eigen::Matrix<Real, 10, 10>::Zero();
    for (std::size_t q = 0; q < rule.size; ++q) {
        const Tet10Values n = tet10_shape(rule.points[q]);
        const Real det = (x * tet10_shape_gradients(rule.points[q])).determinant();
        scalar.noalias() += (rule.weights[q] * det * density) * (n * n.transpose());
    }
    Tet10Matrix m = Tet10Matrix::Zero();
    for (int a = 0; a < 10; ++a) {
        for (int b = 0; b < 10; ++b) {
            for (int c = 0; c < 3; ++c) {
                m(3 * a + c, 3 * b + c) = scalar(a, b);
            }
        }
    }
    return m;
}

Tet10Vector tet10_body_force(const Tet10Coordinates& x, Real density, const Vec3& acceleration) {
    const auto& rule = tet_rule_degree5();
    Tet10Vector f = Tet10Vector::Zero();
    for (std::size_t q = 0; q < rule.size; ++q) {
        const Tet10Values n = tet10_shape(rule.points[q]);
        const Real det = (x * tet10_shape_gradients(rule.points[q])).determinant();
        for (int a = 0; a < 10; ++a) {
            f.segment<3>(3 * a) += (rule.weights[q] * det * density * n[a]) * acceleration;
        }
    }
    return f;
}

}  // namespace pdamp

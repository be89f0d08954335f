// Physics check independent of the eigensolver: the clamped square plate under a uniform
// pressure q. Thin-plate theory (Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells,
// table 35): centre deflection w = 0.00126 q a^4 / D, D = E h^3 / (12 (1 - nu^2)). The 3D
// solid of a / h = 80 lies a few tenths of a per cent above it (shear), well within the 1 %
// allowed below.

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/interface_operators.hpp"
#include "pdamp/mesh/structured_plate.hpp"

namespace pdamp {
namespace {

constexpr Real a = 0.4, h = 0.005, q = 1000.0;
const ElasticMaterial material{3.2e9, 0.35, 1190.0};

// Mid-plane centre deflection (mean of the top and bottom face centres), positive down.
Real centre_deflection(int n, int nz, Real edge_grading, Real centre_grading) {
    const Tet10Mesh mesh = make_plate_mesh({a, a, h, n, n, nz, edge_grading, centre_grading});
    const DofMap dofs(mesh.node_count(), mesh.node_set("clamped"));
    const SpMat k = assemble_stiffness(mesh, material, dofs);
    const VecX f = assemble_face_traction(mesh, "top", Vec3(0.0, 0.0, -q), dofs);
    const Eigen::SimplicialLDLT<SpMat> ldlt(k);
    EXPECT_EQ(ldlt.info(), Eigen::Success);
    const VecX u = ldlt.solve(f);
    const Real top = (point_sensor(mesh, dofs, "top", Vec2::Zero()) * u)[2];
    const Real bottom = (point_sensor(mesh, dofs, "bottom", Vec2::Zero()) * u)[2];
    return -0.5 * (top + bottom);
}

Real thin_plate_deflection() {
    const Real d = material.youngs_modulus * h * h * h /
                   (12.0 * (1.0 - material.poisson_ratio * material.poisson_ratio));
    return 0.00126 * q * a * a * a * a / d;
}

// Measured (structured, nz = 1, uniform): n = 16: -5.9 %, n = 24: -2.7 %, n = 32: -1.6 %,
// about second order in the element size; the extrapolation of 16 and 24 lands within 0.2 %.
TEST(StaticPlate, UniformPressureConvergesToThinPlateTheory) {
    const Real reference = thin_plate_deflection();
    const Real coarse = centre_deflection(16, 1, 0.0, 0.0);
    const Real fine = centre_deflection(24, 1, 0.0, 0.0);
    EXPECT_LT(coarse, fine);  // TET10 is too stiff on coarse meshes, converging from below
    EXPECT_LT(fine, reference * 1.01);
    EXPECT_NEAR(fine / reference, 1.0, 0.03);
    // Richardson extrapolation with the observed order 2 (element-size ratio 1.5).
    const Real extrapolated = fine + (fine - coarse) / (1.5 * 1.5 - 1.0);
    EXPECT_NEAR(extrapolated / reference, 1.0, 0.01);
}

// Grading towards the clamped edges (and centre) improves the same mesh.
TEST(StaticPlate, GradingImprovesTheDeflection) {
    const Real reference = thin_plate_deflection();
    const Real uniform = centre_deflection(16, 1, 0.0, 0.0);
    const Real graded = centre_deflection(16, 1, 0.5, 0.3);
    EXPECT_LT(std::abs(graded / reference - 1.0), std::abs(uniform / reference - 1.0));
}

}  // namespace
}  // namespace pdamp

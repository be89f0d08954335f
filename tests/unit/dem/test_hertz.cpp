#include <cmath>

#include <gtest/gtest.h>

#include "pdamp/dem/hertz.hpp"

namespace pdamp {
namespace {

TEST(Hertz, EffectivePropertiesOfEqualSpheres) {
    const Real e = 210e9, nu = 0.3;
    EXPECT_DOUBLE_EQ(effective_modulus(e, nu, e, nu), e / (2.0 * (1.0 - nu * nu)));
    EXPECT_DOUBLE_EQ(effective_radius(0.002, 0.002), 0.001);
    EXPECT_DOUBLE_EQ(effective_mass(3.0, 3.0), 1.5);
    // G = E / (2 (1 + nu)); 1/G* = 2 (2 - nu) / G.
    EXPECT_DOUBLE_EQ(effective_shear_modulus(e, nu, e, nu),
                     e / (2.0 * (1.0 + nu)) / (2.0 * (2.0 - nu)));
}

TEST(Hertz, WallAndRigidBodyAreTheLimits) {
    EXPECT_DOUBLE_EQ(effective_radius(0.002, infinite), 0.002);
    EXPECT_DOUBLE_EQ(effective_mass(0.1, infinite), 0.1);
    EXPECT_DOUBLE_EQ(effective_modulus(210e9, 0.3, infinite, 0.0), 210e9 / (1.0 - 0.09));
    EXPECT_DOUBLE_EQ(effective_shear_modulus(210e9, 0.3, infinite, 0.0), 210e9 / (2.0 * 1.7 * 1.3));
}

TEST(Hertz, ImpactFormulasMatchJohnson) {
    const Real m = 2.6e-4, r = 1e-3, e = 115e9, v = 1.3;
    const Real tc = hertz_contact_time(m, r, e, v);
    EXPECT_NEAR(tc, 2.868 * std::pow(m * m / (r * e * e * v), 0.2), 2e-4 * tc);
    const Real d = hertz_max_overlap(m, r, e, v);
    // At the deepest point the elastic energy (2/5) k d^{5/2} is all the kinetic energy.
    const Real k = hertz_stiffness(e, r);
    EXPECT_NEAR(0.4 * k * std::pow(d, 2.5), 0.5 * m * v * v, 1e-12 * m * v * v);
    EXPECT_DOUBLE_EQ(hertz_max_force(m, r, e, v), k * std::pow(d, 1.5));
    // t_c = 2.9432 d_max / v (Johnson 1985, eq. 11.24).
    EXPECT_NEAR(tc * v / d, 2.9432, 1e-4);
}

}  // namespace
}  // namespace pdamp

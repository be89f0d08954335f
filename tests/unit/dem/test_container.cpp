#include <Eigen/LU>
#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/fill.hpp"
#include "pdamp/dem/random.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp {
namespace {

TEST(ContainerGeometry, BoxFaceEdgeAndCornerContacts) {
    const ContainerGeometry box = ContainerGeometry::box(0.04, 0.03, 0.01);
    const Real r = 0.002;
    // Centre: no contact.
    EXPECT_EQ(wall_contacts(box, Vec3::Zero(), r).count, 0);
    // Against +x only, 0.1 mm deep.
    WallHits h = wall_contacts(box, Vec3(0.02 - r + 1e-4, 0.0, 0.0), r);
    ASSERT_EQ(h.count, 1);
    EXPECT_EQ(h.hit[0].feature, 1);
    EXPECT_NEAR(h.hit[0].overlap, 1e-4, 1e-15);
    EXPECT_EQ(h.hit[0].normal, Vec3(-1.0, 0.0, 0.0));
    EXPECT_NEAR(h.hit[0].point.x(), 0.02, 1e-15);
    // Edge -y/-z: two contacts with each face's normal.
    h = wall_contacts(box, Vec3(0.0, -0.015 + r - 2e-5, -0.005 + r - 3e-5), r);
    ASSERT_EQ(h.count, 2);
    EXPECT_EQ(h.hit[0].feature, 2);
    EXPECT_EQ(h.hit[0].normal, Vec3(0.0, 1.0, 0.0));
    EXPECT_NEAR(h.hit[0].overlap, 2e-5, 1e-15);
    EXPECT_EQ(h.hit[1].feature, 4);
    EXPECT_EQ(h.hit[1].normal, Vec3(0.0, 0.0, 1.0));
    EXPECT_NEAR(h.hit[1].overlap, 3e-5, 1e-15);
    // Corner +x+y+z: three.
    h = wall_contacts(box, Vec3(0.02 - r + 1e-5, 0.015 - r + 1e-5, 0.005 - r + 1e-5), r);
    ASSERT_EQ(h.count, 3);
    EXPECT_EQ(h.hit[0].feature, 1);
    EXPECT_EQ(h.hit[1].feature, 3);
    EXPECT_EQ(h.hit[2].feature, 5);
    // Centre beyond a face (escaping): still pushed back, overlap above the radius.
    h = wall_contacts(box, Vec3(0.0, 0.0, -0.006), r);
    ASSERT_EQ(h.count, 1);
    EXPECT_NEAR(h.hit[0].overlap, r + 0.001, 1e-15);
}

TEST(ContainerGeometry, CylinderWallFloorAndLid) {
    const ContainerGeometry cyl = ContainerGeometry::cylinder(0.04, 0.008);
    const Real r = 0.002;
    const Vec3 dir = Vec3(3.0, 4.0, 0.0) / 5.0;
    WallHits h = wall_contacts(cyl, (0.02 - r + 5e-5) * dir + Vec3(0, 0, -0.004 + r - 1e-5), r);
    ASSERT_EQ(h.count, 2);
    EXPECT_EQ(h.hit[0].feature, 0);
    EXPECT_NEAR(h.hit[0].overlap, 5e-5, 1e-14);
    EXPECT_NEAR((h.hit[0].normal + dir).norm(), 0.0, 1e-15);
    EXPECT_NEAR(h.hit[0].point.head<2>().norm(), 0.02, 1e-15);
    EXPECT_EQ(h.hit[1].feature, 1);
    EXPECT_NEAR(h.hit[1].overlap, 1e-5, 1e-15);
    h = wall_contacts(cyl, Vec3(0.0, 0.0, 0.004 - r + 1e-5), r);
    ASSERT_EQ(h.count, 1);
    EXPECT_EQ(h.hit[0].feature, 2);
    EXPECT_EQ(h.hit[0].normal, Vec3(0.0, 0.0, -1.0));
    // 45 degrees off the axes, 0.3 mm clear of the curved wall: no contact (a square's corner
    // test on |x| and |y| alone would see one).
    EXPECT_EQ(wall_contacts(cyl, Vec3(0.0125, 0.0125, 0.0), r).count, 0);
    EXPECT_EQ(wall_contacts(cyl, Vec3(0.0135, 0.0135, 0.0), r).count, 1);
}

TEST(RigidMotion, BodyFrameAndPointVelocity) {
    RigidMotion m;
    m.position = Vec3(1.0, 2.0, 3.0);
    m.rotation = rotation_from_vector(Vec3(0.0, 0.0, pi / 2.0));
    m.velocity = Vec3(0.1, 0.0, 0.0);
    m.angular_velocity = Vec3(0.0, 0.0, 2.0);
    const Vec3 body(1.0, 0.0, 0.0);
    const Vec3 world = m.to_world(body);
    EXPECT_NEAR((world - Vec3(1.0, 3.0, 3.0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((m.to_body(world) - body).norm(), 0.0, 1e-15);
    // v + omega x r = (0.1, 0, 0) + (0, 0, 2) x (0, 1, 0) = (0.1 - 2, 0, 0).
    EXPECT_NEAR((m.velocity_at(world) - Vec3(-1.9, 0.0, 0.0)).norm(), 0.0, 1e-15);
    // Rodrigues against the series for a small angle, and orthogonality for a large one.
    const Vec3 small(1e-9, -2e-9, 3e-9);
    const Mat3 r_small = rotation_from_vector(small);
    EXPECT_NEAR((r_small * Vec3(1, 0, 0) - Vec3(1, 0, 0) - small.cross(Vec3(1, 0, 0))).norm(), 0.0,
                1e-17);
    // Just inside the series' range it matches Rodrigues' closed form to rounding.
    const Vec3 edge = Vec3(0.6, -0.3, 0.7).normalized() * 0.0099;
    Mat3 k;
    k << 0.0, -edge.z(), edge.y(), edge.z(), 0.0, -edge.x(), -edge.y(), edge.x(), 0.0;
    const Real a = edge.norm();
    const Mat3 rodrigues =
        Mat3::Identity() + std::sin(a) / a * k + (1.0 - std::cos(a)) / (a * a) * k * k;
    EXPECT_NEAR((rotation_from_vector(edge) - rodrigues).cwiseAbs().maxCoeff(), 0.0, 4e-16);
    const Mat3 r_big = rotation_from_vector(Vec3(0.3, -1.1, 0.7));
    EXPECT_NEAR((r_big.transpose() * r_big - Mat3::Identity()).norm(), 0.0, 1e-15);
    EXPECT_NEAR(r_big.determinant(), 1.0, 1e-15);
}

void expect_valid_fill(const ContainerGeometry& g, const std::vector<Vec3>& c, Real r) {
    for (std::size_t a = 0; a < c.size(); ++a) {
        EXPECT_TRUE(g.contains(c[a], r)) << a;
        for (std::size_t b = a + 1; b < c.size(); ++b) {
            EXPECT_GE((c[a] - c[b]).norm(), 2.0 * r) << a << " " << b;
        }
    }
}

TEST(Fill, NoOverlapInBoxAndCylinderAndReproducible) {
    const Real r = 0.002;
    const ContainerGeometry box = ContainerGeometry::box(0.036, 0.036, 0.008);
    const Index box_max = fill_capacity(box, r);
    // Two close-packed layers fit in a cavity two diameters high.
    EXPECT_GE(box_max, 2 * 64);
    const std::vector<Vec3> a = fill_container(box, 150, r, 42);
    ASSERT_EQ(a.size(), 150U);
    expect_valid_fill(box, a, r);
    const std::vector<Vec3> again = fill_container(box, 150, r, 42);
    const std::vector<Vec3> other = fill_container(box, 150, r, 43);
    EXPECT_EQ(a, again);
    EXPECT_NE(a, other);

    const ContainerGeometry cyl = ContainerGeometry::cylinder(0.04, 0.0085);
    const Index cyl_max = fill_capacity(cyl, r);
    const std::vector<Vec3> c = fill_container(cyl, cyl_max, r, 1);
    ASSERT_EQ(static_cast<Index>(c.size()), cyl_max);
    expect_valid_fill(cyl, c, r);
    // A close-packed layer holds about 0.9069 of the disc area in circles; losses at the wall
    // leave well over half of that.
    const Real per_layer = 0.9069 * 0.02 * 0.02 / (r * r);
    EXPECT_GT(static_cast<Real>(cyl_max), 2 * 0.6 * per_layer);
    EXPECT_LT(static_cast<Real>(cyl_max), 2 * per_layer);
}

// A case's count is refused before the fill (sim/case_checks.hpp): one beyond the capacity
// here is a bug, and says the maximum.
TEST(Fill, CountBeyondTheCapacityIsAnInternalErrorSayingTheMaximum) {
    const ContainerGeometry box = ContainerGeometry::box(0.02, 0.02, 0.02);
    const Index max = fill_capacity(box, 0.002);
    EXPECT_NO_THROW((void)fill_container(box, max, 0.002, 1));
    try {
        (void)fill_container(box, max + 1, 0.002, 1);
        FAIL() << "no error for too many particles";
    } catch (const InternalError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("at most " + std::to_string(max)), std::string::npos) << message;
    }
    // A sphere larger than the cavity: capacity zero.
    EXPECT_EQ(fill_capacity(box, 0.011), 0);
}

TEST(Random, UniformIsInRangeAndReproducible) {
    Random a(123);
    Random b(123);
    Real sum = 0.0;
    for (int k = 0; k < 100000; ++k) {
        const Real u = a.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        ASSERT_EQ(u, b.uniform());
        sum += u;
    }
    EXPECT_NEAR(sum / 100000.0, 0.5, 0.005);  // 5 standard errors
    // The first word of mt19937_64 with the default seed is fixed by the standard.
    Random standard(5489u);
    EXPECT_EQ(standard.uniform(), static_cast<Real>(14514284786278117030ull >> 11) * 0x1.0p-53);
}

}  // namespace
}  // namespace pdamp

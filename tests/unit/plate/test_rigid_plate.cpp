#include <memory>

#include <gtest/gtest.h>

#include "pdamp/dem/fill.hpp"
#include "pdamp/dem/world.hpp"
#include "pdamp/plate/rigid_plate.hpp"

namespace pdamp {
namespace {

TEST(RigidPlate, StaysPutAndAveragesTheLoads) {
    RigidMotion pose;
    pose.position = Vec3(0.0, 0.0, -0.0075);
    pose.rotation = rotation_from_vector(Vec3(0.0, 0.0, 0.1));
    pose.velocity = Vec3(1.0, 2.0, 3.0);  // ignored: a rigid plate does not move
    RigidPlate plate(pose, Vec3(0.0, 0.0, 0.0025));
    const std::unique_ptr<PlateModel> model = std::make_unique<RigidPlate>(plate);
    EXPECT_EQ(model->name(), "rigid");

    PlateLoads a;
    a.container.force = Vec3(0.0, 0.0, -3.0);
    a.container.moment = Vec3(0.1, 0.0, 0.0);
    a.impact_force = Vec3(0.0, 0.0, -100.0);
    PlateLoads b;
    b.container.force = Vec3(0.0, 0.0, -1.0);
    model->advance(a, 1e-6);
    model->advance(b, 3e-6);
    EXPECT_DOUBLE_EQ(model->time(), 4e-6);

    const PlateKinematics k = model->kinematics();
    EXPECT_EQ(k.container.position, pose.position);
    EXPECT_EQ(k.container.rotation, pose.rotation);
    EXPECT_EQ(k.container.velocity, Vec3::Zero());
    EXPECT_EQ(k.container.angular_velocity, Vec3::Zero());
    EXPECT_EQ(k.impact.point(), Vec3(0.0, 0.0, 0.0025));
    EXPECT_EQ(k.impact.velocity, Vec3::Zero());
    EXPECT_EQ(model->sensors().center_displacement, 0.0);
    EXPECT_EQ(model->energy().kinetic + model->energy().strain + model->energy().input_work, 0.0);

    const auto& rigid = dynamic_cast<const RigidPlate&>(*model);
    // Time average: (-3 * 1 + -1 * 3) / 4 = -1.5 N.
    EXPECT_DOUBLE_EQ(rigid.mean_container_wrench().force.z(), -1.5);
    EXPECT_DOUBLE_EQ(rigid.mean_container_wrench().moment.x(), 0.025);
    EXPECT_DOUBLE_EQ(rigid.impact_impulse().z(), -1e-4);
    EXPECT_EQ(rigid.last_loads().container.force, b.container.force);

    EXPECT_THROW(model->advance(a, 0.0), RunError);
}

TEST(RigidPlate, CouplesToTheDemAndCarriesTheBedsWeight) {
    MaterialTable t;
    t.add_material({"steel", 7850.0, 210e9, 0.30});
    t.add_material({"aluminium", 2700.0, 70e9, 0.33});
    t.set_restitution("steel", "steel", 0.5);
    t.set_restitution("steel", "aluminium", 0.5);
    for (const char* other : {"steel", "aluminium"}) {
        t.set_friction_static("steel", other, 0.3);
        t.set_friction_kinetic("steel", other, 0.3);
    }
    RigidMotion pose;
    pose.position = Vec3(0.0, 0.0, -0.00675);  // under a 5 mm plate, 8.5 mm cavity
    RigidPlate plate(pose);
    const ContainerGeometry box = ContainerGeometry::box(0.016, 0.016, 0.0085);
    DemWorld world(t, box, "aluminium");
    world.set_container_motion(plate.kinematics().container);
    world.fill(fill_capacity(box, 0.002), 0.002, "steel", 1);
    Real weight = 0.0;
    for (Index k = 0; k < world.particles().size(); ++k) {
        weight += world.particles().mass[k] * standard_gravity;
    }
    const Real dt = 2e-6;
    world.evaluate_forces();
    for (int s = 0; s < 60000; ++s) {
        // The coupling order of plate_model.hpp: loads at t_n, plate advanced, walls at t_n+1.
        PlateLoads loads;
        loads.container = world.container_wrench();
        plate.advance(loads, dt);
        if (s == 40000) {
            plate.reset_accumulators();
        }
        world.set_container_motion(plate.kinematics().container);
        world.step(dt);
    }
    // Over the last 40 ms the bed rests: the mean wrench is its weight, downward.
    EXPECT_NEAR(plate.mean_container_wrench().force.z() / -weight, 1.0, 2e-3);
    EXPECT_NEAR(plate.time(), 0.12, 1e-9);
}

}  // namespace
}  // namespace pdamp

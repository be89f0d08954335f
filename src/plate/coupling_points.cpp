#include "pdamp/plate/coupling_points.hpp"

namespace pdamp {

PlateKinematics coupling_kinematics(const ModalPlateGeometry& geometry,
                                    const CouplingReadout& displacement,
                                    const CouplingReadout& velocity) {
    const Vec3 theta = displacement.segment<3>(3);
    const Vec3 omega = velocity.segment<3>(3);
    PlateKinematics kinematics;
    RigidMotion& container = kinematics.container;
    container.rotation = rotation_from_vector(theta);
    const Vec3 arm =
        container.rotation * (geometry.container_origin - geometry.container_patch_point);
    container.position = geometry.container_patch_point + displacement.head<3>() + arm;
    container.velocity = velocity.head<3>() + omega.cross(arm);
    container.angular_velocity = omega;
    kinematics.impact.rest_point = geometry.impact_rest_point;
    kinematics.impact.displacement = displacement.tail<3>();
    kinematics.impact.velocity = velocity.tail<3>();
    return kinematics;
}

CouplingReadout coupling_load(const PlateLoads& loads, const Vec3& patch_point,
                              const Vec3& container_origin) {
    CouplingReadout load;
    load.segment<3>(0) = loads.container.force;
    load.segment<3>(3) =
        loads.container.moment + (container_origin - patch_point).cross(loads.container.force);
    load.segment<3>(6) = loads.impact_force;
    return load;
}

}  // namespace pdamp

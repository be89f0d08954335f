#include "pdamp/plate/rigid_plate.hpp"

#include <cmath>

#include "pdamp/core/error.hpp"

namespace pdamp {

RigidPlate::RigidPlate(const RigidMotion& container_pose, const Vec3& impact_rest_point) {
    m_kinematics.container.position = container_pose.position;
    m_kinematics.container.rotation = container_pose.rotation;
    m_kinematics.impact.rest_point = impact_rest_point;
}

void RigidPlate::advance(const PlateLoads& loads, Real dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        throw RunError("rigid plate: the time step must be positive and finite");
    }
    m_last = loads;
    m_impulse.force += dt * loads.container.force;
    m_impulse.moment += dt * loads.container.moment;
    m_impact_impulse += dt * loads.impact_force;
    m_accumulated_time += dt;
    m_time += dt;
}

Wrench RigidPlate::mean_container_wrench() const {
    if (m_accumulated_time <= 0.0) {
        return {};
    }
    return {m_impulse.force / m_accumulated_time, m_impulse.moment / m_accumulated_time};
}

void RigidPlate::reset_accumulators() {
    m_impulse = {};
    m_impact_impulse = Vec3::Zero();
    m_accumulated_time = 0.0;
}

}  // namespace pdamp

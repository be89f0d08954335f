// The particle-wall contact pass (detail/contact_passes.hpp): the wall candidates feature by
// feature, over each feature's run (a plane's normal and offset hold for the whole run). A
// window is a run of consecutive candidates of one parameter set, lane b candidate first + b,
// so that the law reads and writes their history in place. A candidate apart inside the window
// is a lane that does not touch: the law gives it the default history it has already (apart())
// and the scatter skips it. A gap of more than max_gap such candidates closes the window
// instead (the sparse, hopping layer of the study's case, where most candidates are apart,
// takes its few contacts without them).

#include <algorithm>

#include "lane_helpers.hpp"
#include "pdamp/dem/detail/contact_passes.hpp"

namespace pdamp::detail {
namespace {

constexpr std::size_t max_gap = 4;

/// The container's motion as scalars, for the wall's velocity at a wall point q (given as
/// q - p, p the frame origin at the end of the step, world axes): v + omega x (q - p) at the end
/// of the step, and its mean over the step (the start's from the origin where it was then).
struct WallMotion {
    bool moving;  // false: at rest now and over the step (settling, the rigid plate)
    Real px, py, pz;
    Real vel_x, vel_y, vel_z, ox, oy, oz;     // at the end of the step
    Real shift_x, shift_y, shift_z;           // the origin's shift over the step
    Real bv_x, bv_y, bv_z, bo_x, bo_y, bo_z;  // at the start of the step

    explicit WallMotion(const ContainerState& c)
        : moving(!(c.now.velocity.isZero(0.0) && c.now.angular_velocity.isZero(0.0) &&
                   c.before.velocity.isZero(0.0) && c.before.angular_velocity.isZero(0.0)))
        , px(c.now.position.x())
        , py(c.now.position.y())
        , pz(c.now.position.z())
        , vel_x(c.now.velocity.x())
        , vel_y(c.now.velocity.y())
        , vel_z(c.now.velocity.z())
        , ox(c.now.angular_velocity.x())
        , oy(c.now.angular_velocity.y())
        , oz(c.now.angular_velocity.z())
        , shift_x(px - c.before.position.x())
        , shift_y(py - c.before.position.y())
        , shift_z(pz - c.before.position.z())
        , bv_x(c.before.velocity.x())
        , bv_y(c.before.velocity.y())
        , bv_z(c.before.velocity.z())
        , bo_x(c.before.angular_velocity.x())
        , bo_y(c.before.angular_velocity.y())
        , bo_z(c.before.angular_velocity.z()) {}
};

/// A candidate touching its feature: its overlap, the normal and the wall point q - p (world
/// axes).
struct WallTouch {
    std::size_t candidate;
    std::int32_t particle;
    const ContactParameters* parameters;
    Real radius;
    Real overlap;
    Real nx, ny, nz;
    Real qx, qy, qz;
};

/// The open window and the pass's totals.
class WallWindows {
  public:
    WallWindows(const WallMotion& motion, const ParticleMotion& particles,
                const ParticleLoads& loads, ContactHistories& history, ContactScratch& scratch,
                Real dt)
        : m_motion(motion)
        , m_particles(particles)
        , m_loads(loads)
        , m_history(history)
        , m_scratch(scratch)
        , m_dt(dt) {}

    /// A candidate apart from its feature: a contact that ended loses what its springs held at
    /// its last step.
    void apart(std::size_t c, const ContactParameters& p) {
        if (m_history.active(c)) {
            m_totals.separation += m_history.stored_energy(p, c);
            m_history.reset(c);
        }
    }

    /// A touching candidate into the open window, or into a new one when it is of another
    /// parameter set, too far past the window's last lane or beyond the batch's reach.
    void take(const WallTouch& t) {
        if (m_lanes > 0 &&
            (t.parameters != m_parameters || t.candidate - (m_first + m_lanes) > max_gap ||
             t.candidate - m_first >= ContactScratch::capacity)) {
            flush();
        }
        if (m_lanes == 0) {
            m_parameters = t.parameters;
            m_radius = t.radius;
            m_inverse_radius = 1.0 / t.radius;
            m_first = t.candidate;
        }
        // A parameter set is a species, a (material, radius) pair (DemWorld::species_index()).
        PDAMP_ASSERT(t.radius == m_radius);
        for (; m_first + m_lanes < t.candidate; ++m_lanes) {
            m_scratch.batch.touching[m_lanes] = 0.0;
        }
        gather(m_lanes, t);
        ++m_lanes;
        if (m_lanes == ContactScratch::capacity) {
            flush();
        }
    }

    /// The pass's totals, the last window flushed.
    [[nodiscard]] PassTotals finish() {
        if (m_lanes > 0) {
            flush();
        }
        return m_totals;
    }

  private:
    /// Gather: candidate t into lane b, its history read in place (an inactive candidate's is
    /// the default one, zero spring, which the law's rotation keeps zero). The wall's velocity
    /// at the wall point at the end of the step and over it (zero at rest), and the relative
    /// contact-point velocities v and u - v: the contact point at arm -r n moves by
    /// w x (-r n) = n x (r w). Computed here, in scalars, from the particle's arrays: the
    /// stores into lanes, not this arithmetic, bound the pass.
    void gather(std::size_t b, const WallTouch& t) {
        ContactScratch& s = m_scratch;
        ContactBatch& batch = s.batch;
        const WallMotion& m = m_motion;
        s.point[0][b] = t.qx;
        s.point[1][b] = t.qy;
        s.point[2][b] = t.qz;
        s.first[b] = t.particle;
        Real wvx = 0.0, wvy = 0.0, wvz = 0.0;  // at the end of the step
        Real wdx = 0.0, wdy = 0.0, wdz = 0.0;  // mean over the step
        if (m.moving) {
            const Cross now = cross(m.ox, m.oy, m.oz, t.qx, t.qy, t.qz);
            wvx = m.vel_x + now.x;
            wvy = m.vel_y + now.y;
            wvz = m.vel_z + now.z;
            const Cross then =
                cross(m.bo_x, m.bo_y, m.bo_z, t.qx + m.shift_x, t.qy + m.shift_y, t.qz + m.shift_z);
            wdx = 0.5 * (wvx + (m.bv_x + then.x));
            wdy = 0.5 * (wvy + (m.bv_y + then.y));
            wdz = 0.5 * (wvz + (m.bv_z + then.z));
            s.wall_velocity[0][b] = wvx;
            s.wall_velocity[1][b] = wvy;
            s.wall_velocity[2][b] = wvz;
        }
        const Real* vk = m_particles.velocity[t.particle].data();
        const Real* pvk = m_particles.predicted_velocity[t.particle].data();
        const Real* wk = m_particles.spin_arm[t.particle].data();
        const Real* pwk = m_particles.predicted_spin_arm[t.particle].data();
        const Cross cw = cross(t.nx, t.ny, t.nz, wk[0], wk[1], wk[2]);
        const Real vx = (vk[0] + cw.x) - wdx;
        const Real vy = (vk[1] + cw.y) - wdy;
        const Real vz = (vk[2] + cw.z) - wdz;
        const Cross cq = cross(t.nx, t.ny, t.nz, pwk[0], pwk[1], pwk[2]);
        batch.velocity_x[b] = vx;
        batch.velocity_y[b] = vy;
        batch.velocity_z[b] = vz;
        batch.correction_x[b] = ((pvk[0] + cq.x) - wvx) - vx;
        batch.correction_y[b] = ((pvk[1] + cq.y) - wvy) - vy;
        batch.correction_z[b] = ((pvk[2] + cq.z) - wvz) - vz;
        if (t.parameters->rolling_model != RollingModel::none) {
            // u_w,k from the arm r u_w, less the container's rotation rate.
            batch.spin_x[b] = pwk[0] * m_inverse_radius - m.ox;
            batch.spin_y[b] = pwk[1] * m_inverse_radius - m.oy;
            batch.spin_z[b] = pwk[2] * m_inverse_radius - m.oz;
        }
        if (!m_history.active(t.candidate)) {
            // A contact that begins: its approach speed -n.u for the watch (flush()).
            const Real approach =
                -((t.nx * (pvk[0] - wvx) + t.ny * (pvk[1] - wvy)) + t.nz * (pvk[2] - wvz));
            m_fastest_start = std::max(m_fastest_start, approach);
        }
        batch.overlap[b] = t.overlap;
        batch.normal_x[b] = t.nx;
        batch.normal_y[b] = t.ny;
        batch.normal_z[b] = t.nz;
        batch.touching[b] = 1.0;
    }

    /// The window through the law, its lanes and its scatter; then the window is empty.
    void flush() {
        ContactBatch& batch = m_scratch.batch;
        batch.size = m_lanes;
        if (m_fastest_start > 0.0) {
            m_totals.shortest_contact_time = std::min(
                m_totals.shortest_contact_time, contact_time_at(*m_parameters, m_fastest_start));
            m_fastest_start = 0.0;
        }
        contact_forces(*m_parameters, batch, history_window(m_history, m_first), m_dt);
        if (m_parameters->rolling_model != RollingModel::none) {
            lanes<true>();
        } else {
            lanes<false>();
        }
        scatter();
        batch.size = 0;
        m_lanes = 0;
    }

    /// Lanes: each contact's torque on its particle, arm x f_T = -r n x f_T (with Rolling, plus
    /// the rolling torque M_r), its moment on the container about the frame origin,
    /// (q - p) x (-f), and its overlap over the particle's radius, in SIMD lanes.
    template <bool Rolling>
    void lanes() {
        ContactScratch& s = m_scratch;
        const ContactBatch& batch = s.batch;
        const Real arm = -m_radius;
        for (std::size_t b = 0; b < m_lanes; ++b) {
            const Cross nt =
                cross(batch.normal_x[b], batch.normal_y[b], batch.normal_z[b],
                      batch.tangential_x[b], batch.tangential_y[b], batch.tangential_z[b]);
            if constexpr (Rolling) {
                s.torque_a[0][b] = arm * nt.x + batch.rolling_x[b];
                s.torque_a[1][b] = arm * nt.y + batch.rolling_y[b];
                s.torque_a[2][b] = arm * nt.z + batch.rolling_z[b];
            } else {
                s.torque_a[0][b] = arm * nt.x;
                s.torque_a[1][b] = arm * nt.y;
                s.torque_a[2][b] = arm * nt.z;
            }
            const Cross m = cross(s.point[0][b], s.point[1][b], s.point[2][b], -batch.force_x[b],
                                  -batch.force_y[b], -batch.force_z[b]);
            s.moment[0][b] = m.x;
            s.moment[1][b] = m.y;
            s.moment[2][b] = m.z;
            s.overlap_ratio[b] = batch.overlap[b] / m_radius;
        }
    }

    /// Scatter: the touching lanes' forces and torques onto their particles, their reaction
    /// and the wall's work into the totals with their energies.
    void scatter() {
        const ContactScratch& s = m_scratch;
        const ContactBatch& batch = s.batch;
        Vec3* force = m_loads.force;
        Vec3* torque = m_loads.torque;
        const bool moving = m_motion.moving;
        const Real dt = m_dt;
        // The sums in local scalars (in registers: nothing the loop stores can alias them).
        PassTotals& totals = m_totals;
        Real wrench_fx = totals.wrench.force.x(), wrench_fy = totals.wrench.force.y(),
             wrench_fz = totals.wrench.force.z();
        Real wrench_mx = totals.wrench.moment.x(), wrench_my = totals.wrench.moment.y(),
             wrench_mz = totals.wrench.moment.z();
        Real normal_damping = totals.energy.normal_damping;
        Real tangential_damping = totals.energy.tangential_damping;
        Real friction = totals.energy.friction;
        Real stiffening = totals.energy.tangential_stiffening;
        Real rolling = totals.energy.rolling;
        Real wall_work = totals.wall_work;
        Real largest = totals.max_overlap_ratio;
        Index touching = 0;
        for (std::size_t b = 0; b < m_lanes; ++b) {
            if (batch.touching[b] == 0.0) {
                continue;
            }
            const std::int32_t k = s.first[b];
            const Real fx = batch.force_x[b];
            const Real fy = batch.force_y[b];
            const Real fz = batch.force_z[b];
            add_to(force[k].data(), fx, fy, fz);
            add_to(torque[k].data(), s.torque_a[0][b], s.torque_a[1][b], s.torque_a[2][b]);
            wrench_fx -= fx;
            wrench_fy -= fy;
            wrench_fz -= fz;
            wrench_mx += s.moment[0][b];
            wrench_my += s.moment[1][b];
            wrench_mz += s.moment[2][b];
            if (moving) {
                wall_work += ((fx * s.wall_velocity[0][b] + fy * s.wall_velocity[1][b]) +
                              fz * s.wall_velocity[2][b]) *
                             dt;
            }
            normal_damping += batch.normal_damping[b];
            tangential_damping += batch.tangential_damping[b];
            friction += batch.friction[b];
            stiffening += batch.stiffening[b];
            rolling += batch.rolling[b];
            largest = std::max(largest, s.overlap_ratio[b]);
            ++touching;
        }
        totals.wrench.force = Vec3(wrench_fx, wrench_fy, wrench_fz);
        totals.wrench.moment = Vec3(wrench_mx, wrench_my, wrench_mz);
        totals.energy = {normal_damping, tangential_damping, friction, stiffening, rolling};
        totals.wall_work = wall_work;
        totals.max_overlap_ratio = largest;
        totals.contacts += touching;
    }

    const WallMotion& m_motion;
    const ParticleMotion& m_particles;
    const ParticleLoads& m_loads;
    ContactHistories& m_history;
    ContactScratch& m_scratch;
    const Real m_dt;
    PassTotals m_totals;
    std::size_t m_lanes = 0;  // lanes of the open window; 0: none open
    const ContactParameters* m_parameters = nullptr;
    Real m_radius = 0.0;          // one parameter set, one species: one radius
    Real m_inverse_radius = 0.0;  // 1 / m_radius
    Real m_fastest_start = 0.0;   // the window's fastest approach of a contact that begins
    std::size_t m_first = 0;
};

/// The cylinder's wall (feature 0), in the container frame: the centre motion.to_body(x), the
/// normal and the wall point at its foot.
inline void cylinder_wall(const WallCandidates& walls, const ContainerState& container,
                          std::span<const ContactParameters> wall_parameters,
                          const ParticleMotion& particles, WallWindows& windows) {
    const Mat3& rot = container.now.rotation;
    for (std::size_t c = walls.begin(0); c < walls.end(0); ++c) {
        const std::int32_t k = walls.particle(c);
        const WallFoot foot =
            container.geometry.wall_foot(container.now.to_body(particles.position[k]), 0);
        const Real r = particles.radius[k];
        const Real overlap = r - foot.distance;
        const ContactParameters* p =
            &wall_parameters[static_cast<std::size_t>(particles.species[k])];
        if (!(overlap > 0.0)) {
            windows.apart(c, *p);
            continue;
        }
        const Vec3 normal = rot * foot.normal;
        const Vec3 point = rot * foot.point;
        windows.take({c, k, p, r, overlap, normal.x(), normal.y(), normal.z(), point.x(), point.y(),
                      point.z()});
    }
}

/// A plane feature: the centre's distance inward is half + n . (x - p) (the same bits as the
/// body frame's half - side x_axis: n is -side times a column of the rotation), and the wall
/// point is the centre's foot on it, x - distance n.
inline void plane_wall(int feature, const WallCandidates& walls, const ContainerState& container,
                       std::span<const ContactParameters> wall_parameters,
                       const ParticleMotion& particles, const WallMotion& m, WallWindows& windows) {
    const WallPlane plane = container.geometry.plane(feature);
    const Real half = plane.half;
    const Vec3 normal = container.now.rotation * plane.inward_normal();
    const Real nx = normal.x();
    const Real ny = normal.y();
    const Real nz = normal.z();
    const Real px = m.px, py = m.py, pz = m.pz;
    const ContactParameters* parameters = wall_parameters.data();
    for (std::size_t c = walls.begin(feature); c < walls.end(feature); ++c) {
        const std::int32_t k = walls.particle(c);
        const Real r = particles.radius[k];
        const Real* xk = particles.position[k].data();
        const Real d0 = xk[0] - px;
        const Real d1 = xk[1] - py;
        const Real d2 = xk[2] - pz;
        const Real distance = half + ((nx * d0 + ny * d1) + nz * d2);
        const Real overlap = r - distance;
        const ContactParameters* p = parameters + particles.species[k];
        if (!(overlap > 0.0)) {
            windows.apart(c, *p);
            continue;
        }
        windows.take({c, k, p, r, overlap, nx, ny, nz, d0 - distance * nx, d1 - distance * ny,
                      d2 - distance * nz});
    }
}

}  // namespace

PDAMP_FLATTEN PDAMP_VECTOR_CLONES PassTotals
wall_pass(WallCandidates& walls, const ContainerState& container,
          std::span<const ContactParameters> wall_parameters, const ParticleMotion& particles,
          const ParticleLoads& loads, ContactScratch& scratch, Real dt) {
    const WallMotion motion(container);
    WallWindows windows(motion, particles, loads, walls.history(), scratch, dt);
    for (int feature = 0; feature < container.geometry.feature_count(); ++feature) {
        if (container.geometry.is_plane(feature)) {
            plane_wall(feature, walls, container, wall_parameters, particles, motion, windows);
        } else {
            cylinder_wall(walls, container, wall_parameters, particles, windows);
        }
    }
    return windows.finish();
}

}  // namespace pdamp::detail

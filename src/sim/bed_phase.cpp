#include "pdamp/sim/bed_phase.hpp"

#include <algorithm>
#include <cmath>

#include "pdamp/core/error.hpp"
#include "pdamp/core/file_lock.hpp"
#include "pdamp/dem/settle.hpp"
#include "pdamp/dem/world.hpp"
#include "pdamp/plate/rigid_plate.hpp"

namespace pdamp {

SettledBed settle_bed(const CaseConfig& config, const ContainerGeometry& container, int count,
                      Real settle_dt) {
    DemWorld world(config.materials, container, config.container->wall_material);
    world.fill(count, config.particles.diameter / 2.0, config.particles.material,
               config.particles.seed);
    const SettleResult settled =
        settle(world, {.dt = settle_dt, .max_time = std::max(config.time.settle_time, settle_dt)});
    RigidPlate fixed;
    const auto averaging_steps = static_cast<Index>(std::ceil(1e-3 / settle_dt));
    for (Index s = 0; s < averaging_steps; ++s) {
        fixed.advance({world.container_wrench(), Vec3::Zero()}, settle_dt);
        world.step(settle_dt);
    }
    SettledBed bed;
    const Particles& p = world.particles();
    bed.position = p.position;
    bed.velocity = p.velocity;
    bed.angular_velocity = p.angular_velocity;
    bed.mean_wrench = fixed.mean_container_wrench();
    bed.settle_time_s = settled.time;
    bed.at_rest = settled.at_rest;
    // The springs in the container's axes (the world's are the container's at its pose).
    bed.contacts = world.contact_snapshot();
    const Mat3 to_body = world.container_motion().rotation.transpose();
    for (std::vector<ContactRecord>* records : {&bed.contacts.pairs, &bed.contacts.walls}) {
        for (ContactRecord& r : *records) {
            r.history.spring = to_body * r.history.spring;
            r.history.rolling = to_body * r.history.rolling;
        }
    }
    return bed;
}

BedOrigin settled_bed_for(const CaseConfig& config, const ContainerGeometry& container, int count,
                          Real impact_dt, bool reuse, const std::function<void()>& on_settle) {
    const std::uint64_t hash = settled_bed_hash(config, count, impact_dt);
    const std::filesystem::path path = settled_bed_cache_path(hash);
    if (reuse) {
        if (std::optional<SettledBed> cached = read_settled_bed(path, hash)) {
            return {std::move(*cached), true};
        }
    }
    // Another process sharing the cache may be settling the same bed: the first to take the
    // entry's lock settles it, the others wait and read it.
    const FileLock lock(path);
    if (reuse) {
        if (std::optional<SettledBed> cached = read_settled_bed(path, hash)) {
            return {std::move(*cached), true};
        }
    }
    if (on_settle) {
        on_settle();
    }
    BedOrigin origin{settle_bed(config, container, count, settling_time_step(config, impact_dt)),
                     false};
    try {
        write_settled_bed(path, hash, origin.bed);
    } catch (const RunError&) {
        // A cache that cannot be written costs the next run a settling, nothing more.
    }
    return origin;
}

void add_bed(DemWorld& world, const SettledBed& bed, const RigidMotion& pose,
             const ParticlesConfig& particles) {
    if (world.particles().size() != 0) {
        throw RunError("a settled bed goes into a DEM world without particles");
    }
    const Real radius = particles.diameter / 2.0;
    for (std::size_t k = 0; k < bed.position.size(); ++k) {
        const Index i =
            world.add_particle(pose.to_world(bed.position[k]), radius, particles.material);
        world.particles().velocity[i] = bed.velocity[k];
        world.particles().angular_velocity[i] = bed.angular_velocity[k];
    }
    ContactSnapshot contacts = bed.contacts;
    for (std::vector<ContactRecord>* records : {&contacts.pairs, &contacts.walls}) {
        for (ContactRecord& r : *records) {
            r.history.spring = pose.rotation * r.history.spring;
            r.history.rolling = pose.rotation * r.history.rolling;
        }
    }
    world.restore_contacts(contacts);
}

}  // namespace pdamp

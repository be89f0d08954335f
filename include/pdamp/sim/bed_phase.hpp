#pragma once
// Phases 1-2 of a run (sim/impact_run.hpp): the particles filled into the container at rest
// and settled under gravity, or the same bed read back from its checkpoint (settled_bed.hpp),
// then placed in the impact phase's DEM world.

#include <functional>

#include "pdamp/config/case_config.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/rigid_motion.hpp"
#include "pdamp/sim/settled_bed.hpp"

namespace pdamp {

class DemWorld;

/// Fills `count` particles into the fixed container and settles them with the step `settle_dt`;
/// the bed's wrench is averaged over a millisecond at rest, so that the contact chatter of a
/// resting bed does not set the plate ringing.
[[nodiscard]] SettledBed settle_bed(const CaseConfig& config, const ContainerGeometry& container,
                                    int count, Real settle_dt);

struct BedOrigin {
    SettledBed bed;
    bool from_cache = false;  ///< read from its checkpoint rather than settled now
};

/// The case's settled bed of `count` particles for an impact phase stepping `impact_dt`: from
/// its checkpoint when `reuse` and one matches, else settled now (`on_settle` called first)
/// and checkpointed. A checkpoint that cannot be written costs the next run a settling.
[[nodiscard]] BedOrigin settled_bed_for(const CaseConfig& config,
                                        const ContainerGeometry& container, int count,
                                        Real impact_dt, bool reuse,
                                        const std::function<void()>& on_settle = {});

/// Adds the bed's particles to `world` (which has none yet), with their velocities and their
/// contacts' histories, its container frame at `pose`. RunError if `world` has particles.
void add_bed(DemWorld& world, const SettledBed& bed, const RigidMotion& pose,
             const ParticlesConfig& particles);

}  // namespace pdamp

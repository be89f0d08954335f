#pragma once
// The DEM system: particles in a moving rigid container, an optional impactor on a moving
// plate surface, Tsuji contacts (dem/contact_law.hpp), gravity, velocity Verlet.
//
//     DemWorld world(materials, ContainerGeometry::box(0.06, 0.06, 0.0085), "aluminium");
//     world.fill(150, 0.002, "steel", seed);
//     for (...) {
//         world.set_container_motion(motion_at_end_of_step);   // from the PlateModel
//         world.step(dt);
//         Wrench w = world.container_wrench();                  // to the PlateModel
//     }
//
// Integrator: kick-drift-kick velocity Verlet for translation and rotation (spheres: the
// inertia is isotropic, so omega' = T / I with no gyroscopic term and the scheme is the same
// as for translation):
//     v_{n+1/2} = v_n + dt/2 F_n/m,  x_{n+1} = x_n + dt v_{n+1/2},
//     F_{n+1} = F(x_{n+1}, v_{n+1/2}, u_{n+1}, walls at t_{n+1}),
//     v_{n+1} = v_{n+1/2} + dt/2 F_{n+1}/m.
// The tangential springs advance with the half-step velocity v_{n+1/2} (the one the positions
// moved with) relative to the wall's mean velocity over the step; the dashpots and the energy
// increments see the predicted full-step velocity u_{n+1} = v_{n+1/2} + dt/2 F_n/m relative to
// the wall's velocity at t_{n+1} (contact_law.hpp, "Which velocity"), which makes restitution
// and the energy ledger second order in dt. The wall pose and velocity set before step() are
// those at the end of the step, t_{n+1}; the plate surface likewise. The wall work booked is
// F . v_wall(t_{n+1}) dt per contact; a contact that breaks books the elastic energy of its
// last step as lost (EnergyLedger::separation).
//
// Contacts: particle-particle from a two-level Verlet list (dem/neighbour_list.hpp, and from
// it the pairs near contact, dem/pair_contacts.hpp, which keeps each contact's history, the
// tangential spring and sliding flag, and carries it across rebuilds);
// particle-wall per wall feature of the container (dem/container.hpp) from the wall candidates
// (dem/wall_candidates.hpp), a plane's in world axes from its normal and offset, the
// cylinder's wall in the container frame, with the wall point's velocity v + omega x r. The two
// passes over them, in named stages, are dem/detail/contact_passes.hpp's. Impactor-plate
// against the plane through the plate surface point with normal +z. The impactor touches only the
// plate (it falls on the top face; the particles are below it, inside the container).
//
// Every loop runs in index order on one thread, so the same inputs give bit-identical results.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdamp/config/materials.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/contact_snapshot.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/detail/contact_passes.hpp"
#include "pdamp/dem/energy.hpp"
#include "pdamp/dem/neighbour_list.hpp"
#include "pdamp/dem/pair_contacts.hpp"
#include "pdamp/dem/particles.hpp"
#include "pdamp/dem/rigid_motion.hpp"
#include "pdamp/dem/wall_candidates.hpp"

namespace pdamp {

struct DemOptions {
    Vec3 gravity = Vec3(0.0, 0.0, -standard_gravity);
    /// Neighbour-list skin, m; 0: a tenth of the largest particle diameter.
    Real skin = 0.0;
    /// The deepest overlap, over R* (a wall's: over the sphere's radius), that Hertz's law is
    /// taken to hold at: small-strain elasticity of a contact area much smaller than the
    /// sphere (Johnson 1985, section 4.2). A contact beyond it, or a sphere that crossed a wall
    /// or the impact plane within one step, stops the run (RunError).
    Real max_overlap_fraction = 0.1;
};

/// What the contacts showed of the model's validity since the world began (contact_watch()).
struct ContactWatch {
    /// The shortest Hertz contact time of any contact at the approach speed it began with, s
    /// (infinite: none began), and where: the step, its end time and which kind of contact
    /// ("particle-particle", "particle-wall", "ball-plate").
    Real shortest_contact_time_s = std::numeric_limits<Real>::infinity();
    Index shortest_contact_step = 0;
    Real shortest_contact_at_s = 0.0;
    std::string shortest_contact_kind;
    /// The impactor's deepest overlap into the plate surface, m.
    Real deepest_plate_overlap_m = 0.0;
};

/// The falling ball: a sphere of its own, integrated like the particles.
struct Impactor {
    Vec3 position = Vec3::Zero();
    Vec3 velocity = Vec3::Zero();
    Vec3 angular_velocity = Vec3::Zero();
    Vec3 force = Vec3::Zero();
    Vec3 torque = Vec3::Zero();
    Real radius = 0.0;
    Real mass = 0.0;
    Real inertia = 0.0;
    std::int32_t material = 0;
};

class DemWorld {
  public:
    /// `materials` must hold the wall material and, once particles or an impactor are added,
    /// theirs and every pair's contact properties (InputError otherwise).
    DemWorld(MaterialTable materials, const ContainerGeometry& container, std::string wall_material,
             DemOptions options = {});

    // --- building ------------------------------------------------------------------------

    /// A sphere at rest at `centre` (world frame); returns its index.
    Index add_particle(const Vec3& centre, Real radius, std::string_view material);
    /// `count` spheres placed by fill_container() in the container at its current pose.
    void fill(Index count, Real radius, std::string_view material, std::uint64_t seed);
    /// The impactor at `centre` with `velocity`, against a plate of `plate_material`.
    void set_impactor(Real radius, std::string_view material, std::string_view plate_material,
                      const Vec3& centre, const Vec3& velocity);
    void remove_impactor() { m_impactor.reset(); }

    /// The contacts that touch, with their histories (springs in world axes), as of the last
    /// force evaluation.
    [[nodiscard]] ContactSnapshot contact_snapshot() const;
    /// Gives the contacts of `snapshot` (taken of a world with the same particles, indices and
    /// container) their histories: the next force evaluation carries them on as the world they
    /// were taken of would. RunError for a record out of order or of an unknown body.
    void restore_contacts(const ContactSnapshot& snapshot);

    // --- coupling --------------------------------------------------------------------------

    /// Container pose and velocity at the end of the next step.
    void set_container_motion(const RigidMotion& motion) { m_container_motion = motion; }
    /// The plate surface under the impactor: a point of the plane (normal +z) and its velocity,
    /// at the end of the next step.
    void set_plate_surface(const Vec3& point, const Vec3& velocity) {
        m_plate_point = point;
        m_plate_velocity = velocity;
    }

    // --- stepping --------------------------------------------------------------------------

    /// One velocity-Verlet step of length dt > 0.
    void step(Real dt);
    /// Evaluates the forces of the current state without advancing it or any contact history
    /// (the first step() does this itself); call after changing positions or walls by hand.
    void evaluate_forces();

    // --- state and results -----------------------------------------------------------------

    [[nodiscard]] const Particles& particles() const { return m_particles; }
    /// Mutable access for setting initial velocities; call evaluate_forces() after moving
    /// particles by hand.
    [[nodiscard]] Particles& particles() { return m_particles; }
    [[nodiscard]] const std::optional<Impactor>& impactor() const { return m_impactor; }
    [[nodiscard]] std::optional<Impactor>& impactor() { return m_impactor; }
    [[nodiscard]] const ContainerGeometry& container() const { return m_container; }
    [[nodiscard]] const RigidMotion& container_motion() const { return m_container_motion; }
    [[nodiscard]] const NeighbourList& neighbours() const { return m_neighbours; }
    /// The pairs near contact, drawn from neighbours(), with their contact history.
    [[nodiscard]] const PairContacts& contact_list() const { return m_contact_list; }
    [[nodiscard]] const DemOptions& options() const { return m_options; }

    /// The particles' reaction on the container at the last force evaluation: force, and
    /// moment about the container frame origin, world axes.
    [[nodiscard]] const Wrench& container_wrench() const { return m_wrench; }
    /// The impactor's force on the plate surface at the last force evaluation, N.
    [[nodiscard]] const Vec3& plate_force() const { return m_plate_force; }

    [[nodiscard]] Real time() const { return m_time; }
    [[nodiscard]] Index steps() const { return m_steps; }
    /// Particle-particle and particle-wall contacts at the last force evaluation.
    [[nodiscard]] Index pair_contacts() const { return m_pair_contacts; }
    [[nodiscard]] Index wall_contacts_now() const { return m_wall_contacts; }
    /// Largest overlap over radius of any particle-wall contact at the last evaluation.
    [[nodiscard]] Real max_wall_overlap_ratio() const { return m_max_wall_overlap_ratio; }
    /// The validity watch of every step so far.
    [[nodiscard]] const ContactWatch& contact_watch() const { return m_watch; }

    /// The energy ledger now (stored terms are computed from the state on each call).
    [[nodiscard]] EnergyLedger energy() const;
    /// Starts the ledger afresh from the current state (flows zero).
    void reset_energy();

    /// Contact parameters of a particle kind pair, for tests and reports.
    [[nodiscard]] const ContactParameters& pair_parameters(Index particle_a,
                                                           Index particle_b) const;

  private:
    struct Species {
        std::int32_t material;
        Real radius;
    };

    std::int32_t material_index(std::string_view name);
    std::int32_t species_index(std::int32_t material, Real radius);
    void rebuild_parameters();
    void sync_sizes();
    void update_neighbours();
    /// reset = false: the forces and torques already hold gravity and zero (step() resets them
    /// in its first kick).
    void compute_forces(Real dt, bool reset = true);
    /// A contact pass's energies into the ledger's flows.
    void book(const detail::PassTotals& totals);
    void impactor_force(Real dt);
    /// The watch's record of a pass (or the ball's contact); RunError naming the deepest
    /// contact when an overlap is beyond DemOptions::max_overlap_fraction.
    void watch(const detail::PassTotals& totals, const char* kind, Real dt);
    [[noreturn]] void stop_for_overlap(Real dt) const;
    [[nodiscard]] Real elastic_energy() const;

    MaterialTable m_materials;
    ContainerGeometry m_container;
    DemOptions m_options;
    std::vector<std::string> m_material_names;
    std::int32_t m_wall_material;

    Particles m_particles;
    std::vector<std::int32_t> m_species_of;  // per particle
    std::vector<Species> m_species;
    std::vector<ContactParameters> m_pair_params;  // species x species
    std::vector<ContactParameters> m_wall_params;  // per species

    std::optional<Impactor> m_impactor;
    std::int32_t m_plate_material = -1;
    ContactParameters m_plate_params;
    ContactHistory m_plate_history;
    bool m_plate_active = false;

    NeighbourList m_neighbours;
    PairContacts m_contact_list;
    Real m_contact_skin_fraction = PairContacts::skin_fraction;  // of the neighbour list's skin
    Index m_contact_list_age = 0;  // force evaluations since the contact list's build
    WallCandidates m_walls;
    detail::ContactScratch m_scratch{};  // the contact passes'

    // The velocity predicted a half kick on under the previous forces, u = v_{n+1/2} + dt/2
    // F_n/m: what the dashpots see (contact_law.hpp, "Which velocity"); and of the spins what
    // the contact passes take, r w_{n+1/2} and r u_w (kick_and_drift).
    std::vector<Vec3> m_predicted_velocity;
    std::vector<Vec3> m_spin_arm, m_predicted_spin_arm;
    // Per component of the particles' vectors (3 per particle): 1/m, 1/I, the weight m g and
    // the radius.
    std::vector<Real> m_inv_mass3, m_inv_inertia3, m_weight3, m_radius3;
    RigidMotion m_previous_container_motion;
    Vec3 m_previous_plate_velocity = Vec3::Zero();

    RigidMotion m_container_motion;
    Vec3 m_plate_point = Vec3::Zero();
    Vec3 m_plate_velocity = Vec3::Zero();

    Wrench m_wrench;
    Vec3 m_plate_force = Vec3::Zero();
    Index m_pair_contacts = 0;
    Index m_wall_contacts = 0;
    Real m_max_wall_overlap_ratio = 0.0;
    ContactWatch m_watch;

    std::size_t m_sized_for = 0;  // particle count the per-particle arrays were sized for
    EnergyLedger m_flows;         // the cumulative terms and `initial`
    bool m_forces_valid = false;
    bool m_ledger_started = false;
    Real m_time = 0.0;
    Index m_steps = 0;
};

}  // namespace pdamp

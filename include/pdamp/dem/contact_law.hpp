#pragma once
// The contact law of Tsuji, Tanaka & Ishida (1992, Powder Technol. 71, 239) as docs/design.md
// states it, split LAMMPS-style into a normal spring, a normal dashpot and a tangential part
// (spring, dashpot, Coulomb limit), each a kernel written once (dem/contact_kernels.hpp) that
// both contact_force(), for one contact, and contact_forces(), for a batch of contacts in SIMD
// lanes, call.
//
//     ContactParameters p = make_contact_parameters(sphere_body(steel, 0.002),
//                                                   sphere_body(steel, 0.002),
//                                                   table.pair("steel", "steel"));
//     ContactForce c = contact_force(p, {overlap, normal, v_rel, (dt / 2) a_rel}, history, dt);
//     force_a += c.force;  force_b -= c.force;
//     torque_a += (-r_a * normal).cross(c.tangential_force);
//     torque_b += (r_b * normal).cross(-c.tangential_force);
//     history = c.history;  ledger += c.energy;
//
// Conventions.
// - Two bodies a and b. The unit normal n points from b to a (for a wall: the wall's normal
//   towards the particle). The overlap is d = r_a + r_b - |x_a - x_b| > 0. The returned force
//   acts on a; b takes its opposite (Newton's third law, at the contact point).
// - The relative velocity is that of a's contact point seen from b's:
//   v = (v_a + w_a x (-r_a n)) - (v_b + w_b x (r_b n)), taken from the velocities the positions
//   drifted with over the step (velocity Verlet: v_{n+1/2}, w_{n+1/2}); it advances the spring,
//   which so stays the tangential displacement at the time of the positions. The dashpots and
//   the energy increments use the predicted full-step velocity u = v + velocity_correction,
//   with velocity_correction = (dt/2) times the contact points' relative acceleration under the
//   previous step's forces (see "Which velocity", below). Normal part: the approach rate
//   d' = -n.u (> 0 while the bodies approach); tangential parts v_t = v - (n.v) n and
//   u_t = u - (n.u) n.
// - Normal force f_N = k_N d^{3/2} + eta_N d', eta_N = alpha(e) sqrt(m* k_N) d^{1/4}, with m* the
//   effective mass 1/m* = 1/m_a + 1/m_b, i.e. the particle's own mass against a wall (infinite
//   m_b). With alpha(e) = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2), this law returns the
//   restitution e exactly and independently of the impact speed (Antypov & Elliott 2011,
//   EPL 94, 50004; LIGGGHTS' `hertz` model has the same dashpot:
//   2 sqrt(5/6) beta sqrt(m* S_n) with S_n = 2 E* sqrt(R* d)). Tsuji's own alpha(e) curve was
//   computed for another mass convention (and a linear spring), so it is not used.
// - f_N is NOT clamped at zero: near the end of a contact the dashpot outweighs the vanishing
//   spring and f_N turns slightly attractive while the bodies separate. Clamping it (LIGGGHTS'
//   `limitForce on`, LAMMPS' `limit_damping`) would raise the restitution well above e
//   (e = 0.1 gives 0.25), so the exact alpha(e) above holds only unclamped; LIGGGHTS' default
//   is the same. The friction, though, is limited by N = max(f_N, 0), not |f_N|: a pull does
//   not press the surfaces together, so the attractive tail carries no friction (LAMMPS'
//   `limit_damping` gives the same friction by clamping f_N itself). In gross sliding the
//   tangential impulse is then mu int N dt, above mu (1 + e) m* v_n by mu times the tail's
//   pull alone, where |f_N| counted it twice: measured (steel on a rigid wall, 1 m/s at 60 deg,
//   mu = 0.1) 0.13 %, 3.4 % and 14 % at e = 0.9, 0.5 and 0.1, against 0.26 %, 6.7 % and 28 %.
// - Tangential (Mindlin's no-slip form, as Tsuji): f_T = -k_T d^{1/2} s - c_T u_t, with the
//   spring (tangential displacement) s kept per contact, k_T = 8 G* sqrt(R*) (1/G* =
//   (2 - nu_a)/G_a + (2 - nu_b)/G_b; for equal spheres 8 G* sqrt(R*) d^{1/2} =
//   2 sqrt(2) G sqrt(R d) / (2 - nu), Tsuji et al. 1992's k_t) and c_T = alpha(e) sqrt(m* k_T)
//   d^{1/4} (Tsuji's eta_t: same alpha, same m*). The spring is advanced by v_t dt before the
//   force is taken from it (LAMMPS `gran/hertz/history` order), as positions are before forces.
// - Coulomb limit with static and kinetic friction, on N = max(f_N, 0): a sticking contact
//   starts to slide when the trial force (spring + dashpot) exceeds mu_s N; a sliding one slides
//   on while it exceeds mu_k N and sticks again when it falls below. While sliding f_T = mu_k N
//   times the direction of the trial force, and the spring is truncated (shortened along
//   itself) so that it carries at most that force: |s| <= mu_k N / (k_T d^{1/2}). In
//   sustained sliding the trial force points against v_t, so this is docs/design.md's
//   -mu_k N v_t/|v_t|; the trial force's direction keeps it defined when v_t = 0. The
//   spring is never lengthened to the slip force: at the start of a contact the d^{1/4}
//   dashpot outgrows mu N ~ d^{3/2} and makes the contact slide before the spring holds
//   anything, and a spring stretched to mu_k N / (k_T d^{1/2}) there would store energy no
//   work put in. The sliding flag in the history keeps mu_k, not mu_s, in force during sliding
//   (without it a contact with mu_k < mu_s chatters between the two).
//
// Energy (per contact, per step; all in J). The springs' energy is a state,
// U = elastic_energy(...) = (2/5) k_N d^{5/2} + (1/2) k_T d^{1/2} |s|^2, which velocity Verlet
// conserves to second order like any potential (the spring tracks the displacement as the
// positions do). The rest of the contact's work is booked per step as
//   normal_damping        = eta_N d'^2 dt                                    >= 0
//   tangential_damping    = c_T |u_t|^2 dt while sticking                    >= 0
//   friction              = (k_T d^{1/2} / 2) (s* - s_new).(s_old + s_new)
//                           - (f_T + k_T d^{1/2} s_new).u_t dt while sliding, with
//                           s* = s_old + v_t dt the spring before truncation: the energy the
//                           truncation takes from the spring (trapezoidal, as the kicks apply
//                           the spring force), plus the work of the part of the Coulomb force
//                           the spring does not carry; >= 0 unless the sliding direction turns
//                           within one step
//   tangential_stiffening = (k_T / 2) (d^{1/2} - d_old^{1/2}) s_old.s*, d_old the overlap of
//                           the previous step (kept in the history): the energy the spring
//                           gains from its stiffness k_T d^{1/2} changing with d; the total-form
//                           Mindlin spring is not conservative, so this is neither work nor
//                           dissipation. (The same trapezoidal form: with it the ledger closes
//                           at second order; the rate form k_T |s|^2 d' dt / (4 d^{1/2}) left a
//                           first-order error.)
// A ledger closes as  kinetic + potential + sum(U) + sum(energy.loss()) = work of the walls,
// where a contact that ends takes its last U with it: book the elastic_energy of a contact's
// last step as lost when the contact breaks (it is small unless the spring is still loaded).
//
// Which velocity. The dashpot makes the force depend on velocity, and velocity Verlet computes
// the forces at x_{n+1} before v_{n+1} is known. With velocity_correction = 0 the dashpots see
// v_{n+1/2}, half a step late, and restitution and ledger are first order in dt; the predicted
// velocity makes both second order. Measured (steel on a rigid wall, 1 m/s at 30 deg,
// mu = 0.3/0.25), e = 0.1 at its automatic step (189 steps a contact): restitution +0.28 % and
// ledger mismatch 1.5e-4 of the energy lost with the prediction, against -0.97 % and 7.9e-3
// without; at 30 steps a contact +1.7 % / 8.5e-3 against -5.9 % / 5.5e-2.
// binary_collision.cpp shows the prediction.

#include <cmath>
#include <cstddef>
#include <vector>

#include "pdamp/config/materials.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/dem/contact_kernels.hpp"
#include "pdamp/dem/hertz.hpp"

namespace pdamp {

/// One body of a contact: elastic constants, radius (infinite: a flat wall) and mass (infinite:
/// a kinematic wall). youngs_modulus = infinite: a rigid body.
struct ContactBody {
    Real youngs_modulus = 0.0;
    Real poisson_ratio = 0.0;
    Real radius = 0.0;
    Real mass = 0.0;
};

/// A solid sphere of the material: mass = density (4/3) pi r^3.
[[nodiscard]] ContactBody sphere_body(const Material& material, Real radius);
/// A flat kinematic wall of the material (infinite radius and mass).
[[nodiscard]] ContactBody wall_body(const Material& material);
/// A flat, infinitely stiff kinematic wall.
[[nodiscard]] ContactBody rigid_wall_body();

/// alpha(e) = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2) (Antypov & Elliott 2011): the dashpot factor
/// for which the law above returns the restitution e, 0 < e <= 1.
[[nodiscard]] Real damping_factor(Real restitution);

/// The pair's coefficients from the two bodies and the pair's restitution and friction.
/// InputError for a non-positive modulus, radius or mass, two rigid bodies, two walls,
/// e outside (0, 1], negative friction or mu_k > mu_s.
[[nodiscard]] ContactParameters make_contact_parameters(const ContactBody& a, const ContactBody& b,
                                                        const ContactPair& pair);

/// The geometry and motion of one contact at the time the force is wanted (see the header
/// comment for the conventions).
struct ContactKinematics {
    Real overlap = 0.0;                     ///< d > 0, m
    Vec3 normal = Vec3::UnitZ();            ///< unit, from b towards a
    Vec3 relative_velocity = Vec3::Zero();  ///< v: contact point of a relative to b's, m/s
    /// u - v: (dt/2) x the relative acceleration of the contact points under the previous
    /// forces, m/s; 0 leaves the dashpots half a step late (first order).
    Vec3 velocity_correction = Vec3::Zero();
    /// w_a - w_b, predicted full-step (as u), rad/s: what rolling resistance resists.
    Vec3 relative_spin = Vec3::Zero();
};

/// What a contact keeps from one step to the next; a new contact starts from the default.
struct ContactHistory {
    Vec3 spring = Vec3::Zero();   ///< tangential displacement s, m, in the tangent plane
    Real overlap = 0.0;           ///< d at the last step, m (for tangential_stiffening)
    bool sliding = false;         ///< sliding at the last step (Coulomb limit mu_k, else mu_s)
    Vec3 rolling = Vec3::Zero();  ///< EPSD2's rolling spring torque on a, N m (tangent plane)
};

/// The ContactHistory of many contacts, one array per component (structure of arrays), for
/// the DEM's contact lists: their passes stream over it in list order. overlap = 0 marks a
/// contact not touching at the last evaluation (one that touches always has overlap > 0); its
/// spring is then zero and sliding 0, so that a new contact starts from the default history.
struct ContactHistories {
    std::vector<Real> spring_x, spring_y, spring_z, overlap;
    std::vector<Real> sliding;  ///< 1 or 0, as contact_forces() reads and writes it
    std::vector<Real> rolling_x, rolling_y, rolling_z;

    [[nodiscard]] std::size_t size() const { return overlap.size(); }
    [[nodiscard]] bool active(std::size_t k) const { return overlap[k] > 0.0; }
    void clear() {
        for (std::vector<Real>* a : {&spring_x, &spring_y, &spring_z, &overlap, &sliding,
                                     &rolling_x, &rolling_y, &rolling_z}) {
            a->clear();
        }
    }
    void push_back(const ContactHistory& h) {
        spring_x.push_back(h.spring.x());
        spring_y.push_back(h.spring.y());
        spring_z.push_back(h.spring.z());
        overlap.push_back(h.overlap);
        sliding.push_back(h.sliding ? 1.0 : 0.0);
        rolling_x.push_back(h.rolling.x());
        rolling_y.push_back(h.rolling.y());
        rolling_z.push_back(h.rolling.z());
    }
    [[nodiscard]] ContactHistory get(std::size_t k) const {
        return {Vec3(spring_x[k], spring_y[k], spring_z[k]), overlap[k], sliding[k] != 0.0,
                Vec3(rolling_x[k], rolling_y[k], rolling_z[k])};
    }
    /// What contact k's springs hold after its last step, elastic_energy(); 0 if it was not
    /// touching. (Defined below elastic_energy().)
    [[nodiscard]] Real stored_energy(const ContactParameters& p, std::size_t k) const;
    /// Back to the default history (the contact ended).
    void reset(std::size_t k) {
        spring_x[k] = 0.0;
        spring_y[k] = 0.0;
        spring_z[k] = 0.0;
        overlap[k] = 0.0;
        sliding[k] = 0.0;
        rolling_x[k] = 0.0;
        rolling_y[k] = 0.0;
        rolling_z[k] = 0.0;
    }
    void swap(ContactHistories& other) noexcept {
        spring_x.swap(other.spring_x);
        spring_y.swap(other.spring_y);
        spring_z.swap(other.spring_z);
        overlap.swap(other.overlap);
        sliding.swap(other.sliding);
        rolling_x.swap(other.rolling_x);
        rolling_y.swap(other.rolling_y);
        rolling_z.swap(other.rolling_z);
    }
};

/// Energy increments of one contact over one step, J (see the header comment).
struct ContactEnergy {
    Real normal_damping = 0.0;
    Real tangential_damping = 0.0;
    Real friction = 0.0;
    Real tangential_stiffening = 0.0;
    Real rolling = 0.0;  ///< the work the rolling resistance torque took, -M_r.w dt

    /// Energy removed from the motion and not stored: what an energy ledger books as lost.
    [[nodiscard]] Real loss() const {
        return normal_damping + tangential_damping + friction - tangential_stiffening + rolling;
    }
    ContactEnergy& operator+=(const ContactEnergy& other) {
        normal_damping += other.normal_damping;
        tangential_damping += other.tangential_damping;
        friction += other.friction;
        tangential_stiffening += other.tangential_stiffening;
        rolling += other.rolling;
        return *this;
    }
};

/// Everything contact_force() returns.
struct ContactForce {
    Vec3 force = Vec3::Zero();             ///< on a: normal_force n + tangential_force
    Real normal_force = 0.0;               ///< f_N, > 0 repulsive (may be < 0 at the end)
    Vec3 tangential_force = Vec3::Zero();  ///< f_T on a
    Vec3 rolling_torque = Vec3::Zero();    ///< M_r on a (b takes -M_r), N m
    ContactHistory history;                ///< to keep for the next step
    ContactEnergy energy;                  ///< increments over this step
    Real elastic_energy = 0.0;             ///< U after the step, J
};

/// The stored spring s carried into the current tangent plane (normal n, unit) with its length
/// kept: the contact plane turns between steps, the spring must stay in it, and keeping |s|
/// keeps the stored force (a plain projection would bleed it away). A spring parallel to n
/// (only possible after a turn of 90 degrees in one step) comes back zero. contact_force()
/// and contact_forces() do this themselves (kernel::rotate_into_tangent_plane).
[[nodiscard]] Vec3 rotate_into_tangent_plane(const Vec3& spring, const Vec3& normal);

/// U = (2/5) k_N d^{5/2} + (1/2) k_T d^{1/2} |s|^2, J.
[[nodiscard]] inline Real elastic_energy(const ContactParameters& p, Real overlap,
                                         const Vec3& spring) {
    const Real root_d = std::sqrt(overlap);
    return 0.4 * p.normal_stiffness * overlap * overlap * root_d +
           0.5 * p.tangential_stiffness * root_d * spring.squaredNorm();
}

inline Real ContactHistories::stored_energy(const ContactParameters& p, std::size_t k) const {
    return active(k) ? elastic_energy(p, overlap[k], Vec3(spring_x[k], spring_y[k], spring_z[k]))
                     : 0.0;
}

/// The Tsuji contact force on a over one step of length dt (overlap > 0), from the contact's
/// history as kept from its last step (the spring not yet rotated into the tangent plane; the
/// default history for a new contact): kernel::tsuji_contact() for one contact.
[[nodiscard]] ContactForce contact_force(const ContactParameters& p,
                                         const ContactKinematics& contact,
                                         const ContactHistory& history, Real dt);

/// The histories of a batch's contacts, one array per component, contact k at index k: a
/// window of consecutive contacts in place in their list's ContactHistories (history_window():
/// the pair and wall passes stream them through the law without a copy into the batch and
/// back). The five arrays must not overlap each other or the batch, and each must hold the
/// batch's size of entries.
struct ContactHistoryWindow {
    Real* spring_x;
    Real* spring_y;
    Real* spring_z;
    Real* overlap;
    Real* sliding;
    Real* rolling_x;
    Real* rolling_y;
    Real* rolling_z;
};

/// The window of `histories` that starts at contact `first`.
[[nodiscard]] inline ContactHistoryWindow history_window(ContactHistories& histories,
                                                         std::size_t first) {
    return {histories.spring_x.data() + first,  histories.spring_y.data() + first,
            histories.spring_z.data() + first,  histories.overlap.data() + first,
            histories.sliding.data() + first,   histories.rolling_x.data() + first,
            histories.rolling_y.data() + first, histories.rolling_z.data() + first};
}

/// Many contacts of one parameter set, x, y and z apart (structure of arrays), for
/// contact_forces(): the DEM contact loops gather their contacts into a batch, the law runs
/// over it several contacts to a SIMD register, and the loops scatter the results in contact
/// order. Lane k holds what contact_force() takes and gives for contact k but the history,
/// which contact_forces() takes apart (ContactHistoryWindow). A lane may be a candidate that does
/// not touch (touching 0): its results are to be ignored, and its history comes back the default.
struct ContactBatch {
    static constexpr std::size_t capacity = 64;
    std::size_t size = 0;

    // ContactKinematics, and whether the lane touches (1) or not (0).
    Real overlap[capacity];
    Real normal_x[capacity], normal_y[capacity], normal_z[capacity];
    Real velocity_x[capacity], velocity_y[capacity], velocity_z[capacity];
    Real correction_x[capacity], correction_y[capacity], correction_z[capacity];
    Real touching[capacity];
    // With rolling resistance: w_a - w_b (predicted), and the torque M_r on a and its loss.
    Real spin_x[capacity], spin_y[capacity], spin_z[capacity];
    Real rolling_x[capacity], rolling_y[capacity], rolling_z[capacity], rolling[capacity];

    // ContactForce (without the normal force, force . n up to rounding, and the elastic
    // energy).
    Real force_x[capacity], force_y[capacity], force_z[capacity];
    Real tangential_x[capacity], tangential_y[capacity], tangential_z[capacity];
    Real normal_damping[capacity], tangential_damping[capacity], friction[capacity],
        stiffening[capacity];

    [[nodiscard]] bool full() const { return size == capacity; }

    /// Appends a contact that touches (the batch must not be full).
    void push(const ContactKinematics& contact) {
        PDAMP_ASSERT(size < capacity);
        const std::size_t k = size++;
        overlap[k] = contact.overlap;
        normal_x[k] = contact.normal.x();
        normal_y[k] = contact.normal.y();
        normal_z[k] = contact.normal.z();
        velocity_x[k] = contact.relative_velocity.x();
        velocity_y[k] = contact.relative_velocity.y();
        velocity_z[k] = contact.relative_velocity.z();
        correction_x[k] = contact.velocity_correction.x();
        correction_y[k] = contact.velocity_correction.y();
        correction_z[k] = contact.velocity_correction.z();
        spin_x[k] = contact.relative_spin.x();
        spin_y[k] = contact.relative_spin.y();
        spin_z[k] = contact.relative_spin.z();
        touching[k] = 1.0;
    }

    [[nodiscard]] Vec3 force(std::size_t k) const { return {force_x[k], force_y[k], force_z[k]}; }
    [[nodiscard]] Vec3 tangential_force(std::size_t k) const {
        return {tangential_x[k], tangential_y[k], tangential_z[k]};
    }
    /// M_r on a; zero without rolling resistance (contact_forces() leaves it unwritten then).
    [[nodiscard]] Vec3 rolling_torque(std::size_t k) const {
        return {rolling_x[k], rolling_y[k], rolling_z[k]};
    }
    [[nodiscard]] ContactEnergy energy(std::size_t k) const {
        return {normal_damping[k], tangential_damping[k], friction[k], stiffening[k], rolling[k]};
    }
};

/// For every contact k of the batch, with history k of the window (as kept from the last step;
/// the default one for a new contact): contact_force(p, contact, history, dt), bit for bit (the
/// same kernels, lane by lane). History k is overwritten with the one after the step,
/// or with the default one (zero) where the lane does not touch; entries of the window past
/// the batch's size are not touched. Empties nothing: the results stay in the batch until the
/// caller resets its size.
void contact_forces(const ContactParameters& p, ContactBatch& batch,
                    const ContactHistoryWindow& history, Real dt);

}  // namespace pdamp

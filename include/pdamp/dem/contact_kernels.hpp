#pragma once
// The Tsuji contact law's arithmetic, written once: stateless kernels on a lane type T, after
// LAMMPS GRANULAR's gran_sub_mod_*_kernel.h, which its host and accelerated pair styles both
// call so that they "evaluate the exact same expressions". contact_force() calls them for one
// contact (T = Real); contact_forces() calls them in a loop over a batch's lanes, which the
// compiler runs several lanes to a SIMD register (contact_law.cpp). The equations, their
// conventions and the energy booking are those of contact_law.hpp's header.
//
//     kernel::ContactState<Real, bool> in{...};                 // geometry, motion, history
//     kernel::ContactResult<Real, bool> out = kernel::tsuji_contact(p, in, dt);
//
// Rules that make the two paths one:
// - no branch on a value: each choice is a select(mask, a, b), which the vectoriser turns into
//   a blend (both sides computed: the sliding branch costs its square roots on every lane);
// - a dot product sums its three terms in Eigen's order for a Vec3, (x + y) + z;
// - no fused multiply-add: the files that instantiate the kernels are compiled without FMA
//   contraction, so every SIMD width and the scalar code give the same bits.
// A kernel takes the pair's coefficients and the contact's state and returns its results; it
// keeps nothing, reads no memory but its arguments, and is inline so that the loop around it
// sees straight-line code. Mask type M: bool for T = Real.

#include <cmath>

#include "pdamp/config/materials.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

/// The coefficients of one material pair, computed once (make_contact_parameters(),
/// contact_law.hpp) and used for every contact of the pair. Forces are f_N = normal_stiffness
/// d^{3/2} + normal_damping d^{1/4} d' and f_T = -tangential_stiffness d^{1/2} s
/// - tangential_damping d^{1/4} u_t.
struct ContactParameters {
    Real normal_stiffness = 0.0;      ///< k_N = (4/3) E* sqrt(R*), N/m^{3/2}
    Real normal_damping = 0.0;        ///< alpha sqrt(m* k_N), N s/m^{5/4}
    Real tangential_stiffness = 0.0;  ///< k_T = 8 G* sqrt(R*), N/m^{3/2}
    Real tangential_damping = 0.0;    ///< alpha sqrt(m* k_T), N s/m^{5/4}
    Real friction_static = 0.0;       ///< mu_s
    Real friction_kinetic = 0.0;      ///< mu_k <= mu_s
    /// Rolling resistance (contact_law.hpp, "Rolling resistance").
    RollingModel rolling_model = RollingModel::none;
    Real rolling_lever = 0.0;      ///< mu_r R*, m: the torque's limit is this times N
    Real rolling_stiffness = 0.0;  ///< EPSD2: k_T R*^2, k_r = this d^{1/2}, N m/rad/m^{1/2}
    Real rolling_inertia = 0.0;    ///< I* = 1/(1/I_a + 1/I_b), kg m^2 (CDT's stop)
    // Not the law's, its validity's (DemWorld's contact watch):
    Real effective_radius = 0.0;  ///< R*, m
    /// Hertz's elastic contact time at an approach speed of 1 m/s, s: at v it is this
    /// v^{-1/5} (hertz.hpp, hertz_contact_time).
    Real contact_time_at_unit_speed = 0.0;
};

namespace kernel {

#if defined(__GNUC__)
#define PDAMP_KERNEL inline __attribute__((always_inline))
#else
#define PDAMP_KERNEL inline
#endif

/// A vector, one lane type per component.
template <class T>
struct Lanes3 {
    T x, y, z;
};

template <class T>
PDAMP_KERNEL Lanes3<T> operator+(const Lanes3<T>& a, const Lanes3<T>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
PDAMP_KERNEL Lanes3<T> operator-(const Lanes3<T>& a, const Lanes3<T>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
/// s a (s a lane, or a coefficient the same for every lane).
template <class S, class T>
PDAMP_KERNEL Lanes3<T> operator*(const S& s, const Lanes3<T>& a) {
    return {s * a.x, s * a.y, s * a.z};
}
/// Eigen's order for a Vec3: (x + y) + z.
template <class T>
PDAMP_KERNEL T dot(const Lanes3<T>& a, const Lanes3<T>& b) {
    return (a.x * b.x + a.y * b.y) + a.z * b.z;
}

/// mask ? a : b, lane by lane.
template <class T>
PDAMP_KERNEL T select(bool mask, const T& a, const T& b) {
    return mask ? a : b;
}
template <class T>
PDAMP_KERNEL Lanes3<T> select(bool mask, const Lanes3<T>& a, const Lanes3<T>& b) {
    return {select(mask, a.x, b.x), select(mask, a.y, b.y), select(mask, a.z, b.z)};
}

// --- geometry -------------------------------------------------------------------------------

/// The stored spring carried into the tangent plane of unit normal n with its length kept
/// (contact_law.hpp: rotate_into_tangent_plane()): projected, then stretched back unless the
/// projection is zero or already the spring.
template <class T>
PDAMP_KERNEL Lanes3<T> rotate_into_tangent_plane(const Lanes3<T>& spring, const Lanes3<T>& n) {
    const T length2 = dot(spring, spring);
    const Lanes3<T> projected = spring - dot(spring, n) * n;
    const T projected2 = dot(projected, projected);
    const auto keep = (projected2 <= T(0.0)) | (projected2 == length2);
    const T stretch = std::sqrt(length2 / select(keep, T(1.0), projected2));
    return select(keep, projected, stretch * projected);
}

/// The overlap's powers the law takes: d^{1/2} and d^{1/4}.
template <class T>
struct OverlapRoots {
    T half;     ///< d^{1/2}
    T quarter;  ///< d^{1/4}
};

template <class T>
PDAMP_KERNEL OverlapRoots<T> overlap_roots(const T& overlap) {
    const T half = std::sqrt(overlap);
    return {half, std::sqrt(half)};
}

// --- normal ---------------------------------------------------------------------------------

/// Hertz's spring, k_N d^{3/2}, N.
template <class T>
PDAMP_KERNEL T hertz_spring(Real normal_stiffness, const T& overlap, const OverlapRoots<T>& d) {
    return normal_stiffness * overlap * d.half;
}

/// Tsuji's dashpot, alpha sqrt(m* k_N) d^{1/4} d', N (d' > 0 while approaching).
template <class T>
PDAMP_KERNEL T tsuji_dashpot(Real normal_damping, const OverlapRoots<T>& d,
                             const T& approach_rate) {
    return normal_damping * d.quarter * approach_rate;
}

/// The normal load the Coulomb limit is taken of, max(f_N, 0): while the dashpot pulls at the
/// end of a contact (f_N < 0) nothing presses the surfaces together and the contact carries
/// no friction (contact_law.hpp, "Coulomb limit").
template <class T>
PDAMP_KERNEL T coulomb_load(const T& normal_force) {
    return select(normal_force > T(0.0), normal_force, T(0.0));
}

// --- tangential -----------------------------------------------------------------------------

/// What mindlin_tangential() takes besides the coefficients.
template <class T, class M>
struct TangentialState {
    OverlapRoots<T> roots;       ///< of the overlap now
    T last_overlap;              ///< d of the last step (0 for a new contact)
    T normal_load;               ///< coulomb_load(f_N)
    Lanes3<T> spring;            ///< s, rotated into the tangent plane
    M was_sliding;               ///< sliding at the last step: mu_k, else mu_s
    Lanes3<T> drift_velocity;    ///< v_t, advances the spring
    Lanes3<T> damping_velocity;  ///< u_t, drives the dashpot
};

template <class T, class M>
struct TangentialResult {
    Lanes3<T> force;   ///< f_T on a
    Lanes3<T> spring;  ///< s after the step
    M sliding;         ///< on the Coulomb limit this step
    T damping_loss;    ///< ContactEnergy::tangential_damping
    T friction_loss;   ///< ContactEnergy::friction
    T stiffening;      ///< ContactEnergy::tangential_stiffening
};

/// Mindlin's spring k_T d^{1/2} s and the dashpot c_T d^{1/4} u_t over one step, within the
/// Coulomb limit with static and kinetic friction (contact_law.hpp, "Tangential", "Coulomb
/// limit" and "Energy"): the trial force of the advanced spring s* = s + v_t dt; if it exceeds
/// mu N (N = max(f_N, 0)) the contact slides with mu_k N along it and s* is shortened along
/// itself to carry at most that force, never lengthened.
template <class T, class M>
PDAMP_KERNEL TangentialResult<T, M> mindlin_tangential(Real tangential_stiffness,
                                                       Real tangential_damping,
                                                       Real friction_static, Real friction_kinetic,
                                                       const TangentialState<T, M>& in, Real dt) {
    const T stiffness = tangential_stiffness * in.roots.half;
    const T damping = tangential_damping * in.roots.quarter;
    const Lanes3<T> trial_spring = in.spring + dt * in.drift_velocity;
    const Lanes3<T> trial = (-stiffness) * trial_spring - damping * in.damping_velocity;
    const T trial2 = dot(trial, trial);
    const T limit =
        select(in.was_sliding, T(friction_kinetic), T(friction_static)) * in.normal_load;
    const auto sticks = trial2 <= limit * limit;
    // Sliding: the Coulomb force along the trial force, the spring shortened (radial return).
    const T slip = friction_kinetic * in.normal_load;
    const Lanes3<T> coulomb = (slip / std::sqrt(select(sticks, T(1.0), trial2))) * trial;
    const T spring_force = stiffness * std::sqrt(dot(trial_spring, trial_spring));
    const auto shorten = spring_force > slip;
    const Lanes3<T> slid = select(
        shorten, (slip / select(shorten, spring_force, T(1.0))) * trial_spring, trial_spring);

    // Sticking: the dashpot's work. Sliding: the spring's jump s* -> s_new (trapezoidal, as the
    // kicks apply the spring force) plus the work of the rest of the Coulomb force.
    const T dashpot = damping * dot(in.damping_velocity, in.damping_velocity) * dt;
    const T friction = 0.5 * stiffness * dot(trial_spring - slid, in.spring + slid) -
                       dot(coulomb + stiffness * slid, in.damping_velocity) * dt;
    const T stiffening = 0.5 * tangential_stiffness * (in.roots.half - std::sqrt(in.last_overlap)) *
                         dot(in.spring, trial_spring);
    return {
        .force = select(sticks, trial, coulomb),
        .spring = select(sticks, trial_spring, slid),
        .sliding = !sticks,
        .damping_loss = select(sticks, dashpot, T(0.0)),
        .friction_loss = select(sticks, T(0.0), friction),
        .stiffening = stiffening,
    };
}

// --- rolling --------------------------------------------------------------------------------

template <class T>
struct RollingResult {
    Lanes3<T> torque;  ///< M_r on a (b takes -M_r)
    Lanes3<T> spring;  ///< EPSD2's spring torque after the step (CDT: zero)
    T loss;            ///< ContactEnergy::rolling, -M_r.w dt
};

/// CDT's torque from the relative rotation rate w (in the tangent plane) and the normal load N:
/// M_r = -mu_r R* N w/|w|, but never more than stops w within the step, I* |w| / dt (the plain
/// CDT torque reverses a slow rotation every step and feeds it); zero while w = 0.
template <class T>
PDAMP_KERNEL Lanes3<T> cdt_torque(Real rolling_lever, Real rolling_inertia, const T& normal_load,
                                  const Lanes3<T>& w, Real dt) {
    const T limit = rolling_lever * normal_load;
    const T speed = std::sqrt(dot(w, w));
    const auto turning = speed > T(0.0);
    const T stop = rolling_inertia * speed / dt;
    const T size = select(limit < stop, limit, stop);
    const Lanes3<T> torque = (-size / select(turning, speed, T(1.0))) * w;
    return select(turning, torque, Lanes3<T>{T(0.0), T(0.0), T(0.0)});
}

/// EPSD2's spring torque after the step: M* = M_old - k_r w dt, k_r = k_T d^{1/2} R*^2,
/// shortened along itself to mu_r R* N when beyond it (full mobilisation). `spring` is the
/// stored torque, already rotated into the tangent plane.
template <class T>
PDAMP_KERNEL Lanes3<T> epsd2_torque(Real rolling_lever, Real rolling_stiffness,
                                    const OverlapRoots<T>& roots, const T& normal_load,
                                    const Lanes3<T>& w, const Lanes3<T>& spring, Real dt) {
    const T limit = rolling_lever * normal_load;
    const Lanes3<T> trial = spring - (rolling_stiffness * roots.half * dt) * w;
    const T trial_size = std::sqrt(dot(trial, trial));
    const auto mobilised = trial_size > limit;
    return select(mobilised, (limit / select(mobilised, trial_size, T(1.0))) * trial, trial);
}

/// The rolling resistance torque of model R over one step (contact_law.hpp, "Rolling
/// resistance"), from the relative rotation rate `spin` (of a relative to b; only its part in
/// the tangent plane of n resists: twisting is not rolling) and the normal load N. The model
/// is a template argument, so that each instance computes its own law alone and the loop
/// around it has no branch. EPSD2 reads its stored torque `kept` (not yet rotated); CDT keeps
/// none.
template <RollingModel R, class T>
PDAMP_KERNEL RollingResult<T> rolling_resistance(const ContactParameters& p,
                                                 const OverlapRoots<T>& roots, const T& normal_load,
                                                 const Lanes3<T>& n, const Lanes3<T>& spin,
                                                 const Lanes3<T>& kept, Real dt) {
    static_assert(R != RollingModel::none);
    const Lanes3<T> w = spin - dot(n, spin) * n;
    const Lanes3<T> zero{T(0.0), T(0.0), T(0.0)};
    if constexpr (R == RollingModel::cdt) {
        const Lanes3<T> torque = cdt_torque(p.rolling_lever, p.rolling_inertia, normal_load, w, dt);
        return {.torque = torque, .spring = zero, .loss = -dot(torque, w) * dt};
    } else {
        const Lanes3<T> torque =
            epsd2_torque(p.rolling_lever, p.rolling_stiffness, roots, normal_load, w,
                         rotate_into_tangent_plane(kept, n), dt);
        return {.torque = torque, .spring = torque, .loss = -dot(torque, w) * dt};
    }
}

// --- the whole contact ----------------------------------------------------------------------

/// One contact's geometry, motion and history at the time the force is wanted
/// (contact_law.hpp: ContactKinematics and ContactHistory).
template <class T, class M>
struct ContactState {
    T overlap;             ///< d > 0
    Lanes3<T> normal;      ///< n, unit, from b towards a
    Lanes3<T> velocity;    ///< v, relative, of the contact points
    Lanes3<T> correction;  ///< u - v
    Lanes3<T> spring;      ///< s as kept from the last step (not yet rotated)
    T last_overlap;        ///< d of the last step
    M was_sliding;
    Lanes3<T> spin;            ///< w_a - w_b, predicted full-step (rolling only)
    Lanes3<T> rolling_spring;  ///< EPSD2's torque as kept (not yet rotated; EPSD2 only)
};

template <class T, class M>
struct ContactResult {
    Lanes3<T> force;  ///< on a: f_N n + f_T
    T normal_force;   ///< f_N
    TangentialResult<T, M> tangential;
    T normal_damping_loss;     ///< ContactEnergy::normal_damping
    RollingResult<T> rolling;  ///< zero unless Rolling
};

/// The Tsuji force over one step: the spring rotated into the tangent plane, the normal spring
/// and dashpot, the tangential part; with a rolling model, its rolling resistance torque.
template <class T, class M, RollingModel Rolling = RollingModel::none>
PDAMP_KERNEL ContactResult<T, M> tsuji_contact(const ContactParameters& p,
                                               const ContactState<T, M>& in, Real dt) {
    const Lanes3<T>& n = in.normal;
    const Lanes3<T>& v = in.velocity;
    const Lanes3<T> u = v + in.correction;
    const T approach_rate = -dot(n, u);
    const OverlapRoots<T> roots = overlap_roots(in.overlap);

    const T damping = tsuji_dashpot(p.normal_damping, roots, approach_rate);
    const T normal_force = hertz_spring(p.normal_stiffness, in.overlap, roots) + damping;
    const TangentialState<T, M> state{
        .roots = roots,
        .last_overlap = in.last_overlap,
        .normal_load = coulomb_load(normal_force),
        .spring = rotate_into_tangent_plane(in.spring, n),
        .was_sliding = in.was_sliding,
        .drift_velocity = v - dot(n, v) * n,
        .damping_velocity = u + approach_rate * n,
    };
    const TangentialResult<T, M> tangential =
        mindlin_tangential(p.tangential_stiffness, p.tangential_damping, p.friction_static,
                           p.friction_kinetic, state, dt);
    RollingResult<T> rolling{{T(0.0), T(0.0), T(0.0)}, {T(0.0), T(0.0), T(0.0)}, T(0.0)};
    if constexpr (Rolling != RollingModel::none) {
        rolling = rolling_resistance<Rolling>(p, roots, state.normal_load, n, in.spin,
                                              in.rolling_spring, dt);
    }
    return {
        .force = normal_force * n + tangential.force,
        .normal_force = normal_force,
        .tangential = tangential,
        .normal_damping_loss = damping * approach_rate * dt,
        .rolling = rolling,
    };
}

}  // namespace kernel
}  // namespace pdamp

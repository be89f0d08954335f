// The particle-particle contact pass (detail/contact_passes.hpp): the contact list in windows
// of consecutive entries of one parameter set, one lane an entry. Nearly every entry of a bed
// touches, so the lanes are the list's own order and the law reads and writes the history in
// place in the list's arrays (no index, no copy).

#include <algorithm>
#include <cmath>

#include "lane_helpers.hpp"
#include "pdamp/dem/detail/contact_passes.hpp"

namespace pdamp::detail {
namespace {

/// Entries [first, first + size) of the contact list, all of one kind (parameter set).
struct PairWindow {
    std::size_t first;
    std::size_t size;
    std::int32_t kind;
};

/// The window that starts at entry `first`: as many entries of its kind as the batch holds.
PairWindow window_at(const PairContacts& list, std::size_t first) {
    const std::int32_t* kind = list.kind();
    const std::int32_t window_kind = kind[first];
    std::size_t n = 1;
    while (n < ContactScratch::capacity && first + n < list.size() &&
           kind[first + n] == window_kind) {
        ++n;
    }
    return {first, n, window_kind};
}

/// In SIMD lanes, from the centre offsets x_i - x_j in batch.normal_*: whether each pair
/// touches (batch.touching), its unit normal (x_i - x_j) / |x_i - x_j| and its overlap
/// reach - |x_i - x_j|. A lane that does not touch is computed alike and ignored after the law.
PDAMP_VECTOR_CLONES void normals_and_overlaps(std::size_t n, ContactBatch& __restrict batch,
                                              const Real* __restrict reach) {
    for (std::size_t b = 0; b < n; ++b) {
        const Real dx = batch.normal_x[b];
        const Real dy = batch.normal_y[b];
        const Real dz = batch.normal_z[b];
        const Real distance2 = (dx * dx + dy * dy) + dz * dz;
        batch.touching[b] = distance2 < reach[b] * reach[b] ? 1.0 : 0.0;
        const Real dist = std::sqrt(distance2);
        const Real inverse = 1.0 / dist;  // one division, not three
        batch.normal_x[b] = dx * inverse;
        batch.normal_y[b] = dy * inverse;
        batch.normal_z[b] = dz * inverse;
        batch.overlap[b] = reach[b] - dist;
    }
}

/// Gather: the window's geometry (normals_and_overlaps) and contact-point velocities,
/// v = (v_i + w_i x arm_i) - (v_j + w_j x arm_j) with arm_i = -r_i n, arm_j = r_j n, that is
/// (v_i - v_j) - (r_i w_i + r_j w_j) x n, and u likewise from the predicted velocities. A
/// contact that ended adds what its springs held at its last step to the separation; one that
/// begins, its Hertz contact time at its approach speed n.(u_j - u_i) to the watch.
/// With Rolling, also the relative rotation rate u_w,i - u_w,j.
template <bool Rolling>
inline void gather(const PairWindow& w, const PairContacts& list, const ContactParameters& p,
                   const ParticleMotion& particles, ContactBatch& batch, PassTotals& totals) {
    const std::int32_t* fi = list.first() + w.first;
    const std::int32_t* fj = list.second() + w.first;
    const Vec3* x = particles.position;
    for (std::size_t b = 0; b < w.size; ++b) {
        const Real* xi = x[fi[b]].data();
        const Real* xj = x[fj[b]].data();
        batch.normal_x[b] = xi[0] - xj[0];
        batch.normal_y[b] = xi[1] - xj[1];
        batch.normal_z[b] = xi[2] - xj[2];
    }
    normals_and_overlaps(w.size, batch, list.reach() + w.first);
    const ContactHistories& history = list.history();
    const Vec3* v = particles.velocity;
    const Vec3* pv = particles.predicted_velocity;
    const Vec3* rw = particles.spin_arm;
    const Vec3* rpw = particles.predicted_spin_arm;
    Real fastest_start = 0.0;
    // A kind is a pair of species, (material, radius) pairs (DemWorld::species_index()): one
    // pair of radii for the window.
    const Real inverse_i = 1.0 / list.radius_first()[w.first];
    const Real inverse_j = 1.0 / list.radius_second()[w.first];
    for (std::size_t b = 0; b < w.size; ++b) {
        const std::int32_t i = fi[b];
        const std::int32_t j = fj[b];
        const bool begins = batch.touching[b] != 0.0 && !history.active(w.first + b);
        if (batch.touching[b] == 0.0) {
            totals.separation += history.stored_energy(p, w.first + b);
        }
        const Real nx = batch.normal_x[b];
        const Real ny = batch.normal_y[b];
        const Real nz = batch.normal_z[b];
        const Real* vi = v[i].data();
        const Real* vj = v[j].data();
        const Real* ai = rw[i].data();
        const Real* aj = rw[j].data();
        const Cross c = cross(ai[0] + aj[0], ai[1] + aj[1], ai[2] + aj[2], nx, ny, nz);
        const Real vx = (vi[0] - vj[0]) - c.x;
        const Real vy = (vi[1] - vj[1]) - c.y;
        const Real vz = (vi[2] - vj[2]) - c.z;
        const Real* ui = pv[i].data();
        const Real* uj = pv[j].data();
        const Real* qi = rpw[i].data();
        const Real* qj = rpw[j].data();
        const Cross d = cross(qi[0] + qj[0], qi[1] + qj[1], qi[2] + qj[2], nx, ny, nz);
        batch.velocity_x[b] = vx;
        batch.velocity_y[b] = vy;
        batch.velocity_z[b] = vz;
        batch.correction_x[b] = ((ui[0] - uj[0]) - d.x) - vx;
        batch.correction_y[b] = ((ui[1] - uj[1]) - d.y) - vy;
        batch.correction_z[b] = ((ui[2] - uj[2]) - d.z) - vz;
        if constexpr (Rolling) {
            // From the arms r u_w.
            PDAMP_ASSERT(list.radius_first()[w.first + b] == list.radius_first()[w.first] &&
                         list.radius_second()[w.first + b] == list.radius_second()[w.first]);
            batch.spin_x[b] = qi[0] * inverse_i - qj[0] * inverse_j;
            batch.spin_y[b] = qi[1] * inverse_i - qj[1] * inverse_j;
            batch.spin_z[b] = qi[2] * inverse_i - qj[2] * inverse_j;
        }
        if (begins) {
            const Real approach =
                -((nx * (ui[0] - uj[0]) + ny * (ui[1] - uj[1])) + nz * (ui[2] - uj[2]));
            fastest_start = std::max(fastest_start, approach);
        }
    }
    if (fastest_start > 0.0) {
        totals.shortest_contact_time =
            std::min(totals.shortest_contact_time, contact_time_at(p, fastest_start));
    }
    batch.size = w.size;
}

/// Lanes: the torques arm_i x f_T = -r_i n x f_T and arm_j x f_T = r_j n x f_T (i gains the
/// first, j loses the second), with Rolling the rolling torque M_r added to both (i gains it,
/// j loses it), in SIMD lanes.
template <bool Rolling>
inline void torques(const PairWindow& w, const PairContacts& list, ContactScratch& s) {
    const ContactBatch& batch = s.batch;
    const Real* radius_first = list.radius_first() + w.first;
    const Real* radius_second = list.radius_second() + w.first;
    for (std::size_t b = 0; b < w.size; ++b) {
        const Cross nt = cross(batch.normal_x[b], batch.normal_y[b], batch.normal_z[b],
                               batch.tangential_x[b], batch.tangential_y[b], batch.tangential_z[b]);
        const Real ri = -radius_first[b];
        const Real rj = radius_second[b];
        if constexpr (Rolling) {
            const Real mx = batch.rolling_x[b];
            const Real my = batch.rolling_y[b];
            const Real mz = batch.rolling_z[b];
            s.torque_a[0][b] = ri * nt.x + mx;
            s.torque_a[1][b] = ri * nt.y + my;
            s.torque_a[2][b] = ri * nt.z + mz;
            s.torque_b[0][b] = rj * nt.x + mx;
            s.torque_b[1][b] = rj * nt.y + my;
            s.torque_b[2][b] = rj * nt.z + mz;
        } else {
            s.torque_a[0][b] = ri * nt.x;
            s.torque_a[1][b] = ri * nt.y;
            s.torque_a[2][b] = ri * nt.z;
            s.torque_b[0][b] = rj * nt.x;
            s.torque_b[1][b] = rj * nt.y;
            s.torque_b[2][b] = rj * nt.z;
        }
    }
}

/// Scatter: the touching lanes' forces and torques onto i and j, their energies and count into
/// the totals. Particle i's force and torque are held in registers over its run of contacts
/// (the list is (i, j)-sorted and j > i, so no other contact of the run touches them): the same
/// additions in the same order, without a load and a store each.
inline void scatter(const PairWindow& w, const PairContacts& list, const ContactParameters& p,
                    const ContactScratch& s, const ParticleLoads& loads, PassTotals& totals) {
    const ContactBatch& batch = s.batch;
    const std::int32_t* fi = list.first() + w.first;
    const std::int32_t* fj = list.second() + w.first;
    Vec3* f = loads.force;
    Vec3* t = loads.torque;
    // The sums in local scalars (in registers: nothing the loop stores can alias them).
    Real normal_damping = totals.energy.normal_damping;
    Real tangential_damping = totals.energy.tangential_damping;
    Real friction = totals.energy.friction;
    Real stiffening = totals.energy.tangential_stiffening;
    Real rolling = totals.energy.rolling;
    Index touching = 0;
    Real deepest = 0.0;
    std::int32_t held = -1;
    Real hfx = 0.0, hfy = 0.0, hfz = 0.0, htx = 0.0, hty = 0.0, htz = 0.0;
    const auto release = [&]() {
        if (held >= 0) {
            Real* fh = f[held].data();
            Real* th = t[held].data();
            fh[0] = hfx;
            fh[1] = hfy;
            fh[2] = hfz;
            th[0] = htx;
            th[1] = hty;
            th[2] = htz;
        }
    };
    for (std::size_t b = 0; b < w.size; ++b) {
        if (batch.touching[b] == 0.0) {
            continue;
        }
        const std::int32_t i = fi[b];
        const std::int32_t j = fj[b];
        if (i != held) {
            release();
            held = i;
            const Real* fh = f[i].data();
            const Real* th = t[i].data();
            hfx = fh[0];
            hfy = fh[1];
            hfz = fh[2];
            htx = th[0];
            hty = th[1];
            htz = th[2];
        }
        const Real fx = batch.force_x[b];
        const Real fy = batch.force_y[b];
        const Real fz = batch.force_z[b];
        hfx += fx;
        hfy += fy;
        hfz += fz;
        subtract_from(f[j].data(), fx, fy, fz);
        htx += s.torque_a[0][b];
        hty += s.torque_a[1][b];
        htz += s.torque_a[2][b];
        subtract_from(t[j].data(), s.torque_b[0][b], s.torque_b[1][b], s.torque_b[2][b]);
        normal_damping += batch.normal_damping[b];
        tangential_damping += batch.tangential_damping[b];
        friction += batch.friction[b];
        stiffening += batch.stiffening[b];
        rolling += batch.rolling[b];
        deepest = std::max(deepest, batch.overlap[b]);
        ++touching;
    }
    release();
    totals.max_overlap_ratio = std::max(totals.max_overlap_ratio, deepest / p.effective_radius);
    totals.energy = {normal_damping, tangential_damping, friction, stiffening, rolling};
    totals.contacts += touching;
}

/// One window through the four stages, with or without rolling resistance.
template <bool Rolling>
inline void pass_window(const PairWindow& w, PairContacts& list, const ContactParameters& p,
                        const ParticleMotion& particles, const ParticleLoads& loads,
                        ContactScratch& scratch, Real dt, PassTotals& totals) {
    gather<Rolling>(w, list, p, particles, scratch.batch, totals);
    contact_forces(p, scratch.batch, history_window(list.history(), w.first), dt);
    scratch.batch.size = 0;
    torques<Rolling>(w, list, scratch);
    scatter(w, list, p, scratch, loads, totals);
}

}  // namespace

PDAMP_FLATTEN PDAMP_VECTOR_CLONES PassTotals pair_pass(
    PairContacts& list, std::span<const ContactParameters> parameters,
    const ParticleMotion& particles, const ParticleLoads& loads, ContactScratch& scratch, Real dt) {
    PassTotals totals;
    for (std::size_t first = 0; first < list.size();) {
        const PairWindow w = window_at(list, first);
        const ContactParameters& p = parameters[static_cast<std::size_t>(w.kind)];
        if (p.rolling_model != RollingModel::none) {
            pass_window<true>(w, list, p, particles, loads, scratch, dt, totals);
        } else {
            pass_window<false>(w, list, p, particles, loads, scratch, dt, totals);
        }
        first += w.size;
    }
    return totals;
}

}  // namespace pdamp::detail

#include "pdamp/dem/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "pdamp/core/error.hpp"
#include "pdamp/dem/fill.hpp"
#include "pdamp/dem/hertz.hpp"

// The contact loops call contact_force() (inline, in contact_law.hpp) once per contact; GCC
// declines to inline it for its size, and the call plus the lost common subexpressions (the
// law takes sqrt(d) several times) cost about half the loop. `flatten` inlines it into the loop.
#if defined(__GNUC__)
#define PDAMP_FLATTEN __attribute__((flatten))
#else
#define PDAMP_FLATTEN
#endif

namespace pdamp {
namespace {

/// A plane wall feature in the container frame: the face at x_axis = side * half, inward
/// normal -side e_axis (container.hpp: the box's six faces, the cylinder's floor and lid).
struct WallPlane {
    int axis = 2;
    Real side = 1.0;
    Real half = 0.0;
};

/// The plane features by feature index (the cylinder's wall, feature 0, is not a plane).
std::array<WallPlane, 6> wall_planes(const ContainerGeometry& g) {
    std::array<WallPlane, 6> planes{};
    if (g.shape == ContainerShape::box) {
        const Real half[3] = {0.5 * g.length, 0.5 * g.width, 0.5 * g.height};
        for (int f = 0; f < 6; ++f) {
            planes[static_cast<std::size_t>(f)] = {f / 2, f % 2 == 0 ? -1.0 : 1.0, half[f / 2]};
        }
    } else {
        planes[1] = {2, -1.0, 0.5 * g.height};
        planes[2] = {2, 1.0, 0.5 * g.height};
    }
    return planes;
}

/// The distance from a centre (container frame) to one wall feature, inward: the overlap of a
/// sphere is its radius less this, the same operations as wall_contacts().
inline Real wall_distance(const ContainerGeometry& g, const std::array<WallPlane, 6>& planes,
                          const Vec3& c, std::int32_t feature) {
    if (feature == 0 && g.shape == ContainerShape::cylinder) {
        return 0.5 * g.diameter - std::hypot(c.x(), c.y());
    }
    const WallPlane& plane = planes[static_cast<std::size_t>(feature)];
    return plane.half - plane.side * c[plane.axis];
}

// The scatter of contact results, component by component: a particle's force is updated by
// several contacts in a row, and a 16-byte load of a Vec3 that two 8-byte stores just wrote
// cannot take the stored values from the store buffer (it waits for them to reach the cache);
// scalar loads and stores forward. Same operations, in Eigen's order, as a += b, a -= b and
// a += / -= u.cross(w).
inline void add_to(Real* a, Real x, Real y, Real z) {
    a[0] += x;
    a[1] += y;
    a[2] += z;
}
inline void subtract_from(Real* a, Real x, Real y, Real z) {
    a[0] -= x;
    a[1] -= y;
    a[2] -= z;
}
struct Cross {
    Real x, y, z;
};
inline Real dot(Real x, Real y, Real z, const Vec3& b) {
    return (x * b.x() + y * b.y()) + z * b.z();
}
inline Cross cross(Real ux, Real uy, Real uz, Real wx, Real wy, Real wz) {
    return {uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx};
}

// Clones of the contact and integrator loops for AVX-512 and AVX2 (the widest the processor
// has is chosen at load time): wider lanes for the vectorised loops, and for the scalar contact
// passes the three-operand encodings and 256-bit Vec3 arithmetic (1.07x on the settled bed).
// No FMA contraction (-ffp-contract=off for this file), so every clone gives the same bits.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__ELF__)
#define PDAMP_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PDAMP_VECTOR_CLONES
#endif

/// In SIMD lanes, for the pair contacts gathered into `batch` as centre offset x_i - x_j (in
/// normal_*) and its squared length (in overlap): the unit normal (x_i - x_j) / |x_i - x_j| and
/// the overlap reach - |x_i - x_j|.
PDAMP_VECTOR_CLONES void pair_normals(ContactBatch& batch, const Real* reach) {
    for (std::size_t b = 0; b < batch.size; ++b) {
        const Real dist = std::sqrt(batch.overlap[b]);
        const Real inverse = 1.0 / dist;  // one division, not three
        batch.normal_x[b] = batch.normal_x[b] * inverse;
        batch.normal_y[b] = batch.normal_y[b] * inverse;
        batch.normal_z[b] = batch.normal_z[b] * inverse;
        batch.overlap[b] = reach[b] - dist;
    }
}

// The integrator's loops run over the 3N components of the particles' vectors as one flat
// array, with the per-particle factors repeated for each component (DemWorld::sync_sizes):
// plain element-wise loops that vectorise without shuffles. The operations are those of the
// Vec3 form in the same order.

/// v += dt/2 F/m, the predicted velocity u = v + dt/2 F/m, x += dt v (and the same for the
/// spin), then the force and torque reset to gravity and zero for the next evaluation.
PDAMP_VECTOR_CLONES void kick_and_drift(std::size_t n3, Real dt, Real* __restrict x,
                                        Real* __restrict v, Real* __restrict w, Real* __restrict f,
                                        Real* __restrict t, const Real* __restrict inv_m,
                                        const Real* __restrict inv_i, const Real* __restrict weight,
                                        Real* __restrict pv, Real* __restrict pw) {
    const Real half = 0.5 * dt;
    for (std::size_t e = 0; e < n3; ++e) {
        const Real dv = (half * inv_m[e]) * f[e];
        const Real dw = (half * inv_i[e]) * t[e];
        const Real ve = v[e] + dv;
        const Real we = w[e] + dw;
        v[e] = ve;
        w[e] = we;
        pv[e] = ve + dv;
        pw[e] = we + dw;
        x[e] += dt * ve;
        f[e] = weight[e];
        t[e] = 0.0;
    }
}

/// v += dt/2 F/m and the same for the spin; false if a position or velocity is not finite.
PDAMP_VECTOR_CLONES bool kick(std::size_t n3, Real dt, const Real* __restrict x, Real* __restrict v,
                              Real* __restrict w, const Real* __restrict f,
                              const Real* __restrict t, const Real* __restrict inv_m,
                              const Real* __restrict inv_i) {
    const Real half = 0.5 * dt;
    const Real largest = std::numeric_limits<Real>::max();
    int finite = 1;
    for (std::size_t e = 0; e < n3; ++e) {
        const Real ve = v[e] + (half * inv_m[e]) * f[e];
        v[e] = ve;
        w[e] += (half * inv_i[e]) * t[e];
        // false for NaN as for infinity
        finite &= (std::abs(x[e]) <= largest) & (std::abs(ve) <= largest);
    }
    return finite != 0;
}

/// What a contact's springs hold after its last step.
inline Real elastic_energy_of(const ContactParameters& p, const ContactHistory& h) {
    return h.overlap > 0.0 ? elastic_energy(p, h.overlap, h.spring) : 0.0;
}

}  // namespace

Real EnergyLedger::relative_residual() const {
    const Real scale = std::abs(dissipated()) + kinetic() + std::abs(elastic) +
                       std::abs(wall_work) + std::abs(plate_work);
    return scale > 0.0 ? std::abs(residual()) / scale : 0.0;
}

DemWorld::DemWorld(MaterialTable materials, const ContainerGeometry& container,
                   std::string wall_material, DemOptions options)
    : m_materials(std::move(materials))
    , m_container(container)
    , m_options(options)
    , m_neighbours(options.skin > 0.0 ? options.skin : 1.0) {
    m_wall_material = material_index(wall_material);
}

std::int32_t DemWorld::material_index(std::string_view name) {
    (void)m_materials.material(name);  // InputError naming the known ones
    for (std::size_t k = 0; k < m_material_names.size(); ++k) {
        if (m_material_names[k] == name) {
            return static_cast<std::int32_t>(k);
        }
    }
    m_material_names.emplace_back(name);
    return static_cast<std::int32_t>(m_material_names.size() - 1);
}

std::int32_t DemWorld::species_index(std::int32_t material, Real radius) {
    for (std::size_t k = 0; k < m_species.size(); ++k) {
        if (m_species[k].material == material && m_species[k].radius == radius) {
            return static_cast<std::int32_t>(k);
        }
    }
    m_species.push_back({material, radius});
    rebuild_parameters();
    return static_cast<std::int32_t>(m_species.size() - 1);
}

void DemWorld::rebuild_parameters() {
    const std::size_t s = m_species.size();
    auto body = [&](const Species& sp) {
        return sphere_body(m_materials.material(m_material_names[sp.material]), sp.radius);
    };
    auto pair = [&](std::int32_t a, std::int32_t b) {
        return m_materials.pair(m_material_names[a], m_material_names[b]);
    };
    m_pair_params.assign(s * s, {});
    m_wall_params.assign(s, {});
    const ContactBody wall = wall_body(m_materials.material(m_material_names[m_wall_material]));
    for (std::size_t a = 0; a < s; ++a) {
        for (std::size_t b = 0; b < s; ++b) {
            m_pair_params[a * s + b] =
                make_contact_parameters(body(m_species[a]), body(m_species[b]),
                                        pair(m_species[a].material, m_species[b].material));
        }
        m_wall_params[a] = make_contact_parameters(body(m_species[a]), wall,
                                                   pair(m_species[a].material, m_wall_material));
    }
}

Index DemWorld::add_particle(const Vec3& centre, Real radius, std::string_view material) {
    if (!(radius > 0.0) || !std::isfinite(radius)) {
        throw InputError("DEM: a particle radius must be positive");
    }
    const std::int32_t m = material_index(material);
    const std::int32_t sp = species_index(m, radius);
    const Index k = m_particles.add(centre, radius, m_materials.material(material).density, m);
    m_species_of.push_back(sp);
    m_forces_valid = false;
    return k;
}

void DemWorld::fill(Index count, Real radius, std::string_view material, std::uint64_t seed) {
    const std::vector<Vec3> centres = fill_container(m_container, count, radius, seed);
    m_particles.reserve(m_particles.size() + count);
    for (const Vec3& c : centres) {
        add_particle(m_container_motion.to_world(c), radius, material);
    }
}

void DemWorld::set_impactor(Real radius, std::string_view material, std::string_view plate_material,
                            const Vec3& centre, const Vec3& velocity) {
    if (!(radius > 0.0) || !std::isfinite(radius)) {
        throw InputError("DEM: the impactor radius must be positive");
    }
    const std::int32_t m = material_index(material);
    m_plate_material = material_index(plate_material);
    const Material& mat = m_materials.material(material);
    Impactor imp;
    imp.position = centre;
    imp.velocity = velocity;
    imp.radius = radius;
    imp.mass = mat.density * (4.0 / 3.0) * pi * radius * radius * radius;
    imp.inertia = 0.4 * imp.mass * radius * radius;
    imp.material = m;
    m_impactor = imp;
    m_plate_params = make_contact_parameters(sphere_body(mat, radius),
                                             wall_body(m_materials.material(plate_material)),
                                             m_materials.pair(material, plate_material));
    m_plate_history = {};
    m_plate_active = false;
    m_forces_valid = false;
}

void DemWorld::sync_sizes() {
    const auto n = static_cast<std::size_t>(m_particles.size());
    if (n != m_sized_for || m_weight3.size() != 3 * n) {
        // The integrator's per-component factors (kick_and_drift, kick).
        m_inv_mass3.resize(3 * n);
        m_inv_inertia3.resize(3 * n);
        m_weight3.resize(3 * n);
        for (std::size_t k = 0; k < n; ++k) {
            for (std::size_t c = 0; c < 3; ++c) {
                m_inv_mass3[3 * k + c] = m_particles.inv_mass[k];
                m_inv_inertia3[3 * k + c] = m_particles.inv_inertia[k];
                m_weight3[3 * k + c] =
                    m_particles.mass[k] * m_options.gravity[static_cast<Index>(c)];
            }
        }
    }
    m_predicted_velocity.resize(n, Vec3::Zero());
    m_predicted_spin.resize(n, Vec3::Zero());
    if (m_options.skin <= 0.0 && !m_particles.empty() && n != m_sized_for) {
        const Real skin = 0.2 * m_particles.max_radius();
        if (skin != m_neighbours.skin()) {
            m_neighbours.set_skin(skin);
        }
    }
    m_sized_for = n;
}

void DemWorld::update_neighbours() {
    // The wall candidates hold while no particle has moved more than skin/2 since the build
    // (the neighbour list sees to that) and no point of the container within reach of a
    // particle more than skin/4 (here): a gap then shrank by less than the skin. The body-frame
    // centre moves by at most |x - x0| + |p - p0| + |R - R0|_F |x0 - p0|.
    const RigidMotion& now = m_container_motion;
    const RigidMotion& built = m_wall_built_motion;
    const Real shift = (now.position - built.position).norm() +
                       (now.rotation - built.rotation).norm() * m_wall_built_reach;
    if (!(shift <= 0.25 * m_neighbours.skin())) {
        m_neighbours.invalidate();
    }
    if (!m_neighbours.update(m_particles)) {
        return;
    }
    build_wall_candidates();
    // Carry each listed pair's history over to its place in the new list.
    const auto pairs = m_neighbours.pairs();
    const auto previous = m_neighbours.previous_index();
    m_pair_history_swap.assign(pairs.size(), ContactHistory{});
    m_pair_active_swap.assign(pairs.size(), 0);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::int32_t before = previous[k];
        if (before >= 0 && static_cast<std::size_t>(before) < m_pair_history.size()) {
            m_pair_history_swap[k] = m_pair_history[static_cast<std::size_t>(before)];
            m_pair_active_swap[k] = m_pair_active[static_cast<std::size_t>(before)];
        }
    }
    m_pair_history.swap(m_pair_history_swap);
    m_pair_active.swap(m_pair_active_swap);
}

void DemWorld::build_wall_candidates() {
    const RigidMotion& motion = m_container_motion;
    const std::array<WallPlane, 6> planes = wall_planes(m_container);
    const int features = m_container.feature_count();
    const Real skin = m_neighbours.skin();
    m_wall_built_motion = motion;
    // The old lists, (particle, feature)-ordered: a contact that touched keeps its history
    // (and stays a candidate whatever its gap, so that its end is booked).
    m_wall_candidates.swap(m_wall_candidates_swap);
    m_wall_history.swap(m_wall_history_swap);
    m_wall_active.swap(m_wall_active_swap);
    m_wall_candidates.clear();
    m_wall_history.clear();
    m_wall_active.clear();
    const std::size_t old_count = m_wall_candidates_swap.size();
    std::size_t old = 0;
    Real reach = 0.0;
    const Index n = m_particles.size();
    for (Index k = 0; k < n; ++k) {
        const Vec3& x = m_particles.position[k];
        reach = std::max(reach, (x - motion.position).norm());
        const Vec3 xb = motion.to_body(x);
        const Real r = m_particles.radius[k];
        for (std::int32_t f = 0; f < features; ++f) {
            const WallCandidate here{static_cast<std::int32_t>(k), f};
            while (old < old_count && (m_wall_candidates_swap[old].particle < here.particle ||
                                       (m_wall_candidates_swap[old].particle == here.particle &&
                                        m_wall_candidates_swap[old].feature < f))) {
                ++old;
            }
            const bool touched =
                old < old_count && m_wall_candidates_swap[old].particle == here.particle &&
                m_wall_candidates_swap[old].feature == f && m_wall_active_swap[old] != 0;
            if (touched || wall_distance(m_container, planes, xb, f) < r + skin) {
                m_wall_candidates.push_back(here);
                m_wall_history.push_back(touched ? m_wall_history_swap[old] : ContactHistory{});
                m_wall_active.push_back(touched ? 1 : 0);
            }
        }
    }
    m_wall_built_reach = reach;
}

PDAMP_FLATTEN PDAMP_VECTOR_CLONES void DemWorld::pair_forces(Real dt) {
    const auto pairs = m_neighbours.pairs();
    const NeighbourPair* pair = pairs.data();
    const std::size_t count = pairs.size();
    const Vec3* x = m_particles.position.data();
    const Vec3* v = m_particles.velocity.data();
    const Vec3* w = m_particles.angular_velocity.data();
    const Vec3* pv = m_predicted_velocity.data();
    const Vec3* pw = m_predicted_spin.data();
    const Real* r = m_particles.radius.data();
    Vec3* f = m_particles.force.data();
    Vec3* t = m_particles.torque.data();
    const std::int32_t* species = m_species_of.data();
    const std::size_t s = m_species.size();
    ContactHistory* history = m_pair_history.data();
    std::uint8_t* active = m_pair_active.data();
    ContactEnergy energy;
    Real separation = 0.0;
    Index contacts = 0;
    // Pass 1: the listed pairs that touch now, appended without a branch (about half the
    // listed pairs do not touch, in no pattern a branch predictor could learn), so the contact
    // pass runs on contacts alone; likewise the contacts that broke (active, not touching; a
    // branch on `active && !touches` would test `touches` first), which then lose what their
    // springs held at their last step.
    m_touching.resize(count);
    m_broken.resize(count);
    std::int32_t* touching = m_touching.data();
    std::int32_t* broken = m_broken.data();
    std::size_t touching_count = 0;
    std::size_t broken_count = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const std::int32_t i = pair[k].i;
        const std::int32_t j = pair[k].j;
        const Real reach = r[i] + r[j];
        const bool touches = (x[i] - x[j]).squaredNorm() < reach * reach;
        touching[touching_count] = static_cast<std::int32_t>(k);
        touching_count += touches ? 1 : 0;
        broken[broken_count] = static_cast<std::int32_t>(k);
        broken_count += static_cast<std::size_t>(active[k] & (touches ? 0U : 1U));
    }
    for (std::size_t b = 0; b < broken_count; ++b) {
        const auto k = static_cast<std::size_t>(broken[b]);
        separation +=
            elastic_energy_of(m_pair_params[static_cast<std::size_t>(species[pair[k].i]) * s +
                                            static_cast<std::size_t>(species[pair[k].j])],
                              history[k]);
        active[k] = 0;
        history[k] = ContactHistory{};
    }
    // Pass 2: the contacts gathered into batches of one parameter set, the law run over each
    // batch in SIMD lanes (contact_forces), the results scattered in contact order (the sums
    // over contacts keep their order: bit-identical to one contact at a time).
    ContactBatch& batch = m_batch;
    batch.size = 0;
    std::size_t* slot = m_batch_slot.data();
    const ContactParameters* batch_params = nullptr;
    auto flush = [&]() {
        pair_normals(batch, m_batch_reach.data());
        // Contact-point velocities, relative: v = (v_i + w_i x arm_i) - (v_j + w_j x arm_j) with
        // arm_i = -r_i n, arm_j = r_j n, and u likewise from the predicted velocities.
        for (std::size_t b = 0; b < batch.size; ++b) {
            const std::int32_t i = m_batch_i[b];
            const std::int32_t j = m_batch_j[b];
            const Real nx = batch.normal_x[b];
            const Real ny = batch.normal_y[b];
            const Real nz = batch.normal_z[b];
            const Real ri = -r[i];
            const Real rj = r[j];
            const Real aix = ri * nx, aiy = ri * ny, aiz = ri * nz;
            const Real ajx = rj * nx, ajy = rj * ny, ajz = rj * nz;
            const Real* vi = v[i].data();
            const Real* vj = v[j].data();
            const Real* wi = w[i].data();
            const Real* wj = w[j].data();
            const Cross ci = cross(wi[0], wi[1], wi[2], aix, aiy, aiz);
            const Cross cj = cross(wj[0], wj[1], wj[2], ajx, ajy, ajz);
            const Real vx = (vi[0] + ci.x) - (vj[0] + cj.x);
            const Real vy = (vi[1] + ci.y) - (vj[1] + cj.y);
            const Real vz = (vi[2] + ci.z) - (vj[2] + cj.z);
            const Real* ui = pv[i].data();
            const Real* uj = pv[j].data();
            const Real* qi = pw[i].data();
            const Real* qj = pw[j].data();
            const Cross di = cross(qi[0], qi[1], qi[2], aix, aiy, aiz);
            const Cross dj = cross(qj[0], qj[1], qj[2], ajx, ajy, ajz);
            batch.velocity_x[b] = vx;
            batch.velocity_y[b] = vy;
            batch.velocity_z[b] = vz;
            batch.correction_x[b] = ((ui[0] + di.x) - (uj[0] + dj.x)) - vx;
            batch.correction_y[b] = ((ui[1] + di.y) - (uj[1] + dj.y)) - vy;
            batch.correction_z[b] = ((ui[2] + di.z) - (uj[2] + dj.z)) - vz;
        }
        contact_forces(*batch_params, batch, dt);
        for (std::size_t b = 0; b < batch.size; ++b) {
            const std::size_t k = slot[b];
            const std::int32_t i = m_batch_i[b];
            const std::int32_t j = m_batch_j[b];
            const Real nx = batch.normal_x[b];
            const Real ny = batch.normal_y[b];
            const Real nz = batch.normal_z[b];
            const Real fx = batch.force_x[b];
            const Real fy = batch.force_y[b];
            const Real fz = batch.force_z[b];
            const Real tx = batch.tangential_x[b];
            const Real ty = batch.tangential_y[b];
            const Real tz = batch.tangential_z[b];
            const Real ri = -r[i];  // arm_i = -r_i n, arm_j = r_j n
            const Real rj = r[j];
            add_to(f[i].data(), fx, fy, fz);
            subtract_from(f[j].data(), fx, fy, fz);
            const Cross ti = cross(ri * nx, ri * ny, ri * nz, tx, ty, tz);
            const Cross tj = cross(rj * nx, rj * ny, rj * nz, tx, ty, tz);
            add_to(t[i].data(), ti.x, ti.y, ti.z);
            subtract_from(t[j].data(), tj.x, tj.y, tj.z);
            history[k] = batch.history(b);
            active[k] = 1;
            energy += batch.energy(b);
        }
        contacts += static_cast<Index>(batch.size);
        batch.size = 0;
    };
    for (std::size_t t_index = 0; t_index < touching_count; ++t_index) {
        const auto k = static_cast<std::size_t>(touching[t_index]);
        const std::int32_t i = pair[k].i;
        const std::int32_t j = pair[k].j;
        const ContactParameters* p = &m_pair_params[static_cast<std::size_t>(species[i]) * s +
                                                    static_cast<std::size_t>(species[j])];
        if (p != batch_params) {
            if (batch.size > 0) {
                flush();
            }
            batch_params = p;
        }
        // The centre offset and its squared length now; flush() takes the normals, overlaps
        // and velocities from them.
        const std::size_t b = batch.size;
        const Real* xi = x[i].data();
        const Real* xj = x[j].data();
        const Real dx = xi[0] - xj[0];
        const Real dy = xi[1] - xj[1];
        const Real dz = xi[2] - xj[2];
        slot[b] = k;
        m_batch_i[b] = i;
        m_batch_j[b] = j;
        m_batch_reach[b] = r[i] + r[j];
        batch.overlap[b] = (dx * dx + dy * dy) + dz * dz;
        batch.normal_x[b] = dx;
        batch.normal_y[b] = dy;
        batch.normal_z[b] = dz;
        // A new contact starts from no spring (which the batch's rotation keeps zero).
        const ContactHistory h = active[k] ? history[k] : ContactHistory{};
        batch.spring_x[b] = h.spring.x();
        batch.spring_y[b] = h.spring.y();
        batch.spring_z[b] = h.spring.z();
        batch.last_overlap[b] = h.overlap;
        batch.sliding[b] = h.sliding ? 1.0 : 0.0;
        batch.size = b + 1;
        if (batch.full()) {
            flush();
        }
    }
    if (batch.size > 0) {
        flush();
    }
    m_flows.normal_damping += energy.normal_damping;
    m_flows.tangential_damping += energy.tangential_damping;
    m_flows.friction += energy.friction;
    m_flows.tangential_stiffening += energy.tangential_stiffening;
    m_flows.separation += separation;
    m_pair_contacts = contacts;
}

PDAMP_FLATTEN PDAMP_VECTOR_CLONES void DemWorld::wall_forces(Real dt) {
    const RigidMotion& motion = m_container_motion;
    const Mat3& rot = motion.rotation;
    // A container at rest now and over the step (settling, the rigid plate) skips the wall
    // velocities: the same zeros, without their cost.
    const RigidMotion& before = m_previous_container_motion;
    const bool moving = !(motion.velocity.isZero(0.0) && motion.angular_velocity.isZero(0.0) &&
                          before.velocity.isZero(0.0) && before.angular_velocity.isZero(0.0));
    const bool cylinder = m_container.shape == ContainerShape::cylinder;
    // The planes' inward normals in world axes, once a step rather than once a contact.
    const std::array<WallPlane, 6> planes = wall_planes(m_container);
    std::array<Vec3, 6> plane_normal{};
    for (std::size_t f = 0; f < planes.size(); ++f) {
        Vec3 body = Vec3::Zero();
        body[planes[f].axis] = -planes[f].side;
        plane_normal[f] = rot * body;
    }
    const Vec3* x = m_particles.position.data();
    const Vec3* v = m_particles.velocity.data();
    const Vec3* w = m_particles.angular_velocity.data();
    const Vec3* pv = m_predicted_velocity.data();
    const Vec3* pw = m_predicted_spin.data();
    const Real* radius = m_particles.radius.data();
    Vec3* force = m_particles.force.data();
    Vec3* torque = m_particles.torque.data();
    const std::int32_t* species = m_species_of.data();
    const WallCandidate* candidate = m_wall_candidates.data();
    ContactHistory* history = m_wall_history.data();
    std::uint8_t* active = m_wall_active.data();
    const std::size_t count = m_wall_candidates.size();
    // The wrench's sums in scalars (kept in registers, not in memory).
    Real wrench_fx = 0.0, wrench_fy = 0.0, wrench_fz = 0.0;
    Real wrench_mx = 0.0, wrench_my = 0.0, wrench_mz = 0.0;
    ContactEnergy energy;
    Real separation = 0.0;
    Real work = 0.0;
    Index contacts = 0;
    Real worst = 0.0;
    // As pair_forces(): the wall contacts gathered into batches of one parameter set, the law
    // over each batch, the results scattered in contact order.
    ContactBatch& batch = m_batch;
    batch.size = 0;
    WallSlot* slot = m_wall_slot.data();
    const ContactParameters* batch_params = nullptr;
    auto flush = [&]() {
        contact_forces(*batch_params, batch, dt);
        for (std::size_t b = 0; b < batch.size; ++b) {
            const WallSlot& ws = slot[b];
            const std::int32_t k = ws.particle;
            const Real nx = batch.normal_x[b];
            const Real ny = batch.normal_y[b];
            const Real nz = batch.normal_z[b];
            const Real fx = batch.force_x[b];
            const Real fy = batch.force_y[b];
            const Real fz = batch.force_z[b];
            const Real arm = -radius[k];  // arm = -r n
            add_to(force[k].data(), fx, fy, fz);
            const Cross t = cross(arm * nx, arm * ny, arm * nz, batch.tangential_x[b],
                                  batch.tangential_y[b], batch.tangential_z[b]);
            add_to(torque[k].data(), t.x, t.y, t.z);
            wrench_fx -= fx;
            wrench_fy -= fy;
            wrench_fz -= fz;
            const Cross moment =
                cross(ws.point.x() - motion.position.x(), ws.point.y() - motion.position.y(),
                      ws.point.z() - motion.position.z(), -fx, -fy, -fz);
            wrench_mx += moment.x;
            wrench_my += moment.y;
            wrench_mz += moment.z;
            if (moving) {
                work += dot(fx, fy, fz, ws.wall_velocity) * dt;
            }
            history[ws.candidate] = batch.history(b);
            active[ws.candidate] = 1;
            energy += batch.energy(b);
            worst = std::max(worst, batch.overlap[b] / radius[k]);
        }
        contacts += static_cast<Index>(batch.size);
        batch.size = 0;
    };
    for (std::size_t c = 0; c < count; ++c) {
        const std::int32_t k = candidate[c].particle;
        const std::int32_t feature = candidate[c].feature;
        const Real r = radius[k];
        const Vec3 xb = motion.to_body(x[k]);
        const Real overlap = r - wall_distance(m_container, planes, xb, feature);
        const ContactParameters* p = &m_wall_params[static_cast<std::size_t>(species[k])];
        if (!(overlap > 0.0)) {
            // A contact that ended loses what its springs held at its last step.
            if (active[c] != 0) {
                separation += elastic_energy_of(*p, history[c]);
                history[c] = ContactHistory{};
                active[c] = 0;
            }
            continue;
        }
        if (p != batch_params) {
            if (batch.size > 0) {
                flush();
            }
            batch_params = p;
        }
        // The normal and the wall point closest to the centre, as wall_contacts() has them.
        Vec3 normal;
        Vec3 point_body = xb;
        if (feature == 0 && cylinder) {
            const Real wall = 0.5 * m_container.diameter;
            const Real rho = std::hypot(xb.x(), xb.y());
            const Vec3 body =
                rho > 0.0 ? Vec3(-xb.x() / rho, -xb.y() / rho, 0.0) : Vec3(-1.0, 0.0, 0.0);
            normal = rot * body;
            point_body = Vec3(-wall * body.x(), -wall * body.y(), xb.z());
        } else {
            const WallPlane& plane = planes[static_cast<std::size_t>(feature)];
            normal = plane_normal[static_cast<std::size_t>(feature)];
            point_body[plane.axis] = plane.side * plane.half;
        }
        const Vec3 point = motion.to_world(point_body);
        // The wall point's velocity at the end of the step (for the dashpots and the work) and
        // over the step (for the spring's drift).
        Vec3 wall_velocity = Vec3::Zero();
        Vec3 wall_drift = Vec3::Zero();
        if (moving) {
            wall_velocity = motion.velocity_at(point);
            wall_drift = 0.5 * (wall_velocity + before.velocity_at(point));
        }
        // An inactive candidate's history is the empty one (a new contact starts from no
        // spring, which the batch's rotation keeps zero).
        const Vec3 arm = -r * normal;
        const Vec3 vrel = v[k] + w[k].cross(arm) - wall_drift;
        const Vec3 urel = pv[k] + pw[k].cross(arm) - wall_velocity;
        slot[batch.size] = {k, static_cast<std::int32_t>(c), point, wall_velocity};
        batch.push({overlap, normal, vrel, urel - vrel}, history[c]);
        if (batch.full()) {
            flush();
        }
    }
    if (batch.size > 0) {
        flush();
    }
    m_wrench.force = Vec3(wrench_fx, wrench_fy, wrench_fz);
    m_wrench.moment = Vec3(wrench_mx, wrench_my, wrench_mz);
    m_flows.normal_damping += energy.normal_damping;
    m_flows.tangential_damping += energy.tangential_damping;
    m_flows.friction += energy.friction;
    m_flows.tangential_stiffening += energy.tangential_stiffening;
    m_flows.wall_work += work;
    m_flows.separation += separation;
    m_wall_contacts = contacts;
    m_max_wall_overlap_ratio = worst;
}

void DemWorld::impactor_force(Real dt) {
    m_plate_force = Vec3::Zero();
    if (!m_impactor) {
        return;
    }
    Impactor& imp = *m_impactor;
    const Vec3 previous_force = imp.force;
    const Vec3 previous_torque = imp.torque;
    imp.force = imp.mass * m_options.gravity;
    imp.torque = Vec3::Zero();
    const Vec3 normal = Vec3::UnitZ();
    const Real overlap = imp.radius - (imp.position.z() - m_plate_point.z());
    if (overlap <= 0.0) {
        if (m_plate_active) {
            m_flows.separation += elastic_energy_of(m_plate_params, m_plate_history);
        }
        m_plate_active = false;
        m_plate_history = {};
        return;
    }
    ContactHistory state = m_plate_history;
    if (m_plate_active) {
        state.spring = rotate_into_tangent_plane(state.spring, normal);
    } else {
        state = ContactHistory{};
    }
    const Vec3 arm = -imp.radius * normal;
    const Vec3 vrel = imp.velocity + imp.angular_velocity.cross(arm) -
                      0.5 * (m_plate_velocity + m_previous_plate_velocity);
    const Vec3 urel =
        imp.velocity + (0.5 * dt / imp.mass) * previous_force +
        (imp.angular_velocity + (0.5 * dt / imp.inertia) * previous_torque).cross(arm) -
        m_plate_velocity;
    const ContactForce c =
        contact_force(m_plate_params, {overlap, normal, vrel, urel - vrel}, state, dt);
    imp.force += c.force;
    imp.torque += arm.cross(c.tangential_force);
    m_plate_force = -c.force;
    m_plate_history = c.history;
    m_plate_active = true;
    m_flows.normal_damping += c.energy.normal_damping;
    m_flows.tangential_damping += c.energy.tangential_damping;
    m_flows.friction += c.energy.friction;
    m_flows.tangential_stiffening += c.energy.tangential_stiffening;
    m_flows.plate_work += c.force.dot(m_plate_velocity) * dt;
}

void DemWorld::compute_forces(Real dt, bool reset) {
    sync_sizes();
    update_neighbours();
    if (reset) {
        const Index n = m_particles.size();
        const Vec3 g = m_options.gravity;
        for (Index k = 0; k < n; ++k) {
            m_particles.force[k] = m_particles.mass[k] * g;
            m_particles.torque[k] = Vec3::Zero();
        }
    }
    pair_forces(dt);
    wall_forces(dt);
    impactor_force(dt);
    m_forces_valid = true;
}

void DemWorld::evaluate_forces() {
    // dt = 0: the springs do not advance and no energy is booked; the walls have not moved.
    sync_sizes();
    m_predicted_velocity.assign(m_particles.velocity.begin(), m_particles.velocity.end());
    m_predicted_spin.assign(m_particles.angular_velocity.begin(),
                            m_particles.angular_velocity.end());
    m_previous_container_motion = m_container_motion;
    m_previous_plate_velocity = m_plate_velocity;
    compute_forces(0.0);
    if (!m_ledger_started) {
        reset_energy();
    }
}

void DemWorld::step(Real dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        throw RunError("DEM: the time step must be positive and finite");
    }
    if (!m_forces_valid) {
        evaluate_forces();
    }
    const Index n = m_particles.size();
    const Real half = 0.5 * dt;
    // The particle arrays as flat x, y, z reals; none without particles (an empty vector's
    // data() may be null, and reading a member through it is undefined).
    const auto flat = [](std::vector<Vec3>& vectors) {
        return vectors.empty() ? nullptr : vectors.front().data();
    };
    Real* x = flat(m_particles.position);
    Real* v = flat(m_particles.velocity);
    Real* w = flat(m_particles.angular_velocity);
    Real* f = flat(m_particles.force);
    Real* t = flat(m_particles.torque);
    const Real* inv_m = m_inv_mass3.data();
    const Real* inv_i = m_inv_inertia3.data();
    const std::size_t n3 = 3 * static_cast<std::size_t>(n);
    kick_and_drift(n3, dt, x, v, w, f, t, inv_m, inv_i, m_weight3.data(),
                   flat(m_predicted_velocity), flat(m_predicted_spin));
    if (m_impactor) {
        Impactor& imp = *m_impactor;
        imp.velocity += (half / imp.mass) * imp.force;
        imp.angular_velocity += (half / imp.inertia) * imp.torque;
        imp.position += dt * imp.velocity;
    }
    compute_forces(dt, false);
    const bool finite = kick(n3, dt, x, v, w, f, t, inv_m, inv_i);
    if (m_impactor) {
        Impactor& imp = *m_impactor;
        imp.velocity += (half / imp.mass) * imp.force;
        imp.angular_velocity += (half / imp.inertia) * imp.torque;
    }
    m_previous_container_motion = m_container_motion;
    m_previous_plate_velocity = m_plate_velocity;
    m_time += dt;
    ++m_steps;
    if (!finite) {
        for (Index k = 0; k < n; ++k) {
            if (!std::isfinite(m_particles.position[k].sum() + m_particles.velocity[k].sum())) {
                throw RunError("DEM: particle " + std::to_string(k) +
                               " left the finite numbers (time step too large?)");
            }
        }
    }
}

Real DemWorld::elastic_energy() const {
    // Each active contact's history holds its overlap and spring of the last evaluation.
    Real u = 0.0;
    const auto pairs = m_neighbours.pairs();
    const std::size_t s = m_species.size();
    for (std::size_t k = 0; k < pairs.size() && k < m_pair_active.size(); ++k) {
        if (m_pair_active[k]) {
            const ContactParameters& p =
                m_pair_params[static_cast<std::size_t>(m_species_of[pairs[k].i]) * s +
                              static_cast<std::size_t>(m_species_of[pairs[k].j])];
            u += elastic_energy_of(p, m_pair_history[k]);
        }
    }
    for (std::size_t c = 0; c < m_wall_candidates.size(); ++c) {
        if (m_wall_active[c] != 0) {
            const auto k = static_cast<std::size_t>(m_wall_candidates[c].particle);
            u += elastic_energy_of(m_wall_params[static_cast<std::size_t>(m_species_of[k])],
                                   m_wall_history[c]);
        }
    }
    if (m_impactor && m_plate_active) {
        u += elastic_energy_of(m_plate_params, m_plate_history);
    }
    return u;
}

EnergyLedger DemWorld::energy() const {
    EnergyLedger e = m_flows;
    e.kinetic_translational = 0.0;
    e.kinetic_rotational = 0.0;
    e.potential = 0.0;
    const Vec3 g = m_options.gravity;
    for (Index k = 0; k < m_particles.size(); ++k) {
        e.kinetic_translational +=
            0.5 * m_particles.mass[k] * m_particles.velocity[k].squaredNorm();
        e.kinetic_rotational +=
            0.5 * m_particles.inertia[k] * m_particles.angular_velocity[k].squaredNorm();
        e.potential -= m_particles.mass[k] * g.dot(m_particles.position[k]);
    }
    if (m_impactor) {
        const Impactor& imp = *m_impactor;
        e.kinetic_translational += 0.5 * imp.mass * imp.velocity.squaredNorm();
        e.kinetic_rotational += 0.5 * imp.inertia * imp.angular_velocity.squaredNorm();
        e.potential -= imp.mass * g.dot(imp.position);
    }
    e.elastic = elastic_energy();
    return e;
}

void DemWorld::reset_energy() {
    if (!m_forces_valid) {
        m_ledger_started = true;  // so that evaluate_forces() does not call back here
        evaluate_forces();
    }
    m_flows = EnergyLedger{};
    m_flows.initial = energy().mechanical();
    m_ledger_started = true;
}

std::vector<HertzPair> DemWorld::hertz_pairs() const {
    std::vector<HertzPair> out;
    auto name = [&](std::int32_t m) -> const std::string& {
        return m_material_names[static_cast<std::size_t>(m)];
    };
    auto body = [&](const Species& s) {
        return sphere_body(m_materials.material(name(s.material)), s.radius);
    };
    const ContactBody wall = wall_body(m_materials.material(name(m_wall_material)));
    for (const Species& a : m_species) {
        for (const Species& b : m_species) {
            out.push_back(
                hertz_pair(body(a), body(b),
                           m_materials.pair(name(a.material), name(b.material)).restitution));
        }
        out.push_back(hertz_pair(
            body(a), wall, m_materials.pair(name(a.material), name(m_wall_material)).restitution));
    }
    if (m_impactor) {
        const std::string& material = name(m_impactor->material);
        out.push_back(hertz_pair(sphere_body(m_materials.material(material), m_impactor->radius),
                                 wall_body(m_materials.material(name(m_plate_material))),
                                 m_materials.pair(material, name(m_plate_material)).restitution));
    }
    return out;
}

const ContactParameters& DemWorld::pair_parameters(Index a, Index b) const {
    return m_pair_params[static_cast<std::size_t>(m_species_of[a]) * m_species.size() +
                         static_cast<std::size_t>(m_species_of[b])];
}

}  // namespace pdamp

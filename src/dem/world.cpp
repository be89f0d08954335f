#include "pdamp/dem/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/core.h>

#include "detail/lane_helpers.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/fill.hpp"

namespace pdamp {
namespace {

// The integrator's loops run over the 3N components of the particles' vectors as one flat
// array, with the per-particle factors repeated for each component (DemWorld::sync_sizes):
// plain element-wise loops that vectorise without shuffles. The operations are those of the
// Vec3 form in the same order.

/// v += dt/2 F/m, the predicted velocity u = v + dt/2 F/m, x += dt v, and the same for the
/// spin, of which the contact passes take r w and r u_w (a contact point at arm -r n moves by
/// w x (-r n) = n x (r w), a pair's two ends by n x (r_i w_i + r_j w_j)); then the force and
/// torque reset to gravity and zero for the next evaluation; false if a position is not finite.
PDAMP_VECTOR_CLONES bool kick_and_drift(std::size_t n3, Real dt, Real* __restrict x,
                                        Real* __restrict v, Real* __restrict w, Real* __restrict f,
                                        Real* __restrict t, const Real* __restrict inv_m,
                                        const Real* __restrict inv_i, const Real* __restrict weight,
                                        const Real* __restrict radius, Real* __restrict pv,
                                        Real* __restrict rw, Real* __restrict rpw) {
    const Real half = 0.5 * dt;
    const Real largest = std::numeric_limits<Real>::max();
    int finite = 1;
    for (std::size_t e = 0; e < n3; ++e) {
        const Real dv = (half * inv_m[e]) * f[e];
        const Real dw = (half * inv_i[e]) * t[e];
        const Real ve = v[e] + dv;
        const Real we = w[e] + dw;
        v[e] = ve;
        w[e] = we;
        pv[e] = ve + dv;
        rw[e] = radius[e] * we;
        rpw[e] = radius[e] * (we + dw);
        const Real xe = x[e] + dt * ve;
        x[e] = xe;
        f[e] = weight[e];
        t[e] = 0.0;
        finite &= std::abs(xe) <= largest ? 1 : 0;  // false for NaN as for infinity
    }
    return finite != 0;
}

/// v += dt/2 F/m and the same for the spin; false if a velocity is not finite.
PDAMP_VECTOR_CLONES bool kick(std::size_t n3, Real dt, Real* __restrict v, Real* __restrict w,
                              const Real* __restrict f, const Real* __restrict t,
                              const Real* __restrict inv_m, const Real* __restrict inv_i) {
    const Real half = 0.5 * dt;
    const Real largest = std::numeric_limits<Real>::max();
    int finite = 1;
    for (std::size_t e = 0; e < n3; ++e) {
        const Real ve = v[e] + (half * inv_m[e]) * f[e];
        v[e] = ve;
        w[e] += (half * inv_i[e]) * t[e];
        finite &= std::abs(ve) <= largest ? 1 : 0;  // false for NaN as for infinity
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

ContactSnapshot DemWorld::contact_snapshot() const {
    return {m_contact_list.touching(), m_walls.touching()};
}

void DemWorld::restore_contacts(const ContactSnapshot& snapshot) {
    const auto n = static_cast<std::int32_t>(m_particles.size());
    const auto check = [](bool ok, std::string_view what) {
        if (!ok) {
            throw RunError(fmt::format("DEM: a restored contact {}", what));
        }
    };
    for (std::size_t k = 0; k < snapshot.pairs.size(); ++k) {
        const ContactRecord& r = snapshot.pairs[k];
        check(r.first >= 0 && r.first < r.second && r.second < n, "joins unknown particles");
        check(
            k == 0 || snapshot.pairs[k - 1].first < r.first ||
                (snapshot.pairs[k - 1].first == r.first && snapshot.pairs[k - 1].second < r.second),
            "pair is out of (i, j) order");
    }
    for (std::size_t k = 0; k < snapshot.walls.size(); ++k) {
        const ContactRecord& r = snapshot.walls[k];
        check(
            r.first >= 0 && r.first < n && r.second >= 0 && r.second < m_container.feature_count(),
            "joins an unknown particle or wall");
        check(
            k == 0 || snapshot.walls[k - 1].second < r.second ||
                (snapshot.walls[k - 1].second == r.second && snapshot.walls[k - 1].first < r.first),
            "wall contact is out of (feature, particle) order");
    }
    sync_sizes();
    m_contact_list.restore(m_particles, snapshot.pairs, m_species_of, m_species.size());
    m_walls.restore(snapshot.walls);
    // Both lists are rebuilt, and merge the restored histories in, at the next evaluation.
    m_neighbours.invalidate();
    m_forces_valid = false;
}

void DemWorld::sync_sizes() {
    const auto n = static_cast<std::size_t>(m_particles.size());
    if (n != m_sized_for || m_weight3.size() != 3 * n) {
        // The integrator's per-component factors (kick_and_drift, kick).
        m_inv_mass3.resize(3 * n);
        m_inv_inertia3.resize(3 * n);
        m_weight3.resize(3 * n);
        m_radius3.resize(3 * n);
        for (std::size_t k = 0; k < n; ++k) {
            for (std::size_t c = 0; c < 3; ++c) {
                m_inv_mass3[3 * k + c] = m_particles.inv_mass[k];
                m_inv_inertia3[3 * k + c] = m_particles.inv_inertia[k];
                m_radius3[3 * k + c] = m_particles.radius[k];
                m_weight3[3 * k + c] =
                    m_particles.mass[k] * m_options.gravity[static_cast<Index>(c)];
            }
        }
    }
    m_predicted_velocity.resize(n, Vec3::Zero());
    m_spin_arm.resize(n, Vec3::Zero());
    m_predicted_spin_arm.resize(n, Vec3::Zero());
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
    // (the two lists see to that, pair_contacts.hpp) and the container has not moved too far
    // (wall_candidates.hpp).
    if (m_walls.container_moved(m_container_motion, m_neighbours.skin())) {
        m_neighbours.invalidate();
    }
    // One displacement check a step, the contact list's; the neighbour list is checked (with
    // the reserve the contact list needs) only when the contact list is rebuilt.
    ++m_contact_list_age;
    if (!m_neighbours.stale() && !m_contact_list.stale(m_particles)) {
        return;
    }
    // The contact list's skin follows how long its lists last (a function of the trajectory
    // alone, so runs stay bit-identical; the contacts found do not depend on it): thin,
    // PairContacts::skin_fraction, while they last (a bed at rest, the default run), up to four
    // times thicker where particles fly and a thin list would be rebuilt every step or two (a
    // hard-shaken bed: 1.18x the one-level list's time at s/200, 1.08x adaptive).
    if (m_contact_list.builds() > 0) {
        if (m_contact_list_age < 4) {
            m_contact_skin_fraction =
                std::min(4.0 * PairContacts::skin_fraction, 2.0 * m_contact_skin_fraction);
        } else if (m_contact_list_age > 64) {
            m_contact_skin_fraction =
                std::max(PairContacts::skin_fraction, 0.5 * m_contact_skin_fraction);
        }
    }
    m_contact_list_age = 0;
    const Real near_skin = m_contact_skin_fraction * m_neighbours.skin();
    if (m_neighbours.update(m_particles, near_skin)) {
        m_walls.build(m_particles, m_container, m_container_motion, m_neighbours.skin());
    }
    m_flows.separation += m_contact_list.build(m_particles, m_neighbours.pairs(), near_skin,
                                               m_species_of, m_species.size(), m_pair_params);
}

void DemWorld::book(const detail::PassTotals& totals) {
    m_flows.normal_damping += totals.energy.normal_damping;
    m_flows.tangential_damping += totals.energy.tangential_damping;
    m_flows.friction += totals.energy.friction;
    m_flows.tangential_stiffening += totals.energy.tangential_stiffening;
    m_flows.rolling += totals.energy.rolling;
    m_flows.wall_work += totals.wall_work;
    m_flows.separation += totals.separation;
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
    const ContactHistory state = m_plate_active ? m_plate_history : ContactHistory{};
    const Vec3 arm = -imp.radius * normal;
    const Vec3 vrel = imp.velocity + imp.angular_velocity.cross(arm) -
                      0.5 * (m_plate_velocity + m_previous_plate_velocity);
    const Vec3 urel =
        imp.velocity + (0.5 * dt / imp.mass) * previous_force +
        (imp.angular_velocity + (0.5 * dt / imp.inertia) * previous_torque).cross(arm) -
        m_plate_velocity;
    const Vec3 spin = imp.angular_velocity + (0.5 * dt / imp.inertia) * previous_torque;
    const ContactForce c =
        contact_force(m_plate_params, {overlap, normal, vrel, urel - vrel, spin}, state, dt);
    imp.force += c.force;
    imp.torque += arm.cross(c.tangential_force) + c.rolling_torque;
    m_plate_force = -c.force;
    m_plate_history = c.history;
    m_plate_active = true;
    m_flows.normal_damping += c.energy.normal_damping;
    m_flows.tangential_damping += c.energy.tangential_damping;
    m_flows.friction += c.energy.friction;
    m_flows.tangential_stiffening += c.energy.tangential_stiffening;
    m_flows.rolling += c.energy.rolling;
    m_flows.plate_work += c.force.dot(m_plate_velocity) * dt;
    // The ball against the plate surface: R* is the ball's radius.
    detail::PassTotals ball;
    ball.max_overlap_ratio = overlap / imp.radius;
    if (state.overlap <= 0.0 && -normal.dot(urel) > 0.0) {
        ball.shortest_contact_time = detail::contact_time_at(m_plate_params, -normal.dot(urel));
    }
    m_watch.deepest_plate_overlap_m = std::max(m_watch.deepest_plate_overlap_m, overlap);
    watch(ball, "ball-plate", dt);
}

void DemWorld::watch(const detail::PassTotals& totals, const char* kind, Real dt) {
    if (totals.shortest_contact_time < m_watch.shortest_contact_time_s) {
        m_watch.shortest_contact_time_s = totals.shortest_contact_time;
        m_watch.shortest_contact_step = dt > 0.0 ? m_steps + 1 : m_steps;
        m_watch.shortest_contact_at_s = m_time + dt;
        m_watch.shortest_contact_kind = kind;
    }
    if (!(totals.max_overlap_ratio <= m_options.max_overlap_fraction)) {
        stop_for_overlap(dt);
    }
}

void DemWorld::stop_for_overlap(Real dt) const {
    // The deepest contact, found again by a scan (this runs once, when the run stops).
    Real ratio = 0.0, overlap = 0.0, r_star = 0.0;
    std::string who;
    const auto consider = [&](Real d, Real radius, const std::string& name) {
        if (d / radius > ratio || who.empty()) {
            ratio = d / radius;
            overlap = d;
            r_star = radius;
            who = name;
        }
    };
    const Particles& p = m_particles;
    for (std::size_t c = 0; c < m_contact_list.size(); ++c) {
        const std::int32_t i = m_contact_list.first()[c];
        const std::int32_t j = m_contact_list.second()[c];
        const Real d = m_contact_list.reach()[c] - (p.position[i] - p.position[j]).norm();
        consider(d,
                 m_pair_params[static_cast<std::size_t>(m_contact_list.kind()[c])].effective_radius,
                 fmt::format("particles {} and {}", i, j));
    }
    for (Index k = 0; k < p.size(); ++k) {
        const Vec3 centre = m_container_motion.to_body(p.position[k]);
        for (int f = 0; f < m_container.feature_count(); ++f) {
            consider(p.radius[k] - m_container.wall_distance(centre, f), p.radius[k],
                     fmt::format("particle {} with wall {}", k, f));
        }
    }
    if (m_impactor) {
        const Impactor& imp = *m_impactor;
        consider(imp.radius - (imp.position.z() - m_plate_point.z()), imp.radius,
                 "the ball with the plate");
    }
    throw RunError(fmt::format(
        "DEM: at step {} (t = {:.9g} s, dt = {:g} s) the contact of {} overlaps {:.4g} m, "
        "{:.3g} of R* = {:.4g} m, beyond the {:g} to which Hertz's law holds (or the sphere "
        "went through within one step): the contact is faster than the time step resolves "
        "(time.max_contact_speed, time.dt) or than the model holds",
        dt > 0.0 ? m_steps + 1 : m_steps, m_time + dt, dt, who, overlap, ratio, r_star,
        m_options.max_overlap_fraction));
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
    const detail::ParticleMotion motion{m_particles.position.data(), m_particles.velocity.data(),
                                        m_predicted_velocity.data(), m_spin_arm.data(),
                                        m_predicted_spin_arm.data(), m_particles.radius.data(),
                                        m_species_of.data()};
    const detail::ParticleLoads loads{m_particles.force.data(), m_particles.torque.data()};
    const detail::PassTotals pairs =
        detail::pair_pass(m_contact_list, m_pair_params, motion, loads, m_scratch, dt);
    book(pairs);
    watch(pairs, "particle-particle", dt);
    m_pair_contacts = pairs.contacts;
    const detail::PassTotals walls =
        detail::wall_pass(m_walls, {m_container, m_container_motion, m_previous_container_motion},
                          m_wall_params, motion, loads, m_scratch, dt);
    book(walls);
    watch(walls, "particle-wall", dt);
    m_wrench = walls.wrench;
    m_wall_contacts = walls.contacts;
    m_max_wall_overlap_ratio = walls.max_overlap_ratio;
    impactor_force(dt);
    m_forces_valid = true;
}

void DemWorld::evaluate_forces() {
    // dt = 0: the springs do not advance and no energy is booked; the walls have not moved.
    sync_sizes();
    m_predicted_velocity.assign(m_particles.velocity.begin(), m_particles.velocity.end());
    for (Index k = 0; k < m_particles.size(); ++k) {
        const Vec3 arm = m_particles.radius[k] * m_particles.angular_velocity[k];
        m_spin_arm[static_cast<std::size_t>(k)] = arm;
        m_predicted_spin_arm[static_cast<std::size_t>(k)] = arm;
    }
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
    // The step's number and end time name a particle that left the finite numbers, in the
    // drift (before the neighbour grid takes its position) or in the final kick.
    const auto stop_if_not_finite = [&](bool finite) {
        if (finite) {
            return;
        }
        for (Index k = 0; k < n; ++k) {
            if (!std::isfinite(m_particles.position[k].sum() + m_particles.velocity[k].sum())) {
                throw RunError(fmt::format(
                    "DEM: particle {} left the finite numbers at step {} (t = {:.9g} s, "
                    "dt = {:g} s): time step too large?",
                    k, m_steps + 1, m_time + dt, dt));
            }
        }
    };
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
    stop_if_not_finite(kick_and_drift(n3, dt, x, v, w, f, t, inv_m, inv_i, m_weight3.data(),
                                      m_radius3.data(), flat(m_predicted_velocity),
                                      flat(m_spin_arm), flat(m_predicted_spin_arm)));
    if (m_impactor) {
        Impactor& imp = *m_impactor;
        imp.velocity += (half / imp.mass) * imp.force;
        imp.angular_velocity += (half / imp.inertia) * imp.torque;
        imp.position += dt * imp.velocity;
    }
    compute_forces(dt, false);
    stop_if_not_finite(kick(n3, dt, v, w, f, t, inv_m, inv_i));
    if (m_impactor) {
        Impactor& imp = *m_impactor;
        imp.velocity += (half / imp.mass) * imp.force;
        imp.angular_velocity += (half / imp.inertia) * imp.torque;
    }
    m_previous_container_motion = m_container_motion;
    m_previous_plate_velocity = m_plate_velocity;
    m_time += dt;
    ++m_steps;
}

Real DemWorld::elastic_energy() const {
    // Each active contact's history holds its overlap and spring of the last evaluation.
    Real u = 0.0;
    const ContactHistories& pairs = m_contact_list.history();
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        u += pairs.stored_energy(m_pair_params[static_cast<std::size_t>(m_contact_list.kind()[c])],
                                 c);
    }
    for (std::size_t c = 0; c < m_walls.size(); ++c) {
        const auto k = static_cast<std::size_t>(m_walls.particle(c));
        u += m_walls.history().stored_energy(
            m_wall_params[static_cast<std::size_t>(m_species_of[k])], c);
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

const ContactParameters& DemWorld::pair_parameters(Index a, Index b) const {
    return m_pair_params[static_cast<std::size_t>(m_species_of[a]) * m_species.size() +
                         static_cast<std::size_t>(m_species_of[b])];
}

}  // namespace pdamp

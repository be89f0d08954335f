#include "pdamp/sim/settled_bed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/time_step_choice.hpp"

namespace pdamp {
namespace {

constexpr char magic[8] = {'P', 'D', 'A', 'M', 'P', 'B', 'D', '3'};

template <class T>
void put(std::string& out, const T& value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

template <class T>
bool take(const std::string& in, std::size_t& at, T& value) {
    if (at + sizeof(T) > in.size()) {
        return false;
    }
    std::memcpy(&value, in.data() + at, sizeof(T));
    at += sizeof(T);
    return true;
}

void put_contacts(std::string& out, const std::vector<ContactRecord>& records) {
    put(out, static_cast<std::uint64_t>(records.size()));
    for (const ContactRecord& r : records) {
        put(out, r.first);
        put(out, r.second);
        for (int i = 0; i < 3; ++i) {
            put(out, r.history.spring(i));
        }
        put(out, r.history.overlap);
        put(out, static_cast<std::uint64_t>(r.history.sliding ? 1 : 0));
        for (int i = 0; i < 3; ++i) {
            put(out, r.history.rolling(i));
        }
    }
}

bool take_contacts(const std::string& in, std::size_t& at, std::vector<ContactRecord>& records) {
    std::uint64_t count = 0;
    // A record takes 72 bytes: a count the file cannot hold is damage, not a size to allocate.
    if (!take(in, at, count) || count > (in.size() - at) / 72) {
        return false;
    }
    records.resize(count);
    for (ContactRecord& r : records) {
        std::uint64_t sliding = 0;
        if (!take(in, at, r.first) || !take(in, at, r.second) ||
            !take(in, at, r.history.spring(0)) || !take(in, at, r.history.spring(1)) ||
            !take(in, at, r.history.spring(2)) || !take(in, at, r.history.overlap) ||
            !take(in, at, sliding) || !take(in, at, r.history.rolling(0)) ||
            !take(in, at, r.history.rolling(1)) || !take(in, at, r.history.rolling(2))) {
            return false;
        }
        r.history.sliding = sliding != 0;
    }
    return true;
}

}  // namespace

std::string settled_bed_key(const CaseConfig& config, int particle_count, Real settle_dt) {
    std::ostringstream key;
    key << "format=pdamp-bed-" << settled_bed_format_version << "\n";
    const ContainerConfig& c = *config.container;
    key << "container.shape=" << (c.shape == ContainerShape::box ? "box" : "cylinder") << "\n"
        << "container.inner_length=" << hex_real(c.inner_length) << "\n"
        << "container.inner_width=" << hex_real(c.inner_width) << "\n"
        << "container.inner_diameter=" << hex_real(c.inner_diameter) << "\n"
        << "container.inner_height=" << hex_real(c.inner_height) << "\n";
    const ParticlesConfig& p = config.particles;
    key << "particles.count=" << particle_count << "\nparticles.diameter=" << hex_real(p.diameter)
        << "\nparticles.seed=" << p.seed << "\n";
    for (const std::string& name : {p.material, c.wall_material}) {
        const Material& m = config.materials.material(name);
        key << "material." << name << "=" << hex_real(m.density) << ","
            << hex_real(m.youngs_modulus) << "," << hex_real(m.poisson_ratio) << "\n";
    }
    for (const std::string& other : {p.material, c.wall_material}) {
        const ContactPair pair = config.materials.pair(p.material, other);
        key << "pair." << MaterialTable::pair_key(p.material, other) << "="
            << hex_real(pair.restitution) << "," << hex_real(pair.friction_static) << ","
            << hex_real(pair.friction_kinetic);
        if (pair.rolling_model != RollingModel::none) {
            key << ",rolling=" << static_cast<int>(pair.rolling_model) << ","
                << hex_real(pair.rolling_friction);
        }
        key << "\n";
    }
    key << "gravity=" << hex_real(standard_gravity) << "\nsettle.dt=" << hex_real(settle_dt)
        << "\nsettle.max_time=" << hex_real(config.time.settle_time) << "\n";
    return key.str();
}

std::filesystem::path settled_bed_cache_path(std::uint64_t hash) {
    return basis_cache_dir() / ("bed-" + hash_hex(hash) + ".bin");
}

Real settling_time_step(const CaseConfig& config, Real impact_dt) {
    CaseConfig settling = config;
    settling.impactor.enabled = false;
    settling.time.dt = 0.0;
    settling.time.max_contact_speed =
        std::max(0.5, 2.0 * std::sqrt(2.0 * standard_gravity * config.container->inner_height));
    return std::max(impact_dt, choose_time_step(settling).dt_s);
}

std::uint64_t settled_bed_hash(const CaseConfig& config, int particle_count, Real impact_dt) {
    return fnv1a64(settled_bed_key(config, particle_count, settling_time_step(config, impact_dt)));
}

void write_settled_bed(const std::filesystem::path& path, std::uint64_t hash,
                       const SettledBed& bed) {
    std::string out(magic, sizeof magic);
    put(out, hash);
    put(out, static_cast<std::uint64_t>(bed.position.size()));
    for (std::size_t k = 0; k < bed.position.size(); ++k) {
        for (const Vec3* v : {&bed.position[k], &bed.velocity[k], &bed.angular_velocity[k]}) {
            for (int i = 0; i < 3; ++i) {
                put(out, (*v)(i));
            }
        }
    }
    for (const Vec3* v : {&bed.mean_wrench.force, &bed.mean_wrench.moment}) {
        for (int i = 0; i < 3; ++i) {
            put(out, (*v)(i));
        }
    }
    put(out, bed.settle_time_s);
    put(out, static_cast<std::uint64_t>(bed.at_rest ? 1 : 0));
    put_contacts(out, bed.contacts.pairs);
    put_contacts(out, bed.contacts.walls);
    put(out, fnv1a64(out));
    write_file_atomically(path, out);
}

std::optional<SettledBed> read_settled_bed(const std::filesystem::path& path, std::uint64_t hash) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        return std::nullopt;
    }
    const std::string in((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (in.size() < sizeof magic + 8 || std::memcmp(in.data(), magic, sizeof magic) != 0) {
        return std::nullopt;
    }
    std::uint64_t checksum = 0;
    std::size_t tail = in.size() - sizeof checksum;
    if (!take(in, tail, checksum) ||
        checksum != fnv1a64(std::string_view(in).substr(0, in.size() - 8))) {
        return std::nullopt;
    }
    std::size_t at = sizeof magic;
    std::uint64_t stored_hash = 0, count = 0;
    if (!take(in, at, stored_hash) || stored_hash != hash || !take(in, at, count)) {
        return std::nullopt;
    }
    SettledBed bed;
    bed.position.resize(count);
    bed.velocity.resize(count);
    bed.angular_velocity.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
        for (Vec3* v : {&bed.position[k], &bed.velocity[k], &bed.angular_velocity[k]}) {
            for (int i = 0; i < 3; ++i) {
                if (!take(in, at, (*v)(i))) {
                    return std::nullopt;
                }
            }
        }
    }
    for (Vec3* v : {&bed.mean_wrench.force, &bed.mean_wrench.moment}) {
        for (int i = 0; i < 3; ++i) {
            if (!take(in, at, (*v)(i))) {
                return std::nullopt;
            }
        }
    }
    std::uint64_t at_rest = 0;
    if (!take(in, at, bed.settle_time_s) || !take(in, at, at_rest) ||
        !take_contacts(in, at, bed.contacts.pairs) || !take_contacts(in, at, bed.contacts.walls) ||
        at != in.size() - 8) {
        return std::nullopt;
    }
    bed.at_rest = at_rest != 0;
    return bed;
}

}  // namespace pdamp

#include "pdamp/sim/effective_field_cache.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/file_lock.hpp"
#include "pdamp/core/hash.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/settled_bed.hpp"
#include "pdamp/sim/time_step_choice.hpp"

namespace pdamp {
namespace {

std::string hex_list(const std::vector<Real>& values) {
    std::string out;
    for (std::size_t k = 0; k < values.size(); ++k) {
        out += (k > 0 ? "," : "") + hex_real(values[k]);
    }
    return out;
}

/// The comma-separated reals of `text`; nullopt when one does not parse.
std::optional<std::vector<Real>> parse_list(const std::string& text) {
    std::vector<Real> values;
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        char* end = nullptr;
        const Real value = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || !std::isfinite(value)) {
            return std::nullopt;
        }
        values.push_back(value);
    }
    return values;
}

}  // namespace

CaseConfig effective_field_case(const CaseConfig& config, const ModalBasis& basis) {
    CaseConfig shaken = config;
    const ParticleLoad load = particle_load(config.particles, config.materials, basis.m1_kg);
    // The count as realised, so the shaker needs no basis and settles `run`'s very bed.
    shaken.particles.count = load.count;
    shaken.particles.mass_ratio.reset();
    if (shaken.shake.frequency_hz.empty()) {
        const Real f1 = basis.frequencies_hz(0);
        shaken.shake.frequency_hz = {f1 / std::sqrt(1.0 + load.mass_ratio), f1};
    }
    return shaken;
}

std::uint64_t effective_field_hash(const CaseConfig& shaken, int particle_count) {
    const ShakeConfig& s = shaken.shake;
    CaseConfig first = shaken;
    first.particles.seed = s.seeds.empty() ? shaken.particles.seed : s.seeds.front();
    const Real impact_dt = choose_time_step(shaken).dt_s;
    std::ostringstream key;
    key << "format=pdamp-effective-field-" << effective_field_format_version << "\n"
        << settled_bed_key(first, particle_count, settling_time_step(first, impact_dt))
        << "shake.direction=" << static_cast<int>(s.direction)
        << "\nshake.frequency=" << hex_list(s.frequency_hz)
        << "\nshake.acceleration=" << hex_list(s.acceleration) << "\nshake.cycles=" << s.cycles
        << "\nshake.discard_cycles=" << s.discard_cycles << "\nshake.seeds=";
    for (const std::uint64_t seed : s.seeds) {
        key << seed << ",";
    }
    key << "\ncontainer.wall_thickness=" << hex_real(shaken.container->wall_thickness) << "\n";
    return fnv1a64(key.str());
}

void write_effective_field(const std::filesystem::path& path, std::uint64_t hash,
                           const EffectiveFieldTable& table, Real build_time_s) {
    std::ostringstream out;
    out << "format=pdamp-effective-field-" << effective_field_format_version << "\n"
        << "hash=" << hash_hex(hash) << "\n"
        << "bed_mass_kg=" << hex_real(table.bed_mass_kg) << "\n"
        << "frequencies_hz=" << hex_list(table.frequencies_hz) << "\n"
        << "gammas=" << hex_list(table.gammas) << "\n"
        << "real_over_mp=" << hex_list(table.real_over_mp) << "\n"
        << "imag_over_mp=" << hex_list(table.imag_over_mp) << "\n"
        << "build_time_s=" << hex_real(build_time_s) << "\n";
    // The last line checks every byte before it: a damaged file is measured again, never read.
    std::string text = out.str();
    text += "checksum=" + hash_hex(fnv1a64(text)) + "\n";
    write_file_atomically(path, text);
}

std::optional<std::pair<EffectiveFieldTable, Real>> read_effective_field(
    const std::filesystem::path& path, std::uint64_t hash) {
    std::ifstream file(path);
    if (!file) {
        return std::nullopt;
    }
    std::map<std::string, std::string> fields;
    std::string body;
    bool checked = false;
    for (std::string line; std::getline(file, line);) {
        if (line.starts_with("checksum=")) {
            checked = line.substr(9) == hash_hex(fnv1a64(body));
            break;
        }
        body += line + "\n";
        const auto equals = line.find('=');
        if (equals != std::string::npos) {
            fields[line.substr(0, equals)] = line.substr(equals + 1);
        }
    }
    if (!checked ||
        fields["format"] !=
            "pdamp-effective-field-" + std::to_string(effective_field_format_version) ||
        fields["hash"] != hash_hex(hash)) {
        return std::nullopt;
    }
    EffectiveFieldTable table;
    std::vector<Real> scalars;
    for (const auto& [name, into] :
         std::initializer_list<std::pair<const char*, std::vector<Real>*>>{
             {"frequencies_hz", &table.frequencies_hz},
             {"gammas", &table.gammas},
             {"real_over_mp", &table.real_over_mp},
             {"imag_over_mp", &table.imag_over_mp}}) {
        auto values = parse_list(fields[name]);
        if (!values) {
            return std::nullopt;
        }
        *into = std::move(*values);
    }
    const auto mass = parse_list(fields["bed_mass_kg"]);
    const auto build = parse_list(fields["build_time_s"]);
    if (!mass || mass->size() != 1 || !build || build->size() != 1) {
        return std::nullopt;
    }
    table.bed_mass_kg = mass->front();
    try {
        table.check();
    } catch (const RunError&) {
        return std::nullopt;
    }
    return std::pair{std::move(table), build->front()};
}

EffectiveFieldTable effective_field_of(const ShakeRunResult& result) {
    EffectiveFieldTable table;
    table.frequencies_hz = result.frequencies_hz;
    table.gammas = result.accelerations;
    table.bed_mass_kg = bed_mass_kg(result);
    const std::size_t points = table.frequencies_hz.size() * table.gammas.size();
    const std::size_t seeds = result.beds.size();
    if (seeds == 0 || result.rows.size() != points * seeds) {
        throw RunError("effective field: the shaker gave " + std::to_string(result.rows.size()) +
                       " rows for " + std::to_string(points) + " points");
    }
    table.real_over_mp.assign(points, 0.0);
    table.imag_over_mp.assign(points, 0.0);
    // Rows run frequency slowest, then Gamma, then seed (sim/shake_run.hpp).
    for (std::size_t r = 0; r < result.rows.size(); ++r) {
        const ShakeRow& row = result.rows[r];
        if (!row.measurement) {
            throw RunError("effective field: the shaker's point at " +
                           std::to_string(row.frequency_hz) + " Hz, Gamma " +
                           std::to_string(row.gamma) + ", seed " + std::to_string(row.seed) +
                           " failed: " + row.error);
        }
        const std::complex<Real> m =
            row.measurement->apparent_mass_kg / row.measurement->particle_mass_kg;
        table.real_over_mp[r / seeds] += m.real() / static_cast<Real>(seeds);
        table.imag_over_mp[r / seeds] += m.imag() / static_cast<Real>(seeds);
    }
    table.check();
    return table;
}

EffectiveFieldSource load_or_build_effective_field(const CaseConfig& config,
                                                   const ModalBasis& basis,
                                                   const ShakeRunOptions& options) {
    const CaseConfig shaken = effective_field_case(config, basis);
    const std::uint64_t hash = effective_field_hash(shaken, *shaken.particles.count);
    EffectiveFieldSource source;
    source.path = basis_cache_dir() / ("effective-field-" + hash_hex(hash) + ".txt");
    const auto from_cache = [&] {
        auto cached = read_effective_field(source.path, hash);
        if (cached) {
            source.table = std::move(cached->first);
            source.build_time_s = cached->second;
            source.from_cache = true;
        }
        return cached.has_value();
    };
    if (from_cache()) {
        return source;
    }
    // Cases sharing the cache (a sweep's threads and ranks) measure each table once.
    const FileLock lock(source.path);
    if (from_cache()) {
        return source;
    }
    const auto start = std::chrono::steady_clock::now();
    const ShakeRunResult result = run_shake(shaken, options);
    if (result.status != RunStatus::completed) {
        throw RunError("effective field: the shaker did not complete: " + result.error);
    }
    source.table = effective_field_of(result);
    source.build_time_s = seconds_since(start);
    try {
        write_effective_field(source.path, hash, source.table, source.build_time_s);
    } catch (const RunError&) {
        // Not cached: the next run measures it again.
    }
    return source;
}

}  // namespace pdamp

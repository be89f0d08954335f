#include "pdamp/modal/modal_basis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {

namespace {

constexpr char magic[8] = {'P', 'D', 'A', 'M', 'P', 'M', 'B', '1'};

template <typename T>
void put(std::string& out, T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

void put_text(std::string& out, std::string_view text) {
    put<std::uint64_t>(out, text.size());
    out.append(text);
}

void put_block(std::string& out, std::string_view name, const MatX& values) {
    put_text(out, name);
    put<std::uint64_t>(out, static_cast<std::uint64_t>(values.rows()));
    put<std::uint64_t>(out, static_cast<std::uint64_t>(values.cols()));
    out.append(reinterpret_cast<const char*>(values.data()),
               static_cast<std::size_t>(values.size()) * sizeof(Real));
}

// A bounds-checked cursor over the file's bytes; running off the end is corruption.
class Reader {
  public:
    explicit Reader(std::string_view bytes) : m_bytes(bytes) {}

    template <typename T>
    bool get(T& value) {
        if (m_bytes.size() - m_at < sizeof(T)) {
            return false;
        }
        std::memcpy(&value, m_bytes.data() + m_at, sizeof(T));
        m_at += sizeof(T);
        return true;
    }

    bool get_text(std::string& text) {
        std::uint64_t size = 0;
        if (!get(size) || size > m_bytes.size() - m_at) {
            return false;
        }
        text.assign(m_bytes.data() + m_at, size);
        m_at += size;
        return true;
    }

    bool get_matrix(MatX& values) {
        std::uint64_t rows = 0, cols = 0;
        if (!get(rows) || !get(cols)) {
            return false;
        }
        const std::uint64_t left = (m_bytes.size() - m_at) / sizeof(Real);
        if (rows > left || (rows > 0 && cols > left / rows)) {
            return false;
        }
        values.resize(static_cast<Index>(rows), static_cast<Index>(cols));
        std::memcpy(values.data(), m_bytes.data() + m_at, rows * cols * sizeof(Real));
        m_at += rows * cols * sizeof(Real);
        return true;
    }

    [[nodiscard]] std::size_t position() const { return m_at; }

  private:
    std::string_view m_bytes;
    std::size_t m_at = 0;
};

BasisReadResult failure(BasisStatus status, std::string reason) {
    BasisReadResult result;
    result.status = status;
    result.reason = std::move(reason);
    return result;
}

}  // namespace

std::string hex_real(Real value) {
    char text[64];
    std::snprintf(text, sizeof(text), "%a", value);
    return text;
}

void write_basis_file(const std::filesystem::path& path, const ModalBasis& basis) {
    const Index n = basis.mode_count();
    if (basis.frequencies_hz.size() != n || basis.modal_mass_center_kg.size() != n ||
        (basis.container.size() > 0 && basis.container.cols() != n) || basis.impact.cols() != n ||
        basis.sensor.cols() != n || (basis.full.size() > 0 && basis.full.cols() != n) ||
        basis.enrichment_count < 0 || basis.enrichment_count >= std::max<Index>(n, 1)) {
        throw RunError("basis file: the blocks of the basis disagree on the mode count");
    }
    std::string out(magic, sizeof(magic));
    put<std::uint32_t>(out, basis_file_version);
    put<std::uint32_t>(out, 0);
    put<std::uint64_t>(out, basis.content_hash);
    put_text(out, basis.hash_key);

    MatX scalars(1, 8);
    scalars << basis.k1_n_per_m, basis.m1_kg, basis.plate_mass_kg, basis.container_mass_kg,
        basis.shift, static_cast<Real>(basis.nodes), static_cast<Real>(basis.dofs),
        static_cast<Real>(basis.elements);
    std::vector<std::pair<std::string_view, const MatX*>> blocks;
    const MatX eigenvalues = basis.eigenvalues, frequencies = basis.frequencies_hz,
               modal_mass = basis.modal_mass_center_kg;
    blocks.emplace_back("eigenvalues", &eigenvalues);
    blocks.emplace_back("frequencies_hz", &frequencies);
    blocks.emplace_back("modal_mass_center_kg", &modal_mass);
    blocks.emplace_back("scalars", &scalars);
    MatX k1_readings(1, 2);
    k1_readings << basis.k1_footprint_mean_n_per_m, basis.k1_centre_point_n_per_m;
    blocks.emplace_back("k1_readings", &k1_readings);
    const MatX enrichment = MatX::Constant(1, 1, static_cast<Real>(basis.enrichment_count));
    if (basis.enrichment_count > 0) {
        blocks.emplace_back("enrichment_count", &enrichment);
    }
    const MatX impact_modes = MatX::Constant(1, 1, static_cast<Real>(basis.impact_mode_count));
    if (basis.impact_mode_count > 0) {
        blocks.emplace_back("impact_mode_count", &impact_modes);
    }
    const MatX container_reference = basis.container_reference;
    if (basis.container.size() > 0) {
        blocks.emplace_back("container", &basis.container);
        blocks.emplace_back("container_reference", &container_reference);
    }
    blocks.emplace_back("impact", &basis.impact);
    blocks.emplace_back("sensor", &basis.sensor);
    if (basis.full.size() > 0) {
        blocks.emplace_back("full", &basis.full);
    }
    const ImpactResidual& residual = basis.impact_residual;
    MatX residual_band(residual.omega.size(), 3), residual_window(1, 3);
    if (!residual.empty()) {
        residual_band << residual.omega, residual.impact_weight, residual.sensor_weight;
        residual_window << residual.window_s, residual.step_s, residual.fit_error;
        blocks.emplace_back("impact_residual", &residual_band);
        blocks.emplace_back("impact_residual_window", &residual_window);
    }
    put<std::uint64_t>(out, blocks.size());
    for (const auto& [name, values] : blocks) {
        put_block(out, name, *values);
    }
    put<std::uint64_t>(out, fnv1a64(out));
    write_file_atomically(path, out);
}

BasisReadResult read_basis_file(const std::filesystem::path& path,
                                std::optional<std::uint64_t> expected_hash) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        return failure(BasisStatus::missing, "no basis file at '" + path.string() + "'");
    }
    std::ostringstream content;
    content << file.rdbuf();
    return parse_basis_file(content.str(), path, expected_hash);
}

BasisReadResult parse_basis_file(std::string_view bytes, const std::filesystem::path& path,
                                 std::optional<std::uint64_t> expected_hash) {
    if (bytes.size() < sizeof(magic) || std::memcmp(bytes.data(), magic, sizeof(magic)) != 0) {
        return failure(BasisStatus::not_a_basis_file,
                       "'" + path.string() + "' is not a pdamp basis file");
    }
    Reader reader(bytes);
    char skip[sizeof(magic)];
    for (char& c : skip) {
        (void)reader.get(c);
    }
    std::uint32_t version = 0, reserved = 0;
    if (!reader.get(version) || !reader.get(reserved)) {
        return failure(BasisStatus::corrupt, "'" + path.string() + "' is truncated");
    }
    if (version != basis_file_version) {
        return failure(BasisStatus::other_version,
                       "'" + path.string() + "' has format version " + std::to_string(version) +
                           ", this pdamp reads version " + std::to_string(basis_file_version));
    }
    if (bytes.size() < sizeof(magic) + 8 + 8) {
        return failure(BasisStatus::corrupt, "'" + path.string() + "' is truncated");
    }
    std::uint64_t stored_checksum = 0;
    std::memcpy(&stored_checksum, bytes.data() + bytes.size() - 8, 8);
    if (fnv1a64(bytes.substr(0, bytes.size() - 8)) != stored_checksum) {
        return failure(BasisStatus::corrupt,
                       "'" + path.string() + "' fails its checksum (truncated or damaged)");
    }
    ModalBasis basis;
    if (!reader.get(basis.content_hash) || !reader.get_text(basis.hash_key)) {
        return failure(BasisStatus::corrupt, "'" + path.string() + "' is truncated");
    }
    if (expected_hash && *expected_hash != basis.content_hash) {
        return failure(BasisStatus::stale, "'" + path.string() +
                                               "' was made for other inputs (hash " +
                                               hash_hex(basis.content_hash) + ", expected " +
                                               hash_hex(*expected_hash) + ")");
    }
    std::uint64_t block_count = 0;
    if (!reader.get(block_count)) {
        return failure(BasisStatus::corrupt, "'" + path.string() + "' is truncated");
    }
    std::map<std::string, MatX> blocks;
    for (std::uint64_t b = 0; b < block_count; ++b) {
        std::string name;
        MatX values;
        if (!reader.get_text(name) || !reader.get_matrix(values)) {
            return failure(BasisStatus::corrupt, "'" + path.string() + "' has a damaged block");
        }
        blocks[name] = std::move(values);
    }
    if (reader.position() != bytes.size() - 8) {
        return failure(BasisStatus::corrupt, "'" + path.string() + "' has trailing bytes");
    }
    for (const char* required :
         {"eigenvalues", "frequencies_hz", "modal_mass_center_kg", "scalars", "impact", "sensor"}) {
        if (blocks.find(required) == blocks.end()) {
            return failure(BasisStatus::corrupt,
                           "'" + path.string() + "' has no block '" + required + "'");
        }
    }
    const MatX& scalars = blocks["scalars"];
    const Index n = blocks["eigenvalues"].size();
    // Mesh counts stored as doubles: whole numbers an Index holds, or the file is damaged.
    const auto whole = [](Real x) { return x >= 0.0 && x < 1e15 && x == std::floor(x); };
    if (scalars.size() != 8 || blocks["frequencies_hz"].size() != n ||
        blocks["modal_mass_center_kg"].size() != n || blocks["impact"].cols() != n ||
        blocks["sensor"].cols() != n || !whole(scalars(5)) || !whole(scalars(6)) ||
        !whole(scalars(7))) {
        return failure(BasisStatus::corrupt, "'" + path.string() + "' has inconsistent blocks");
    }
    basis.eigenvalues = blocks["eigenvalues"].reshaped();
    basis.frequencies_hz = blocks["frequencies_hz"].reshaped();
    basis.modal_mass_center_kg = blocks["modal_mass_center_kg"].reshaped();
    basis.k1_n_per_m = scalars(0);
    basis.m1_kg = scalars(1);
    basis.plate_mass_kg = scalars(2);
    basis.container_mass_kg = scalars(3);
    basis.shift = scalars(4);
    basis.nodes = static_cast<Index>(scalars(5));
    basis.dofs = static_cast<Index>(scalars(6));
    basis.elements = static_cast<Index>(scalars(7));
    basis.impact = std::move(blocks["impact"]);
    basis.sensor = std::move(blocks["sensor"]);
    if (auto it = blocks.find("container"); it != blocks.end()) {
        basis.container = std::move(it->second);
    }
    if (auto it = blocks.find("container_reference");
        it != blocks.end() && it->second.size() == 3) {
        basis.container_reference = it->second.reshaped();
    }
    if (auto it = blocks.find("full"); it != blocks.end()) {
        basis.full = std::move(it->second);
    }
    if (auto it = blocks.find("k1_readings"); it != blocks.end() && it->second.size() == 2) {
        basis.k1_footprint_mean_n_per_m = it->second(0);
        basis.k1_centre_point_n_per_m = it->second(1);
    }
    if (auto it = blocks.find("enrichment_count"); it != blocks.end()) {
        const Real count = it->second.size() == 1 ? it->second(0) : -1.0;
        if (!(count >= 0.0 && count < static_cast<Real>(n))) {
            return failure(BasisStatus::corrupt,
                           "'" + path.string() + "' has an impossible enrichment count");
        }
        basis.enrichment_count = static_cast<Index>(count);
    }
    if (auto it = blocks.find("impact_mode_count"); it != blocks.end()) {
        const Real count = it->second.size() == 1 ? it->second(0) : -1.0;
        if (!(count >= 0.0 &&
              count <= static_cast<Real>(n) - static_cast<Real>(basis.enrichment_count))) {
            return failure(BasisStatus::corrupt,
                           "'" + path.string() + "' has an impossible impact mode count");
        }
        basis.impact_mode_count = static_cast<Index>(count);
    }
    if (auto it = blocks.find("impact_residual"); it != blocks.end()) {
        const auto window = blocks.find("impact_residual_window");
        const MatX& band = it->second;
        if (band.cols() != 3 || window == blocks.end() || window->second.size() != 3 ||
            !(band.col(0).array() > 0.0).all() || !(band.col(1).array() >= 0.0).all()) {
            return failure(BasisStatus::corrupt,
                           "'" + path.string() + "' has an impossible impact residual");
        }
        basis.impact_residual.omega = band.col(0);
        basis.impact_residual.impact_weight = band.col(1);
        basis.impact_residual.sensor_weight = band.col(2);
        basis.impact_residual.window_s = window->second(0);
        basis.impact_residual.step_s = window->second(1);
        basis.impact_residual.fit_error = window->second(2);
    }
    BasisReadResult result;
    result.status = BasisStatus::ok;
    result.basis = std::move(basis);
    return result;
}

}  // namespace pdamp

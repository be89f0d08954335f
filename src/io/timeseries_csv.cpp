#include "pdamp/io/timeseries_csv.hpp"

#include <array>
#include <charconv>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/input_file.hpp"

namespace pdamp {
namespace {

constexpr const char* fixed_columns[] = {"t_s",
                                         "w_center_m",
                                         "v_center_m_s",
                                         "impactor_height_m",
                                         "impactor_speed_m_s",
                                         "container_w_m",
                                         "particle_kinetic_j",
                                         "impact_force_n"};
/// Files written before impact_force_n end their fixed columns before it; they read with it 0.
constexpr std::size_t required_count = 7;
constexpr std::size_t fixed_count = std::size(fixed_columns);

/// The fixed columns of a series, in file order (const or mutable as the series is).
template <class Series>
auto fixed_series(Series& series) {
    return std::array{&series.t_s,
                      &series.w_center_m,
                      &series.v_center_m_s,
                      &series.impactor_height_m,
                      &series.impactor_speed_m_s,
                      &series.container_w_m,
                      &series.particle_kinetic_j,
                      &series.impact_force_n};
}

}  // namespace

std::string timeseries_csv(const RunSeries& series) {
    fmt::memory_buffer out;
    for (std::size_t c = 0; c < fixed_count; ++c) {
        fmt::format_to(std::back_inserter(out), "{}{}", c == 0 ? "" : ",", fixed_columns[c]);
    }
    const std::size_t modes =
        series.modal_coordinates.empty() ? 0 : series.modal_coordinates[0].size();
    for (std::size_t i = 0; i < modes; ++i) {
        fmt::format_to(std::back_inserter(out), ",q{}", i + 1);
    }
    out.push_back('\n');
    const auto fixed = fixed_series(series);
    for (std::size_t c = 0; c < fixed_count; ++c) {
        PDAMP_VERIFY(fixed[c]->size() == series.t_s.size(),
                     std::string("timeseries: column ") + fixed_columns[c] + " has " +
                         std::to_string(fixed[c]->size()) + " rows for " +
                         std::to_string(series.t_s.size()) + " times");
    }
    for (std::size_t row = 0; row < series.t_s.size(); ++row) {
        for (std::size_t c = 0; c < fixed_count; ++c) {
            fmt::format_to(std::back_inserter(out), "{}{}", c == 0 ? "" : ",", (*fixed[c])[row]);
        }
        for (std::size_t i = 0; i < modes; ++i) {
            fmt::format_to(std::back_inserter(out), ",{}", series.modal_coordinates[row][i]);
        }
        out.push_back('\n');
    }
    return fmt::to_string(out);
}

void write_timeseries_csv(const std::filesystem::path& path, const RunSeries& series) {
    write_file_atomically(path, timeseries_csv(series));
}

RunSeries read_timeseries_csv(const std::filesystem::path& path) {
    return parse_timeseries_csv(read_input_file(path, "timeseries file", max_data_file_bytes),
                                path.string());
}

RunSeries parse_timeseries_csv(std::string_view text, const std::string& name) {
    std::istringstream in{std::string(text)};
    const auto fail = [&](int line, const std::string& what) {
        throw InputError(name + ":" + std::to_string(line) + ": " + what);
    };
    std::string line;
    if (!std::getline(in, line)) {
        fail(1, "empty file; expected a header line");
    }
    std::vector<std::string> header;
    for (std::stringstream cells(line); std::getline(cells, header.emplace_back(), ',');) {
    }
    header.pop_back();
    if (header.size() < required_count) {
        fail(1, "expected the columns t_s, w_center_m, ...");
    }
    const std::size_t present =
        header.size() > required_count && header[required_count] == fixed_columns[required_count]
            ? fixed_count
            : required_count;
    for (std::size_t c = 0; c < present; ++c) {
        if (header[c] != fixed_columns[c]) {
            fail(1, "column " + std::to_string(c + 1) + " is '" + header[c] + "', expected '" +
                        fixed_columns[c] + "'");
        }
    }
    RunSeries series;
    const auto fixed = fixed_series(series);
    const std::size_t modes = header.size() - present;
    for (int number = 2; std::getline(in, line); ++number) {
        if (line.empty()) {
            continue;
        }
        std::vector<Real> values;
        const char* cursor = line.data();
        const char* end = line.data() + line.size();
        while (cursor <= end) {
            Real value = 0.0;
            const auto [next, status] = std::from_chars(cursor, end, value);
            if (status != std::errc()) {
                fail(number, "expected a number in column " + std::to_string(values.size() + 1));
            }
            values.push_back(value);
            if (next == end) {
                break;
            }
            if (*next != ',') {
                fail(number, "expected ',' after column " + std::to_string(values.size()));
            }
            cursor = next + 1;
        }
        if (values.size() != header.size()) {
            fail(number, std::to_string(values.size()) + " values for " +
                             std::to_string(header.size()) + " columns");
        }
        for (std::size_t c = 0; c < fixed_count; ++c) {
            fixed[c]->push_back(c < present ? values[c] : 0.0);
        }
        if (modes > 0) {
            series.modal_coordinates.emplace_back(
                values.begin() + static_cast<std::ptrdiff_t>(present), values.end());
        }
    }
    return series;
}

}  // namespace pdamp

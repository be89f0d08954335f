#include "pdamp/study/sweep_table.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pdamp/config/case_hash.hpp"
#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/hash.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// The columns every row takes from the case's summary.json, after the varied keys.
const std::vector<std::string> summary_columns = {"particle_count",
                                                  "mass_ratio",
                                                  "equivalent_damping_ratio",
                                                  "settling_time_s",
                                                  "peak_displacement_m",
                                                  "rms_displacement_m",
                                                  "wall_time_s",
                                                  "status"};

std::string quoted(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) {
        return text;
    }
    std::string out = "\"";
    for (const char c : text) {
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return out + "\"";
}

/// A JSON value as a cell: reals in their shortest exact form, null (a metric that does not
/// exist) empty.
std::string cell(const nlohmann::json& value) {
    if (value.is_null()) {
        return "";
    }
    if (value.is_string()) {
        return value.get<std::string>();
    }
    if (value.is_number_float()) {
        return fmt::format("{}", value.get<double>());
    }
    return value.dump();
}

std::optional<nlohmann::json> read_json(const fs::path& file, std::string& error) {
    std::ifstream in(file);
    if (!in) {
        return std::nullopt;
    }
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        error = "unreadable " + file.string() + ": " + e.what();
        return nlohmann::json::object();
    }
}

SweepRow row_from_record(const SweepCase& sweep_case, const nlohmann::json& record) {
    SweepRow row;
    row.index = sweep_case.index;
    row.status = record.value("status", "");
    row.config_hash = record.value("config_hash", "");
    if (const auto bed = record.find("settled_bed_hash"); bed != record.end() && bed->is_string()) {
        row.settled_bed = bed->get<std::string>();
    }
    row.cells = sweep_case.values;
    for (const std::string& column : summary_columns) {
        const nlohmann::json value = record.value(column, nlohmann::json());
        row.cells.push_back(cell(value));
        if (value.is_number()) {
            row.numbers[column] = value.get<Real>();
        }
    }
    row.cells.push_back(std::to_string(sweep_case.index));
    row.cells.push_back(cell(record.value("error", nlohmann::json())));
    return row;
}

nlohmann::json failure_record(const std::string& error, const std::string& config_hash = "") {
    nlohmann::json record = {{"status", "failed"}, {"error", error}};
    if (!config_hash.empty()) {
        record["config_hash"] = config_hash;
    }
    return record;
}

}  // namespace

Real SweepRow::number(const std::string& column) const {
    const auto found = numbers.find(column);
    return found != numbers.end() ? found->second : std::numeric_limits<Real>::quiet_NaN();
}

const std::vector<std::string>& sweep_metric_columns() {
    static const std::vector<std::string> metrics = {
        "equivalent_damping_ratio", "peak_displacement_m", "settling_time_s", "rms_displacement_m"};
    return metrics;
}

fs::path case_folder(const fs::path& sweep_dir, int index) {
    return sweep_dir / fmt::format("case-{:04d}", index);
}

bool case_completed(const fs::path& folder) {
    std::string error;
    const std::optional<nlohmann::json> summary = read_json(folder / "summary.json", error);
    return summary && error.empty() && summary->value("status", "") == "completed";
}

void write_case_failure(const fs::path& folder, const std::string& error,
                        const std::string& config_hash) {
    write_file_atomically(folder / "failure.json",
                          failure_record(error, config_hash).dump(2) + "\n");
}

void clear_case_results(const fs::path& folder) {
    std::error_code ignored;
    for (const char* name : {"summary.json", "failure.json"}) {
        fs::remove(folder / name, ignored);
    }
}

std::optional<SweepRow> read_sweep_row(const SweepCase& sweep_case, const fs::path& folder) {
    std::string unreadable;
    std::optional<nlohmann::json> record = read_json(folder / "summary.json", unreadable);
    if (!record) {
        record = read_json(folder / "failure.json", unreadable);
    }
    if (!record) {
        return std::nullopt;
    }
    return row_from_record(sweep_case, unreadable.empty() ? *record : failure_record(unreadable));
}

SweepRow failed_sweep_row(const SweepCase& sweep_case, const std::string& error) {
    return row_from_record(sweep_case, failure_record(error));
}

SweepRow interrupted_sweep_row(const SweepCase& sweep_case, const fs::path& folder,
                               const std::string& reason) {
    nlohmann::json record = failure_record(reason, hash_hex(case_config_hash(sweep_case.config)));
    record["status"] = "interrupted";
    try {
        write_file_atomically(folder / "failure.json", record.dump(2) + "\n");
    } catch (const RunError&) {
        // The row says it all the same.
    }
    return row_from_record(sweep_case, record);
}

std::vector<std::string> sweep_csv_header(const SweepConfig& sweep) {
    std::vector<std::string> header = sweep_columns(sweep);
    header.insert(header.end(), summary_columns.begin(), summary_columns.end());
    header.emplace_back("case");
    header.emplace_back("error");
    return header;
}

std::string csv_line(const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t k = 0; k < cells.size(); ++k) {
        text += (k > 0 ? "," : "") + quoted(cells[k]);
    }
    return text + "\n";
}

std::string sweep_csv_text(const SweepConfig& sweep, std::vector<SweepRow> rows) {
    std::sort(rows.begin(), rows.end(),
              [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
    std::string text = csv_line(sweep_csv_header(sweep));
    for (const SweepRow& row : rows) {
        text += csv_line(row.cells);
    }
    return text;
}

}  // namespace pdamp

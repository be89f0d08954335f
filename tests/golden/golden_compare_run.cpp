// golden_compare_run RESULTS REFERENCE TOLERANCE: compares a results folder of `pdamp run`
// (timeseries.csv, summary.json) with a stored reference folder (golden_compare.hpp), skipping
// what differs between two runs of the same case (wall times, provenance) and the modal
// coordinates: those of a degenerate pair of modes (the square plate's modes 2 and 3) are any
// rotation of each other, and a BLAS that rounds otherwise (another thread count or
// processor) gives another one; the plate's motion, their sum, is compared. Prints each
// difference beyond the tolerance and the largest relative difference per file; exit code 0
// when both agree, 1 when not, 2 for a bad command line.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "golden_compare.hpp"

namespace {

namespace fs = std::filesystem;
using pdamp::golden::Comparison;

/// summary.json's keys that two runs of one case need not share, and the resolved config (its
/// outputs are what is compared; a key added with its default changes nothing).
const std::set<std::string> run_specific_keys = {"wall_time_s",
                                                 "phase_times_s",
                                                 "plate_time_s",
                                                 "plate_time_share",
                                                 "particle_steps_per_s",
                                                 "started_at",
                                                 "command_line",
                                                 "pdamp_version",
                                                 "config",
                                                 "config_hash",
                                                 "ensemble_hash",
                                                 "settled_bed_hash",
                                                 "run_by"};

bool report(const std::string& file, const Comparison& comparison) {
    for (const std::string& difference : comparison.differences) {
        std::printf("%s: %s\n", file.c_str(), difference.c_str());
    }
    for (const std::string& addition : comparison.additions) {
        std::printf("%s: %s is new (not in the reference)\n", file.c_str(), addition.c_str());
    }
    std::printf("%s: largest relative difference %.3g\n", file.c_str(),
                comparison.largest_relative);
    return comparison.agrees();
}

nlohmann::json read_json(const fs::path& file) {
    std::ifstream in(file);
    if (!in) {
        throw std::runtime_error("cannot open " + file.string());
    }
    return nlohmann::json::parse(in);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: golden_compare_run RESULTS REFERENCE TOLERANCE\n");
        return 2;
    }
    const fs::path results = argv[1], reference = argv[2];
    const double tolerance = std::strtod(argv[3], nullptr);
    try {
        bool agrees = report("timeseries.csv", pdamp::golden::compare_csv(
                                                   results / "timeseries.csv",
                                                   reference / "timeseries.csv", tolerance, {"q"}));
        agrees &= report("summary.json",
                         pdamp::golden::compare_json(read_json(results / "summary.json"),
                                                     read_json(reference / "summary.json"),
                                                     tolerance, run_specific_keys));
        return agrees ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "golden_compare_run: %s\n", error.what());
        return 2;
    }
}

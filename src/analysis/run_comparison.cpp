#include "pdamp/analysis/run_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <vector>

#include "pdamp/analysis/response_metrics.hpp"
#include "pdamp/analysis/signal_metrics.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/io/timeseries_csv.hpp"

namespace pdamp {
namespace {

nlohmann::json read_summary(const std::filesystem::path& folder) {
    const std::filesystem::path file = folder / "summary.json";
    std::ifstream in(file);
    if (!in) {
        throw InputError("cannot open '" + file.string() + "': is '" + folder.string() +
                         "' the results folder of a pdamp run?");
    }
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& error) {
        throw InputError(file.string() + ": not valid JSON (" + error.what() + ")");
    }
}

Real number_or_nan(const nlohmann::json& summary, const char* key) {
    const auto found = summary.find(key);
    return found != summary.end() && found->is_number() ? found->get<Real>()
                                                        : std::numeric_limits<Real>::quiet_NaN();
}

Real relative(Real a, Real b) {
    return (a - b) / b;
}

/// |w| at its envelope peaks, linearly between them, on the times t.
std::vector<Real> envelope_on(const RunSeries& series, const std::vector<Real>& t) {
    const ResponseMetrics m = analyse_response(series.t_s, series.w_center_m);
    std::vector<Real> times, amplitudes;
    for (const Peak& peak : m.envelope) {
        times.push_back(peak.time_s);
        amplitudes.push_back(peak.amplitude());
    }
    std::vector<Real> out;
    out.reserve(t.size());
    for (const Real time : t) {
        out.push_back(interpolate(times, amplitudes, time));
    }
    return out;
}

}  // namespace

RunComparison compare_runs(const std::filesystem::path& run_a, const std::filesystem::path& run_b,
                           Real window_s) {
    const RunSeries a = read_timeseries_csv(run_a / "timeseries.csv");
    const RunSeries b = read_timeseries_csv(run_b / "timeseries.csv");
    if (a.t_s.size() < 8 || b.t_s.size() < 8) {
        throw InputError("compare: each run needs at least 8 output rows");
    }
    const nlohmann::json summary_a = read_summary(run_a);
    const nlohmann::json summary_b = read_summary(run_b);

    RunComparison c;
    c.window_begin_s = std::max(a.t_s.front(), b.t_s.front());
    c.window_end_s = std::min({window_s, a.t_s.back(), b.t_s.back()});
    c.nrmse = normalised_rms_error(a.t_s, a.w_center_m, b.t_s, b.w_center_m, c.window_begin_s,
                                   c.window_end_s);
    const std::vector<Real> envelope_a = envelope_on(a, a.t_s);
    const std::vector<Real> envelope_b = envelope_on(b, a.t_s);
    c.envelope_nrmse = normalised_rms_error(a.t_s, envelope_a, a.t_s, envelope_b, c.window_begin_s,
                                            c.window_end_s);
    c.peak_rel_diff = relative(number_or_nan(summary_a, "peak_displacement_m"),
                               number_or_nan(summary_b, "peak_displacement_m"));
    c.zeta_rel_diff = relative(number_or_nan(summary_a, "equivalent_damping_ratio"),
                               number_or_nan(summary_b, "equivalent_damping_ratio"));
    c.frequency_rel_diff = relative(number_or_nan(summary_a, "dominant_frequency_hz"),
                                    number_or_nan(summary_b, "dominant_frequency_hz"));
    c.wall_time_ratio =
        number_or_nan(summary_b, "wall_time_s") / number_or_nan(summary_a, "wall_time_s");
    return c;
}

nlohmann::json comparison_json(const RunComparison& c, const std::filesystem::path& run_a,
                               const std::filesystem::path& run_b) {
    const auto finite = [](Real value) {
        return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
    };
    return {{"run_a", run_a.string()},
            {"run_b", run_b.string()},
            {"window_s", {c.window_begin_s, c.window_end_s}},
            {"nrmse", finite(c.nrmse)},
            {"envelope_nrmse", finite(c.envelope_nrmse)},
            {"peak_rel_diff", finite(c.peak_rel_diff)},
            {"zeta_rel_diff", finite(c.zeta_rel_diff)},
            {"frequency_rel_diff", finite(c.frequency_rel_diff)},
            {"wall_time_ratio", finite(c.wall_time_ratio)}};
}

}  // namespace pdamp

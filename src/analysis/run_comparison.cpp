#include "pdamp/analysis/run_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "pdamp/analysis/decay_fit.hpp"
#include "pdamp/analysis/ensemble_difference.hpp"
#include "pdamp/analysis/response_metrics.hpp"
#include "pdamp/analysis/signal_metrics.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/io/timeseries_csv.hpp"

namespace pdamp {
namespace {

nlohmann::json read_json_file(const std::filesystem::path& file,
                              const std::filesystem::path& folder) {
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

/// A completed run's summary: a run that stopped early or failed has metrics of a record cut
/// short, which no comparison should take for the case's answer.
nlohmann::json read_summary(const std::filesystem::path& folder) {
    const std::filesystem::path file = folder / "summary.json";
    nlohmann::json summary = read_json_file(file, folder);
    const std::string status = summary.value("status", "");
    if (status != "completed") {
        throw InputError(fmt::format(
            "compare: {} holds a run that did not complete (status \"{}\"{}); compare completed "
            "runs only (rerun it, or `pdamp sweep --resume` for a sweep's case)",
            folder.string(), status.empty() ? "missing" : status,
            summary.contains("error") ? ": " + summary.value("error", "") : std::string()));
    }
    return summary;
}

/// Every key of a JSON object as "a.b.c" = its value's text.
void flatten(const nlohmann::json& value, const std::string& prefix,
             std::map<std::string, std::string>& out) {
    if (value.is_object()) {
        for (const auto& [key, item] : value.items()) {
            flatten(item, prefix.empty() ? key : prefix + "." + key, out);
        }
        return;
    }
    out[prefix] = value.dump();
}

/// What makes a run a member of its ensemble: its resolved config without the seed and the
/// description, and its plate model (which `pdamp run --model` may set over the config).
std::map<std::string, std::string> ensemble_identity(const nlohmann::json& summary) {
    std::map<std::string, std::string> keys;
    flatten(summary.value("config", nlohmann::json::object()), "", keys);
    keys.erase("particles.seed");
    // The shaker's beds default to seeds from particles.seed on (config/case_config.hpp).
    keys.erase("shake.seeds");
    keys.erase("description");
    keys["model"] = summary.value("model", "");
    return keys;
}

Real number_or_nan(const nlohmann::json& summary, const char* key) {
    const auto found = summary.find(key);
    return found != summary.end() && found->is_number() ? found->get<Real>()
                                                        : std::numeric_limits<Real>::quiet_NaN();
}

Real relative(Real a, Real b) {
    return (a - b) / b;
}

/// A record's cycle envelope: its cycle centres and amplitudes.
struct EnvelopeCurve {
    std::vector<Real> t, a;
};

EnvelopeCurve envelope_curve(const RunSeries& series) {
    EnvelopeCurve curve;
    for (const Peak& peak : cycle_envelope(series.t_s, series.w_center_m)) {
        curve.t.push_back(peak.time_s);
        curve.a.push_back(peak.value);
    }
    return curve;
}

std::vector<Real> envelope_on(const EnvelopeCurve& curve, std::span<const Real> t) {
    std::vector<Real> out;
    out.reserve(t.size());
    for (const Real time : t) {
        out.push_back(interpolate(curve.t, curve.a, time));
    }
    return out;
}

/// Narrows [begin, end] to the span of the curve's cycle centres (outside it the envelope would
/// be extrapolated); false when the curve has fewer than two centres.
bool narrow_to(const EnvelopeCurve& curve, Real& begin, Real& end) {
    if (curve.t.size() < 2) {
        return false;
    }
    begin = std::max(begin, curve.t.front());
    end = std::min(end, curve.t.back());
    return true;
}

Real nrmse_or_nan(std::span<const Real> t, std::span<const Real> a, std::span<const Real> b,
                  Real begin, Real end) {
    try {
        return normalised_rms_error(t, a, t, b, begin, end);
    } catch (const RunError&) {
        return std::numeric_limits<Real>::quiet_NaN();
    }
}

struct Moments {
    Real mean = 0.0;
    Real deviation = std::numeric_limits<Real>::quiet_NaN();  ///< sample standard deviation
};

Moments moments(const std::vector<Real>& values) {
    Moments m;
    for (const Real v : values) {
        m.mean += v / static_cast<Real>(values.size());
    }
    if (values.size() > 1) {
        Real sum = 0.0;
        for (const Real v : values) {
            sum += (v - m.mean) * (v - m.mean);
        }
        m.deviation = std::sqrt(sum / static_cast<Real>(values.size() - 1));
    }
    return m;
}

/// The relative difference of two ensembles' means of a summary value, its standard error and
/// each side's scatter, into `diff`, `noise`, `scatter_a`, `scatter_b`. Paired: the standard
/// error of the mean of the members' differences a_i - b_i.
void compare_means(const std::vector<Real>& a, const std::vector<Real>& b, bool paired, Real& diff,
                   Real& noise, Real& scatter_a, Real& scatter_b) {
    const Moments ma = moments(a), mb = moments(b);
    diff = relative(ma.mean, mb.mean);
    scatter_a = ma.deviation / ma.mean;
    scatter_b = mb.deviation / mb.mean;
    if (paired) {
        std::vector<Real> d(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            d[i] = a[i] - b[i];
        }
        noise = moments(d).deviation / std::sqrt(static_cast<Real>(d.size())) / std::abs(mb.mean);
        return;
    }
    noise = std::sqrt(ma.deviation * ma.deviation / static_cast<Real>(a.size()) +
                      mb.deviation * mb.deviation / static_cast<Real>(b.size())) /
            std::abs(mb.mean);
}

/// The window must hold enough of run A's output to compare: InputError naming --window.
void check_window(const RunSeries& a, Real window_s) {
    const auto inside =
        std::count_if(a.t_s.begin(), a.t_s.end(), [&](Real t) { return t <= window_s; });
    if (inside < 8) {
        const Real interval = a.t_s[1] - a.t_s[0];
        throw InputError(fmt::format(
            "--window {}: the window holds {} output row(s) of {}; a comparison needs at least "
            "8, a window of at least {:.3g} s at its output interval of {:.3g} s",
            window_s, inside, "run A", a.t_s.front() + 7.0 * interval, interval));
    }
}

/// A metric for the JSON: null where it could not be measured (NaN), not an invalid number.
nlohmann::json json_metric(Real value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

RunComparison compare_runs(const std::filesystem::path& run_a, const std::filesystem::path& run_b,
                           Real window_s) {
    const nlohmann::json summary_a = read_summary(run_a);
    const nlohmann::json summary_b = read_summary(run_b);
    const RunSeries a = read_timeseries_csv(run_a / "timeseries.csv");
    const RunSeries b = read_timeseries_csv(run_b / "timeseries.csv");
    if (a.t_s.size() < 8 || b.t_s.size() < 8) {
        throw InputError("compare: each run needs at least 8 output rows");
    }
    check_window(a, window_s);

    RunComparison c;
    c.window_begin_s = std::max(a.t_s.front(), b.t_s.front());
    c.window_end_s = std::min({window_s, a.t_s.back(), b.t_s.back()});
    c.nrmse = normalised_rms_error(a.t_s, a.w_center_m, b.t_s, b.w_center_m, c.window_begin_s,
                                   c.window_end_s);
    const EnvelopeCurve curve_a = envelope_curve(a), curve_b = envelope_curve(b);
    Real begin = c.window_begin_s, end = c.window_end_s;
    c.envelope_nrmse = std::numeric_limits<Real>::quiet_NaN();
    if (narrow_to(curve_a, begin, end) && narrow_to(curve_b, begin, end)) {
        c.envelope_nrmse = nrmse_or_nan(a.t_s, envelope_on(curve_a, a.t_s),
                                        envelope_on(curve_b, a.t_s), begin, end);
    }
    c.peak_rel_diff = relative(number_or_nan(summary_a, "peak_displacement_m"),
                               number_or_nan(summary_b, "peak_displacement_m"));
    c.zeta_rel_diff = relative(number_or_nan(summary_a, "equivalent_damping_ratio"),
                               number_or_nan(summary_b, "equivalent_damping_ratio"));
    c.frequency_rel_diff = relative(number_or_nan(summary_a, "dominant_frequency_hz"),
                                    number_or_nan(summary_b, "dominant_frequency_hz"));
    // A wall time of zero (a summary that records none) gives no ratio, not 0 or infinity.
    const Real wall_a = number_or_nan(summary_a, "wall_time_s");
    const Real wall_b = number_or_nan(summary_b, "wall_time_s");
    c.wall_time_ratio =
        wall_a > 0.0 && wall_b > 0.0 ? wall_b / wall_a : std::numeric_limits<Real>::quiet_NaN();
    return c;
}

std::vector<std::filesystem::path> ensemble_runs(const std::filesystem::path& folder) {
    namespace fs = std::filesystem;
    if (fs::exists(folder / "summary.json") || !fs::is_directory(folder)) {
        return {folder};
    }
    std::vector<fs::path> runs;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        if (entry.is_directory() && fs::exists(entry.path() / "summary.json")) {
            runs.push_back(entry.path());
        }
    }
    std::sort(runs.begin(), runs.end());
    if (runs.empty()) {
        throw InputError("compare: '" + folder.string() +
                         "' holds no summary.json, nor folders that do: give a run's results "
                         "folder, or a folder of the runs of one ensemble");
    }
    return runs;
}

void check_one_ensemble(std::span<const std::filesystem::path> runs, const std::string& name) {
    if (runs.empty()) {
        throw InputError("compare: ensemble " + name + " holds no run");
    }
    const std::map<std::string, std::string> first = ensemble_identity(read_summary(runs[0]));
    for (std::size_t k = 1; k < runs.size(); ++k) {
        const std::map<std::string, std::string> other = ensemble_identity(read_summary(runs[k]));
        std::vector<std::string> differing;
        for (const auto& [key, value] : first) {
            const auto found = other.find(key);
            if (found == other.end() || found->second != value) {
                differing.push_back(
                    fmt::format("{} = {} in {}, {} in {}", key, value, runs[0].string(),
                                found == other.end() ? "absent" : found->second, runs[k].string()));
            }
        }
        for (const auto& [key, value] : other) {
            if (first.count(key) == 0) {
                differing.push_back(fmt::format("{} = {} in {}, absent in {}", key, value,
                                                runs[k].string(), runs[0].string()));
            }
        }
        if (!differing.empty()) {
            std::string list;
            for (std::size_t i = 0; i < differing.size() && i < 5; ++i) {
                list += "\n  " + differing[i];
            }
            throw InputError(fmt::format(
                "compare: the runs of ensemble {} differ in more than particles.seed, so their "
                "scatter is not chance alone ({} key(s)):{}",
                name, differing.size(), list));
        }
    }
}

EnsembleMember ensemble_member(const std::filesystem::path& run) {
    const nlohmann::json summary = read_summary(run);
    EnsembleMember member;
    member.label = run.string();
    for (const std::string& metric : compared_metrics()) {
        const Real value = number_or_nan(summary, metric.c_str());
        if (std::isfinite(value)) {
            member.metrics[metric] = value;
        }
    }
    const auto bed = summary.find("settled_bed_hash");
    if (bed != summary.end() && bed->is_string()) {
        member.settled_bed = bed->get<std::string>();
    }
    return member;
}

nlohmann::json comparison_json(const RunComparison& c, const std::filesystem::path& run_a,
                               const std::filesystem::path& run_b) {
    return {{"run_a", run_a.string()},
            {"run_b", run_b.string()},
            {"window_s", {c.window_begin_s, c.window_end_s}},
            {"nrmse", json_metric(c.nrmse)},
            {"envelope_nrmse", json_metric(c.envelope_nrmse)},
            {"peak_rel_diff", json_metric(c.peak_rel_diff)},
            {"zeta_rel_diff", json_metric(c.zeta_rel_diff)},
            {"frequency_rel_diff", json_metric(c.frequency_rel_diff)},
            {"wall_time_ratio", json_metric(c.wall_time_ratio)}};
}

std::vector<Peak> cycle_envelope(std::span<const Real> t, std::span<const Real> w) {
    const ResponseMetrics m = analyse_response(t, w);
    std::vector<Real> centres;
    centres.reserve(m.envelope.size());
    for (const Peak& peak : m.envelope) {
        centres.push_back(peak.time_s);
    }
    return cycle_amplitudes(t, w, centres, 1.0 / m.dominant_frequency_hz);
}

namespace {

/// The ensembles' cycle envelopes, their means, scatter and chance part (EnsembleComparison),
/// over the part of the window every member's envelope spans. RunError when a member holds
/// fewer than two whole cycles or the envelopes share no span.
void compare_envelopes(std::span<const std::filesystem::path> runs_a,
                       std::span<const std::filesystem::path> runs_b, Real window_s,
                       EnsembleComparison& e) {
    std::vector<RunSeries> series;
    std::vector<EnvelopeCurve> curves;
    Real begin = 0.0, end = window_s;
    for (const auto runs : {runs_a, runs_b}) {
        for (const std::filesystem::path& run : runs) {
            series.push_back(read_timeseries_csv(run / "timeseries.csv"));
            const RunSeries& s = series.back();
            if (s.t_s.size() < 8) {
                throw InputError("compare: " + run.string() + " holds fewer than 8 output rows");
            }
            begin = std::max(begin, s.t_s.front());
            end = std::min(end, s.t_s.back());
            curves.push_back(envelope_curve(s));
            if (!narrow_to(curves.back(), begin, end)) {
                throw RunError(run.string() +
                               " holds fewer than two whole cycles to draw an envelope from");
            }
        }
    }
    if (!(end > begin)) {
        throw RunError("the ensembles' envelopes share no span in [0, " +
                       fmt::format("{}", window_s) + "] s");
    }
    e.window_begin_s = begin;
    e.window_end_s = end;

    EnsembleEnvelopes& env = e.envelopes;
    for (const Real time : series.front().t_s) {
        if (time >= begin && time <= end) {
            env.t_s.push_back(time);
        }
    }
    env.mean_a.assign(env.t_s.size(), 0.0);
    env.mean_b.assign(env.t_s.size(), 0.0);
    for (std::size_t k = 0; k < curves.size(); ++k) {
        const bool is_a = k < runs_a.size();
        auto& members = is_a ? env.members_a : env.members_b;
        auto& mean = is_a ? env.mean_a : env.mean_b;
        members.push_back(envelope_on(curves[k], env.t_s));
        const Real weight = 1.0 / static_cast<Real>(is_a ? e.size_a : e.size_b);
        for (std::size_t i = 0; i < mean.size(); ++i) {
            mean[i] += weight * members.back()[i];
        }
    }
    e.envelope_nrmse = nrmse_or_nan(env.t_s, env.mean_a, env.mean_b, begin, end);
    // s^2 = sum_i |e_i - E|^2 / (K - 1) / |E|^2, the unbiased estimate of one member's spread.
    const auto scatter = [&](const std::vector<std::vector<Real>>& members,
                             const std::vector<Real>& mean) {
        if (members.size() < 2) {
            return std::numeric_limits<Real>::quiet_NaN();
        }
        Real sum = 0.0;
        for (const auto& member : members) {
            const Real r = nrmse_or_nan(env.t_s, member, mean, begin, end);
            sum += r * r;
        }
        return std::sqrt(sum / static_cast<Real>(members.size() - 1));
    };
    e.envelope_scatter_a = scatter(env.members_a, env.mean_a);
    e.envelope_scatter_b = scatter(env.members_b, env.mean_b);
    const Real rms_a = rms(env.t_s, env.mean_a, begin, end);
    const Real rms_b = rms(env.t_s, env.mean_b, begin, end);
    if (e.paired) {
        // d_i about their mean D = E_A - E_B; the standard error of D is s_d / sqrt(K).
        Real sum = 0.0;
        for (std::size_t k = 0; k < env.members_a.size(); ++k) {
            std::vector<Real> residual(env.t_s.size());
            for (std::size_t i = 0; i < residual.size(); ++i) {
                residual[i] =
                    env.members_a[k][i] - env.members_b[k][i] - (env.mean_a[i] - env.mean_b[i]);
            }
            const Real r = rms(env.t_s, residual, begin, end);
            sum += r * r;
        }
        e.envelope_noise = e.size_a > 1 ? std::sqrt(sum / (e.size_a * (e.size_a - 1.0))) / rms_b
                                        : std::numeric_limits<Real>::quiet_NaN();
    } else {
        const Real sa = e.envelope_scatter_a * rms_a, sb = e.envelope_scatter_b * rms_b;
        e.envelope_noise = std::sqrt(sa * sa / e.size_a + sb * sb / e.size_b) / rms_b;
    }
}

std::vector<Real> metric_values(std::span<const EnsembleMember> members, const char* metric) {
    std::vector<Real> values;
    for (const EnsembleMember& m : members) {
        const auto found = m.metrics.find(metric);
        values.push_back(found != m.metrics.end() ? found->second
                                                  : std::numeric_limits<Real>::quiet_NaN());
    }
    return values;
}

}  // namespace

EnsembleComparison compare_ensembles(std::span<const std::filesystem::path> runs_a,
                                     std::span<const std::filesystem::path> given_b, Real window_s,
                                     Pairing pairing) {
    if (runs_a.empty() || given_b.empty()) {
        throw InputError("compare: each ensemble needs at least one run");
    }
    check_one_ensemble(runs_a, "A");
    check_one_ensemble(given_b, "B");
    check_window(read_timeseries_csv(runs_a[0] / "timeseries.csv"), window_s);
    std::vector<EnsembleMember> members_a, members_b;
    for (const std::filesystem::path& run : runs_a) {
        members_a.push_back(ensemble_member(run));
    }
    for (const std::filesystem::path& run : given_b) {
        members_b.push_back(ensemble_member(run));
    }
    EnsembleComparison e;
    e.differences = difference_of_ensembles(members_a, members_b, pairing);
    e.paired = e.differences.paired;
    e.size_a = static_cast<int>(runs_a.size());
    e.size_b = static_cast<int>(given_b.size());
    // Paired, B's members are taken in the order of their partners in A.
    std::vector<std::filesystem::path> runs_b(given_b.begin(), given_b.end());
    if (e.paired) {
        for (std::size_t i = 0; i < runs_a.size(); ++i) {
            const auto j = static_cast<std::size_t>(e.differences.partner_of_a[i]);
            runs_b[i] = given_b[j];
            members_b[i] = ensemble_member(given_b[j]);
        }
    }
    try {
        compare_envelopes(runs_a, runs_b, window_s, e);
    } catch (const RunError& error) {
        const Real nan = std::numeric_limits<Real>::quiet_NaN();
        e.envelope_nrmse = e.envelope_noise = e.envelope_scatter_a = e.envelope_scatter_b = nan;
        e.envelopes = {};
        e.envelope_unavailable = error.what();
    }
    compare_means(metric_values(members_a, "peak_displacement_m"),
                  metric_values(members_b, "peak_displacement_m"), e.paired, e.peak_rel_diff,
                  e.peak_noise, e.peak_scatter_a, e.peak_scatter_b);
    compare_means(metric_values(members_a, "equivalent_damping_ratio"),
                  metric_values(members_b, "equivalent_damping_ratio"), e.paired, e.zeta_rel_diff,
                  e.zeta_noise, e.zeta_scatter_a, e.zeta_scatter_b);
    return e;
}

nlohmann::json ensemble_json(const EnsembleComparison& e,
                             std::span<const std::filesystem::path> runs_a,
                             std::span<const std::filesystem::path> runs_b) {
    const auto names = [](std::span<const std::filesystem::path> runs) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& run : runs) {
            list.push_back(run.string());
        }
        return list;
    };
    return {{"runs_a", names(runs_a)},
            {"runs_b", names(runs_b)},
            {"size_a", e.size_a},
            {"size_b", e.size_b},
            {"paired", e.paired},
            {"window_s", {e.window_begin_s, e.window_end_s}},
            {"envelope_nrmse", json_metric(e.envelope_nrmse)},
            {"envelope_noise", json_metric(e.envelope_noise)},
            {"envelope_scatter_a", json_metric(e.envelope_scatter_a)},
            {"envelope_scatter_b", json_metric(e.envelope_scatter_b)},
            {"peak_rel_diff", json_metric(e.peak_rel_diff)},
            {"peak_noise", json_metric(e.peak_noise)},
            {"peak_scatter_a", json_metric(e.peak_scatter_a)},
            {"peak_scatter_b", json_metric(e.peak_scatter_b)},
            {"zeta_rel_diff", json_metric(e.zeta_rel_diff)},
            {"zeta_noise", json_metric(e.zeta_noise)},
            {"zeta_scatter_a", json_metric(e.zeta_scatter_a)},
            {"zeta_scatter_b", json_metric(e.zeta_scatter_b)},
            {"envelope_unavailable", e.envelope_unavailable.empty()
                                         ? nlohmann::json(nullptr)
                                         : nlohmann::json(e.envelope_unavailable)},
            {"differences", ensemble_differences_json(e.differences)}};
}

std::string ensemble_envelopes_csv(const EnsembleEnvelopes& env) {
    fmt::memory_buffer out;
    fmt::format_to(std::back_inserter(out), "t_s,mean_a_m,mean_b_m");
    for (std::size_t k = 0; k < env.members_a.size(); ++k) {
        fmt::format_to(std::back_inserter(out), ",a_{}_m", k + 1);
    }
    for (std::size_t k = 0; k < env.members_b.size(); ++k) {
        fmt::format_to(std::back_inserter(out), ",b_{}_m", k + 1);
    }
    fmt::format_to(std::back_inserter(out), "\n");
    for (std::size_t i = 0; i < env.t_s.size(); ++i) {
        fmt::format_to(std::back_inserter(out), "{:.9g},{:.9g},{:.9g}", env.t_s[i], env.mean_a[i],
                       env.mean_b[i]);
        for (const auto* members : {&env.members_a, &env.members_b}) {
            for (const auto& member : *members) {
                fmt::format_to(std::back_inserter(out), ",{:.9g}", member[i]);
            }
        }
        fmt::format_to(std::back_inserter(out), "\n");
    }
    return fmt::to_string(out);
}

}  // namespace pdamp

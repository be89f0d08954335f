#pragma once
// Strict, typed reading of one TOML table (internal to the config module). Every key read is
// marked; finish() turns any key left unread into an "unknown key" error with the closest
// known name. Every value read is also written, in SI, to the resolved table, and its source
// location recorded, so a case can be printed and later errors can point at the line.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "pdamp/core/error.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/core/units.hpp"

namespace pdamp::config::detail {

/// Accepted range of a real value, with its wording for messages.
struct Bounds {
    std::optional<Real> lower;
    bool lower_open = false;
    std::optional<Real> upper;
    bool upper_open = false;

    [[nodiscard]] bool contains(Real value) const;
    [[nodiscard]] std::string describe() const;
};

[[nodiscard]] inline Bounds any_value() {
    return {};
}
[[nodiscard]] inline Bounds positive() {
    return {0.0, true, std::nullopt, false};
}
[[nodiscard]] inline Bounds non_negative() {
    return {0.0, false, std::nullopt, false};
}

/// Location of a toml++ node; values set with --set are reported as such, without line.
[[nodiscard]] SourceLocation location_of(const toml::source_region& region,
                                         const std::string& fallback_file);

/// Where each dotted key was set, shared by the readers of one case.
using KeyLocations = std::map<std::string, SourceLocation>;

class TableReader {
  public:
    /// `table` may be null (the table is absent): every key then takes its default.
    TableReader(const toml::table* table, std::string prefix, std::string file,
                toml::table& resolved, KeyLocations& locations);

    [[nodiscard]] bool present() const { return m_table != nullptr; }
    [[nodiscard]] bool has(std::string_view key) const;

    /// A number, or a string with a unit of `dimension`; absent: `fallback`, or an error when
    /// there is none.
    Real quantity(std::string_view key, Dimension dimension, Bounds bounds,
                  std::optional<Real> fallback = std::nullopt);
    std::optional<Real> optional_quantity(std::string_view key, Dimension dimension, Bounds bounds);
    int integer(std::string_view key, int lower, int upper, std::optional<int> fallback = {});
    std::optional<int> optional_integer(std::string_view key, int lower, int upper);
    std::string string(std::string_view key, std::optional<std::string> fallback = {});
    bool boolean(std::string_view key, std::optional<bool> fallback = {});
    /// A fixed-length array of quantities (e.g. two damping ratios); `length` 0: a list of any
    /// non-zero length (e.g. the shaker's frequencies).
    std::optional<std::vector<Real>> optional_quantity_array(std::string_view key,
                                                             Dimension dimension, Bounds bounds,
                                                             std::size_t length);
    /// Likewise for integers.
    std::optional<std::vector<int>> optional_integer_array(std::string_view key, int lower,
                                                           int upper, std::size_t length);

    /// A list of any non-zero length; absent: `fallback` (recorded as the resolved value).
    std::vector<Real> quantity_list(std::string_view key, Dimension dimension, Bounds bounds,
                                    const std::vector<Real>& fallback);
    std::vector<int> integer_list(std::string_view key, int lower, int upper,
                                  const std::vector<int>& fallback);

    /// A sub-table (a section such as [plate]), marked as read; null when absent, an error when
    /// the key holds something else.
    const toml::table* table(std::string_view key);

    /// One of a fixed set of words, returned as its index in `choices`.
    template <class Enum>
    Enum choice(std::string_view key, const std::vector<std::pair<std::string_view, Enum>>& choices,
                std::optional<Enum> fallback = std::nullopt) {
        const std::string word = string(
            key, fallback ? std::optional<std::string>(std::string(name_of(*fallback, choices)))
                          : std::nullopt);
        for (const auto& [name, value] : choices) {
            if (name == word) {
                return value;
            }
        }
        std::string list;
        for (const auto& [name, value] : choices) {
            list += (list.empty() ? "\"" : ", \"") + std::string(name) + "\"";
        }
        fail(key, "expected one of " + list + "; got \"" + word + "\"");
    }

    /// The error for `key` at its location (or the table's, when the key is absent).
    [[noreturn]] void fail(std::string_view key, const std::string& what) const;

    /// The error for a required key that is absent. A key of the table that is a near miss of
    /// it (a typo) is reported instead, at the typo's line.
    [[noreturn]] void missing(std::string_view key, const std::string& expected) const;

    /// Location of a key, or of the table when the key is absent.
    [[nodiscard]] SourceLocation location(std::string_view key) const;

    /// Errors on the first key that was not read: an unknown key, with a suggestion.
    void finish() const;

    [[nodiscard]] std::string dotted(std::string_view key) const;

  private:
    template <class Enum>
    static std::string_view name_of(Enum value,
                                    const std::vector<std::pair<std::string_view, Enum>>& choices) {
        for (const auto& [name, candidate] : choices) {
            if (candidate == value) {
                return name;
            }
        }
        return {};
    }

    const toml::node* find(std::string_view key);
    void record(std::string_view key);
    Real to_quantity(std::string_view key, const toml::node& node, Dimension dimension,
                     Bounds bounds);

    const toml::table* m_table;
    std::string m_prefix;
    std::string m_file;
    toml::table& m_resolved;
    KeyLocations& m_locations;
    std::vector<std::string> m_read;
};

/// Levenshtein distance, for "did you mean" suggestions.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace pdamp::config::detail

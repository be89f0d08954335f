#include "table_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pdamp::config::detail {
namespace {

std::string format_real(Real value) {
    std::ostringstream out;
    out.precision(12);
    out << value;
    return out.str();
}

std::string describe_node(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string:
            return "the string \"" + std::string(*node.value<std::string_view>()) + "\"";
        case toml::node_type::integer:
            return "the integer " + std::to_string(*node.value<int64_t>());
        case toml::node_type::floating_point:
            return "the number " + format_real(*node.value<double>());
        case toml::node_type::boolean:
            return *node.value<bool>() ? "true" : "false";
        case toml::node_type::table:
            return "a table";
        case toml::node_type::array:
            return "an array";
        default:
            return "a date or time";
    }
}

/// "an array of 2" for a fixed length, "a non-empty array of" for a list (length 0).
std::string array_of(std::size_t length) {
    return length > 0 ? "an array of " + std::to_string(length) : "a non-empty array of";
}

}  // namespace

bool Bounds::contains(Real value) const {
    if (lower && (lower_open ? value <= *lower : value < *lower)) {
        return false;
    }
    if (upper && (upper_open ? value >= *upper : value > *upper)) {
        return false;
    }
    return true;
}

std::string Bounds::describe() const {
    std::string text;
    if (lower) {
        text += (lower_open ? "> " : ">= ") + format_real(*lower);
    }
    if (upper) {
        text += (text.empty() ? "" : " and ") + std::string(upper_open ? "< " : "<= ") +
                format_real(*upper);
    }
    return text;
}

SourceLocation location_of(const toml::source_region& region, const std::string& fallback_file) {
    const std::string file = region.path ? *region.path : fallback_file;
    if (file.rfind("--set", 0) == 0) {
        return {file, 0, 0};
    }
    return {file, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] =
                std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

TableReader::TableReader(const toml::table* table, std::string prefix, std::string file,
                         toml::table& resolved, KeyLocations& locations)
    : m_table(table)
    , m_prefix(std::move(prefix))
    , m_file(std::move(file))
    , m_resolved(resolved)
    , m_locations(locations) {}

std::string TableReader::dotted(std::string_view key) const {
    return m_prefix.empty() ? std::string(key) : m_prefix + "." + std::string(key);
}

bool TableReader::has(std::string_view key) const {
    return m_table != nullptr && m_table->contains(key);
}

const toml::node* TableReader::find(std::string_view key) {
    m_read.emplace_back(key);
    m_locations[dotted(key)] = location(key);
    return m_table ? m_table->get(key) : nullptr;
}

SourceLocation TableReader::location(std::string_view key) const {
    if (m_table) {
        if (const toml::node* node = m_table->get(key)) {
            return location_of(node->source(), m_file);
        }
        if (m_table->source().begin.line > 0) {
            return location_of(m_table->source(), m_file);
        }
    }
    return {m_file, 0, 0};
}

void TableReader::fail(std::string_view key, const std::string& what) const {
    throw InputError(location(key), dotted(key), what);
}

void TableReader::missing(std::string_view key, const std::string& expected) const {
    if (m_table) {
        for (const auto& [other, node] : *m_table) {
            if (edit_distance(other.str(), key) < 3) {
                throw InputError(location_of(other.source(), m_file), dotted(other.str()),
                                 "unknown key (did you mean '" + dotted(key) + "'?)");
            }
        }
    }
    fail(key, "missing; expected " + expected);
}

Real TableReader::to_quantity(std::string_view key, const toml::node& node, Dimension dimension,
                              Bounds bounds) {
    Real value = 0.0;
    if (const auto number = node.value_exact<double>()) {
        value = *number;
    } else if (const auto whole = node.value_exact<int64_t>()) {
        value = static_cast<Real>(*whole);
    } else if (const auto text = node.value_exact<std::string>()) {
        try {
            value = parse_quantity(*text, dimension);
        } catch (const std::invalid_argument& error) {
            fail(key, error.what());
        }
    } else {
        fail(key, "expected " + std::string(dimension_name(dimension)) +
                      " (a number in SI, or a "
                      "string with a unit: " +
                      accepted_units(dimension) + "); got " + describe_node(node));
    }
    if (!std::isfinite(value)) {
        fail(key, "expected a finite value");
    }
    if (!bounds.contains(value)) {
        fail(key, "expected a value " + bounds.describe() + "; got " + format_real(value));
    }
    return value;
}

Real TableReader::quantity(std::string_view key, Dimension dimension, Bounds bounds,
                           std::optional<Real> fallback) {
    if (auto value = optional_quantity(key, dimension, bounds)) {
        return *value;
    }
    if (!fallback) {
        missing(key, std::string(dimension_name(dimension)) +
                         (bounds.describe().empty() ? "" : " " + bounds.describe()));
    }
    m_resolved.insert_or_assign(key, *fallback);
    return *fallback;
}

std::optional<Real> TableReader::optional_quantity(std::string_view key, Dimension dimension,
                                                   Bounds bounds) {
    const toml::node* node = find(key);
    if (!node) {
        return std::nullopt;
    }
    const Real value = to_quantity(key, *node, dimension, bounds);
    m_resolved.insert_or_assign(key, value);
    return value;
}

const toml::table* TableReader::table(std::string_view key) {
    const toml::node* node = find(key);
    if (node && !node->is_table()) {
        fail(key, "expected a table ([" + dotted(key) + "]); got " + describe_node(*node));
    }
    return node ? node->as_table() : nullptr;
}

std::optional<int> TableReader::optional_integer(std::string_view key, int lower, int upper) {
    const toml::node* node = find(key);
    if (!node) {
        return std::nullopt;
    }
    const auto value = node->value_exact<int64_t>();
    if (!value) {
        fail(key, "expected an integer; got " + describe_node(*node));
    }
    if (*value < lower || *value > upper) {
        fail(key, "expected an integer from " + std::to_string(lower) + " to " +
                      std::to_string(upper) + "; got " + std::to_string(*value));
    }
    m_resolved.insert_or_assign(key, *value);
    return static_cast<int>(*value);
}

int TableReader::integer(std::string_view key, int lower, int upper, std::optional<int> fallback) {
    if (auto value = optional_integer(key, lower, upper)) {
        return *value;
    }
    if (!fallback) {
        missing(key, "an integer from " + std::to_string(lower) + " to " + std::to_string(upper));
    }
    m_resolved.insert_or_assign(key, static_cast<int64_t>(*fallback));
    return *fallback;
}

std::string TableReader::string(std::string_view key, std::optional<std::string> fallback) {
    const toml::node* node = find(key);
    std::string value;
    if (node) {
        const auto text = node->value_exact<std::string>();
        if (!text) {
            fail(key, "expected a string; got " + describe_node(*node));
        }
        value = *text;
    } else if (fallback) {
        value = *fallback;
    } else {
        missing(key, "a string");
    }
    m_resolved.insert_or_assign(key, value);
    return value;
}

bool TableReader::boolean(std::string_view key, std::optional<bool> fallback) {
    const toml::node* node = find(key);
    bool value = false;
    if (node) {
        const auto flag = node->value_exact<bool>();
        if (!flag) {
            fail(key, "expected true or false; got " + describe_node(*node));
        }
        value = *flag;
    } else if (fallback) {
        value = *fallback;
    } else {
        missing(key, "true or false");
    }
    m_resolved.insert_or_assign(key, value);
    return value;
}

std::optional<std::vector<Real>> TableReader::optional_quantity_array(std::string_view key,
                                                                      Dimension dimension,
                                                                      Bounds bounds,
                                                                      std::size_t length) {
    const toml::node* node = find(key);
    if (!node) {
        return std::nullopt;
    }
    const toml::array* array = node->as_array();
    if (!array || (length > 0 ? array->size() != length : array->empty())) {
        fail(key, "expected " + array_of(length) + " values; got " + describe_node(*node) +
                      (array ? " of " + std::to_string(array->size()) : std::string()));
    }
    std::vector<Real> values;
    toml::array resolved;
    for (const toml::node& element : *array) {
        values.push_back(to_quantity(key, element, dimension, bounds));
        resolved.push_back(values.back());
    }
    m_resolved.insert_or_assign(key, std::move(resolved));
    return values;
}

std::optional<std::vector<int>> TableReader::optional_integer_array(std::string_view key, int lower,
                                                                    int upper, std::size_t length) {
    const toml::node* node = find(key);
    if (!node) {
        return std::nullopt;
    }
    const toml::array* array = node->as_array();
    if (!array || (length > 0 ? array->size() != length : array->empty())) {
        fail(key, "expected " + array_of(length) + " integers; got " + describe_node(*node));
    }
    std::vector<int> values;
    toml::array resolved;
    for (const toml::node& element : *array) {
        const auto value = element.value_exact<int64_t>();
        if (!value || *value < lower || *value > upper) {
            fail(key, "expected integers from " + std::to_string(lower) + " to " +
                          std::to_string(upper) + "; got " + describe_node(element));
        }
        values.push_back(static_cast<int>(*value));
        resolved.push_back(*value);
    }
    m_resolved.insert_or_assign(key, std::move(resolved));
    return values;
}

std::vector<Real> TableReader::quantity_list(std::string_view key, Dimension dimension,
                                             Bounds bounds, const std::vector<Real>& fallback) {
    if (auto values = optional_quantity_array(key, dimension, bounds, 0)) {
        return std::move(*values);
    }
    toml::array resolved;
    for (const Real value : fallback) {
        resolved.push_back(value);
    }
    m_resolved.insert_or_assign(key, std::move(resolved));
    return fallback;
}

std::vector<int> TableReader::integer_list(std::string_view key, int lower, int upper,
                                           const std::vector<int>& fallback) {
    if (auto values = optional_integer_array(key, lower, upper, 0)) {
        return std::move(*values);
    }
    toml::array resolved;
    for (const int value : fallback) {
        resolved.push_back(static_cast<int64_t>(value));
    }
    m_resolved.insert_or_assign(key, std::move(resolved));
    return fallback;
}

void TableReader::finish() const {
    if (!m_table) {
        return;
    }
    for (const auto& [key, node] : *m_table) {
        if (std::find(m_read.begin(), m_read.end(), key.str()) != m_read.end()) {
            continue;
        }
        std::string suggestion;
        std::size_t best = 3;  // suggest only close names: a typo, not another key
        for (const std::string& known : m_read) {
            const std::size_t distance = edit_distance(key.str(), known);
            if (distance < best) {
                best = distance;
                suggestion = known;
            }
        }
        std::string known_list;
        for (const std::string& known : m_read) {
            known_list += (known_list.empty() ? "" : ", ") + known;
        }
        const SourceLocation where =
            location_of(key.source().begin.line > 0 ? key.source() : node.source(), m_file);
        throw InputError(
            where, dotted(key.str()),
            "unknown key" +
                (suggestion.empty() ? std::string()
                                    : " (did you mean '" + dotted(suggestion) + "'?)") +
                (known_list.empty() ? std::string() : "; known keys here: " + known_list));
    }
}

}  // namespace pdamp::config::detail

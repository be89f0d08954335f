#include "toml_writer.hpp"

#include <charconv>

namespace pdamp::config::detail {
namespace {

std::string format_double(double value) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    std::string text(buffer, end);
    // TOML needs a '.' or an exponent to read a float back as a float.
    if (text.find_first_of(".en") == std::string::npos) {
        text += ".0";
    }
    return text;
}

std::string format_string(std::string_view text) {
    std::string quoted = "\"";
    for (const char c : text) {
        switch (c) {
            case '"':
                quoted += "\\\"";
                break;
            case '\\':
                quoted += "\\\\";
                break;
            case '\n':
                quoted += "\\n";
                break;
            case '\t':
                quoted += "\\t";
                break;
            default:
                quoted += c;
        }
    }
    return quoted + "\"";
}

std::string format_value(const toml::node& node) {
    if (const auto number = node.value_exact<double>()) {
        return format_double(*number);
    }
    if (const auto whole = node.value_exact<int64_t>()) {
        return std::to_string(*whole);
    }
    if (const auto flag = node.value_exact<bool>()) {
        return *flag ? "true" : "false";
    }
    if (const auto text = node.value_exact<std::string>()) {
        return format_string(*text);
    }
    if (const toml::array* array = node.as_array()) {
        std::string list = "[";
        for (const toml::node& element : *array) {
            list += (list.size() > 1 ? ", " : "") + format_value(element);
        }
        return list + "]";
    }
    return format_string("<unsupported value>");
}

void write_table(const toml::table& table, const std::string& header, std::string& out) {
    if (!header.empty()) {
        out += (out.empty() ? "[" : "\n[") + header + "]\n";
    }
    for (const auto& [key, node] : table) {
        if (!node.is_table()) {
            out += std::string(key.str()) + " = " + format_value(node) + "\n";
        }
    }
    for (const auto& [key, node] : table) {
        if (node.is_table()) {
            const std::string name =
                header.empty() ? std::string(key.str()) : header + "." + std::string(key.str());
            write_table(*node.as_table(), name, out);
        }
    }
}

}  // namespace

std::string to_toml_text(const toml::table& root) {
    std::string out;
    write_table(root, "", out);
    return out;
}

}  // namespace pdamp::config::detail

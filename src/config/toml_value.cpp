#include "pdamp/config/toml_value.hpp"

#include <charconv>
#include <cstdio>

namespace pdamp {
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
                if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
                    // TOML's basic strings take no other control character unescaped.
                    char escaped[8];
                    std::snprintf(escaped, sizeof escaped, "\\u%04x",
                                  static_cast<unsigned>(static_cast<unsigned char>(c)));
                    quoted += escaped;
                } else {
                    quoted += c;
                }
        }
    }
    return quoted + "\"";
}

}  // namespace

std::optional<std::string> toml_value_text(const toml::node& node) {
    if (const auto number = node.value_exact<double>()) {
        return format_double(*number);
    }
    if (const auto whole = node.value_exact<int64_t>()) {
        return std::to_string(*whole);
    }
    if (const auto flag = node.value_exact<bool>()) {
        return std::string(*flag ? "true" : "false");
    }
    if (const auto text = node.value_exact<std::string>()) {
        return format_string(*text);
    }
    if (const toml::array* array = node.as_array()) {
        std::string list = "[";
        for (const toml::node& element : *array) {
            const std::optional<std::string> value = toml_value_text(element);
            if (!value) {
                return std::nullopt;
            }
            list += (list.size() > 1 ? ", " : "") + *value;
        }
        return list + "]";
    }
    return std::nullopt;
}

}  // namespace pdamp

#include "toml_writer.hpp"

#include "pdamp/config/toml_value.hpp"

namespace pdamp::config::detail {
namespace {

std::string format_value(const toml::node& node) {
    return toml_value_text(node).value_or("\"<unsupported value>\"");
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

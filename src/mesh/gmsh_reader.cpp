#include "pdamp/mesh/gmsh_reader.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "pdamp/core/error.hpp"
#include "pdamp/core/input_file.hpp"
#include "pdamp/mesh/topology.hpp"

namespace pdamp {
namespace {

constexpr int gmsh_tet10 = 11;

// A cursor over the file's text that knows the line it is on, for error messages.
class Cursor {
  public:
    Cursor(std::string_view text, std::string file) : m_text(text), m_file(std::move(file)) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(SourceLocation{m_file, m_line}.to_string() + ": " + what);
    }

    [[nodiscard]] bool at_end() {
        skip_space();
        return m_pos >= m_text.size();
    }

    [[nodiscard]] int line() const { return m_line; }

    std::string_view token() {
        skip_space();
        if (m_pos >= m_text.size()) {
            fail("unexpected end of file");
        }
        const std::size_t start = m_pos;
        if (m_text[m_pos] == '"') {
            const std::size_t close = m_text.find('"', m_pos + 1);
            if (close == std::string::npos || m_text.find('\n', m_pos) < close) {
                fail("unterminated quoted name");
            }
            m_pos = close + 1;
            return std::string_view(m_text).substr(start + 1, close - start - 1);
        }
        while (m_pos < m_text.size() && !is_space(m_text[m_pos])) {
            ++m_pos;
        }
        return std::string_view(m_text).substr(start, m_pos - start);
    }

    template <class T>
    T number(const char* what) {
        const std::string_view t = token();
        T value{};
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec != std::errc() || end != t.data() + t.size()) {
            fail("expected " + std::string(what) + ", found '" + std::string(t) + "'");
        }
        return value;
    }

    /// The integers left on the current line.
    std::vector<long long> rest_of_line() {
        std::vector<long long> values;
        while (true) {
            while (m_pos < m_text.size() &&
                   (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' || m_text[m_pos] == '\r')) {
                ++m_pos;
            }
            if (m_pos >= m_text.size() || m_text[m_pos] == '\n') {
                return values;
            }
            values.push_back(number<long long>("an integer"));
        }
    }

    void expect(std::string_view word) {
        const std::string_view t = token();
        if (t != word) {
            fail("expected '" + std::string(word) + "', found '" + std::string(t) + "'");
        }
    }

    /// Skips to the line after "$End<name>".
    void skip_section(std::string_view name) {
        const std::string end = "$End" + std::string(name);
        while (token() != end) {
        }
    }

  private:
    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

    void skip_space() {
        while (m_pos < m_text.size() && is_space(m_text[m_pos])) {
            if (m_text[m_pos] == '\n') {
                ++m_line;
            }
            ++m_pos;
        }
    }

    std::string_view m_text;
    std::string m_file;
    std::size_t m_pos = 0;
    int m_line = 1;
};

struct RawMesh {
    std::map<int, std::string> physical_names_2d;       // physical tag -> name, surfaces
    std::map<int, std::vector<int>> surface_physicals;  // surface entity tag -> physical tags
    std::map<long long, Vec3> nodes;                    // node tag -> coordinates
    std::vector<std::array<long long, 10>> tets;        // Gmsh tags, Gmsh order
    std::vector<int> tet_lines;
    std::set<long long> clamped;  // node tags
    bool has_clamped_group = false;
    bool has_entities = false;
};

void read_mesh_format(Cursor& in) {
    const int line = in.line();
    const std::string_view version = in.token();
    if (version != "4.1") {
        in.fail("MSH version " + std::string(version) +
                " is not supported; write MSH 4.1 (gmsh -format msh41)");
    }
    const int file_type = in.number<int>("the file type");
    if (file_type != 0) {
        in.fail("binary MSH files are not supported; write ASCII (without -bin)");
    }
    (void)in.number<int>("the data size");
    (void)line;
    in.expect("$EndMeshFormat");
}

void read_physical_names(Cursor& in, RawMesh& raw) {
    const int count = in.number<int>("the number of physical names");
    for (int i = 0; i < count; ++i) {
        const int dim = in.number<int>("a physical dimension");
        const int tag = in.number<int>("a physical tag");
        const std::string name(in.token());
        if (dim == 2) {
            raw.physical_names_2d[tag] = name;
        }
    }
    in.expect("$EndPhysicalNames");
}

void read_entities(Cursor& in, RawMesh& raw) {
    raw.has_entities = true;
    std::array<long long, 4> counts{};
    for (auto& c : counts) {
        c = in.number<long long>("an entity count");
    }
    for (int dim = 0; dim < 4; ++dim) {
        for (long long i = 0; i < counts[static_cast<std::size_t>(dim)]; ++i) {
            const int tag = in.number<int>("an entity tag");
            const int coordinates = dim == 0 ? 3 : 6;
            for (int k = 0; k < coordinates; ++k) {
                (void)in.number<double>("a coordinate");
            }
            const int physical_count = in.number<int>("a physical tag count");
            std::vector<int> physicals;
            for (int k = 0; k < physical_count; ++k) {
                physicals.push_back(in.number<int>("a physical tag"));
            }
            if (dim > 0) {
                const int bounding = in.number<int>("a bounding entity count");
                for (int k = 0; k < bounding; ++k) {
                    (void)in.number<int>("a bounding entity tag");
                }
            }
            if (dim == 2) {
                raw.surface_physicals[tag] = std::move(physicals);
            }
        }
    }
    in.expect("$EndEntities");
}

void read_nodes(Cursor& in, RawMesh& raw) {
    const long long blocks = in.number<long long>("the number of node blocks");
    (void)in.number<long long>("the number of nodes");
    (void)in.number<long long>("the smallest node tag");
    (void)in.number<long long>("the largest node tag");
    for (long long b = 0; b < blocks; ++b) {
        const int dim = in.number<int>("an entity dimension");
        (void)in.number<int>("an entity tag");
        const int parametric = in.number<int>("the parametric flag");
        const long long count = in.number<long long>("a node count");
        std::vector<long long> tags(static_cast<std::size_t>(count));
        for (auto& t : tags) {
            t = in.number<long long>("a node tag");
        }
        for (const long long t : tags) {
            Vec3 x;
            for (int k = 0; k < 3; ++k) {
                x[k] = in.number<double>("a node coordinate");
            }
            for (int k = 0; parametric != 0 && k < dim; ++k) {
                (void)in.number<double>("a parametric coordinate");
            }
            raw.nodes[t] = x;
        }
    }
    in.expect("$EndNodes");
}

bool is_clamped_surface(const RawMesh& raw, int entity) {
    const auto it = raw.surface_physicals.find(entity);
    if (it == raw.surface_physicals.end()) {
        return false;
    }
    return std::any_of(it->second.begin(), it->second.end(), [&](int physical) {
        const auto name = raw.physical_names_2d.find(physical);
        return name != raw.physical_names_2d.end() && name->second == "clamped";
    });
}

void read_elements(Cursor& in, RawMesh& raw) {
    const long long blocks = in.number<long long>("the number of element blocks");
    (void)in.number<long long>("the number of elements");
    (void)in.number<long long>("the smallest element tag");
    (void)in.number<long long>("the largest element tag");
    for (long long b = 0; b < blocks; ++b) {
        const int dim = in.number<int>("an entity dimension");
        const int entity = in.number<int>("an entity tag");
        const int type = in.number<int>("an element type");
        const long long count = in.number<long long>("an element count");
        const bool clamped = dim == 2 && is_clamped_surface(raw, entity);
        for (long long i = 0; i < count; ++i) {
            const int line = in.line();
            (void)in.number<long long>("an element tag");
            const std::vector<long long> nodes = in.rest_of_line();
            if (type == gmsh_tet10) {
                if (nodes.size() != 10) {
                    in.fail("a 10-node tetrahedron (type 11) lists " +
                            std::to_string(nodes.size()) + " nodes");
                }
                std::array<long long, 10> tet{};
                std::copy(nodes.begin(), nodes.end(), tet.begin());
                raw.tets.push_back(tet);
                raw.tet_lines.push_back(line);
            } else if (clamped) {
                raw.clamped.insert(nodes.begin(), nodes.end());
            }
        }
    }
    in.expect("$EndElements");
}

}  // namespace

Tet10Mesh read_gmsh_mesh(const std::filesystem::path& path) {
    return parse_gmsh_mesh(read_input_file(path, "mesh file", max_data_file_bytes), path.string());
}

Tet10Mesh parse_gmsh_mesh(std::string_view text, const std::string& name) {
    Cursor in(text, name);

    RawMesh raw;
    bool has_format = false;
    while (!in.at_end()) {
        const std::string section(in.token());
        if (section.empty() || section[0] != '$') {
            in.fail("expected a section header such as $Nodes, found '" + section + "'");
        }
        if (section == "$MeshFormat") {
            read_mesh_format(in);
            has_format = true;
        } else if (!has_format) {
            in.fail("the file does not start with $MeshFormat: not a Gmsh MSH file");
        } else if (section == "$PhysicalNames") {
            read_physical_names(in, raw);
        } else if (section == "$Entities") {
            read_entities(in, raw);
        } else if (section == "$Nodes") {
            read_nodes(in, raw);
        } else if (section == "$Elements") {
            if (!raw.has_entities) {
                in.fail("$Elements before $Entities: the physical groups are unknown");
            }
            raw.has_clamped_group =
                std::any_of(raw.physical_names_2d.begin(), raw.physical_names_2d.end(),
                            [](const auto& p) { return p.second == "clamped"; });
            read_elements(in, raw);
        } else {
            in.skip_section(std::string_view(section).substr(1));
        }
    }
    const std::string where = name + ": ";
    if (!has_format) {
        throw InputError(where + "empty file: not a Gmsh MSH file");
    }
    if (raw.tets.empty()) {
        throw InputError(where +
                         "no 10-node tetrahedra (element type 11): mesh with -3 -order 2, and "
                         "put the volume in a physical group (Physical Volume)");
    }
    if (!raw.has_clamped_group) {
        throw InputError(where +
                         "no physical surface group named \"clamped\": add Physical "
                         "Surface(\"clamped\") = {...} for the clamped side faces");
    }
    if (raw.clamped.empty()) {
        throw InputError(where + "the physical group \"clamped\" has no surface elements");
    }

    // Nodes the tetrahedra use, in ascending tag order.
    std::map<long long, Index> index_of;
    for (std::size_t e = 0; e < raw.tets.size(); ++e) {
        for (const long long t : raw.tets[e]) {
            if (raw.nodes.find(t) == raw.nodes.end()) {
                throw InputError(SourceLocation{name, raw.tet_lines[e]}.to_string() +
                                 ": element refers to node " + std::to_string(t) +
                                 ", which $Nodes does not define");
            }
            index_of.emplace(t, 0);
        }
    }
    Tet10Mesh mesh;
    mesh.nodes.resize(3, static_cast<Index>(index_of.size()));
    Index next = 0;
    for (auto& [tag, index] : index_of) {
        index = next;
        mesh.nodes.col(next++) = raw.nodes.at(tag);
    }

    // Gmsh's type 11 stores edges 2-3 and 1-3 as nodes 8 and 9; pdamp (VTK) as 1-3 and 2-3.
    constexpr std::array<int, 10> from_gmsh{0, 1, 2, 3, 4, 5, 6, 7, 9, 8};
    mesh.elements.resize(10, static_cast<Index>(raw.tets.size()));
    for (std::size_t e = 0; e < raw.tets.size(); ++e) {
        const auto c = static_cast<Index>(e);
        for (int a = 0; a < 10; ++a) {
            mesh.elements(a, c) = index_of.at(raw.tets[e][static_cast<std::size_t>(from_gmsh[a])]);
        }
        const Real volume = vertex_volume(mesh.element_coordinates(c));
        if (volume == 0.0) {
            throw InputError(SourceLocation{name, raw.tet_lines[e]}.to_string() +
                             ": degenerate tetrahedron (zero volume)");
        }
        if (volume < 0.0) {
            // Swap vertices 1 and 2: edges 0-1 <-> 2-0 and 1-3 <-> 2-3 swap, 1-2 and 0-3 stay.
            std::swap(mesh.elements(1, c), mesh.elements(2, c));
            std::swap(mesh.elements(4, c), mesh.elements(6, c));
            std::swap(mesh.elements(8, c), mesh.elements(9, c));
        }
    }

    auto& clamped = mesh.node_sets["clamped"];
    for (const long long t : raw.clamped) {
        const auto it = index_of.find(t);
        if (it != index_of.end()) {
            clamped.push_back(it->second);
        }
    }
    std::sort(clamped.begin(), clamped.end());
    if (clamped.empty()) {
        throw InputError(where + "the nodes of the \"clamped\" group belong to no tetrahedron");
    }

    const Real z_min = mesh.nodes.row(2).minCoeff();
    const Real z_max = mesh.nodes.row(2).maxCoeff();
    const Real tolerance = 1e-6 * (z_max - z_min);
    auto& top = mesh.node_sets["top"];
    auto& bottom = mesh.node_sets["bottom"];
    for (Index n = 0; n < mesh.node_count(); ++n) {
        if (mesh.nodes(2, n) >= z_max - tolerance) {
            top.push_back(n);
        }
        if (mesh.nodes(2, n) <= z_min + tolerance) {
            bottom.push_back(n);
        }
    }
    return mesh;
}

}  // namespace pdamp

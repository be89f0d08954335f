#include "pdamp/io/vtu_writer.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {

namespace {

// XML attribute text: the names are ours, but a user's config could put '&' or '"' in one.
std::string escaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

class Appended {
  public:
    // Adds a block (UInt64 byte count, then the bytes) and returns its offset.
    template <typename T>
    std::uint64_t add(const std::vector<T>& values) {
        const std::uint64_t offset = m_data.size();
        const std::uint64_t bytes = values.size() * sizeof(T);
        char header[sizeof(bytes)];
        std::memcpy(header, &bytes, sizeof(bytes));
        m_data.append(header, sizeof(bytes));
        m_data.append(reinterpret_cast<const char*>(values.data()), bytes);
        return offset;
    }
    [[nodiscard]] const std::string& data() const { return m_data; }

  private:
    std::string m_data;
};

}  // namespace

std::string vtu_bytes(const Tet10Mesh& mesh, const std::vector<PointField>& fields) {
    const Index n = mesh.node_count();
    const Index e = mesh.element_count();
    Appended appended;
    std::string point_data;
    for (const PointField& field : fields) {
        if (field.values.cols() != n || field.values.rows() < 1) {
            throw RunError("vtu: point field '" + field.name + "' has " +
                           std::to_string(field.values.cols()) + " columns for " +
                           std::to_string(n) + " nodes");
        }
        std::uint64_t offset = 0;
        if (field.single_precision) {
            std::vector<float> values(static_cast<std::size_t>(field.values.size()));
            for (Index i = 0; i < field.values.size(); ++i) {
                values[static_cast<std::size_t>(i)] = static_cast<float>(field.values.data()[i]);
            }
            offset = appended.add(values);
        } else {
            offset = appended.add(
                std::vector<Real>(field.values.data(), field.values.data() + field.values.size()));
        }
        point_data += "        <DataArray type=\"" +
                      std::string(field.single_precision ? "Float32" : "Float64") + "\" Name=\"" +
                      escaped(field.name) + "\" NumberOfComponents=\"" +
                      std::to_string(field.values.rows()) + "\" format=\"appended\" offset=\"" +
                      std::to_string(offset) + "\"/>\n";
    }
    const std::uint64_t points =
        appended.add(std::vector<Real>(mesh.nodes.data(), mesh.nodes.data() + mesh.nodes.size()));
    std::vector<std::int64_t> connectivity(mesh.elements.data(),
                                           mesh.elements.data() + mesh.elements.size());
    const std::uint64_t cells = appended.add(connectivity);
    std::vector<std::int64_t> offsets(static_cast<std::size_t>(e));
    for (Index c = 0; c < e; ++c) {
        offsets[static_cast<std::size_t>(c)] = 10 * (c + 1);
    }
    const std::uint64_t cell_offsets = appended.add(offsets);
    const std::uint64_t types =
        appended.add(std::vector<std::uint8_t>(static_cast<std::size_t>(e), vtk_quadratic_tetra));

    std::string xml =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n"
        "  <UnstructuredGrid>\n"
        "    <Piece NumberOfPoints=\"" +
        std::to_string(n) + "\" NumberOfCells=\"" + std::to_string(e) +
        "\">\n"
        "      <PointData>\n" +
        point_data +
        "      </PointData>\n"
        "      <Points>\n"
        "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" "
        "offset=\"" +
        std::to_string(points) +
        "\"/>\n"
        "      </Points>\n"
        "      <Cells>\n"
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"" +
        std::to_string(cells) +
        "\"/>\n"
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"" +
        std::to_string(cell_offsets) +
        "\"/>\n"
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" +
        std::to_string(types) +
        "\"/>\n"
        "      </Cells>\n"
        "    </Piece>\n"
        "  </UnstructuredGrid>\n"
        "  <AppendedData encoding=\"raw\">\n"
        "   _";
    xml += appended.data();
    xml += "\n  </AppendedData>\n</VTKFile>\n";
    return xml;
}

void write_vtu(const std::filesystem::path& path, const Tet10Mesh& mesh,
               const std::vector<PointField>& fields) {
    write_file_atomically(path, vtu_bytes(mesh, fields));
}

}  // namespace pdamp

#pragma once
// A TET10 mesh with point data as a VTK XML UnstructuredGrid (.vtu) for ParaView: cell type
// 24 (VTK_QUADRATIC_TETRA), whose node order is the mesh's own (tet10_mesh.hpp), so
// connectivity is written unchanged. Data are appended raw binary (little-endian, UInt64 block
// headers): compact and fast for a hundred modes on a large mesh.
//
//     std::vector<PointField> fields{{"mode_001_93.4Hz", shapes}};  // 3 x nodes
//     write_vtu("modes.vtu", mesh, fields);

#include <filesystem>
#include <string>
#include <vector>

#include "pdamp/core/types.hpp"
#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

inline constexpr int vtk_quadratic_tetra = 24;

/// One point-data array: components x nodes (3 x nodes for a displacement field).
struct PointField {
    std::string name;
    MatX values;
    bool single_precision = true;  ///< Float32 (mode shapes need no more) or Float64
};

/// The file's bytes. RunError when a field's column count is not the node count.
[[nodiscard]] std::string vtu_bytes(const Tet10Mesh& mesh, const std::vector<PointField>& fields);

/// Writes them atomically.
void write_vtu(const std::filesystem::path& path, const Tet10Mesh& mesh,
               const std::vector<PointField>& fields);

}  // namespace pdamp

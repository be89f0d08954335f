#include "pdamp/modal/offline_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <system_error>
#include <unistd.h>
#include <vector>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/file_lock.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/interface_operators.hpp"
#include "pdamp/fem/tet10_geometry.hpp"
#include "pdamp/mesh/gmsh_reader.hpp"
#include "pdamp/mesh/structured_plate.hpp"
#include "pdamp/mesh/topology.hpp"
#include "pdamp/modal/impact_modes.hpp"
#include "pdamp/modal/plate_interface.hpp"
#include "pdamp/modal/shift_invert_operator.hpp"

namespace pdamp {

namespace {

using Clock = std::chrono::steady_clock;

void say(const OfflineOptions& options, const std::string& line) {
    if (options.progress) {
        options.progress(line);
    }
}

/// A Gmsh plate must sit where the rest of pdamp puts the plate (plate_model.hpp, "Frames and
/// signs"): centred in x and y, the top face at z = +h/2, of the configured size, since the
/// patches, the sensor, the container and the ball are placed from the config. A mesh drawn
/// from a corner would otherwise load the wrong nodes without a word.
void check_gmsh_placement(const Tet10Mesh& mesh, const CaseConfig& config) {
    const Vec3 low = mesh.nodes.rowwise().minCoeff();
    const Vec3 high = mesh.nodes.rowwise().maxCoeff();
    const Vec3 size(config.plate.length, config.plate.width, config.plate.thickness);
    const Vec3 expected_low = -0.5 * size;
    const Real tolerance = 1e-6 * size.maxCoeff();
    if (((low - expected_low).cwiseAbs().array() > tolerance).any() ||
        ((high + expected_low).cwiseAbs().array() > tolerance).any()) {
        std::ostringstream message;
        message << "the mesh spans x [" << low.x() << ", " << high.x() << "], y [" << low.y()
                << ", " << high.y() << "], z [" << low.z() << ", " << high.z()
                << "] m; expected the plate of [plate] centred at the origin, x +-" << size.x() / 2
                << ", y +-" << size.y() / 2 << ", z +-" << size.z() / 2
                << " (top face at z = +h/2)";
        throw InputError(config.location_of("mesh.file"), "mesh.file", message.str());
    }
}

Tet10Mesh make_mesh(const CaseConfig& config) {
    if (config.mesh.source == MeshSource::gmsh) {
        Tet10Mesh mesh = read_gmsh_mesh(config.mesh.file);
        check_gmsh_placement(mesh, config);
        return mesh;
    }
    PlateMeshSpec spec;
    spec.length = config.plate.length;
    spec.width = config.plate.width;
    spec.thickness = config.plate.thickness;
    spec.nx = config.mesh.nx;
    spec.ny = config.mesh.ny;
    spec.nz = config.mesh.nz;
    spec.edge_grading = config.mesh.edge_grading;
    spec.centre_grading = config.mesh.centre_grading;
    if (config.container && config.container->shape == ContainerShape::box) {
        const ContainerConfig& c = *config.container;
        if (c.attachment == ContainerAttachment::meshed) {
            spec.box = ContainerBoxSpec{.inner_length = c.inner_length,
                                        .inner_width = c.inner_width,
                                        .inner_height = c.inner_height,
                                        .wall_thickness = c.wall_thickness};
        } else if (config.mesh.conform_to_container) {
            spec.x_lines = {0.5 * c.inner_length, 0.5 * c.inner_length + c.wall_thickness};
            spec.y_lines = {0.5 * c.inner_width, 0.5 * c.inner_width + c.wall_thickness};
        }
    }
    return make_plate_mesh(spec);
}

bool meshes_the_container(const CaseConfig& config) {
    return config.container && config.container->attachment == ContainerAttachment::meshed;
}

/// The meshed box's material: the wall material's stiffness, its density scaled so that the
/// box weighs container.mass (the attachments then differ in stiffness alone); the material's
/// own density when the mass is zero.
ElasticMaterial container_box_material(const CaseConfig& config, const Tet10Mesh& box) {
    const ContainerConfig& c = *config.container;
    const Material& m = config.materials.material(c.wall_material);
    const Real volume = mesh_volume(box);
    return ElasticMaterial{m.youngs_modulus, m.poisson_ratio,
                           c.mass > 0.0 ? c.mass / volume : m.density};
}

/// K and M of the plate, and of the meshed container in its own material.
PlateMatrices assemble_matrices(const CaseConfig& config, const Tet10Mesh& mesh,
                                const ElasticMaterial& plate, const DofMap& dofs) {
    if (!meshes_the_container(config)) {
        return assemble_stiffness_and_mass(mesh, plate, dofs);
    }
    const std::vector<Index>& box_elements = mesh.element_sets.at("container_box");
    const Tet10Mesh box = mesh.with_elements(box_elements);
    const PlateMatrices plate_part =
        assemble_stiffness_and_mass(mesh.without_elements(box_elements), plate, dofs);
    const PlateMatrices box_part =
        assemble_stiffness_and_mass(box, container_box_material(config, box), dofs);
    return PlateMatrices{plate_part.stiffness + box_part.stiffness,
                         plate_part.mass + box_part.mass};
}

ElasticMaterial plate_material(const CaseConfig& config) {
    const Material& m = config.materials.material(config.plate.material);
    return ElasticMaterial{m.youngs_modulus, m.poisson_ratio, m.density};
}

/// The rigid attachment: the footprint's nodes (the distributing patch's) tied to the
/// container's six DOFs at the patch's reference point, and everything moved onto the tied
/// system's DOFs (PlateSystem). The container's mass stays in its 6 x 6 block: T now picks q.
void tie_container_rigidly(PlateSystem& system) {
    RigidPatch& patch = *system.io.container;
    RigidTie tie = make_rigid_tie(system.mesh, system.dofs, patch.nodes, patch.reference_point);
    system.stiffness = tie.condense(system.stiffness);
    system.mass = tie.condense(system.mass);
    patch.operator_matrix = tie.master_operator();
    system.io.impact.operator_matrix = tie.restrict_operator(system.io.impact.operator_matrix);
    system.io.sensor = tie.restrict_operator(system.io.sensor);
    system.tie = std::move(tie);
}

/// The truncated band's residual at the impact patch (impact_residual.hpp): the full model's
/// response to a unit normal force on the patch, by its own trapezoidal rule on the
/// eigensolver's factorisation refactorised (same pattern), fitted above the eigenmodes.
ImpactResidual impact_residual_of(const PlateMatrices& km, const PlateInterface& io,
                                  const VecX& eigenvalues, const MatX& modes,
                                  const VecX& impact_static, SparseCholesky factor,
                                  const ImpactResidualOptions& options) {
    const SpMat impact_z = io.impact.operator_matrix.middleRows(2, 1);
    const SpMat sensor_z = io.sensor.middleRows(2, 1);
    SpMat readout(2, impact_z.cols());
    {
        std::vector<Triplet> entries;
        for (int row = 0; row < 2; ++row) {
            const SpMat& r = row == 0 ? impact_z : sensor_z;
            for (Index c = 0; c < r.outerSize(); ++c) {
                for (SpMat::InnerIterator it(r, c); it; ++it) {
                    entries.emplace_back(row, static_cast<int>(it.col()), it.value());
                }
            }
        }
        readout.setFromTriplets(entries.begin(), entries.end());
    }
    const VecX load = VecX(impact_z.transpose());
    const int steps = std::max(2, static_cast<int>(std::lround(options.window_s / options.step_s)));
    const MatX response = trapezoidal_step_response(factor, km.stiffness, km.mass, load, readout,
                                                    options.step_s, steps);
    const MatX participations = readout * modes;
    const Vec2 statics = readout * impact_static;
    const VecX inverse_omega2 = eigenvalues.cwiseInverse();
    const Vec2 residual(
        statics(0) - participations.row(0).cwiseAbs2().dot(inverse_omega2.transpose()),
        statics(1) - participations.row(0)
                         .cwiseProduct(participations.row(1))
                         .dot(inverse_omega2.transpose()));
    return fit_impact_residual(response, eigenvalues, participations, residual, options);
}

/// `m` without its column `column`.
MatX without_column(const MatX& m, Index column) {
    MatX out(m.rows(), m.cols() - 1);
    out << m.leftCols(column), m.rightCols(m.cols() - column - 1);
    return out;
}

}  // namespace

Tet10Mesh case_mesh(const CaseConfig& config) {
    return make_mesh(config);
}

std::string basis_hash_key(const CaseConfig& config, const OfflineOptions& options) {
    std::ostringstream key;
    key << "format=pdamp-basis-" << basis_file_version << "\n";
    key << "algorithm=" << basis_algorithm_version << "\n";
    key << "plate.length=" << hex_real(config.plate.length) << "\n";
    key << "plate.width=" << hex_real(config.plate.width) << "\n";
    key << "plate.thickness=" << hex_real(config.plate.thickness) << "\n";
    const ElasticMaterial material = plate_material(config);
    key << "plate.density=" << hex_real(material.density) << "\n";
    key << "plate.youngs_modulus=" << hex_real(material.youngs_modulus) << "\n";
    key << "plate.poisson_ratio=" << hex_real(material.poisson_ratio) << "\n";
    if (config.mesh.source == MeshSource::gmsh) {
        std::ifstream file(config.mesh.file, std::ios::binary);
        if (!file) {
            throw InputError(config.location_of("mesh.file"), "mesh.file",
                             "cannot read '" + config.mesh.file.string() + "'");
        }
        const std::string bytes{std::istreambuf_iterator<char>(file),
                                std::istreambuf_iterator<char>()};
        key << "mesh.source=gmsh\nmesh.file_fnv1a64=" << hash_hex(fnv1a64(bytes)) << "\n";
    } else {
        key << "mesh.source=structured\nmesh.nx=" << config.mesh.nx
            << "\nmesh.ny=" << config.mesh.ny << "\nmesh.nz=" << config.mesh.nz
            << "\nmesh.edge_grading=" << hex_real(config.mesh.edge_grading)
            << "\nmesh.centre_grading=" << hex_real(config.mesh.centre_grading) << "\n";
        if (config.mesh.conform_to_container) {
            key << "mesh.conform_to_container=1\n";
        }
    }
    if (config.container) {
        const ContainerConfig& c = *config.container;
        key << "container.shape=" << (c.shape == ContainerShape::box ? "box" : "cylinder") << "\n";
        key << "container.inner_length=" << hex_real(c.inner_length) << "\n";
        key << "container.inner_width=" << hex_real(c.inner_width) << "\n";
        key << "container.inner_diameter=" << hex_real(c.inner_diameter) << "\n";
        key << "container.inner_height=" << hex_real(c.inner_height) << "\n";
        key << "container.wall_thickness=" << hex_real(c.wall_thickness) << "\n";
        key << "container.mass=" << hex_real(c.mass) << "\n";
        key << "container.attachment=" << to_string(c.attachment) << "\n";
        if (c.attachment == ContainerAttachment::meshed) {
            const Material& wall = config.materials.material(c.wall_material);
            key << "container.youngs_modulus=" << hex_real(wall.youngs_modulus)
                << "\ncontainer.poisson_ratio=" << hex_real(wall.poisson_ratio)
                << "\ncontainer.density=" << hex_real(wall.density) << "\n";
        }
    } else {
        key << "container=none\n";
    }
    key << "modes.count=" << config.modes.count << "\n";
    key << "modes.shift=" << hex_real(config.modes.shift.value_or(default_modal_shift)) << "\n";
    key << "modes.enrichment=" << to_string(config.modes.enrichment) << "\n";
    if (config.modes.enrichment != ModeEnrichment::none) {
        if (config.modes.enrichment == ModeEnrichment::ritz) {
            key << "modes.ritz_blocks=" << config.modes.ritz_blocks << "\n";
        }
        key << "enrichment.drop_tolerance=" << hex_real(EnrichmentOptions{}.drop_tolerance)
            << "\nenrichment.continued=impact_z\nenrichment.krylov=shifted\n";
    }
    const EigenOptions& e = options.eigen;
    if (config.modes.impact_modes > 0) {
        key << "impact_modes.steps=" << config.modes.impact_modes
            << "\nimpact_modes.tolerance=" << hex_real(ImpactModesOptions{}.residual_tolerance)
            << "\n";
    }
    if (config.modes.impact_residual) {
        const ImpactResidualOptions residual{.window_s = config.modes.impact_residual_window};
        key << "impact_residual.window=" << hex_real(residual.window_s)
            << "\nimpact_residual.step=" << hex_real(residual.step_s)
            << "\nimpact_residual.frequencies=" << residual.frequencies << "\n";
    }
    key << "eigen.extra=" << e.extra << "\neigen.ncv_factor=" << hex_real(e.ncv_factor)
        << "\neigen.tolerance=" << hex_real(e.arpack_tolerance) << "\neigen.seed=" << e.seed
        << "\n";
    key << "impactor.x=" << hex_real(config.impactor.x) << "\n";
    key << "impactor.y=" << hex_real(config.impactor.y) << "\n";
    key << "impactor.diameter=" << hex_real(config.impactor.diameter) << "\n";
    key << "sensor=top:0x0p+0,0x0p+0\n";
    key << "full_modes=" << (options.full_modes_in_basis ? 1 : 0) << "\n";
    return key.str();
}

namespace {

/// The plate and its coupling operators on the free DOFs, the container's mass in its block,
/// before any tie.
PlateSystem assemble_untied_plate_system(const CaseConfig& config) {
    PlateSystem system;
    auto start = Clock::now();
    system.mesh = make_mesh(config);
    system.material = plate_material(config);
    system.dofs = DofMap(system.mesh.node_count(), system.mesh.node_set("clamped"));
    system.mesh_s = seconds_since(start);

    start = Clock::now();
    PlateMatrices km = assemble_matrices(config, system.mesh, system.material, system.dofs);
    system.stiffness = std::move(km.stiffness);
    system.mass = std::move(km.mass);
    system.stiffness.makeCompressed();
    system.mass.makeCompressed();
    system.io = make_plate_interface(system.mesh, system.dofs, config);
    if (system.io.container && !meshes_the_container(config)) {
        system.container_mass =
            rigid_body_mass_matrix(*system.io.container_body, system.io.container->reference_point);
    }
    system.assembly_s = seconds_since(start);
    return system;
}

bool ties_rigidly(const CaseConfig& config) {
    return config.container && config.container->attachment == ContainerAttachment::rigid;
}

/// The static displacements k1's readings divide (equivalent_mass.hpp), from unit vertical
/// loads on the impact patch and on the container through its attachment (T^T e_z), read at
/// the top-face centre (the sensor) and through the loaded operator. `bare_centre_under_impact`
/// replaces the impact load's centre reading when the system is not the bare plate (a rigid
/// tie stiffens its footprint).
StaticResponses static_responses(const PlateInterface& io, Index dofs, const StaticSolver& solve,
                                 std::optional<Real> bare_centre_under_impact) {
    MatX loads(dofs, io.container ? 2 : 1);
    loads.col(0) = VecX(io.impact.operator_matrix.row(2).transpose());
    if (io.container) {
        loads.col(1) = VecX(io.container->operator_matrix.row(2).transpose());
    }
    const MatX u = solve(loads);
    const Real centre_under_impact = (io.sensor * u.col(0))(2);
    StaticResponses responses;
    responses.centre_under_impact = bare_centre_under_impact.value_or(centre_under_impact);
    if (io.container) {
        responses.centre_under_container = (io.sensor * u.col(1))(2);
        responses.footprint_under_container = (io.container->operator_matrix * u.col(1))(2);
    } else {
        responses.centre_under_container = centre_under_impact;
        responses.footprint_under_container = (io.impact.operator_matrix * u.col(0))(2);
    }
    return responses;
}

/// The bare plate's centre displacement under a unit vertical load on the impact patch, on
/// its own factorisation of the untied K.
Real bare_centre_under_impact(const PlateSystem& untied, CholeskyOrdering ordering) {
    SparseCholesky factor(ordering);
    factor.compute(untied.stiffness);
    const StaticSolver solve = [&](const MatX& f) { return factor.solve_many(f); };
    PlateInterface bare = untied.io;
    bare.container.reset();
    return static_responses(bare, untied.stiffness.rows(), solve, std::nullopt).centre_under_impact;
}

}  // namespace

PlateSystem assemble_plate_system(const CaseConfig& config) {
    PlateSystem system = assemble_untied_plate_system(config);
    if (ties_rigidly(config)) {
        const auto start = Clock::now();
        tie_container_rigidly(system);
        system.assembly_s += seconds_since(start);
    }
    return system;
}

MatX free_dof_vectors(const std::optional<RigidTie>& tie, const Eigen::Ref<const MatX>& x) {
    if (!tie) {
        return x;
    }
    return tie->expansion * x;
}

SpMat mass_with_container(const PlateSystem& system) {
    if (!system.io.container) {
        return system.mass;
    }
    SpMat mass = add_rigid_body_mass(system.mass, system.io.container->operator_matrix,
                                     system.container_mass);
    mass.makeCompressed();
    return mass;
}

OfflineResult compute_modes(const CaseConfig& config, const OfflineOptions& options) {
    const auto start_total = Clock::now();
    OfflineResult result;
    result.basis.hash_key = basis_hash_key(config, options);
    result.basis.content_hash = fnv1a64(result.basis.hash_key);

    PlateSystem system = assemble_untied_plate_system(config);
    // A rigid tie stiffens the footprint: the bare plate's reading needs the untied K.
    std::optional<Real> bare_centre;
    if (ties_rigidly(config)) {
        const auto tie_start = Clock::now();
        bare_centre = bare_centre_under_impact(system, options.eigen.ordering);
        result.timings.static_s += seconds_since(tie_start);
        tie_container_rigidly(system);
    } else if (meshes_the_container(config)) {
        // The meshed box stiffens the footprint likewise: the bare plate on the same grid.
        const auto bare_start = Clock::now();
        CaseConfig bare = config;
        bare.container->attachment = ContainerAttachment::distributed;
        bare.mesh.conform_to_container = true;
        bare_centre =
            bare_centre_under_impact(assemble_untied_plate_system(bare), options.eigen.ordering);
        result.timings.static_s += seconds_since(bare_start);
    }
    result.mesh = std::move(system.mesh);
    result.dofs = std::move(system.dofs);
    result.tie = std::move(system.tie);
    result.material = system.material;
    result.timings.mesh_s = system.mesh_s;
    say(options, "mesh: " + std::to_string(result.mesh.node_count()) + " nodes, " +
                     std::to_string(result.mesh.element_count()) + " TET10 elements, " +
                     std::to_string(result.dofs.free_dof_count()) + " free DOFs");

    auto start = Clock::now();
    PlateMatrices km;
    km.mass = mass_with_container(system);
    system.mass = SpMat();
    km.stiffness = std::move(system.stiffness);
    const PlateInterface io = std::move(system.io);
    result.timings.assembly_s = system.assembly_s + seconds_since(start);
    say(options, "assembled K and M (" + std::to_string(km.stiffness.nonZeros()) + " non-zeros)");

    EigenOptions eigen_options = options.eigen;
    eigen_options.count = config.modes.count;
    eigen_options.shift = config.modes.shift.value_or(default_modal_shift);
    start = Clock::now();
    ShiftInvertOperator op(km.stiffness, km.mass, *eigen_options.shift, eigen_options.ordering);
    result.timings.factorise_s = seconds_since(start);
    result.blas = loaded_blas();
    const CholeskyStats& chol = op.factor_stats();
    say(options, "factorised K - sigma M: " + chol.ordering +
                     " ordering, nnz(L) = " + std::to_string(chol.nnz_factor) + ", " +
                     std::to_string(chol.analyse_s) + " s ordering + " +
                     std::to_string(chol.factorise_s) + " s numeric; BLAS: " + result.blas);

    start = Clock::now();
    result.eigen = solve_lowest_modes(op, km.stiffness, km.mass, eigen_options);
    result.timings.iterate_s = seconds_since(start);
    say(options, std::to_string(result.eigen.converged) + " Ritz pairs converged in " +
                     std::to_string(result.eigen.iterations) + " restarts, " +
                     std::to_string(result.eigen.operator_applications) +
                     " operator applications (" + std::to_string(result.eigen.operator_s) +
                     " s of solves), checks " + std::to_string(result.eigen.check_s) + " s");

    // The static responses to unit loads on the coupling patches, U = K^-1 T^T (the container
    // patch's 6 rows, then the impact patch's 3), in one multi-right-hand-side solve on the
    // shifted factorisation: the enrichment starts from all of U. k1's readings take their
    // own two columns (equivalent_mass.hpp).
    start = Clock::now();
    const Index container_rows = io.container ? 6 : 0;
    MatX loads(km.stiffness.rows(), container_rows + 3);
    if (io.container) {
        loads.leftCols(6) = MatX(io.container->operator_matrix.transpose());
    }
    loads.rightCols(3) = MatX(io.impact.operator_matrix.transpose());
    std::optional<SparseCholesky> direct;
    const StaticSolver solve_static = [&](const MatX& f) -> MatX {
        if (!direct) {
            try {
                return op.solve_unshifted_many(f);
            } catch (const RunError&) {
                direct.emplace(eigen_options.ordering);
                direct->compute(km.stiffness);
            }
        }
        return direct->solve_many(f);
    };
    const StaticStiffness stiffness =
        static_stiffness(static_responses(io, km.stiffness.rows(), solve_static, bare_centre));
    const bool enriched = config.modes.enrichment != ModeEnrichment::none;
    const bool for_impact = config.modes.impact_modes > 0 || config.modes.impact_residual;
    const MatX statics = enriched || for_impact ? solve_static(loads) : MatX();
    result.timings.static_s += seconds_since(start);

    // The impact's modes (impact_modes.hpp), from the impact patch's normal static response on
    // the eigensolver's shifted factorisation; they join the eigenmodes as exact modes.
    const Index impact_column = container_rows + 2;
    if (config.modes.impact_modes > 0) {
        start = Clock::now();
        const ShiftedSolve shifted = [&](const VecX& b) {
            VecX x(b.size());
            op.solve(b.data(), x.data());
            return x;
        };
        result.impact_modes =
            impact_modes(km.stiffness, km.mass, result.eigen.modes, statics.col(impact_column),
                         shifted, {.steps = config.modes.impact_modes});
        result.timings.impact_modes_s = seconds_since(start);
        say(options, "impact modes: " + std::to_string(result.impact_modes.vectors.cols()) +
                         " of " + std::to_string(result.impact_modes.offered) +
                         " Lanczos vectors converged, " +
                         std::to_string(result.timings.impact_modes_s) + " s");
    }
    const MatX exact_modes = [&] {
        MatX modes(result.eigen.modes.rows(),
                   result.eigen.modes.cols() + result.impact_modes.vectors.cols());
        modes << result.eigen.modes, result.impact_modes.vectors;
        return modes;
    }();
    VecX exact_eigenvalues(exact_modes.cols());
    exact_eigenvalues << result.eigen.eigenvalues, result.impact_modes.eigenvalues;
    // With the impact residual the patch's normal load needs no static vector of its own: the
    // residual holds what the modes leave of its static response (impact_residual.hpp), and a
    // static vector would ring after the contact where the plate has no mode.
    const bool drop_impact_normal = config.modes.impact_residual &&
                                    config.modes.enrichment == ModeEnrichment::residual_flexibility;
    const MatX enrichment_loads = drop_impact_normal ? without_column(loads, impact_column) : loads;
    const MatX enrichment_statics =
        drop_impact_normal ? without_column(statics, impact_column) : statics;
    if (enriched) {
        start = Clock::now();
        EnrichmentOptions enrichment_options;
        enrichment_options.kind = config.modes.enrichment;
        enrichment_options.blocks = config.modes.ritz_blocks;
        // The Krylov sequence continues from the impact patch's normal load only: the ball's
        // 0.3 ms contact is what needs the plate's dynamic response above the kept modes
        // (bending waves under the patch, docs/design.md "How many modes the impact needs"). The
        // in-plane loads meet a stiffness about (L / h)^2 higher (lowest in-plane modes above
        // 3 kHz), and the container's loads reach the plate through a rigid body tens of times
        // heavier than a particle: their static vectors in the first block suffice. Measured
        // on fig8a_empty with 30 vectors: continuing the four out-of-plane loads (container
        // t_z, theta_x, theta_y, impact z) leaves fewer blocks for the impact and a first peak
        // 7 to 13 % high, against 4 to 5 % continuing the impact's alone.
        if (!drop_impact_normal) {
            enrichment_options.continued_columns = {impact_column};
        }
        // The first block is the static solve already made: hand it over instead of solving
        // again. The Krylov blocks after it need no exact K^-1: (K - sigma M)^-1 M X spans a
        // load-dependent Ritz sequence as good (sigma is 1e-6 of the w^2 they reach; it is
        // ARPACK's own operator), at one solve a block instead of the fixed-point iteration's
        // four or five. Only the first block must be K^-1 T^T, for the static exactness.
        bool first = true;
        const StaticSolver reuse_first = [&](const MatX& f) -> MatX {
            if (first) {
                first = false;
                return enrichment_statics;
            }
            if (direct) {
                return direct->solve_many(f);
            }
            MatX x(f.rows(), f.cols());
            for (Index j = 0; j < f.cols(); ++j) {
                op.solve(f.col(j).data(), x.col(j).data());
            }
            return x;
        };
        result.enrichment = enrich_basis(km.stiffness, km.mass, exact_modes, enrichment_loads,
                                         reuse_first, enrichment_options);
        result.timings.enrichment_s = seconds_since(start);
        say(options, "enrichment (" + std::string(to_string(config.modes.enrichment)) +
                         "): " + std::to_string(result.enrichment.vectors.cols()) + " vectors of " +
                         std::to_string(result.enrichment.candidates) + " offered (" +
                         std::to_string(result.enrichment.dropped) + " already in the span), " +
                         std::to_string(result.timings.enrichment_s) + " s");
    }
    if (config.modes.impact_residual) {
        start = Clock::now();
        result.basis.impact_residual = impact_residual_of(
            km, io, exact_eigenvalues, exact_modes, statics.col(impact_column),
            std::move(op).release_factor(), {.window_s = config.modes.impact_residual_window});
        result.timings.impact_residual_s = seconds_since(start);
        const ImpactResidual& residual = result.basis.impact_residual;
        say(options, "impact residual: " + std::to_string(residual.omega.size()) +
                         " oscillators fitted to " + std::to_string(residual.window_s * 1e6) +
                         " us of the full model's response (max error " +
                         std::to_string(100.0 * residual.fit_error) + " %), " +
                         std::to_string(result.timings.impact_residual_s) + " s");
    }
    const Index extra = result.enrichment.vectors.cols();
    MatX vectors(exact_modes.rows(), exact_modes.cols() + extra);
    vectors << exact_modes, result.enrichment.vectors;
    VecX omega2(vectors.cols());
    omega2 << exact_eigenvalues, result.enrichment.eigenvalues;

    ModalBasis& basis = result.basis;
    basis.eigenvalues = omega2;
    basis.frequencies_hz = omega2.cwiseSqrt() / (2.0 * pi);
    basis.enrichment_count = extra;
    basis.impact_mode_count = result.impact_modes.vectors.cols();
    basis.shift = result.eigen.shift;
    basis.k1_n_per_m = stiffness.k1_n_per_m;
    basis.k1_footprint_mean_n_per_m = stiffness.footprint_mean_n_per_m;
    basis.k1_centre_point_n_per_m = stiffness.centre_point_n_per_m;
    basis.m1_kg = equivalent_mass_kg(basis.k1_n_per_m, basis.frequencies_hz(0));
    if (io.container) {
        basis.container = io.container->operator_matrix * vectors;
        basis.container_reference = io.container->reference_point;
    }
    basis.impact = io.impact.operator_matrix * vectors;
    basis.sensor = io.sensor * vectors;
    basis.modal_mass_center_kg = basis.sensor.row(2).transpose().array().square().inverse();
    if (options.full_modes_in_basis) {
        basis.full = free_dof_vectors(result.tie, vectors);
    }
    Real volume = 0.0;
    for (Index e = 0; e < result.mesh.element_count(); ++e) {
        volume += vertex_volume(result.mesh.element_coordinates(e));
    }
    if (meshes_the_container(config)) {
        for (const Index e : result.mesh.element_sets.at("container_box")) {
            volume -= vertex_volume(result.mesh.element_coordinates(e));
        }
    }
    basis.plate_mass_kg = result.material.density * volume;
    basis.container_mass_kg = config.container ? config.container->mass : 0.0;
    basis.nodes = result.mesh.node_count();
    basis.dofs = km.stiffness.rows();
    basis.elements = result.mesh.element_count();
    result.particles = particle_load(config.particles, config.materials, basis.m1_kg);
    result.timings.total_s = seconds_since(start_total);
    return result;
}

std::filesystem::path basis_cache_dir() {
    if (const char* dir = std::getenv("PDAMP_CACHE_DIR"); dir != nullptr && *dir != '\0') {
        return dir;
    }
    return std::filesystem::path("results") / ".cache";
}

void check_cache_dir() {
    const std::filesystem::path dir = basis_cache_dir();
    const char* variable = std::getenv("PDAMP_CACHE_DIR");
    const std::string named = variable != nullptr && *variable != '\0'
                                  ? "PDAMP_CACHE_DIR=" + std::string(variable)
                                  : "the cache folder " + dir.string();
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    const std::filesystem::path probe = dir / (".write-test-" + std::to_string(::getpid()));
    if (!error) {
        std::ofstream out(probe);
        out << "pdamp\n";
        out.close();
        if (!out) {
            error = std::make_error_code(std::errc::permission_denied);
        }
        std::error_code ignored;
        std::filesystem::remove(probe, ignored);
    }
    if (error) {
        throw InputError(named + ": cannot make or write the cache of bases and settled beds (" +
                         error.message() +
                         "); set PDAMP_CACHE_DIR to a folder this user may write");
    }
}

std::filesystem::path basis_cache_path(std::uint64_t content_hash) {
    return basis_cache_dir() / ("basis-" + hash_hex(content_hash) + ".bin");
}

CachedBasis load_or_compute_basis(const CaseConfig& config, const OfflineOptions& options) {
    CachedBasis cached;
    const std::uint64_t hash = fnv1a64(basis_hash_key(config, options));
    cached.path = basis_cache_path(hash);
    BasisReadResult read = read_basis_file(cached.path, hash);
    if (read.status == BasisStatus::ok) {
        cached.basis = std::move(*read.basis);
        cached.from_cache = true;
        return cached;
    }
    // Another process sharing the cache (a sweep's rank, a job array's task) may be computing
    // the same basis: the first to take the entry's lock computes it, the others wait and
    // read it.
    const FileLock lock(cached.path, [&](const std::string& holder) {
        say(options, "basis cache: waiting for " + holder + ", which is computing it");
    });
    read = read_basis_file(cached.path, hash);
    if (read.status == BasisStatus::ok) {
        cached.basis = std::move(*read.basis);
        cached.from_cache = true;
        return cached;
    }
    cached.reason = read.reason;
    say(options, "basis cache: " + read.reason + "; computing the modes");
    cached.basis = compute_modes(config, options).basis;
    write_basis_file(cached.path, cached.basis);
    return cached;
}

}  // namespace pdamp

#pragma once
// What a case will take, known before any of it is solved, and the checks that need more than
// its keys one by one. `pdamp check` prints the estimate; `pdamp run`, `pdamp modes` and
// `pdamp sweep` make the same checks before any expensive work:
//
//   - the particles fit the container, by the one rule filling uses (dem/fill.hpp's lattice,
//     fill_capacity), the count from lambda m1 / m_p with m1 from the cached basis or, before
//     there is one, from the thin-plate estimate (refused only when even 80 % of that count
//     does not fit; the run checks the exact count again once the basis gives m1);
//   - the plate steps the model takes: a FEM step of at least two DEM steps (full model; the
//     modal plate takes any step, plate/make_plate.hpp);
//   - an eigensolver shift below the first eigenvalue and within ten times it below zero;
//   - memory and work: the plate's DOFs (exact for the structured mesh, read from a Gmsh
//     mesh), the DEM steps of settling and impact and the particle-steps, against the
//     machine's memory and WorkBudget, refused beyond them unless forced.
//
//     const CaseEstimate estimate = estimate_case(config, PlateModelKind::modal);  // throws
//     check_budget(estimate, WorkBudget{}, "pdamp run");                            // throws

#include <optional>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

/// What one command may take unless told --force. The step budgets are an hour or two of
/// this machine's DEM (some 3e7 particle-steps per second on one core).
struct WorkBudget {
    Index dem_steps = 200'000'000;  ///< DEM steps of one run: settling and impact
    Real particle_steps = 2e11;     ///< particles x DEM steps
    Real memory_bytes = 0.0;        ///< 0: the machine's (machine_memory_bytes())
};

/// The physical memory, or the control group's limit when lower, bytes.
[[nodiscard]] Real machine_memory_bytes();

/// "685 MB", "4.93e+03 GB".
[[nodiscard]] std::string memory_text(Real bytes);

struct CaseEstimate {
    /// The first mode's equivalent mass the particle count follows from, kg, and whence.
    Real m1_kg = 0.0;
    bool m1_from_basis = false;       ///< the cached basis's; else the thin-plate estimate
    Index particle_count = 0;         ///< what the run fills (estimated with m1 when it is)
    Index particle_capacity = 0;      ///< the most the container holds (fill_capacity)
    Index dofs = 0;                   ///< the plate's free DOFs
    Real offline_memory_bytes = 0.0;  ///< the offline stage's peak (the full model's too)
    Real dt_s = 0.0;                  ///< the impact phase's DEM step
    Index settle_steps = 0;           ///< DEM steps of settling at most (time.settle_time)
    Index impact_steps = 0;
    Real particle_steps = 0.0;    ///< particles x DEM steps, settling and impact
    Real run_memory_bytes = 0.0;  ///< the online stage's peak
    /// The lowest natural frequency expected, Hz, and whether it is the basis's.
    Real f1_hz = 0.0;
    bool f1_from_basis = false;
};

/// Estimates the case for `model` and checks what its keys alone cannot say (the header's
/// list); InputError naming the key at fault and what it would need.
[[nodiscard]] CaseEstimate estimate_case(const CaseConfig& config, PlateModelKind model);

/// InputError when the estimate goes beyond `budget`, saying by how much and that --force
/// runs it anyway; `command` names what would run ("pdamp run"). `offline_only`: the
/// offline stage alone (pdamp modes).
void check_budget(const CaseEstimate& estimate, const WorkBudget& budget,
                  const std::string& command, bool offline_only = false);

/// The particle count a mass ratio asks for, in floating point (no overflow for tiny spheres),
/// and the fit check: InputError naming particles.mass_ratio (or count) when more than
/// fill_capacity spheres would be needed. `m1_exact`: m1 from a basis, so no margin.
void check_particle_fit(const CaseConfig& config, Real m1_kg, bool m1_exact);

}  // namespace pdamp

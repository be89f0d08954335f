// The reduced model under the ball against an independent limit: during the first few hundred
// microseconds of a held force the bending waves leave the impact point and do not come back
// from the clamped edges, so the struck plate is an infinite thin plate, whose point mobility
// is real: the patch moves at F / (8 sqrt(D rho h)) (Zener 1941, Phys. Rev. 59: 669; Cremer,
// Heckl and Petersson, "Structure-Borne Sound", 5.3). On the study's bare plate (its own mesh
// and basis), the modal plate with its impact's modes and residual follows that line; its
// eigenmodes alone ring about it.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/coupled_modes.hpp"
#include "pdamp/plate/modal_plate.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// The largest distance of the patch's displacement from the line u0 + t / Z fitted to it by
/// least squares over [t_begin, t_end], relative to its rise over that span, and the fitted
/// mobility 1 / Z.
struct LineFit {
    Real mobility = 0.0;           ///< m/(N s)
    Real largest_deviation = 0.0;  ///< relative to the rise
};

LineFit fit_line(const std::vector<Real>& t, const std::vector<Real>& u) {
    const auto n = static_cast<Real>(t.size());
    Real st = 0.0, su = 0.0, stt = 0.0, stu = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        st += t[i];
        su += u[i];
        stt += t[i] * t[i];
        stu += t[i] * u[i];
    }
    LineFit fit;
    fit.mobility = (n * stu - st * su) / (n * stt - st * st);
    const Real offset = (su - fit.mobility * st) / n;
    const Real rise = fit.mobility * (t.back() - t.front());
    for (std::size_t i = 0; i < t.size(); ++i) {
        fit.largest_deviation =
            std::max(fit.largest_deviation, std::abs(u[i] - offset - fit.mobility * t[i]) / rise);
    }
    return fit;
}

/// The impact patch's downward displacement under a unit force held from rest, every step of
/// the residual's own step, between t_begin and t_end.
LineFit held_force_line(const ModalBasis& basis, Real half_thickness, Real t_begin, Real t_end) {
    CouplingGeometry geometry;
    geometry.impact_rest_point = Vec3(0.0, 0.0, half_thickness);
    ModalPlate plate(basis, PlateDamping{}, geometry);
    PlateLoads loads;
    loads.impact_force = Vec3(0.0, 0.0, -1.0);
    const Real h = 5e-6;
    std::vector<Real> t, u;
    for (int s = 1; s * h <= t_end + 1e-12; ++s) {
        plate.advance(loads, h);
        if (s * h >= t_begin - 1e-12) {
            t.push_back(s * h);
            u.push_back(-plate.kinematics().impact.displacement.z());
        }
    }
    return fit_line(t, u);
}

TEST(ImpactLimit, BarePlatePatchMovesAsZenersInfinitePlate) {
    const CaseConfig config =
        load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "plate_bare.toml", {});
    const OfflineResult offline = compute_modes(config);
    ASSERT_FALSE(offline.basis.impact_residual.empty());
    const Material& pmma = config.materials.material(config.plate.material);
    const Real h = config.plate.thickness;
    const Real bending_stiffness =
        pmma.youngs_modulus * h * h * h / (12.0 * (1.0 - pmma.poisson_ratio * pmma.poisson_ratio));
    const Real zener_mobility = 1.0 / (8.0 * std::sqrt(bending_stiffness * pmma.density * h));

    // From 50 us (past the local, through-thickness response at the patch) to 300 us (the
    // residual's window; the first reflection from the edges 0.2 m away is later).
    const LineFit reduced = held_force_line(offline.basis, h / 2.0, 50e-6, 300e-6);
    EXPECT_NEAR(reduced.mobility / zener_mobility, 1.0, 0.05);
    EXPECT_LT(reduced.largest_deviation, 0.03);

    // The study's former basis, its 15 eigenmodes and the static vectors without the impact's
    // modes and residual, rings about the line (the split contact of a few discrete poles).
    ModalBasis modes_only = offline.basis;
    modes_only.impact_residual = {};
    CoupledModes band;
    for (Index i = 0; i < modes_only.mode_count(); ++i) {
        const bool impact_mode = i >= config.modes.count && i < modes_only.eigenmode_count();
        (impact_mode ? band.left_out : band.kept).push_back(i);
    }
    ASSERT_FALSE(band.left_out.empty());
    const LineFit plain = held_force_line(coupled_basis(modes_only, band), h / 2.0, 50e-6, 300e-6);
    EXPECT_GT(plain.largest_deviation, 3.0 * reduced.largest_deviation)
        << "the modes alone already follow the line: the test cannot tell what the rest adds";
    RecordProperty("reduced_mobility_over_zener",
                   std::to_string(reduced.mobility / zener_mobility));
    RecordProperty("reduced_deviation", std::to_string(reduced.largest_deviation));
    RecordProperty("modes_only_deviation", std::to_string(plain.largest_deviation));
}

}  // namespace
}  // namespace pdamp

#pragma once
// Sampling designs over ranges of a sweep's inputs, in the unit cube [0, 1]^k (a sweep maps
// them onto its [ranges], study/sweep_config.hpp), each reproducible from a seed with pdamp's
// own mapping of std::mt19937_64 (dem/random.hpp), so a design is the same on every machine.
//
//   Latin hypercube (McKay, Beckman and Conover 1979): n points; each input's range cut into
//   n equal strata, every stratum holding exactly one point, at a uniform place within it; the
//   strata paired across inputs by independent random permutations. Good for regressions of
//   the answers on the inputs (standardised coefficients), with fewer runs than a grid.
//
//   Morris trajectories (Morris 1991; the one-at-a-time steps of Campolongo, Cariboni and
//   Saltelli 2007): r trajectories of k + 1 points on a grid of p levels {0, 1/(p-1), ..., 1};
//   each starts at a random grid point and changes one input at a time, in a random order, by
//   Delta = p / (2 (p - 1)) up or down (whichever stays in the cube). The change of an answer
//   over each step, divided by the step, is one elementary effect of that input: their mean
//   absolute value mu* ranks the inputs, their spread sigma says how non-linear or interacting
//   an input is.
//
//     std::vector<std::vector<Real>> x = latin_hypercube(5, 20, 1);   // 20 points, 5 inputs
//     MorrisDesign m = morris_trajectories(5, 6, 4, 1);               // 6 x 6 points

#include <cstdint>
#include <vector>

#include "pdamp/core/types.hpp"

namespace pdamp {

/// `samples` points of `inputs` coordinates in [0, 1).
[[nodiscard]] std::vector<std::vector<Real>> latin_hypercube(int inputs, int samples,
                                                             std::uint64_t seed);

struct MorrisDesign {
    int inputs = 0;
    int levels = 0;
    Real delta = 0.0;  ///< the step, p / (2 (p - 1))
    /// trajectories x (inputs + 1) points, trajectory by trajectory.
    std::vector<std::vector<Real>> points;
    /// For point m > 0 of a trajectory: the input changed from point m - 1, and the signed step.
    std::vector<int> changed;
    std::vector<Real> step;
};

/// `levels` even and at least 2.
[[nodiscard]] MorrisDesign morris_trajectories(int inputs, int trajectories, int levels,
                                               std::uint64_t seed);

}  // namespace pdamp

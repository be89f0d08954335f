#include "pdamp/study/sweep_design.hpp"

#include <numeric>

#include "pdamp/core/error.hpp"
#include "pdamp/dem/random.hpp"

namespace pdamp {
namespace {

/// A uniformly random permutation of 0 ... n - 1 (Fisher and Yates).
std::vector<int> permutation(int n, Random& random) {
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    for (int i = n - 1; i > 0; --i) {
        const auto j = static_cast<int>(random.below(static_cast<std::uint64_t>(i) + 1));
        std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
    }
    return order;
}

}  // namespace

std::vector<std::vector<Real>> latin_hypercube(int inputs, int samples, std::uint64_t seed) {
    if (inputs < 1 || samples < 1) {
        throw InputError("latin hypercube: needs at least one input and one sample");
    }
    Random random(seed);
    std::vector<std::vector<Real>> points(static_cast<std::size_t>(samples),
                                          std::vector<Real>(static_cast<std::size_t>(inputs)));
    for (int k = 0; k < inputs; ++k) {
        const std::vector<int> strata = permutation(samples, random);
        for (int j = 0; j < samples; ++j) {
            points[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)] =
                (strata[static_cast<std::size_t>(j)] + random.uniform()) / samples;
        }
    }
    return points;
}

MorrisDesign morris_trajectories(int inputs, int trajectories, int levels, std::uint64_t seed) {
    if (inputs < 1 || trajectories < 1 || levels < 2 || levels % 2 != 0) {
        throw InputError(
            "morris design: needs inputs >= 1, trajectories >= 1 and an even "
            "number of levels >= 2");
    }
    MorrisDesign design;
    design.inputs = inputs;
    design.levels = levels;
    // In grid units the step is p / 2 levels: from level l the move is up when l < p / 2 and
    // down otherwise, so that every level has exactly one move that stays on the grid.
    const int half = levels / 2;
    design.delta = static_cast<Real>(half) / (levels - 1);
    Random random(seed);
    for (int t = 0; t < trajectories; ++t) {
        std::vector<int> level(static_cast<std::size_t>(inputs));
        for (int& l : level) {
            l = static_cast<int>(random.below(static_cast<std::uint64_t>(levels)));
        }
        const std::vector<int> order = permutation(inputs, random);
        const auto point = [&] {
            std::vector<Real> x;
            for (const int l : level) {
                x.push_back(static_cast<Real>(l) / (levels - 1));
            }
            return x;
        };
        design.points.push_back(point());
        design.changed.push_back(-1);
        design.step.push_back(0.0);
        for (const int k : order) {
            int& l = level[static_cast<std::size_t>(k)];
            const bool up = l < half;
            l += up ? half : -half;
            design.points.push_back(point());
            design.changed.push_back(k);
            design.step.push_back(up ? design.delta : -design.delta);
        }
    }
    return design;
}

}  // namespace pdamp

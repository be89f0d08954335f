#pragma once
// The dominant frequency of a sampled signal: the highest peak of its Hann-windowed, zero-padded
// amplitude spectrum, refined by a parabola through the log-magnitudes of the three bins around
// it (Grandke's interpolation; for a Hann window the error is a small fraction of a bin).

#include <span>

#include "pdamp/core/types.hpp"

namespace pdamp {

/// Samples must be uniformly spaced by dt_s. Frequencies below min_frequency_hz are ignored
/// (a drift or a static offset is not a vibration). RunError for fewer than 8 samples.
[[nodiscard]] Real dominant_frequency(std::span<const Real> w, Real dt_s,
                                      Real min_frequency_hz = 0.0);

}  // namespace pdamp

#include "pdamp/analysis/dominant_frequency.hpp"

#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {

Real dominant_frequency(std::span<const Real> w, Real dt_s, Real min_frequency_hz) {
    const std::size_t n = w.size();
    if (n < 8) {
        throw RunError("dominant frequency: " + std::to_string(n) + " samples are too few");
    }
    Real mean = 0.0;
    for (const Real value : w) {
        mean += value;
    }
    mean /= static_cast<Real>(n);

    // Zero-padding to 4x the next power of two samples the spectrum finely enough that the
    // parabola refines within a quarter of the window's main lobe.
    std::size_t padded = 1;
    while (padded < 4 * n) {
        padded *= 2;
    }
    std::vector<Real> samples(padded, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const Real hann =
            0.5 - 0.5 * std::cos(2.0 * pi * static_cast<Real>(i) / static_cast<Real>(n - 1));
        samples[i] = (w[i] - mean) * hann;
    }
    Eigen::FFT<Real> fft;
    std::vector<std::complex<Real>> spectrum;
    fft.fwd(spectrum, samples);

    const Real bin_hz = 1.0 / (static_cast<Real>(padded) * dt_s);
    const auto first =
        static_cast<std::size_t>(std::max<Real>(1.0, std::ceil(min_frequency_hz / bin_hz)));
    std::size_t best = first;
    for (std::size_t k = first; k < padded / 2; ++k) {
        if (std::abs(spectrum[k]) > std::abs(spectrum[best])) {
            best = k;
        }
    }
    if (best == 0 || best + 1 >= padded / 2) {
        return static_cast<Real>(best) * bin_hz;
    }
    const Real left = std::log(std::abs(spectrum[best - 1]) + 1e-300);
    const Real middle = std::log(std::abs(spectrum[best]) + 1e-300);
    const Real right = std::log(std::abs(spectrum[best + 1]) + 1e-300);
    const Real curvature = left - 2.0 * middle + right;
    const Real offset = curvature == 0.0 ? 0.0 : 0.5 * (left - right) / curvature;
    return (static_cast<Real>(best) + offset) * bin_hz;
}

}  // namespace pdamp

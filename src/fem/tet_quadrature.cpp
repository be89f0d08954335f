#include "pdamp/fem/tet_quadrature.hpp"

#include <algorithm>
#include <cmath>

namespace pdamp {
namespace {

// A point given by its four volume coordinates; (xi, eta, zeta) = (L1, L2, L3).
Vec3 from_volume_coordinates(const std::array<Real, 4>& l) {
    return Vec3(l[1], l[2], l[3]);
}

TetRule<4> make_degree2() {
    TetRule<4> rule;
    const Real a = (5.0 + 3.0 * std::sqrt(5.0)) / 20.0;
    const Real b = (5.0 - std::sqrt(5.0)) / 20.0;
    for (std::size_t k = 0; k < 4; ++k) {
        std::array<Real, 4> l{b, b, b, b};
        l[k] = a;
        rule.points[k] = from_volume_coordinates(l);
        rule.weights[k] = 1.0 / 24.0;
    }
    rule.degree = 2;
    return rule;
}

TetRule<14> make_degree5() {
    // Orbits: 4 points (a, a, a, 1 - 3a) twice, 6 points (b, b, 1/2 - b, 1/2 - b). Values
    // solved from the moment equations to round-off (they match Walkington's table).
    constexpr Real a1 = 0.09273525031089115, w1 = 0.012248840519393641;
    constexpr Real a2 = 0.31088591926330084, w2 = 0.01878132095300268;
    constexpr Real b = 0.4544962958743502, w3 = 0.007091003462846899;
    TetRule<14> rule;
    std::size_t p = 0;
    for (const auto& [a, w] : {std::pair{a1, w1}, std::pair{a2, w2}}) {
        for (std::size_t k = 0; k < 4; ++k) {
            std::array<Real, 4> l{a, a, a, a};
            l[k] = 1.0 - 3.0 * a;
            rule.points[p] = from_volume_coordinates(l);
            rule.weights[p++] = w;
        }
    }
    for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = i + 1; j < 4; ++j) {
            std::array<Real, 4> l{0.5 - b, 0.5 - b, 0.5 - b, 0.5 - b};
            l[i] = b;
            l[j] = b;
            rule.points[p] = from_volume_coordinates(l);
            rule.weights[p++] = w3;
        }
    }
    rule.degree = 5;
    return rule;
}

}  // namespace

const TetRule<4>& tet_rule_degree2() {
    static const TetRule<4> rule = make_degree2();
    return rule;
}

const TetRule<14>& tet_rule_degree5() {
    static const TetRule<14> rule = make_degree5();
    return rule;
}

}  // namespace pdamp

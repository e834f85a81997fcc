#pragma once
// Fixtures shared by the morph tests: comparing two height fields, the
// cutter shapes at one radius, and a switch for the AVX-512 code.
#include "../../src/morph/envelope_simd.hpp"

#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace basso::test {

/// Largest |a - b| over all cells (mm); both -inf (or equal) counts as 0,
/// one finite and one not as 1e30. REQUIREs equal shapes.
inline double max_difference(const HeightField& a, const HeightField& b)
{
    REQUIRE(a.rows() == b.rows());
    REQUIRE(a.cols() == b.cols());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const float x = a.heights()[i];
        const float y = b.heights()[i];
        if (x == y)
            continue;
        worst = std::max(worst, std::isfinite(x) && std::isfinite(y) ? std::abs(double(x) - y) : 1e30);
    }
    return worst;
}

/// Every shape, scaled so that its radius is `radius_mm`.
inline std::vector<tool::Cutter> cutters_of_radius(double radius_mm)
{
    const double d = 2.0 * radius_mm;
    return {tool::Cutter::flat(d),
            tool::Cutter::ball(d),
            tool::Cutter::bull(d, 0.4 * radius_mm),
            tool::Cutter::vbit(d, 60.0),
            tool::Cutter::vbit(d, 120.0, 0.3 * d),
            tool::Cutter::tapered_ball(0.5 * d, 12.0, d)};
}

/// Allows or forbids the AVX-512 code for its lifetime; allowed again after.
struct SimdSwitch {
    explicit SimdSwitch(bool allowed) { morph::detail::set_simd_allowed(allowed); }
    ~SimdSwitch() { morph::detail::set_simd_allowed(true); }
    SimdSwitch(const SimdSwitch&) = delete;
    SimdSwitch& operator=(const SimdSwitch&) = delete;
};

} // namespace basso::test

#pragma once
// Fixtures shared by the morph tests: comparing two height fields, the
// cutter shapes at one radius, and the scalar / AVX-512 envelope paths.
#include "basso/core/height_field.hpp"
#include "basso/morph/testing.hpp"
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
        worst =
            std::max(worst, std::isfinite(x) && std::isfinite(y) ? std::abs(double(x) - y) : 1e30);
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
    explicit SimdSwitch(bool allowed) { morph::testing::allow_avx512(allowed); }
    ~SimdSwitch() { morph::testing::allow_avx512(true); }
    SimdSwitch(const SimdSwitch&) = delete;
    SimdSwitch& operator=(const SimdSwitch&) = delete;
};

/// Runs `check` on the scalar envelope code and CHECKs that the AVX-512 code
/// did not run.
template <typename Check> void on_scalar_envelopes(Check&& check)
{
    const SimdSwitch scalar(false);
    morph::testing::reset_avx512_ran();
    check();
    CHECK_FALSE(morph::testing::avx512_ran());
}

/// Runs `check` on the AVX-512 envelope code and CHECKs that it ran; on a
/// processor without AVX-512 only WARNs that the case is skipped (tests
/// tagged [avx512] pass there without testing anything).
template <typename Check> void on_avx512_envelopes(Check&& check)
{
    if (!morph::testing::cpu_has_avx512()) {
        WARN("skipped: this CPU has no AVX-512");
        return;
    }
    const SimdSwitch simd(true);
    morph::testing::reset_avx512_ran();
    check();
    CHECK(morph::testing::avx512_ran());
}

} // namespace basso::test

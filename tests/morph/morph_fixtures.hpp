#pragma once
// Fixtures shared by the morph tests: comparing two height fields, the
// cutter shapes at one radius, the scalar / SIMD envelope paths and the
// direct transform's limit.
#include "basso/core/height_field.hpp"
#include "basso/morph/testing.hpp"
#include "basso/tool/cutter.hpp"
#include "test_cutters.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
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

/// Selects an envelope code (testing::use_envelope_code) for its lifetime;
/// "best" again after.
struct EnvelopeCode {
    explicit EnvelopeCode(const std::string& name)
    {
        REQUIRE(morph::testing::use_envelope_code(name));
    }
    ~EnvelopeCode() { morph::testing::use_envelope_code("best"); }
    EnvelopeCode(const EnvelopeCode&) = delete;
    EnvelopeCode& operator=(const EnvelopeCode&) = delete;
};

/// Computes row kernels up to `half_width` cells directly for its lifetime
/// (testing::set_direct_max_w; 0: every kernel through the envelopes, a
/// large value: every kernel directly); the previous limit again after.
struct DirectLimit {
    static constexpr int envelopes_only = 0;
    static constexpr int direct_only = 1 << 20;
    explicit DirectLimit(int half_width) : m_old(morph::testing::set_direct_max_w(half_width)) {}
    ~DirectLimit() { morph::testing::set_direct_max_w(m_old); }
    DirectLimit(const DirectLimit&) = delete;
    DirectLimit& operator=(const DirectLimit&) = delete;

private:
    int m_old;
};

/// Runs `check` on the scalar envelope code and CHECKs that no SIMD code ran.
template <typename Check> void on_scalar_envelopes(Check&& check)
{
    const EnvelopeCode scalar("scalar");
    morph::testing::reset_simd_ran();
    check();
    CHECK(morph::testing::simd_ran() == "");
}

/// Runs `check` once on each SIMD target this processor runs (AVX-512,
/// AVX2, SSE4 on x86; NEON, SVE on Arm) and CHECKs that its code, and only
/// its, ran; a target compiled in but missing here is only WARNed about
/// (skipped), as is a processor with none.
template <typename Check> void on_simd_envelopes(Check&& check)
{
    bool any = false;
    for (const morph::testing::SimdTarget& target : morph::testing::simd_targets()) {
        if (!target.available) {
            WARN("skipped: this CPU has no " << target.name);
            continue;
        }
        any = true;
        INFO("SIMD target " << target.name);
        const EnvelopeCode simd(target.name);
        CHECK(morph::testing::envelope_code() == target.name);
        morph::testing::reset_simd_ran();
        check();
        CHECK(morph::testing::simd_ran() == target.name);
    }
    if (!any)
        WARN("skipped: this CPU runs none of the SIMD targets");
}

} // namespace basso::test

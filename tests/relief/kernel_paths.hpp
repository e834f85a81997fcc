#pragma once
// Running a relief test on a chosen row-kernel path (AVX2 + FMA or the
// baseline) and checking that path really ran.
#include "basso/relief/testing.hpp"

#include <catch2/catch.hpp>

#include <optional>

namespace basso::test::relief {

/// Allows or forbids the AVX2 + FMA kernels for its lifetime; allowed after.
struct Avx2Switch {
    explicit Avx2Switch(bool allowed) { basso::relief::testing::allow_avx2_fma(allowed); }
    ~Avx2Switch() { basso::relief::testing::allow_avx2_fma(true); }
    Avx2Switch(const Avx2Switch&) = delete;
    Avx2Switch& operator=(const Avx2Switch&) = delete;
};

/// Runs `check` with the AVX2 + FMA kernels forbidden; returns which ran
/// (the caller CHECKs the kernels it meant to exercise).
template <typename Check> basso::relief::testing::KernelRuns on_baseline(Check&& check)
{
    const Avx2Switch baseline(false);
    basso::relief::testing::reset_kernel_runs();
    check();
    const basso::relief::testing::KernelRuns runs = basso::relief::testing::kernel_runs();
    CHECK_FALSE(runs.blur_avx2);
    CHECK_FALSE(runs.relax_avx2);
    return runs;
}

/// Runs `check` on the AVX2 + FMA kernels; on a processor without them only
/// WARNs that the case is skipped and returns nothing.
template <typename Check>
std::optional<basso::relief::testing::KernelRuns> on_avx2_fma(Check&& check)
{
    if (!basso::relief::testing::cpu_has_avx2_fma()) {
        WARN("skipped: this CPU has no AVX2 + FMA");
        return std::nullopt;
    }
    const Avx2Switch avx2(true);
    basso::relief::testing::reset_kernel_runs();
    check();
    const basso::relief::testing::KernelRuns runs = basso::relief::testing::kernel_runs();
    CHECK_FALSE(runs.blur_baseline);
    CHECK_FALSE(runs.relax_baseline);
    return runs;
}

} // namespace basso::test::relief

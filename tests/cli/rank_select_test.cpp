// value_at_rank against std::nth_element over the same values gathered into
// one array, on random pieces: duplicates, negatives, signed zeros,
// infinities, tiny and huge magnitudes, empty pieces, every rank's edge.
#include "rank_select.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <vector>

using basso::cli::value_at_rank;

namespace {

float random_value(std::mt19937& rng)
{
    std::uniform_int_distribution<int> kind(0, 9);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    switch (kind(rng)) {
    case 0:
        return 0.0f;
    case 1:
        return -0.0f;
    case 2:
        return std::numeric_limits<float>::infinity() * (unit(rng) < 0 ? -1.0f : 1.0f);
    case 3:
        return std::ldexp(unit(rng), -120); // tiny, some of them subnormal
    case 4:
        return std::ldexp(unit(rng), 100);
    case 5:
        return std::round(unit(rng) * 4.0f) / 4.0f; // many equal values
    default:
        return unit(rng) * 3.0f;
    }
}

} // namespace

TEST_CASE("value_at_rank finds what nth_element finds", "[cli]")
{
    std::mt19937 rng(2026);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<std::vector<float>> storage(std::uniform_int_distribution<int>(1, 40)(rng));
        std::vector<float> all;
        for (auto& piece : storage) {
            piece.resize(std::uniform_int_distribution<std::size_t>(0, trial % 3 ? 30 : 3000)(rng));
            for (float& v : piece)
                v = trial % 50 == 7 ? 0.5f : random_value(rng); // some trials all equal
            all.insert(all.end(), piece.begin(), piece.end());
        }
        if (all.empty())
            continue;
        const std::vector<std::span<const float>> pieces(storage.begin(), storage.end());
        for (const std::size_t rank :
             {std::size_t{0}, all.size() - 1, all.size() / 2,
              static_cast<std::size_t>(0.95 * static_cast<double>(all.size() - 1)),
              std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)}) {
            std::vector<float> sorted = all;
            std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(rank),
                             sorted.end());
            INFO("trial " << trial << " rank " << rank << " of " << all.size());
            CHECK(value_at_rank(pieces, rank) == sorted[rank]);
        }
    }
}

TEST_CASE("value_at_rank refuses a rank beyond the values", "[cli]")
{
    const std::vector<float> values = {1.0f, 2.0f};
    const std::vector<std::span<const float>> pieces = {values};
    CHECK(value_at_rank(pieces, 1) == 2.0f);
    CHECK_THROWS(value_at_rank(pieces, 2));
}

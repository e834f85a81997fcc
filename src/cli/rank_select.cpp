#include "rank_select.hpp"

#include <bit>
#include <cstdint>
#include <stdexcept>

namespace basso::cli {

namespace {

/// Unsigned keys in the floats' order (-0 as +0: nth_element treats them
/// alike, so the value found is equal to its, if not always of its sign).
std::uint32_t key_of(float v)
{
    const std::uint32_t u = std::bit_cast<std::uint32_t>(v == 0.0f ? 0.0f : v);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

float value_of(std::uint32_t key)
{
    return std::bit_cast<float>((key & 0x80000000u) ? (key & 0x7fffffffu) : ~key);
}

constexpr std::size_t bins = 1u << 16;

/// Counts of the keys' upper 16 bits (lower ones, among the keys whose
/// upper bits are `upper`, when upper >= 0), summed over all threads.
std::vector<std::size_t> count_keys(const std::vector<std::span<const float>>& pieces, long upper)
{
    std::vector<std::size_t> total(bins, 0);
    const auto n = static_cast<std::ptrdiff_t>(pieces.size());
#pragma omp parallel
    {
        std::vector<std::size_t> mine(bins, 0);
#pragma omp for schedule(dynamic, 16) nowait
        for (std::ptrdiff_t p = 0; p < n; ++p)
            for (const float v : pieces[static_cast<std::size_t>(p)]) {
                const std::uint32_t k = key_of(v);
                if (upper < 0)
                    ++mine[k >> 16];
                else if (static_cast<long>(k >> 16) == upper)
                    ++mine[k & 0xffffu];
            }
#pragma omp critical(basso_count_keys)
        for (std::size_t b = 0; b < bins; ++b)
            total[b] += mine[b];
    }
    return total;
}

/// The bin that holds `rank` in counts, and the rank left within it.
std::size_t bin_of(const std::vector<std::size_t>& counts, std::size_t& rank)
{
    for (std::size_t b = 0; b < bins; ++b) {
        if (rank < counts[b])
            return b;
        rank -= counts[b];
    }
    throw std::out_of_range("value_at_rank: rank beyond the values");
}

} // namespace

float value_at_rank(const std::vector<std::span<const float>>& pieces, std::size_t rank)
{
    const std::size_t upper = bin_of(count_keys(pieces, -1), rank);
    const std::size_t lower = bin_of(count_keys(pieces, static_cast<long>(upper)), rank);
    return value_of(static_cast<std::uint32_t>((upper << 16) | lower));
}

} // namespace basso::cli

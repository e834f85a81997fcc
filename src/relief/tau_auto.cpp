#include "basso/relief/filters.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace basso::relief {

namespace {

// The quantile is taken over at most this many samples (a fixed stride):
// plenty for a percentile, and it keeps nth_element cheap on 16-Mpixel grids.
constexpr std::size_t max_samples = 1 << 20;

} // namespace

double auto_tau(std::span<const std::span<const float>> values, std::span<const std::uint8_t> mask)
{
    std::size_t total = 0;
    for (std::span<const float> v : values)
        total += v.size();
    const std::size_t stride = std::max<std::size_t>(1, total / max_samples);
    std::vector<float> samples;
    samples.reserve(std::min(total, max_samples + values.size()));
    for (std::span<const float> v : values)
        for (std::size_t k = 0; k < v.size(); k += stride)
            if (mask[k] && v[k] != 0.0f && std::isfinite(v[k]))
                samples.push_back(std::fabs(v[k]));
    if (samples.empty())
        return std::numeric_limits<double>::infinity();
    const auto nth =
        samples.begin() +
        static_cast<std::ptrdiff_t>(auto_tau_quantile * static_cast<double>(samples.size() - 1));
    std::nth_element(samples.begin(), nth, samples.end());
    return auto_tau_factor * static_cast<double>(*nth);
}

} // namespace basso::relief

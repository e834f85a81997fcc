#include "basso/relief/filters.hpp"

#include <cmath>
#include <cstddef>

namespace basso::relief {

double attenuate(std::span<float> x, std::span<const std::uint8_t> mask, double b, double a_frac)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(x.size());
    double sum = 0.0;
    std::ptrdiff_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum, count)
    for (std::ptrdiff_t k = 0; k < n; ++k)
        if (mask[k] && x[k] != 0.0f) {
            sum += std::fabs(x[k]);
            ++count;
        }
    if (count == 0)
        return 0.0;
    const double a = a_frac * sum / static_cast<double>(count);
    if (b == 1.0 || !(a > 0.0))
        return a;
    // x * (|x|/a)^(b-1) = sign(x) a^(1-b) |x|^b, written so that float stays in range.
    const float inv_a = static_cast<float>(1.0 / a);
    const float e = static_cast<float>(b - 1.0);
#pragma omp parallel for schedule(dynamic, 1 << 15)
    for (std::ptrdiff_t k = 0; k < n; ++k)
        if (x[k] != 0.0f)
            x[k] *= std::exp(e * std::log(std::fabs(x[k]) * inv_a));
    return a;
}

} // namespace basso::relief

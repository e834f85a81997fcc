#pragma once
// Reliefs and cutters for the checks against the triangulated surface
// (morph::brute_force_triangle_drop): steps, slopes and noise, every shape.
#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"
#include "test_cutters.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace basso::test {

/// A seeded relief in machine Z (<= 0): a tilted plane, a raised block with
/// vertical steps, a ridge and noise.
inline HeightField faceted_relief(std::uint32_t seed, int rows, int cols, double pixel)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    const double gx = u(rng) - 0.5, gy = u(rng) - 0.5, step = 0.3 + 1.5 * u(rng);
    const int r0 = static_cast<int>(u(rng) * rows / 2), c0 = static_cast<int>(u(rng) * cols / 2);
    const double noise = 0.3 * u(rng);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = f.x_of(c), y = f.y_of(r);
            double z = gx * x + gy * y + noise * u(rng);
            if (r >= r0 && r < r0 + rows / 3 && c >= c0 && c < c0 + cols / 3)
                z += step;
            z += 0.8 * std::max(0.0, 1.0 - std::fabs(x - 0.6 * f.width_mm()) / (3.0 * pixel));
            f.at(r, c) = static_cast<float>(z - 4.0);
        }
    return f;
}

} // namespace basso::test

#pragma once
// Shared pieces of the toolpath tests: reliefs in machine Z and dense
// sampling of emitted moves.
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/pass.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <utility>

namespace basso::test {

/// `f` moved down so that its highest cell is at Z0 (machine Z, <= 0).
inline HeightField lowered_to_z0(HeightField f)
{
    float top = -1e30f;
    for (float v : f.heights())
        top = std::max(top, v);
    for (float& v : f.heights())
        v -= top;
    return f;
}

/// Smooth bumps, a sharp ridge and a vertical step, in machine Z (<= 0).
inline HeightField analytic_relief(int rows, int cols, double pixel)
{
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = f.x_of(c), y = f.y_of(r);
            const double w = f.width_mm(), h = f.height_mm();
            double z =
                2.0 * std::exp(-((x - 0.3 * w) * (x - 0.3 * w) + (y - 0.5 * h) * (y - 0.5 * h)) /
                               (0.02 * w * w));
            z += 1.5 * std::max(0.0, 1.0 - std::fabs(x - 0.7 * w) / (0.08 * w)); // ridge
            if (y < 0.25 * h && x > 0.5 * w)
                z += 1.0; // step
            z += 0.2 * std::sin(x * 1.3) * std::cos(y * 0.9);
            f.at(r, c) = static_cast<float>(z);
        }
    return lowered_to_z0(std::move(f));
}

/// Random heights in [-d, 0].
inline HeightField noisy_relief(int rows, int cols, double pixel, float d, std::uint32_t seed)
{
    HeightField f(rows, cols, pixel, 0.0f);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-d, 0.0f);
    for (float& v : f.heights())
        v = u(rng);
    return f;
}

/// Calls visit(point, in_move) at points at most `step` apart along every
/// move of the pass (lines straight, arcs on their circle).
inline void sample_pass(const toolpath::FittedPass& pass, double step,
                        const std::function<void(const Vec3&)>& visit)
{
    using namespace toolpath;
    Vec3 at = pass.start;
    visit(at);
    for (const Move& m : pass.moves) {
        if (const auto* l = std::get_if<Line>(&m)) {
            const double len = std::hypot(l->end.x - at.x, l->end.y - at.y, l->end.z - at.z);
            const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
            for (int k = 1; k <= n; ++k) {
                const double t = static_cast<double>(k) / n;
                visit({at.x + t * (l->end.x - at.x), at.y + t * (l->end.y - at.y),
                       at.z + t * (l->end.z - at.z)});
            }
            at = l->end;
        } else if (const auto* a = std::get_if<Arc>(&m)) {
            const ArcCurve arc = curve(at, *a);
            const double len = std::fabs(arc_sweep(arc)) * arc_radius(arc);
            const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
            for (int k = 1; k <= n; ++k)
                visit(arc_point(arc, static_cast<double>(k) / n));
            at = a->end;
        }
    }
}

} // namespace basso::test

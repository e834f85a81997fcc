#pragma once
// Shapes and measures shared by the relief tests.
#include "basso/core/height_field.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace basso::test::relief {

/// A field sampled from f(x, y) on [-1, 1]^2 (pixel centres); f returns NaN
/// for background.
inline HeightField sample(int rows, int cols, const std::function<double(double, double)>& f)
{
    HeightField h(rows, cols, 1.0, 0.0f);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = (c + 0.5) / cols * 2 - 1, y = (r + 0.5) / rows * 2 - 1;
            const double v = f(x, y);
            if (std::isnan(v))
                h.set_foreground(r, c, false);
            else
                h.at(r, c) = static_cast<float>(v);
        }
    return h;
}

/// Random mask with roughly `density` foreground, fixed seed.
inline std::vector<std::uint8_t> random_mask(int rows, int cols, double density, unsigned seed)
{
    std::mt19937 rng(seed);
    std::bernoulli_distribution on(density);
    std::vector<std::uint8_t> m(static_cast<std::size_t>(rows) * cols);
    for (auto& v : m)
        v = on(rng) ? 1 : 0;
    return m;
}

/// Band-pass detail of a relief: RMS of (box mean of radius k1) - (box mean
/// of radius k2), k1 < k2 (k1 = 0: the height itself), over the pixels whose
/// whole (2 k2 + 1)^2 window is foreground (the eroded foreground), divided by
/// the relief's range. Box means come from an integral image.
inline double band_rms(const HeightField& h, int k1, int k2)
{
    const int R = h.rows(), C = h.cols();
    std::vector<double> sum((R + 1) * std::size_t(C + 1), 0.0), cnt(sum.size(), 0.0);
    const auto at = [C](int r, int c) { return std::size_t(r) * (C + 1) + c; };
    for (int r = 0; r < R; ++r)
        for (int c = 0; c < C; ++c) {
            const bool fg = h.foreground(r, c);
            sum[at(r + 1, c + 1)] =
                sum[at(r, c + 1)] + sum[at(r + 1, c)] - sum[at(r, c)] + (fg ? h.at(r, c) : 0.0);
            cnt[at(r + 1, c + 1)] = cnt[at(r, c + 1)] + cnt[at(r + 1, c)] - cnt[at(r, c)] + fg;
        }
    const auto box = [&](const std::vector<double>& s, int r, int c, int k) {
        return s[at(r + k + 1, c + k + 1)] - s[at(r - k, c + k + 1)] - s[at(r + k + 1, c - k)] +
               s[at(r - k, c - k)];
    };
    const double range = h.foreground_range().span();
    const double n1 = double(2 * k1 + 1) * (2 * k1 + 1), n2 = double(2 * k2 + 1) * (2 * k2 + 1);
    double acc = 0.0;
    std::size_t n = 0;
    for (int r = k2; r < R - k2; ++r)
        for (int c = k2; c < C - k2; ++c) {
            if (box(cnt, r, c, k2) < n2)
                continue;
            const double d = box(sum, r, c, k1) / n1 - box(sum, r, c, k2) / n2;
            acc += d * d;
            ++n;
        }
    return n && range > 0 ? std::sqrt(acc / static_cast<double>(n)) / range : 0.0;
}

/// Fine detail: band_rms(h, 0, k), the height minus its box mean of radius k.
inline double detail_rms(const HeightField& h, int k)
{
    return band_rms(h, 0, k);
}

} // namespace basso::test::relief

#include "basso/relief/field_ops.hpp"
#include "basso/relief/filters.hpp"
#include "kernel_paths.hpp"
#include "relief_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

using namespace basso;

TEST_CASE("divergence of the forward gradient is the 5-point Laplacian", "[relief]")
{
    const HeightField h = test::random_field(23, 31, 1.0, -5.0f, 5.0f, 7);
    const int R = h.rows(), C = h.cols();
    std::vector<float> gx(h.size()), gy(h.size()), div(h.size()), lap(h.size());
    relief::forward_gradient(h.heights(), {}, R, C, gx, gy);
    relief::backward_divergence(gx, gy, R, C, div);
    relief::laplacian_5pt(h.heights(), {}, R, C, lap);
    for (int r = 1; r + 1 < R; ++r)
        for (int c = 1; c + 1 < C; ++c)
            REQUIRE(div[h.index(r, c)] == Approx(lap[h.index(r, c)]).margin(1e-4));
}

TEST_CASE("with a mask, div grad is the sum over foreground neighbours", "[relief]")
{
    HeightField h = test::random_field(20, 17, 1.0, 0.0f, 10.0f, 11);
    const auto mask = test::relief::random_mask(20, 17, 0.7, 3);
    h.mask().assign(mask.begin(), mask.end());
    const int R = h.rows(), C = h.cols();
    std::vector<float> gx(h.size()), gy(h.size()), div(h.size());
    relief::forward_gradient(h.heights(), h.mask(), R, C, gx, gy);
    relief::backward_divergence(gx, gy, R, C, div);
    for (int r = 0; r < R; ++r)
        for (int c = 0; c < C; ++c) {
            if (!h.foreground(r, c))
                continue;
            double expected = 0.0;
            const int dr[4] = {0, 0, 1, -1}, dc[4] = {1, -1, 0, 0};
            for (int i = 0; i < 4; ++i) {
                const int rr = r + dr[i], cc = c + dc[i];
                if (rr >= 0 && rr < R && cc >= 0 && cc < C && h.foreground(rr, cc))
                    expected += h.at(rr, cc) - h.at(r, c);
            }
            REQUIRE(div[h.index(r, c)] == Approx(expected).margin(1e-4));
        }
}

TEST_CASE("silhouette jumps are removed from the gradient", "[relief]")
{
    HeightField h(3, 3, 1.0, 5.0f);
    h.set_foreground(1, 1, false);
    std::vector<float> gx(9), gy(9);
    relief::forward_gradient(h.heights(), h.mask(), 3, 3, gx, gy);
    for (float v : gx)
        CHECK(v == 0.0f);
    h.at(0, 1) = 7.0f;
    relief::forward_gradient(h.heights(), h.mask(), 3, 3, gx, gy);
    CHECK(gx[h.index(0, 0)] == 2.0f);
    CHECK(gx[h.index(0, 1)] == -2.0f);
    CHECK(gy[h.index(0, 1)] == 0.0f); // (1, 1) is background
    CHECK(gx[h.index(0, 2)] == 0.0f); // leaves the image
}

TEST_CASE("attenuation compresses large entries and keeps zeros", "[relief]")
{
    std::vector<float> x = {0.0f, 1.0f, -1.0f, 10.0f, 100.0f};
    const std::vector<std::uint8_t> m(x.size(), 1);
    const double a = relief::attenuate(x, m, 0.5, 0.1);
    CHECK(a == Approx(0.1 * (1 + 1 + 10 + 100) / 4.0));
    CHECK(x[0] == 0.0f);
    CHECK(x[2] == Approx(-x[1]));
    CHECK(x[1] == Approx(std::sqrt(a) * 1.0));
    CHECK(x[4] == Approx(std::sqrt(a) * 10.0));
    CHECK(x[4] / x[3] == Approx(std::sqrt(10.0))); // ratio 10 became sqrt(10)
    std::vector<float> y = {1.0f, 5.0f};
    relief::attenuate(y, std::vector<std::uint8_t>(2, 1), 1.0, 0.1);
    CHECK(y[1] == 5.0f);
}

TEST_CASE("masked blur: constants stay, masked pixels neither give nor get", "[relief]")
{
    const int R = 30, C = 40;
    auto mask = test::relief::random_mask(R, C, 0.6, 5);
    std::vector<float> x(R * C, 3.0f), y(R * C, 0.0f);
    for (int k = 0; k < R * C; ++k)
        if (!mask[k])
            y[k] = 1e6f; // must not leak into unmasked pixels
        else
            y[k] = 2.0f;
    const std::span<float> fields[2] = {x, y};
    relief::masked_blur(fields, mask, R, C, 2.0);
    for (int k = 0; k < R * C; ++k) {
        if (mask[k]) {
            REQUIRE(x[k] == Approx(3.0f));
            REQUIRE(y[k] == Approx(2.0f));
        } else {
            REQUIRE(x[k] == 0.0f);
            REQUIRE(y[k] == 0.0f);
        }
    }
}

namespace {

void check_blur_against_brute_force()
{
    // Widths that exercise the 64-column blocks, the 8-column tail blocks and
    // the scalar remainder of the separable kernel; a sigma whose 3-sigma
    // kernel is wider than some of the grids.
    for (const auto& [R, C, sigma] :
         {std::tuple{23, 150, 2.3}, std::tuple{41, 13, 5.1}, std::tuple{64, 71, 1.0}}) {
        const auto mask = test::relief::random_mask(R, C, 0.7, unsigned(R * C));
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> value(-1.0f, 1.0f);
        std::vector<float> x(std::size_t(R) * C);
        for (float& v : x)
            v = value(rng);
        std::vector<float> blurred = x;
        const std::span<float> fields[1] = {blurred};
        relief::masked_blur(fields, mask, R, C, sigma);
        const int radius = std::max(1, int(std::ceil(3 * sigma)));
        double worst = 0.0;
        for (int r = 0; r < R; ++r)
            for (int c = 0; c < C; ++c) {
                const std::size_t k = std::size_t(r) * C + c;
                if (!mask[k]) {
                    REQUIRE(blurred[k] == 0.0f);
                    continue;
                }
                double num = 0.0, den = 0.0;
                for (int i = std::max(0, r - radius); i <= std::min(R - 1, r + radius); ++i)
                    for (int j = std::max(0, c - radius); j <= std::min(C - 1, c + radius); ++j) {
                        const std::size_t q = std::size_t(i) * C + j;
                        const double g =
                            std::exp(-0.5 * ((i - r) * (i - r) + 0.0) / (sigma * sigma)) *
                            std::exp(-0.5 * (j - c) * (j - c) / (sigma * sigma));
                        num += mask[q] ? g * x[q] : 0.0;
                        den += mask[q] ? g : 0.0;
                    }
                worst = std::max(worst, std::fabs(blurred[k] - num / den));
            }
        INFO(R << "x" << C << " sigma " << sigma);
        CHECK(worst < 1e-5);
    }
}

} // namespace

// The weighted sums are dispatched at run time: the baseline is forced in one
// case, AVX2 + FMA (skipped with a warning where the CPU lacks it) in the other.
TEST_CASE("masked blur equals the brute-force normalised convolution (baseline)", "[relief]")
{
    CHECK(test::relief::on_baseline(check_blur_against_brute_force).blur_baseline);
}

TEST_CASE("masked blur equals the brute-force normalised convolution (AVX2 + FMA)",
          "[relief][avx2]")
{
    if (const auto runs = test::relief::on_avx2_fma(check_blur_against_brute_force))
        CHECK(runs->blur_avx2);
}

TEST_CASE("unsharp masking with alpha 1 and sigma2 0 is the identity", "[relief]")
{
    const int R = 25, C = 25;
    const HeightField h = test::random_field(R, C, 1.0, -1.0f, 1.0f, 9);
    std::vector<float> x = h.heights();
    const std::vector<std::uint8_t> mask(R * C, 1);
    const std::span<float> fields[1] = {x};
    relief::unsharp_mask(fields, mask, R, C, 3.0, 0.0, 1.0);
    for (int k = 0; k < R * C; ++k)
        REQUIRE(x[k] == Approx(h.heights()[k]).margin(1e-5));
}

TEST_CASE("auto tau scales with the values and ignores zeros", "[relief]")
{
    std::vector<float> v(1000);
    for (int i = 0; i < 1000; ++i)
        v[i] = i % 2 ? 0.0f : float(i / 2 + 1); // 1..500 and zeros
    const std::vector<std::uint8_t> m(v.size(), 1);
    const std::span<const float> one[1] = {v};
    const double tau = relief::auto_tau(one, m);
    CHECK(tau == Approx(relief::auto_tau_factor * 450).epsilon(0.01));
    for (float& x : v)
        x *= 100.0f;
    CHECK(relief::auto_tau(one, m) == Approx(100 * tau));
    const std::vector<float> zeros(10, 0.0f);
    const std::span<const float> z[1] = {zeros};
    CHECK(std::isinf(relief::auto_tau(z, std::vector<std::uint8_t>(10, 1))));
}

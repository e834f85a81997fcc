#include "basso/relief/filters.hpp"

#include "row_kernels.hpp"
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include <vector>

namespace basso::relief {

namespace {

std::vector<float> gaussian_kernel(double sigma)
{
    const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
    std::vector<float> w(2 * static_cast<std::size_t>(radius) + 1);
    for (int i = -radius; i <= radius; ++i)
        w[static_cast<std::size_t>(i + radius)] =
            static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
    return w; // unnormalised: the normalised convolution divides it out
}

// Eight floats: GCC lowers it to one AVX register, or two SSE ones.
typedef float v8f __attribute__((vector_size(32)));

template <int vectors>
__attribute__((always_inline)) inline int weighted_blocks(const float* const* src, const float* w,
                                                          int taps, int c0, int n, float* out)
{
    constexpr int block = 8 * vectors;
    for (; c0 + block <= n; c0 += block) {
        v8f acc[vectors] = {};
        for (int k = 0; k < taps; ++k) {
            const v8f wk = v8f{} + w[k];
            const float* x = src[k] + c0;
            for (int v = 0; v < vectors; ++v) {
                v8f xv;
                std::memcpy(&xv, x + 8 * v, sizeof xv);
                acc[v] += wk * xv;
            }
        }
        std::memcpy(out + c0, acc, sizeof acc);
    }
    return c0;
}

// out[j] = sum_k w[k] * src[k][j] for j < n: the one kernel of both passes
// (vertical: src[k] = input row r + k; horizontal: src[k] = padded row + k).
// Blocks of `block` columns keep the accumulators in (8) vector registers, so
// each tap costs one load and one multiply-add (the old row-streaming loops
// loaded and stored the accumulator row at every tap).
template <int block>
__attribute__((always_inline)) inline void
weighted_sum_body(const float* const* src, const float* w, int taps, int n, float* out)
{
    int c0 = weighted_blocks<block / 8>(src, w, taps, 0, n, out);
    c0 = weighted_blocks<1>(src, w, taps, c0, n, out); // the tail, still vectorised
    for (; c0 < n; ++c0) {
        float acc = 0.0f;
        for (int k = 0; k < taps; ++k)
            acc += w[k] * src[k][c0];
        out[c0] = acc;
    }
}

__attribute__((target("avx2,fma"))) void weighted_sum_avx2(const float* const* src, const float* w,
                                                           int taps, int n, float* out)
{
    weighted_sum_body<64>(src, w, taps, n, out);
}

void weighted_sum_sse(const float* const* src, const float* w, int taps, int n, float* out)
{
    weighted_sum_body<32>(src, w, taps, n, out); // 4 x 2 SSE registers
}

// AVX2 + FMA when the CPU has them (detail::use_avx2: checked once; a
// virtual CPU may hide some x86-64-v3 features, so the two are asked for by
// name) and the tests have not forbidden them.
void weighted_sum(const float* const* src, const float* w, int taps, int n, float* out)
{
    if (detail::use_avx2()) {
        detail::note_kernel_ran(detail::Kernel::blur_avx2);
        weighted_sum_avx2(src, w, taps, n, out);
    } else {
        detail::note_kernel_ran(detail::Kernel::blur_baseline);
        weighted_sum_sse(src, w, taps, n, out);
    }
}

// Vertical pass: out(r, :) = sum_k w_k * in(r+k, :) (rows outside are 0); `in`
// must already be 0 where the mask is.
void vertical(const float* in, int rows, int cols, const std::vector<float>& w, float* out)
{
    const int radius = static_cast<int>(w.size() / 2);
#pragma omp parallel
    {
        std::vector<const float*> src(w.size());
#pragma omp for schedule(dynamic, 8)
        for (int r = 0; r < rows; ++r) {
            const int k0 = std::max(-radius, -r), k1 = std::min(radius, rows - 1 - r);
            for (int k = k0; k <= k1; ++k)
                src[static_cast<std::size_t>(k - k0)] = in + static_cast<std::size_t>(r + k) * cols;
            weighted_sum(src.data(), w.data() + (k0 + radius), k1 - k0 + 1, cols,
                         out + static_cast<std::size_t>(r) * cols);
        }
    }
}

// Horizontal pass, in place per row through a zero-padded row buffer.
void horizontal(float* data, int rows, int cols, const std::vector<float>& w)
{
    const int radius = static_cast<int>(w.size() / 2);
#pragma omp parallel
    {
        std::vector<float> buf(static_cast<std::size_t>(cols) + 2 * radius, 0.0f);
        std::vector<const float*> src(w.size());
        for (std::size_t k = 0; k < w.size(); ++k)
            src[k] = buf.data() + k;
#pragma omp for schedule(dynamic, 8)
        for (int r = 0; r < rows; ++r) {
            float* row = data + static_cast<std::size_t>(r) * cols;
            std::copy(row, row + cols, buf.begin() + radius);
            weighted_sum(src.data(), w.data(), static_cast<int>(w.size()), cols, row);
        }
    }
}

// weights = G * mask, the normalisation of the masked blur (`tmp`: scratch).
std::vector<float> blur_weights(std::span<const std::uint8_t> mask, int rows, int cols,
                                const std::vector<float>& w, std::vector<float>& tmp)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(mask.size());
#pragma omp parallel for schedule(dynamic, 1 << 15)
    for (std::ptrdiff_t k = 0; k < n; ++k)
        tmp[k] = static_cast<float>(mask[k]);
    std::vector<float> weight(mask.size());
    vertical(tmp.data(), rows, cols, w, weight.data());
    horizontal(weight.data(), rows, cols, w);
    return weight;
}

void blur_one(std::span<float> x, std::span<const std::uint8_t> mask, int rows, int cols,
              const std::vector<float>& w, const std::vector<float>& weight,
              std::vector<float>& tmp)
{
    vertical(x.data(), rows, cols, w, tmp.data());
    horizontal(tmp.data(), rows, cols, w);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(dynamic, 1 << 15)
    for (std::ptrdiff_t k = 0; k < n; ++k)
        x[k] = mask[k] ? tmp[k] / weight[k] : 0.0f;
}

void zero_masked(std::span<float> x, std::span<const std::uint8_t> mask)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(dynamic, 1 << 15)
    for (std::ptrdiff_t k = 0; k < n; ++k)
        x[k] = mask[k] ? x[k] : 0.0f;
}

} // namespace

void masked_blur(std::span<const std::span<float>> fields, std::span<const std::uint8_t> mask,
                 int rows, int cols, double sigma)
{
    const std::vector<float> w = gaussian_kernel(sigma);
    std::vector<float> tmp(mask.size());
    const std::vector<float> weight = blur_weights(mask, rows, cols, w, tmp);
    for (std::span<float> x : fields) {
        zero_masked(x, mask);
        blur_one(x, mask, rows, cols, w, weight, tmp);
    }
}

void unsharp_mask(std::span<const std::span<float>> fields, std::span<const std::uint8_t> mask,
                  int rows, int cols, double sigma1, double sigma2, double alpha)
{
    const std::vector<float> w1 = gaussian_kernel(sigma1);
    std::vector<float> tmp(mask.size()), low(mask.size());
    std::vector<float> weight = blur_weights(mask, rows, cols, w1, tmp);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(mask.size());
    std::vector<float> w2;
    std::vector<float> weight2;
    if (sigma2 > 0.0) {
        w2 = gaussian_kernel(sigma2);
        weight2 = blur_weights(mask, rows, cols, w2, tmp);
    }
    for (std::span<float> x : fields) {
        zero_masked(x, mask);
        std::copy(x.begin(), x.end(), low.begin());
        blur_one(low, mask, rows, cols, w1, weight, tmp);
        // x := x - low (the detail), zero where masked so it never leaks back.
#pragma omp parallel for schedule(dynamic, 1 << 15)
        for (std::ptrdiff_t k = 0; k < n; ++k)
            x[k] = mask[k] ? x[k] - low[k] : 0.0f;
        if (sigma2 > 0.0)
            blur_one(x, mask, rows, cols, w2, weight2, tmp);
        const float a = static_cast<float>(alpha);
#pragma omp parallel for schedule(dynamic, 1 << 15)
        for (std::ptrdiff_t k = 0; k < n; ++k)
            x[k] = low[k] + a * x[k];
    }
}

} // namespace basso::relief

#include "basso/relief/field_ops.hpp"

#include <cstddef>

namespace basso::relief {

namespace {

bool is_fg(std::span<const std::uint8_t> fg, std::size_t k)
{
    return fg.empty() || fg[k] != 0;
}

} // namespace

void forward_gradient(std::span<const float> heights, std::span<const std::uint8_t> fg, int rows,
                      int cols, std::span<float> gx, std::span<float> gy)
{
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::size_t k = static_cast<std::size_t>(r) * cols + c;
            const bool here = is_fg(fg, k);
            const bool east = c + 1 < cols && here && is_fg(fg, k + 1);
            const bool south = r + 1 < rows && here && is_fg(fg, k + cols);
            gx[k] = east ? heights[k + 1] - heights[k] : 0.0f;
            gy[k] = south ? heights[k + cols] - heights[k] : 0.0f;
        }
}

void backward_divergence(std::span<const float> gx, std::span<const float> gy, int rows, int cols,
                         std::span<float> div)
{
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::size_t k = static_cast<std::size_t>(r) * cols + c;
            const float west = c > 0 ? gx[k - 1] : 0.0f;
            const float north = r > 0 ? gy[k - cols] : 0.0f;
            div[k] = gx[k] - west + gy[k] - north;
        }
}

void laplacian_5pt(std::span<const float> heights, std::span<const std::uint8_t> fg, int rows,
                   int cols, std::span<float> out)
{
#pragma omp parallel for schedule(dynamic, 8)
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::size_t k = static_cast<std::size_t>(r) * cols + c;
            const bool inside = r > 0 && r + 1 < rows && c > 0 && c + 1 < cols;
            const bool all = inside && is_fg(fg, k) && is_fg(fg, k - 1) && is_fg(fg, k + 1) &&
                             is_fg(fg, k - cols) && is_fg(fg, k + cols);
            out[k] = all ? heights[k - 1] + heights[k + 1] + heights[k - cols] + heights[k + cols] -
                               4.0f * heights[k]
                         : 0.0f;
        }
}

} // namespace basso::relief

#pragma once
// The coin face's geometric elements on its grid (private to design).
#include "basso/core/height_field.hpp"
#include "basso/design/coin.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace basso::design::detail {

/// The coin's grid: n x n cells of `pixel` mm centred on the coin.
GridWindow coin_grid(const CoinSpec& spec);

/// Radius (mm) of the cell centre (r, c) from the coin's centre.
inline double cell_radius(const GridWindow& g, int r, int c)
{
    const double x = g.x0 + (c + 0.5) * g.pixel, y = g.y0 - (r + 0.5) * g.pixel;
    return std::sqrt(x * x + y * y);
}

/// Rim heights above the field (anti-aliased drafted inner wall).
std::vector<float> rim_heights(const CoinSpec& spec, const GridWindow& g);

/// Bead dome heights above the field; fills the face's bead centres.
std::vector<float> bead_heights(const CoinSpec& spec, const GridWindow& g, CoinFace& face,
                                const std::string& source);

/// The portrait's heights above the field (0 outside its circle or its
/// foreground) and its mask.
std::vector<float> portrait_heights(const CoinSpec& spec, const HeightField& portrait,
                                    const GridWindow& g, std::vector<std::uint8_t>& mask,
                                    const std::string& source);

} // namespace basso::design::detail

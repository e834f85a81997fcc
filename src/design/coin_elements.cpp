// Rim, beads and portrait of a coin face.
#include "coin_elements.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace basso::design::detail {

namespace {
std::size_t at(const GridWindow& g, int r, int c)
{
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) +
           static_cast<std::size_t>(c);
}
double rim_wall(const RimSpec& rim)
{
    return rim.height_mm * std::tan(rim.draft_deg * std::numbers::pi / 180.0);
}
} // namespace

GridWindow coin_grid(const CoinSpec& spec)
{
    const int n = std::max(1, static_cast<int>(std::ceil(spec.diameter_mm / spec.pixel_mm - 1e-9)));
    const double half = 0.5 * n * spec.pixel_mm;
    return {-half, half, spec.pixel_mm, n, n};
}

std::vector<float> rim_heights(const CoinSpec& spec, const GridWindow& g)
{
    std::vector<float> out(static_cast<std::size_t>(g.rows) * static_cast<std::size_t>(g.cols),
                           0.0f);
    if (spec.rim.width_mm <= 0 || spec.rim.height_mm <= 0)
        return out;
    const double r_top = 0.5 * spec.diameter_mm - spec.rim.width_mm, wall = rim_wall(spec.rim);
#pragma omp parallel for schedule(static)
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c)
            out[at(g, r, c)] = static_cast<float>(
                wall_profile(cell_radius(g, r, c) - r_top, spec.rim.height_mm, wall, g.pixel));
    return out;
}

std::vector<float> bead_heights(const CoinSpec& spec, const GridWindow& g, CoinFace& face,
                                const std::string& source)
{
    std::vector<float> out(static_cast<std::size_t>(g.rows) * static_cast<std::size_t>(g.cols),
                           0.0f);
    const BeadSpec& b = spec.beads;
    if (b.diameter_mm <= 0)
        return out;
    const double a = 0.5 * b.diameter_mm;
    double radius = b.radius_mm;
    if (radius <= 0) {
        const double rim_foot =
            0.5 * spec.diameter_mm -
            (spec.rim.width_mm > 0 ? spec.rim.width_mm + rim_wall(spec.rim) : 0.0);
        radius = rim_foot - 1.25 * a;
    }
    if (radius <= a)
        throw InputError(source, "coin.beads.radius_mm",
                         "the bead circle does not fit inside the rim");
    const BeadLayout layout = bead_layout(b, radius);
    face.bead_radius_mm = radius;
    for (int i = 0; i < layout.count; ++i) {
        const double t = std::numbers::pi / 2 + 2 * std::numbers::pi * i / layout.count;
        const Point2 centre{radius * std::cos(t), radius * std::sin(t)};
        face.bead_centres.push_back(centre);
        const int c0 = std::max(0, static_cast<int>(std::floor((centre.x - a - g.x0) / g.pixel)));
        const int c1 =
            std::min(g.cols - 1, static_cast<int>(std::floor((centre.x + a - g.x0) / g.pixel)));
        const int r0 = std::max(0, static_cast<int>(std::floor((g.y0 - centre.y - a) / g.pixel)));
        const int r1 =
            std::min(g.rows - 1, static_cast<int>(std::floor((g.y0 - centre.y + a) / g.pixel)));
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) {
                const double dx = g.x0 + (c + 0.5) * g.pixel - centre.x;
                const double dy = g.y0 - (r + 0.5) * g.pixel - centre.y;
                const double q = 1.0 - (dx * dx + dy * dy) / (a * a);
                if (q > 0)
                    out[at(g, r, c)] =
                        std::max(out[at(g, r, c)], static_cast<float>(b.height_mm * std::sqrt(q)));
            }
    }
    return out;
}

std::vector<float> portrait_heights(const CoinSpec& spec, const HeightField& portrait,
                                    const GridWindow& g, std::vector<std::uint8_t>& mask,
                                    const std::string& source)
{
    const std::size_t n = static_cast<std::size_t>(g.rows) * static_cast<std::size_t>(g.cols);
    std::vector<float> out(n, 0.0f);
    mask.assign(n, 0);
    const PortraitSpec& p = spec.portrait;
    if (p.diameter_mm <= 0)
        return out;
    if (portrait.empty() || portrait.foreground_count() == 0)
        throw InputError(source, "coin.portrait", "the portrait relief is empty");
    const float top = portrait.foreground_range().max;
    if (!(top > 0))
        throw InputError(source, "coin.portrait", "the portrait relief has no height above 0");
    const double cell =
        p.diameter_mm / std::max(portrait.rows(), portrait.cols()); // mm per relief cell
    const double k = p.depth_mm / top, rad = 0.5 * p.diameter_mm;
    auto sample = [&](int rr, int cc) {
        rr = std::clamp(rr, 0, portrait.rows() - 1), cc = std::clamp(cc, 0, portrait.cols() - 1);
        const float h = portrait.at(rr, cc);
        return portrait.foreground(rr, cc) && std::isfinite(h) ? std::max(h, 0.0f) : 0.0f;
    };
#pragma omp parallel for schedule(static)
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            if (cell_radius(g, r, c) > rad)
                continue;
            const double u = (g.x0 + (c + 0.5) * g.pixel) / cell + 0.5 * portrait.cols() - 0.5;
            const double v = -(g.y0 - (r + 0.5) * g.pixel) / cell + 0.5 * portrait.rows() - 0.5;
            const int iu = static_cast<int>(std::floor(u)), iv = static_cast<int>(std::floor(v));
            const int nu = static_cast<int>(std::lround(u)), nv = static_cast<int>(std::lround(v));
            if (nu < 0 || nv < 0 || nu >= portrait.cols() || nv >= portrait.rows() ||
                !portrait.foreground(nv, nu))
                continue;
            const double fu = u - iu, fv = v - iv;
            const double h = (1 - fv) * ((1 - fu) * sample(iv, iu) + fu * sample(iv, iu + 1)) +
                             fv * ((1 - fu) * sample(iv + 1, iu) + fu * sample(iv + 1, iu + 1));
            out[at(g, r, c)] = static_cast<float>(k * h);
            mask[at(g, r, c)] = 1;
        }
    return out;
}

} // namespace basso::design::detail

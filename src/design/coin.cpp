// Coin face composition: field, portrait, rim, beads by max, raised letters
// by max, incuse letters cut into the field.
#include "basso/design/coin.hpp"

#include "basso/core/error.hpp"
#include "coin_elements.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace basso::design {

namespace {

void positive(double v, const std::string& source, const char* key)
{
    if (!(v > 0) || !std::isfinite(v))
        throw InputError(source, key, "must be > 0");
}
void non_negative(double v, const std::string& source, const char* key)
{
    if (!(v >= 0) || !std::isfinite(v))
        throw InputError(source, key, "must be >= 0");
}

} // namespace

void check_coin_spec(const CoinSpec& s, const std::string& source)
{
    positive(s.diameter_mm, source, "coin.diameter_mm");
    positive(s.pixel_mm, source, "coin.pixel_mm");
    if (!std::isfinite(s.field_mm))
        throw InputError(source, "coin.field_mm", "must be finite");
    non_negative(s.rim.width_mm, source, "coin.rim.width_mm");
    non_negative(s.rim.height_mm, source, "coin.rim.height_mm");
    if (!(s.rim.draft_deg >= 0 && s.rim.draft_deg < 80))
        throw InputError(source, "coin.rim.draft_deg", "must be in [0, 80)");
    if (s.rim.width_mm >= 0.5 * s.diameter_mm)
        throw InputError(source, "coin.rim.width_mm", "must be less than the coin's radius");
    non_negative(s.beads.diameter_mm, source, "coin.beads.diameter_mm");
    if (s.beads.diameter_mm > 0) {
        positive(s.beads.height_mm, source, "coin.beads.height_mm");
        if (s.beads.count < 0 || (s.beads.count == 0 && !(s.beads.spacing_mm > 0)))
            throw InputError(source, "coin.beads.count", "give a bead count > 0 or spacing_mm > 0");
        if (s.beads.count == 0 && s.beads.spacing_mm < s.beads.diameter_mm)
            throw InputError(source, "coin.beads.spacing_mm", "must be at least the bead diameter");
    }
    non_negative(s.portrait.diameter_mm, source, "coin.portrait.diameter_mm");
    if (s.portrait.diameter_mm > 0)
        positive(s.portrait.depth_mm, source, "coin.portrait.depth_mm");
    if (s.portrait.diameter_mm > s.diameter_mm)
        throw InputError(source, "coin.portrait.diameter_mm",
                         "must not exceed the coin's diameter");
    non_negative(s.tolerance_mm, source, "coin.tolerance_mm");
    check_grid_size(static_cast<std::int64_t>(std::ceil(s.diameter_mm / s.pixel_mm)),
                    static_cast<std::int64_t>(std::ceil(s.diameter_mm / s.pixel_mm)), source);
}

namespace {

/// Raises `h` to field + element by max and marks the element's cells.
void raise(std::vector<float>& h, const std::vector<float>& element, float field,
           std::vector<std::uint8_t>& mask)
{
    mask.resize(h.size(), 0);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(h.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t j = 0; j < n; ++j) {
        const std::size_t i = static_cast<std::size_t>(j);
        if (element[i] > 1e-6f) {
            h[i] = std::max(h[i], field + element[i]);
            mask[i] = 1;
        }
    }
}

void compose_legends(const CoinSpec& spec, const GridWindow& g, CoinFace& face,
                     std::vector<float>& h, const std::string& source)
{
    const std::size_t n = h.size();
    std::vector<float> raised(n, 0.0f), incuse(n, 0.0f);
    std::map<std::string, Font> fonts;
    const double tol = spec.tolerance_mm > 0 ? spec.tolerance_mm : 0.1 * spec.pixel_mm;
    for (std::size_t i = 0; i < spec.legends.size(); ++i) {
        const LegendSpec& l = spec.legends[i];
        const std::string key = "coin.legend[" + std::to_string(i + 1) + "]";
        try {
            auto it = fonts.find(l.font);
            if (it == fonts.end())
                it = fonts.emplace(l.font, Font(l.font, key)).first;
            face.legends.push_back(lay_out_legend(l, it->second, tol, key));
        } catch (const InputError& e) {
            throw InputError(source, key + "." + e.location(), e.problem());
        }
        const double wall = l.letter_height_mm * std::tan(l.draft_deg * std::numbers::pi / 180.0);
        for (const PlacedGlyph& glyph : face.legends.back().glyphs)
            rasterize_outline(glyph.outline, l.letter_height_mm, wall, g,
                              l.incuse ? incuse : raised);
    }
    const float field = static_cast<float>(spec.field_mm);
    raise(h, raised, field, face.masks.lettering);
    for (std::size_t k = 0; k < n; ++k)
        if (incuse[k] > 1e-6f) {
            h[k] = std::min(h[k], field - incuse[k]);
            face.masks.lettering[k] = 1;
        }
}

} // namespace

BeadLayout bead_layout(const BeadSpec& beads, double radius_mm)
{
    const double circumference = 2 * std::numbers::pi * radius_mm;
    const int count =
        beads.count > 0
            ? beads.count
            : std::max(1, static_cast<int>(std::lround(circumference / beads.spacing_mm)));
    return {count, circumference / count};
}

CoinFace compose_coin(const CoinSpec& spec, const HeightField& portrait, const std::string& source)
{
    check_coin_spec(spec, source);
    const GridWindow g = detail::coin_grid(spec);
    CoinFace face;
    face.heights = HeightField(g.rows, g.cols, spec.pixel_mm, 0.0f);
    face.heights.set_pixel_known(true);
    std::vector<float>& h = face.heights.heights();
    const float field = static_cast<float>(spec.field_mm);
    const double radius = 0.5 * spec.diameter_mm;
#pragma omp parallel for schedule(static)
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            const bool in = detail::cell_radius(g, r, c) <= radius;
            face.heights.set_foreground(r, c, in);
            face.heights.at(r, c) = in ? field : 0.0f;
        }
    raise(h, detail::portrait_heights(spec, portrait, g, face.masks.portrait, source), field,
          face.masks.portrait);
    raise(h, detail::rim_heights(spec, g), field, face.masks.rim);
    raise(h, detail::bead_heights(spec, g, face, source), field, face.masks.beads);
    compose_legends(spec, g, face, h, source);
    face.heights.clear_background(0.0f);
    for (auto* m :
         {&face.masks.rim, &face.masks.beads, &face.masks.portrait, &face.masks.lettering})
        for (std::size_t i = 0; i < m->size(); ++i)
            (*m)[i] = static_cast<std::uint8_t>((*m)[i] & face.heights.mask()[i]);
    return face;
}

} // namespace basso::design

// Legend layout: rigid glyphs along an arc or a straight baseline.
#include "basso/design/legend.hpp"

#include "basso/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace basso::design {

namespace {

void check(const LegendSpec& s, const std::string& source)
{
    auto positive = [&](double v, const char* key) {
        if (!(v > 0) || !std::isfinite(v))
            throw InputError(source, key, "must be > 0");
    };
    if (s.text.find_first_not_of(" \t") == std::string::npos)
        throw InputError(source, "text", "the legend is empty");
    positive(s.cap_height_mm, "cap_height_mm");
    positive(s.letter_height_mm, "letter_height_mm");
    if (!(s.draft_deg >= 0 && s.draft_deg < 80))
        throw InputError(source, "draft_deg", "must be in [0, 80)");
    if (!std::isfinite(s.letter_spacing_mm))
        throw InputError(source, "letter_spacing_mm", "must be finite");
    if (s.layout == LegendLayout::arc) {
        positive(s.radius_mm, "radius_mm");
        if (!(s.max_arc_deg > 0 && s.max_arc_deg <= 360))
            throw InputError(source, "max_arc_deg", "must be in (0, 360]");
    }
}

/// Places a glyph rigidly: local (x, y) relative to its advance's middle on
/// the baseline -> mid + x t + y n (t the reading direction, n up).
PlacedGlyph place(const ShapedGlyph& g, Point2 mid, double angle)
{
    PlacedGlyph p;
    p.baseline_mid = mid;
    p.baseline_angle = angle;
    p.arc_position = g.pen_x + 0.5 * g.advance;
    const double tx = std::cos(angle), ty = std::sin(angle);
    const double half = 0.5 * g.advance;
    for (const auto& contour : g.outline.contours) {
        auto& out = p.outline.contours.emplace_back();
        out.reserve(contour.size());
        for (const Point2& q : contour) {
            const double x = q.x - half, y = q.y;
            out.push_back({mid.x + x * tx - y * ty, mid.y + x * ty + y * tx});
        }
    }
    return p;
}

std::string fixed(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
}

} // namespace

LaidOutLegend lay_out_legend(const LegendSpec& spec, const Font& font, double tolerance_mm,
                             const std::string& source)
{
    check(spec, source);
    const ShapedText shaped =
        font.shape(spec.text, spec.cap_height_mm, spec.letter_spacing_mm, tolerance_mm);
    LaidOutLegend out;
    out.advance_mm = shaped.advance;
    const double deg = std::numbers::pi / 180.0;
    if (spec.layout == LegendLayout::straight) {
        const double a = spec.rotation_deg * deg;
        for (const ShapedGlyph& g : shaped.glyphs) {
            const double s = g.pen_x + 0.5 * g.advance - 0.5 * shaped.advance;
            out.glyphs.push_back(
                place(g, {spec.x_mm + s * std::cos(a), spec.y_mm + s * std::sin(a)}, a));
        }
        return out;
    }
    const double r = spec.radius_mm;
    out.span_deg = shaped.advance / r / deg;
    if (out.span_deg > spec.max_arc_deg || out.span_deg >= 360.0)
        throw InputError(source, "text",
                         "'" + spec.text + "' spans " + fixed(out.span_deg) +
                             " degrees at radius " + fixed(r) + " mm, more than its arc (" +
                             fixed(std::min(spec.max_arc_deg, 360.0)) + " degrees)");
    const bool cw = spec.direction == TextDirection::clockwise;
    for (const ShapedGlyph& g : shaped.glyphs) {
        const double s = g.pen_x + 0.5 * g.advance - 0.5 * shaped.advance; // from the centre
        const double theta = spec.angle_deg * deg + (cw ? -s / r : s / r);
        const Point2 mid{r * std::cos(theta), r * std::sin(theta)};
        // reading direction: the tangent, clockwise or counter-clockwise
        const double reading = cw ? theta - std::numbers::pi / 2 : theta + std::numbers::pi / 2;
        out.glyphs.push_back(place(g, mid, reading));
    }
    return out;
}

} // namespace basso::design

#pragma once
/// Legends: shaped text laid out on an arc around the coin's centre or on a
/// straight baseline, as outlines in the coin's frame (mm, origin at the
/// centre, x east, y north).
#include "basso/design/font.hpp"

#include <string>
#include <vector>

namespace basso::design {

enum class LegendLayout { arc, straight };
/// Which way an arc legend reads: clockwise with the letters' tops outward
/// (a top legend), counter-clockwise with the tops towards the centre (a
/// bottom legend, read from outside the coin's foot).
enum class TextDirection { clockwise, counterclockwise };

struct LegendSpec {
    std::string text;                  ///< UTF-8, not empty
    std::string font = "Nimbus Roman"; ///< fontconfig family or a font file
    LegendLayout layout = LegendLayout::arc;
    TextDirection direction = TextDirection::clockwise;
    double radius_mm = 0.0;         ///< arc: the baseline's radius (> 0)
    double angle_deg = 90.0;        ///< arc: the text's centre, degrees counter-clockwise from east
    double max_arc_deg = 360.0;     ///< arc: the legend must fit in this span
    double x_mm = 0.0, y_mm = 0.0;  ///< straight: the baseline's centre
    double rotation_deg = 0.0;      ///< straight: the baseline's direction
    double cap_height_mm = 2.0;     ///< height of a capital letter
    double letter_height_mm = 0.2;  ///< relief height (raised) or depth (incuse), > 0
    double draft_deg = 15.0;        ///< wall draft from vertical, [0, 80)
    double letter_spacing_mm = 0.0; ///< added to every shaped advance
    bool incuse = false;            ///< cut into the field instead of raised
};

/// One placed glyph: its outline in the coin's frame and its baseline's
/// midpoint (the middle of its advance) and baseline direction.
struct PlacedGlyph {
    Outline outline;
    Point2 baseline_mid;
    double baseline_angle = 0.0; ///< radians, direction of reading
    double arc_position = 0.0;   ///< shaped position of the advance's middle along the line (mm)
};

struct LaidOutLegend {
    std::vector<PlacedGlyph> glyphs;
    double advance_mm = 0.0; ///< shaped total advance
    double span_deg = 0.0;   ///< arc: the angle it spans (0 for straight)
};

/// Shapes and places `spec` with `font` (outlines flattened to within
/// `tolerance_mm`). Each glyph is rigid (keeps its shape): an arc legend puts
/// each glyph's baseline midpoint on the circle at its shaped position along
/// the arc, the baseline tangent there. `source` names the legend in errors.
/// Throws InputError for an empty text, bad sizes, or an arc legend longer
/// than max_arc_deg (or a full turn).
LaidOutLegend lay_out_legend(const LegendSpec& spec, const Font& font, double tolerance_mm,
                             const std::string& source);

} // namespace basso::design

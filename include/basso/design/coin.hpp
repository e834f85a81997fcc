#pragma once
/// Coin and medal faces (issue 17): a field, a raised rim with a drafted inner
/// wall, a beaded border, the portrait (a relief) in an inner circle and any
/// number of legends, composed on one grid in mm.
///
/// Heights are in mm above the coin's zero. The field stands at field_mm;
/// raised elements (portrait, rim, beads, raised letters) compose by max with
/// it, incuse letters are then cut into it (min with field - depth). Outside
/// the coin's circle the grid is background (mask 0, height 0).
#include "basso/core/height_field.hpp"
#include "basso/design/legend.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace basso::design {

struct RimSpec {
    double width_mm = 1.5;  ///< radial width of the rim's flat top (0 = no rim)
    double height_mm = 0.5; ///< above the field
    double draft_deg = 20;  ///< inner wall's draft from vertical, [0, 80)
};

struct BeadSpec {
    double diameter_mm = 0.0; ///< 0 = no beads
    int count = 0;            ///< number of beads, or 0 to derive it from spacing_mm
    double spacing_mm = 0.0;  ///< centre to centre along the circle (when count is 0)
    double height_mm = 0.3;   ///< dome height above the field
    double radius_mm = 0.0;   ///< circle of the bead centres; 0 = just inside the rim's foot
};

struct PortraitSpec {
    double diameter_mm = 0.0; ///< inner circle the relief is scaled into; 0 = no portrait
    double depth_mm = 0.8;    ///< the relief's highest point above the field
};

struct CoinSpec {
    double diameter_mm = 38.0;
    double pixel_mm = 0.05; ///< grid cell
    double field_mm = 0.0;  ///< field level
    RimSpec rim;
    BeadSpec beads;
    PortraitSpec portrait;
    std::vector<LegendSpec> legends;
    double tolerance_mm = 0.0; ///< glyph flattening; 0 = pixel / 10
};

/// Per-cell masks of each element (1 where the element stands above, or is
/// cut below, the field), on the face's grid.
struct CoinMasks {
    std::vector<std::uint8_t> rim, beads, portrait, lettering;
};

struct CoinFace {
    HeightField heights; ///< foreground = inside the coin's circle
    CoinMasks masks;
    std::vector<LaidOutLegend> legends; ///< in spec order, coin frame (mm from the centre)
    std::vector<Point2> bead_centres;   ///< coin frame
    double bead_radius_mm = 0.0;        ///< circle of the bead centres
};

/// Composes the face. `portrait` (heights in any unit, its foreground the
/// subject) is scaled so that its larger side spans the portrait circle and
/// its highest point stands depth_mm above the field; it may be empty when
/// portrait.diameter_mm is 0. `source` names the spec in errors ("job.toml").
/// Throws InputError naming the key for bad sizes (e.g. "coin.rim.width_mm"),
/// a missing font, an empty legend or one longer than its arc (key
/// "coin.legend[N].font", "coin.legend[N].text", ...).
CoinFace compose_coin(const CoinSpec& spec, const HeightField& portrait, const std::string& source);

/// The checks of compose_coin on the numbers of `spec` alone (no fonts, no
/// portrait): throws InputError(source, key, ...) like it.
void check_coin_spec(const CoinSpec& spec, const std::string& source);

/// The number of beads and their centre-to-centre spacing along the circle
/// of `radius_mm` for `beads` (count, or spacing rounded to a whole number).
struct BeadLayout {
    int count = 0;
    double spacing_mm = 0.0;
};
BeadLayout bead_layout(const BeadSpec& beads, double radius_mm);

} // namespace basso::design

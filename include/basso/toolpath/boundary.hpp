#pragma once
/// Boundary: the region of machine XY (mm) the tool axis may cut in.
///
///   stock       the stock rectangle [0, W] x [0, H], inset by `margin`
///   silhouette  the relief's foreground cells grown by `margin` (mm)
///   circle      a disk centred on the stock, diameter `circle_diameter`
///               (0: the stock width), radius grown by `margin`
///
/// Every region is clipped to the stock rectangle, so the axis never leaves
/// the stock and the cutter never reaches more than its radius beyond it.
#include "basso/core/height_field.hpp"

#include <utility>
#include <vector>

namespace basso::toolpath {

enum class BoundaryKind { stock, silhouette, circle };

struct BoundaryParams {
    BoundaryKind kind = BoundaryKind::stock;
    double margin_mm = 0.0;
    double circle_diameter_mm = 0.0; ///< 0: the stock width
};

/// Parses "stock", "silhouette", "circle" or "circle:D" (D in mm).
/// Throws InputError("boundary", ...).
BoundaryParams parse_boundary(const std::string& text);

class Boundary {
public:
    /// `relief` gives the stock extent (its grid) and the silhouette (its
    /// mask). Throws InputError("boundary", ...) for a circle larger than
    /// the stock, InputError("margin", ...) for a non-finite margin or one
    /// that leaves nothing to cut.
    Boundary(const HeightField& relief, const BoundaryParams& params);

    bool inside(double x, double y) const noexcept;
    /// Parameter intervals [t0, t1] (mm) of the line o + t d (|d| = 1) that
    /// lie inside, for t in [t_min, t_max], in increasing order.
    std::vector<std::pair<double, double>> clip(double ox, double oy, double dx, double dy,
                                                double t_min, double t_max) const;

    double width() const noexcept { return m_width; }
    double height() const noexcept { return m_height; }
    BoundaryKind kind() const noexcept { return m_params.kind; }

private:
    BoundaryParams m_params;
    double m_width = 0.0;
    double m_height = 0.0;
    double m_x0 = 0.0, m_x1 = 0.0, m_y0 = 0.0, m_y1 = 0.0; // clipping rectangle
    double m_cx = 0.0, m_cy = 0.0, m_radius = 0.0;         // circle
    // Silhouette grown by the margin, on the relief's grid.
    int m_rows = 0, m_cols = 0;
    double m_pixel = 1.0;
    std::vector<unsigned char> m_grown;
};

} // namespace basso::toolpath

#include "basso/toolpath/scallop.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace basso::toolpath {

namespace {

std::string text(double v)
{
    std::ostringstream out;
    out << v;
    return out.str();
}

} // namespace

double stepover_for_scallop(const tool::Cutter& cutter, double scallop_mm)
{
    if (!std::isfinite(scallop_mm) || !(scallop_mm > 0.0))
        throw InputError("scallop", "must be a positive height in mm, got " + text(scallop_mm));
    if (cutter.shape() == tool::Shape::flat)
        throw InputError("scallop", "a flat end mill leaves no scallop on flat ground (" +
                                        cutter.describe() + "): give a stepover");
    return std::min(2.0 * cutter.radius_at(scallop_mm), cutter.diameter());
}

double scallop_for_stepover(const tool::Cutter& cutter, double stepover_mm)
{
    return cutter.height_at(0.5 * std::abs(stepover_mm));
}

std::vector<unsigned char> steep_cells(const HeightField& cl, const tool::Cutter& cutter,
                                       double stepover_mm, double allowed_mm, double angle_deg)
{
    if (!(stepover_mm > 0.0) || !std::isfinite(stepover_mm) || !(allowed_mm > 0.0))
        throw InputError("scallop", "the stepover and the allowed cusp must be > 0");
    const double a = angle_deg * std::acos(-1.0) / 180.0;
    const double nx = -std::sin(a), ny = std::cos(a); // across the lines, in X and Y
    const int rows = cl.rows(), cols = cl.cols();
    const double px = cl.pixel();
    const auto height = [&](int r, int c) {
        const double z = cl.at(r, c);
        return std::isfinite(z) ? z : 0.0;
    };
    const double tip =
        cutter.shape() == tool::Shape::tapered_ball ? cutter.tip_radius() : cutter.radius();
    std::vector<unsigned char> out(cl.size(), 0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int c0 = std::max(0, c - 1), c1 = std::min(cols - 1, c + 1);
            const int r0 = std::max(0, r - 1), r1 = std::min(rows - 1, r + 1);
            // Row 0 is north: Y grows as r falls.
            const double gx = c1 > c0 ? (height(r, c1) - height(r, c0)) / ((c1 - c0) * px) : 0.0;
            const double gy = r1 > r0 ? (height(r0, c) - height(r1, c)) / ((r1 - r0) * px) : 0.0;
            const double g = gx * nx + gy * ny;
            const double stretch = std::sqrt(1.0 + g * g);
            // Concave across the lines (the CL bends up) the cusp grows by
            // 1 + R k, k the CL's curvature across them, R the tip radius.
            double bend = 1.0;
            if (c0 < c && c < c1 && r0 < r && r < r1) {
                const double zxx = (height(r, c1) - 2 * height(r, c) + height(r, c0)) / (px * px);
                const double zyy = (height(r0, c) - 2 * height(r, c) + height(r1, c)) / (px * px);
                const double zxy =
                    (height(r0, c1) - height(r0, c0) - height(r1, c1) + height(r1, c0)) /
                    (4 * px * px);
                const double znn = nx * nx * zxx + 2 * nx * ny * zxy + ny * ny * zyy;
                bend = std::max(0.0, 1.0 + tip * znn / (stretch * stretch * stretch));
            }
            const double cusp = scallop_for_stepover(cutter, stepover_mm * stretch);
            out[cl.index(r, c)] = !std::isfinite(cusp) || cusp * stretch * bend > allowed_mm;
        }
    return out;
}

double scallop_margin_mm(double stepover_mm, double pixel_mm)
{
    return 0.5 * stepover_mm + 0.5 * std::sqrt(2.0) * pixel_mm;
}

} // namespace basso::toolpath

#pragma once
/// Closed planar outlines (glyphs, in mm) and the exact height field of a
/// raised or incuse element bounded by them: a flat face inside the outline
/// and a drafted wall outside it, from the exact signed Euclidean distance to
/// the outline's segments, anti-aliased to the grid.
#include <vector>

namespace basso::design {

/// A point in mm in the coin's plane (x east, y north).
struct Point2 {
    double x = 0.0;
    double y = 0.0;
};

/// Closed polygons (the last point joins the first); inside is where the
/// non-zero winding number is not 0 (the rule of TrueType and CFF fonts).
struct Outline {
    std::vector<std::vector<Point2>> contours;
};

/// Signed Euclidean distance from p to the outline in mm: > 0 inside, < 0
/// outside (brute force over every segment: the reference of the tests).
double signed_distance(const Outline& outline, Point2 p);

/// Non-zero winding number of the outline about p (brute force).
int winding_number(const Outline& outline, Point2 p);

/// The wall profile of an element: full `height` at signed distance s >= 0,
/// falling linearly to 0 at s = -wall (wall = height * tan(draft); 0 is a
/// vertical wall), averaged over a cell `pixel` mm wide across the edge (the
/// anti-aliasing). Heights in mm.
double wall_profile(double s, double height, double wall, double pixel) noexcept;

/// A square-cell window of a grid: `cols` x `rows` cells of `pixel` mm, cell
/// (r, c) centred at x = x0 + (c + 0.5) pixel, y = y0 - (r + 0.5) pixel
/// (row 0 north, as HeightField).
struct GridWindow {
    double x0 = 0.0;
    double y0 = 0.0;
    double pixel = 1.0;
    int rows = 0;
    int cols = 0;
};

/// The element's heights (wall_profile of the signed distance) on the cells
/// of `grid`, composed into `out` (rows x cols, row-major) by max. Exact:
/// the distance is computed to every segment within wall + pixel of a cell
/// (segments bucketed by their bounding boxes) and the sign by scanline
/// crossings (non-zero winding); cells farther than that get 0 or height.
void rasterize_outline(const Outline& outline, double height, double wall, const GridWindow& grid,
                       std::vector<float>& out);

} // namespace basso::design

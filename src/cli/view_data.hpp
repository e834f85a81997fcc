#pragma once
// The data of a report page (html_report.hpp): height fields decimated for
// the browser and quantised, toolpaths simplified and quantised, all as
// little-endian binary in base64.
#include "basso/core/geometry.hpp"
#include "basso/core/height_field.hpp"
#include "basso/gcode/parser.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace basso::cli {

/// Standard base64 (RFC 4648, with '=' padding) of `bytes`.
std::string base64(const std::string& bytes);
/// The inverse of base64(); throws InputError("base64", ...) on a bad character.
std::string base64_decode(const std::string& text);

/// Every `stride`-th cell of a rows x cols grid in both directions, from
/// cell (0, 0): vertex (i, j) is cell (i * stride, j * stride). The stride is
/// the smallest that keeps ceil(rows / stride) * ceil(cols / stride) <=
/// max_vertices (>= 1).
struct Decimation {
    int stride = 1;
    int rows = 0; ///< vertex rows
    int cols = 0; ///< vertex columns
};
Decimation decimate(int rows, int cols, std::size_t max_vertices);

/// Heights as uint16: lo + q * step, q = 65535 for no surface (background
/// when `masked`, or not finite). step = (hi - lo) / 65534 (0 for a flat field).
struct Quantised {
    std::string bytes; ///< 2 bytes a value, little-endian
    double lo = 0.0;
    double step = 0.0;
};
constexpr std::uint16_t no_height = 65535;
/// `values` (one per vertex) quantised over their finite range.
Quantised quantise(const std::vector<float>& values);

/// The heights of `field` at the vertices of `d`, row by row; background
/// cells as NaN when `masked` (a relief's background is no surface), else
/// their heights.
std::vector<float> sample_vertices(const HeightField& field, const Decimation& d, bool masked);

/// Points of one operation's path as polylines in mm: `feed` holds the
/// cutting moves (arcs and splines linearised), `rapid` the rapids; a NaN
/// point ends a polyline.
struct PathLines {
    std::vector<Vec3> feed;
    std::vector<Vec3> rapid;
};

/// The motions of `program` whose tool is `tool` (every motion when tool < 0),
/// simplified (Douglas-Peucker) to within `tolerance_mm` of the exact path.
PathLines path_lines(const gcode::Program& program, int tool, double tolerance_mm);

/// Number of points in `lines` (breaks not counted).
std::size_t point_count(const PathLines& lines);

/// Box around points (NaN skipped), for the quantisation of paths.
struct Box {
    Vec3 lo{1e300, 1e300, 1e300};
    Vec3 hi{-1e300, -1e300, -1e300};
    void add(const std::vector<Vec3>& points);
};

/// Points quantised to uint16 x, y, z over `box` (65535, 65535, 65535 for
/// a break), little-endian.
std::string quantise_points(const std::vector<Vec3>& points, const Box& box);

} // namespace basso::cli

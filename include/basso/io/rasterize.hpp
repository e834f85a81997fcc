#pragma once
/// Orthographic rasterization of a triangle mesh into a HeightField: the
/// depth image a viewer far out on one axis sees when looking at the origin.
///
/// View axes. Each view maps a model point (x, y, z) to picture coordinates
/// (east, north, height): east runs along the columns (column 0 is west),
/// north up the picture (row 0 is north), height towards the viewer. Every
/// view is right-handed (east x north = towards the viewer), so the picture
/// is never mirrored; side views have +z up, the top and bottom views +y up:
///
///   view  viewer at   east   north   height
///   +z    +z (top)     +x     +y      +z
///   -z    -z (bottom)  -x     +y      -z
///   +x    +x           +y     +z      +x
///   -x    -x           -y     +z      -x
///   +y    +y (back)    -x     +z      +y
///   -y    -y (front)   +x     +z      -y
///
/// The nearest surface wins: a cell holds the largest height of the triangles
/// over its centre. Heights are model coordinates along the view axis (model
/// units, treated as mm), not shifted.
#include "basso/core/height_field.hpp"
#include "basso/io/mesh.hpp"

#include <array>
#include <string>
#include <string_view>

namespace basso::io {

enum class View { pos_z, neg_z, pos_x, neg_x, pos_y, neg_y };

/// Parses "+z", "-z", "+x", "-x", "+y", "-y" (also "z" for "+z", any case).
/// Throws InputError(source, ...) for anything else.
View parse_view(std::string_view text, const std::string& source = "view");
/// "+z", "-z", ... (the form parse_view reads).
std::string to_string(View view);

/// (east, north, height) of model point `p` in the picture of `view`
/// (the table above).
std::array<double, 3> view_coordinates(View view, const std::array<double, 3>& p) noexcept;

struct RasterOptions {
    View view = View::pos_z;
    /// Columns across the model's extent (without margins): pixel size =
    /// east extent / width_px. Used when pixel_mm is 0.
    int width_px = 1000;
    /// Pixel size in model units (mm); when > 0 it wins over width_px and the
    /// columns are ceil(east extent / pixel_mm).
    double pixel_mm = 0.0;
    /// Background cells added on every side.
    int margin_px = 0;
};

/// Rasterizes `mesh` as seen from options.view.
///
/// Grid: the picture-space bounding box of the mesh, east extent W, north
/// extent H, pixel p; cols = width_px (or ceil(W / p)) + 2 margin, rows =
/// max(1, ceil(H / p)) + 2 margin. Cell (r, c) samples the picture point
///   east  = east_min  - margin p + (c + 0.5) p,
///   north = north_min - margin p + (rows - r - 0.5) p,
/// i.e. HeightField's cell-centre convention with the grid's lower-left
/// (south-west) corner margin pixels beyond the model's bounding box corner.
/// A cell is foreground when a triangle covers its centre (edges and corners
/// included, so no cell on a shared edge is dropped); its height comes from
/// the triangle's plane, evaluated in double precision. Background cells are
/// 0 with the mask cleared. The result has pixel() = p and pixel_known().
/// Triangles seen edge-on cover nothing.
///
/// Runs on all OpenMP threads. Throws InputError("mesh", ...) for an invalid
/// mesh (see validate_mesh), InputError("width" / "pixel" / "margin")
/// for bad options, a mesh with no extent across the view, or a grid beyond
/// check_grid_size.
HeightField rasterize(const Mesh& mesh, const RasterOptions& options = {});

/// The grid rasterize() would make, without making it (for estimates).
struct RasterSize {
    int rows = 0, cols = 0;
    double pixel = 0.0;
};
RasterSize raster_size(const Mesh& mesh, const RasterOptions& options = {});

} // namespace basso::io

#pragma once
// report.html: one self-contained page (three.js inlined, data in base64)
// with a 3D view of one or more surfaces (the simulated cut, the relief as
// designed, the deviation, a struck coin, ...), the toolpaths of each
// operation as lines, the report's summary and the PNG previews. Written by
// `basso run` (report.html), `basso simulate --html` and `basso view`.
#include "basso/core/height_field.hpp"
#include "basso/gcode/parser.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace basso::cli {

/// One surface the page can show. The list is open: a new view is one more
/// entry (its `key` selects it in the page's URL fragment, #view=KEY).
struct PageSurface {
    std::string key;                      ///< "cut", "relief", "deviation", "coin", ...
    std::string label;                    ///< what the page's button says
    const HeightField* heights = nullptr; ///< machine Z (mm); required
    double x0 = 0.0, y0 = 0.0;            ///< machine X Y (mm) of the grid's lower-left corner
    bool masked = false;                  ///< background cells are no surface
    /// Optional, same grid: signed deviation (mm, > 0 material left, < 0
    /// gouge), shown as a colour map with a legend.
    const HeightField* deviation = nullptr;
    double base_z = 0.0; ///< bottom of the block's sides (mm); >= the lowest height: no sides
    /// Deviations at which the colours are full (mm); 0: the page takes the
    /// 98th percentile of the deviations beyond the tolerance.
    double full_left_mm = 0.0, full_gouge_mm = 0.0;
};

/// The motions of one operation: those of `program` made with `tool` (< 0: all).
struct PagePaths {
    std::string label;
    const gcode::Program* program = nullptr;
    int tool = -1;
};

struct PageInput {
    std::string title;
    std::string kind;        ///< "job", "simulation" or "view": how the summary reads `report`
    std::string report_json; ///< a JSON object (report.json, simulate's report), or ""
    double tolerance_mm = 0.01;
    std::vector<PageSurface> surfaces; ///< the first is shown first
    std::vector<PagePaths> paths;
    std::vector<std::pair<std::string, std::string>> previews; ///< file name, PNG bytes
    std::vector<std::string> skipped_previews;                 ///< named on the page, not embedded
    std::size_t max_vertices = 1'000'000;    ///< per surface (view_data.hpp decimate)
    std::size_t max_path_points = 1'000'000; ///< all paths together
    /// Owners of what the pointers above point into, when the page owns them.
    std::vector<std::shared_ptr<const void>> keep;
};

/// The part of a page that takes time: its surfaces and paths, sampled and
/// encoded. It needs only input.surfaces, paths, max_vertices and
/// max_path_points, so a job computes it while it writes its other files.
struct PageData {
    std::string json;  ///< "\"surfaces\":[...],\"paths\":{...}"
    std::string blobs; ///< the <script> elements that json refers to
};
/// Throws InputError for a surface without heights.
PageData page_data(const PageInput& input);

/// The page as one HTML text: the rest of `input` with `data`.
std::string html_page(const PageInput& input, const PageData& data);
/// The page as one HTML text. Throws InputError for a surface without heights.
std::string html_page(const PageInput& input);

/// html_page written through a temporary file (no partial page on failure).
/// Throws InputError.
void write_html_page(const std::filesystem::path& path, const PageInput& input);
void write_html_page(const std::filesystem::path& path, const PageInput& input,
                     const PageData& data);

/// Reads previews into page.previews: each existing file of `names` in
/// `folder` ending in .png, while they add up to at most max_bytes (a large
/// job's full-size PNGs would make the page too heavy to open); the others
/// go to page.skipped_previews.
void read_previews(PageInput& page, const std::filesystem::path& folder,
                   const std::vector<std::string>& names, std::size_t max_bytes = 8'000'000);

} // namespace basso::cli

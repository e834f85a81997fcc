#include "basso/sim/simulate.hpp"

#include "basso/core/error.hpp"

#include "basso/sim/sweep.hpp"
#include "sim_internal.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <omp.h>

namespace basso::sim {

namespace {

// Straight pieces of every motion's tip on the stock's grid (less the tool
// length and the stock's origin), and the lowest tip Z reached (program Z).
std::vector<Segment> build_segments(const gcode::Program& program, double tolerance,
                                    const Vec3& origin, double& lowest_z)
{
    std::vector<Segment> segments;
    segments.reserve(program.motions.size());
    const double x0 = origin.x, y0 = origin.y;
    lowest_z = program.motions.empty() ? 0.0 : program.motions.front().start.z;
    double lowest = lowest_z;
    double length = 0.0; // the tool length of the motion before (0 before the first)
    for (std::size_t i = 0; i < program.motions.size(); ++i) {
        const gcode::Motion& m = program.motions[i];
        if (m.kind == gcode::MotionKind::dwell)
            continue;
        const double z0 = origin.z + m.tool_length;
        // A new tool (or the first) enters from where the tool before left
        // its start point, or higher: its own tip there is a consequence of
        // an unknown tool-change position, not a move of the program.
        const double start_z = m.start.z - origin.z - std::min(length, m.tool_length);
        length = m.tool_length;
        if (m.kind == gcode::MotionKind::rapid || m.kind == gcode::MotionKind::feed) {
            // Straight: no need to build a point list (a million-move program).
            segments.push_back({m.start.x - x0, m.start.y - y0, start_z, m.end.x - x0, m.end.y - y0,
                                m.end.z - z0, static_cast<int>(i)});
            lowest = std::min(lowest, m.end.z - m.tool_length);
            continue;
        }
        Vec3 previous = m.start;
        bool first = true;
        for (const Vec3& p : gcode::linearize(m, tolerance, 1 << 20)) {
            segments.push_back({previous.x - x0, previous.y - y0, first ? start_z : previous.z - z0,
                                p.x - x0, p.y - y0, p.z - z0, static_cast<int>(i)});
            first = false;
            lowest = std::min(lowest, p.z - m.tool_length);
            previous = p;
        }
    }
    lowest_z = lowest;
    return segments;
}

struct BandState {
    HeightField& map;
    std::vector<std::int32_t>& owner;
    double bottom; // -thickness
    double top;    // the highest cell of the band's rows before the sweep (they only get lower)
    bool limit_reach;
    MotionMarks& marks;
    std::vector<double> scratch; // a row of the sweep's heights (map.cols())
    // Per row of the band: its centre's Y, and needed_row's x range and result.
    std::vector<double> y, x_lo, x_hi;
    std::vector<unsigned char> found;
};

// A cell index from a coordinate that may be far outside the grid (clamped
// as a double first: casting 1e13 to int would be undefined).
int clamped_index(double v, int lo, int hi)
{
    return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi)));
}

// The rows [first, last] of [r0, r1) whose centre Y lies within the segment's
// Y range widened by the tool radius.
void segment_rows(const Segment& s, double radius, const HeightField& map, int r0, int r1,
                  int& first, int& last)
{
    const double pixel = map.pixel();
    const int rows = map.rows();
    const double y_lo = std::min(s.y0, s.y1) - radius, y_hi = std::max(s.y0, s.y1) + radius;
    first = clamped_index(std::ceil(rows - 0.5 - y_hi / pixel), r0, r1);
    last = clamped_index(std::floor(rows - 0.5 - y_lo / pixel), r0 - 1, r1 - 1);
}

// A chain passes the cells at a shared end on to the next segment, which
// moves what they carry (MotionMarks) to the next motion. So that every
// warning stays with the motion that cuts, only cutting feeds pass them on
// (rapid_cut, spindle_off), and only at an end above the stock bottom (below
// it the end cells would carry the depth below the bottom).
struct SegmentLinks {
    bool start_shared = false;
    bool end_shared = false;
};

std::vector<SegmentLinks> link_segments(const std::vector<Segment>& segments,
                                        const gcode::Program& program, double bottom)
{
    std::vector<SegmentLinks> links(segments.size());
    auto cutting = [&](const Segment& s) {
        const gcode::Motion& m = program.motions[static_cast<std::size_t>(s.motion)];
        return m.kind != gcode::MotionKind::rapid && m.spindle_on;
    };
    for (std::size_t i = 1; i < segments.size(); ++i) {
        const Segment &a = segments[i - 1], &b = segments[i];
        if (a.x1 == b.x0 && a.y1 == b.y0 && a.z1 == b.z0) {
            links[i].start_shared = true;
            links[i - 1].end_shared = cutting(a) && cutting(b) && a.z1 >= bottom;
        }
    }
    return links;
}

// mm added to the depth a segment can reach (Sweeper::reach): the sweep of
// every cell left out is then above the highest cell by more than a rounding
// error, so it cannot lower any.
constexpr double reach_margin = 1e-6;

// The radius of the part of the tool that can lower a cell no higher than
// `top` on segment `s`; < 0 if the segment cannot lower any.
double segment_reach(const Sweeper& sweeper, const Segment& s, double top, bool limit)
{
    if (!limit)
        return sweeper.radius();
    return sweeper.reach(top - std::min(s.z0, s.z1) + reach_margin);
}

// Sweeps segment `i` over rows [r0, r1) of the map.
void sweep_rows(const Sweeper& sweeper, const std::vector<Segment>& segments,
                const std::vector<SegmentLinks>& links, std::size_t i, int r0, int r1,
                BandState& band)
{
    const Segment& s = segments[i];
    const double reach = segment_reach(sweeper, s, band.top, band.limit_reach);
    if (reach < 0.0)
        return;
    const double pixel = band.map.pixel();
    const int cols = band.map.cols();
    int row_first, row_last;
    segment_rows(s, reach, band.map, r0, r1, row_first, row_last);
    if (row_first > row_last)
        return;
    const Sweeper::Frame f = sweeper.prepare(s);
    Sweeper::Frame next;
    Sweeper::Links link;
    if (!links.empty()) {
        link.start_shared = links[i].start_shared;
        link.end_shared = links[i].end_shared;
        if (link.end_shared) {
            next = sweeper.prepare(segments[i + 1]);
            if (next.length > 0.0)
                link.next = &next;
        }
    }
    // Only the rows of the needed region: a short segment of a chain needs a
    // few of the rows its footprint covers, found here without a look at the others.
    double y_lo, y_hi;
    if (!sweeper.needed_rows(f, link, y_lo, y_hi))
        return;
    const int rows = band.map.rows();
    row_first = std::max(row_first, clamped_index(std::ceil(rows - 0.5 - y_hi / pixel), r0, r1));
    row_last =
        std::min(row_last, clamped_index(std::floor(rows - 0.5 - y_lo / pixel), r0 - 1, r1 - 1));
    // Only the cells within reach, on every row at once.
    const int lines = std::max(0, row_last - row_first + 1);
    for (int k = 0; k < lines; ++k)
        band.y[static_cast<std::size_t>(k)] = band.map.y_of(row_first + k);
    sweeper.needed_row_ranges(f, link, band.y.data(), lines, reach, band.x_lo.data(),
                              band.x_hi.data(), band.found.data());
    float removed = 0.0f;
    float lowest = 0.0f;
    for (int k = 0; k < lines; ++k) {
        if (!band.found[static_cast<std::size_t>(k)])
            continue;
        const int row = row_first + k;
        const double y = band.y[static_cast<std::size_t>(k)];
        double x_lo = band.x_lo[static_cast<std::size_t>(k)];
        double x_hi = band.x_hi[static_cast<std::size_t>(k)];
        // A bull's cells that a neighbour cuts as low: out of [x_lo, x_hi]
        // and in a middle [m_lo, m_hi].
        double m_lo = 0.0, m_hi = 0.0;
        const bool middle = sweeper.excluded_middle(f, link, y, x_lo, x_hi, m_lo, m_hi);
        const int c0 = clamped_index(std::ceil(x_lo / pixel - 0.5), 0, cols);
        const int c1 = clamped_index(std::floor(x_hi / pixel - 0.5), -1, cols - 1);
        if (c1 < c0)
            continue;
        const auto sweep_cells = [&](int first_col, int last_col) {
            const int n = last_col - first_col + 1;
            if (n <= 0)
                return;
            sweeper.lowest_tips_row(f, y, (first_col + 0.5) * pixel, pixel, n, band.scratch.data());
            const std::size_t first = band.map.index(row, first_col);
            lower_cells(band.scratch.data(), n, s.motion, band.bottom, &band.map.heights()[first],
                        &band.owner[first], removed, lowest);
        };
        if (middle) {
            const int g0 = clamped_index(std::ceil(m_lo / pixel - 0.5), c0, c1 + 1);
            const int g1 = clamped_index(std::floor(m_hi / pixel - 0.5), c0 - 1, c1);
            if (g0 <= g1) {
                sweep_cells(c0, g0 - 1);
                sweep_cells(g1 + 1, c1);
                continue;
            }
        }
        sweep_cells(c0, c1);
    }
    band.marks.note(s.motion, removed, -lowest);
}

// Rows a band holds, about: a segment is prepared once per band it reaches
// (its frame, needed rows and row range), so thin bands repeat that work (a
// 3.175 mm ball's 63 rows at 0.05 mm cross 8 bands of 8 rows). The plaque
// job's programs on its 1500-row stock, one thread, alternated: 8 rows
// 0.98-1.07 CPU-s, 32 rows 0.86-0.95, cut byte-identical (bands only
// split the rows). At least 16 bands a thread keep the threads even.
constexpr int rows_per_band = 32;

int band_count(int rows, int threads)
{
    return std::clamp(rows / rows_per_band, std::min(rows, 16 * threads), 512);
}

// Consecutive segments [first, last) that reach one band.
struct Run {
    std::size_t first = 0, last = 0;
};

// Per band, the runs of segments that reach its rows, in program order.
std::vector<std::vector<Run>> band_runs(const std::vector<Segment>& segments,
                                        const Sweeper& sweeper, double top, bool limit_reach,
                                        const HeightField& map, int bands)
{
    const int rows = map.rows();
    auto band_start = [&](int b) {
        return static_cast<int>(static_cast<long long>(rows) * b / bands);
    };
    auto band_of = [&](int row) {
        int b = static_cast<int>(static_cast<long long>(row) * bands / rows);
        while (b + 1 < bands && band_start(b + 1) <= row)
            ++b;
        while (b > 0 && band_start(b) > row)
            --b;
        return b;
    };
    std::vector<std::vector<Run>> runs(static_cast<std::size_t>(bands));
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const double reach = segment_reach(sweeper, segments[i], top, limit_reach);
        if (reach < 0.0)
            continue;
        int first, last;
        segment_rows(segments[i], reach, map, 0, rows, first, last);
        if (first > last)
            continue;
        for (int b = band_of(first); b <= band_of(last); ++b) {
            std::vector<Run>& list = runs[static_cast<std::size_t>(b)];
            if (!list.empty() && list.back().last == i)
                list.back().last = i + 1;
            else
                list.push_back({i, i + 1});
        }
    }
    return runs;
}

// rows [r0, r1) of the map: the highest cell.
double highest(const HeightField& map, int r0, int r1)
{
    double top = -std::numeric_limits<double>::infinity();
    for (int row = r0; row < r1; ++row) {
        for (int c = 0; c < map.cols(); ++c)
            top = std::max(top, static_cast<double>(map.at(row, c)));
    }
    return top;
}

// limit_reach: sweep only the cells within the segment's reach (Sweeper::reach).
void sweep_all(const std::vector<Segment>& segments, const std::vector<SegmentLinks>& links,
               const Sweeper& sweeper, bool limit_reach, HeightField& map,
               std::vector<std::int32_t>& owner, double bottom, std::vector<MotionMarks>& marks,
               const Progress& progress)
{
    const int rows = map.rows();
    const int threads = std::max(1, omp_get_max_threads());
    const int bands = band_count(rows, threads);
    const std::size_t motions = marks.front().removed.size();
    marks.assign(static_cast<std::size_t>(threads), MotionMarks(motions));
    auto band_row = [&](int b) {
        return static_cast<int>(static_cast<long long>(rows) * b / bands);
    };
    std::vector<double> band_top(static_cast<std::size_t>(bands));
    for (int b = 0; b < bands; ++b)
        band_top[static_cast<std::size_t>(b)] = highest(map, band_row(b), band_row(b + 1));
    const double top = band_top.empty() ? 0.0 : *std::max_element(band_top.begin(), band_top.end());
    const std::vector<std::vector<Run>> runs =
        band_runs(segments, sweeper, top, limit_reach, map, bands);
    std::atomic<int> done{0};
#pragma omp parallel num_threads(threads)
    {
        MotionMarks& mine = marks[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 1)
        for (int b = 0; b < bands; ++b) {
            const int r0 = band_row(b), r1 = band_row(b + 1);
            const auto band_rows = static_cast<std::size_t>(r1 - r0);
            BandState state{map,
                            owner,
                            bottom,
                            band_top[static_cast<std::size_t>(b)],
                            limit_reach,
                            mine,
                            std::vector<double>(static_cast<std::size_t>(map.cols())),
                            std::vector<double>(band_rows),
                            std::vector<double>(band_rows),
                            std::vector<double>(band_rows),
                            std::vector<unsigned char>(band_rows)};
            for (const Run& run : runs[static_cast<std::size_t>(b)])
                for (std::size_t i = run.first; i < run.last; ++i)
                    sweep_rows(sweeper, segments, links, i, r0, r1, state);
            const int finished = ++done;
            if (omp_get_thread_num() == 0) // the callback need not be thread-safe
                progress.update("simulate", static_cast<double>(finished) / bands);
        }
    }
    progress.done("simulate");
}

// The stock's material above its bottom (mm of height summed over the cells).
double material(const HeightField& map, double bottom)
{
    double sum = 0.0;
    for (const float h : map.heights())
        sum += std::max(static_cast<double>(h), bottom) - bottom;
    return sum;
}

// Several tools: the runs of segments made with one tool, swept in program
// order, each with its tool's cutter.
void sweep_tools(const gcode::Program& program, const std::vector<Segment>& segments,
                 const tool::Cutter& fallback, const SimOptions& options, double bottom,
                 SimResult& result, std::vector<MotionMarks>& parts, const Progress& progress)
{
    const auto cutter_of = [&](int tool) -> const tool::Cutter& {
        const auto it = options.tools.find(tool);
        return it == options.tools.end() ? fallback : it->second;
    };
    const auto stats_of = [&](int tool) -> ToolStats& {
        for (ToolStats& t : result.stats.tools)
            if (t.tool == tool)
                return t;
        result.stats.tools.push_back({tool, cutter_of(tool).spec(), 0, 0.0, 0.0, 0.0});
        return result.stats.tools.back();
    };
    for (const gcode::Motion& m : program.motions) {
        if (m.kind == gcode::MotionKind::dwell)
            continue;
        ToolStats& t = stats_of(m.tool);
        ++t.motions;
        if (m.kind != gcode::MotionKind::rapid) {
            const double length = gcode::path_length(m);
            t.feed_mm += length;
            t.feed_s += length / m.feed * 60.0;
        }
    }
    const double area = result.cut.pixel() * result.cut.pixel();
    for (std::size_t first = 0; first < segments.size();) {
        const int tool = program.motions[static_cast<std::size_t>(segments[first].motion)].tool;
        std::size_t last = first + 1;
        while (last < segments.size() &&
               program.motions[static_cast<std::size_t>(segments[last].motion)].tool == tool)
            ++last;
        const std::vector<Segment> run(segments.begin() + static_cast<std::ptrdiff_t>(first),
                                       segments.begin() + static_cast<std::ptrdiff_t>(last));
        const std::vector<SegmentLinks> links = options.whole_footprints
                                                    ? std::vector<SegmentLinks>{}
                                                    : link_segments(run, program, bottom);
        const double before = material(result.cut, bottom);
        std::vector<MotionMarks> marks(1, MotionMarks(program.motions.size()));
        sweep_all(run, links, Sweeper(cutter_of(tool)), !options.whole_footprints, result.cut,
                  result.owner, bottom, marks, progress);
        stats_of(tool).removed_mm3 += (before - material(result.cut, bottom)) * area;
        for (MotionMarks& m : marks)
            parts.push_back(std::move(m));
        first = last;
    }
    if (parts.empty())
        parts.emplace_back(program.motions.size());
}

} // namespace

SimResult simulate(const gcode::Program& program, const tool::Cutter& cutter,
                   const StockSpec& stock, const SimOptions& options, const Progress& progress)
{
    check_stock(stock, "stock");
    SimResult result;
    result.stats.time = estimate_time(program, options.time);
    const std::vector<Segment> segments =
        build_segments(program, options.arc_tolerance, options.stock_origin, result.stats.lowest_z);
    result.stats.motions = program.motions.size();
    result.stats.segments = segments.size();

    result.cut = make_stock_map(stock);
    double removed_before = 0.0;
    if (options.start) {
        if (options.start->rows() != result.cut.rows() ||
            options.start->cols() != result.cut.cols())
            throw InputError("stock", "the start surface does not match the stock grid");
        result.cut.heights() = options.start->heights();
        for (const float h : result.cut.heights())
            removed_before += -static_cast<double>(h);
    }
    result.owner.assign(result.cut.size(), -1);
    const double bottom = -stock.thickness;
    std::vector<MotionMarks> parts;
    if (options.tools.empty()) {
        std::vector<MotionMarks> marks(1, MotionMarks(program.motions.size()));
        const std::vector<SegmentLinks> links = options.whole_footprints
                                                    ? std::vector<SegmentLinks>{}
                                                    : link_segments(segments, program, bottom);
        sweep_all(segments, links, Sweeper(cutter), !options.whole_footprints, result.cut,
                  result.owner, bottom, marks, progress);
        parts = std::move(marks);
    } else {
        sweep_tools(program, segments, cutter, options, bottom, result, parts, progress);
    }
    double removed = 0.0;
    for (float& h : result.cut.heights()) {
        h = std::max(h, static_cast<float>(bottom));
        removed += -static_cast<double>(h);
    }
    result.stats.removed_mm3 = (removed - removed_before) * stock.pixel * stock.pixel;
    collect_warnings(program, cutter, MotionMarks::merge(parts), options, result);
    return result;
}

} // namespace basso::sim

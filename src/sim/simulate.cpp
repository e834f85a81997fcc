#include "basso/sim/simulate.hpp"

#include "basso/core/error.hpp"

#include "basso/sim/sweep.hpp"
#include "sim_internal.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <omp.h>

namespace basso::sim {

namespace {

// Straight pieces of every motion, and the lowest tip Z reached.
std::vector<Segment> build_segments(const gcode::Program& program, double tolerance,
                                    double& lowest_z)
{
    std::vector<Segment> segments;
    segments.reserve(program.motions.size());
    lowest_z = program.motions.empty() ? 0.0 : program.motions.front().start.z;
    for (std::size_t i = 0; i < program.motions.size(); ++i) {
        const gcode::Motion& m = program.motions[i];
        if (m.kind == gcode::MotionKind::dwell)
            continue;
        if (m.kind == gcode::MotionKind::rapid || m.kind == gcode::MotionKind::feed) {
            // Straight: no need to build a point list (a million-move program).
            segments.push_back(
                {m.start.x, m.start.y, m.start.z, m.end.x, m.end.y, m.end.z, static_cast<int>(i)});
            lowest_z = std::min(lowest_z, m.end.z);
            continue;
        }
        Vec3 previous = m.start;
        for (const Vec3& p : gcode::linearize(m, tolerance, 1 << 20)) {
            segments.push_back(
                {previous.x, previous.y, previous.z, p.x, p.y, p.z, static_cast<int>(i)});
            lowest_z = std::min(lowest_z, p.z);
            previous = p;
        }
    }
    return segments;
}

struct BandState {
    HeightField& map;
    std::vector<std::int32_t>& owner;
    double bottom; // -thickness
    MotionMarks& marks;
    std::vector<double> scratch;
};

// A cell index from a coordinate that may be far outside the grid (clamped
// as a double first: casting 1e13 to int would be undefined).
int clamped_index(double v, int lo, int hi)
{
    return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi)));
}

// Sweeps one segment over rows [r0, r1) of the map.
void sweep_rows(const Sweeper& sweeper, const Segment& s, int r0, int r1, BandState& band)
{
    const double pixel = band.map.pixel();
    const int rows = band.map.rows(), cols = band.map.cols();
    const double r = sweeper.radius();
    // Rows whose centre Y lies within the segment's Y range widened by R.
    const double y_lo = std::min(s.y0, s.y1) - r, y_hi = std::max(s.y0, s.y1) + r;
    const int row_first = clamped_index(std::ceil(rows - 0.5 - y_hi / pixel), r0, r1);
    const int row_last = clamped_index(std::floor(rows - 0.5 - y_lo / pixel), r0 - 1, r1 - 1);
    if (row_first > row_last)
        return;
    const Sweeper::Frame f = Sweeper::frame(s);
    float removed = 0.0f;
    float lowest = 0.0f;
    for (int row = row_first; row <= row_last; ++row) {
        const double y = band.map.y_of(row);
        double x_lo, x_hi;
        if (!sweeper.footprint_row(f, y, x_lo, x_hi))
            continue;
        const int c0 = clamped_index(std::ceil(x_lo / pixel - 0.5), 0, cols);
        const int c1 = clamped_index(std::floor(x_hi / pixel - 0.5), -1, cols - 1);
        if (c1 < c0)
            continue;
        band.scratch.resize(static_cast<std::size_t>(c1 - c0 + 1));
        sweeper.lowest_tips_row(f, y, (c0 + 0.5) * pixel, pixel, c1 - c0 + 1, band.scratch.data());
        float* heights = &band.map.at(row, 0);
        std::int32_t* owners = &band.owner[band.map.index(row, 0)];
        for (int c = c0; c <= c1; ++c) {
            const double z = band.scratch[static_cast<std::size_t>(c - c0)];
            if (!(z < heights[c]))
                continue;
            const double floor_z = std::max(z, band.bottom);
            removed = std::max(removed, static_cast<float>(heights[c] - floor_z));
            lowest = std::min(lowest, static_cast<float>(z - band.bottom));
            heights[c] = static_cast<float>(z);
            owners[c] = s.motion;
        }
    }
    band.marks.note(s.motion, removed, -lowest);
}

int band_count(int rows, int threads)
{
    return std::clamp(rows / 8, std::min(rows, 2 * threads), 512);
}

void sweep_all(const std::vector<Segment>& segments, const Sweeper& sweeper, HeightField& map,
               std::vector<std::int32_t>& owner, double bottom, std::vector<MotionMarks>& marks,
               const Progress& progress)
{
    const int rows = map.rows();
    const int threads = std::max(1, omp_get_max_threads());
    const int bands = band_count(rows, threads);
    const std::size_t motions = marks.front().removed.size();
    marks.assign(static_cast<std::size_t>(threads), MotionMarks(motions));
    std::atomic<int> done{0};
#pragma omp parallel num_threads(threads)
    {
        MotionMarks& mine = marks[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 1)
        for (int b = 0; b < bands; ++b) {
            const int r0 = static_cast<int>(static_cast<long long>(rows) * b / bands);
            const int r1 = static_cast<int>(static_cast<long long>(rows) * (b + 1) / bands);
            BandState state{map, owner, bottom, mine, {}};
            for (const Segment& s : segments)
                sweep_rows(sweeper, s, r0, r1, state);
            const int finished = ++done;
            if (omp_get_thread_num() == 0) // the callback need not be thread-safe
                progress.update("simulate", static_cast<double>(finished) / bands);
        }
    }
    progress.done("simulate");
}

} // namespace

SimResult simulate(const gcode::Program& program, const tool::Cutter& cutter,
                   const StockSpec& stock, const SimOptions& options, const Progress& progress)
{
    check_stock(stock, "stock");
    SimResult result;
    result.stats.time = estimate_time(program, options.time);
    const std::vector<Segment> segments =
        build_segments(program, options.arc_tolerance, result.stats.lowest_z);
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
    std::vector<MotionMarks> marks(1, MotionMarks(program.motions.size()));
    const double bottom = -stock.thickness;
    sweep_all(segments, Sweeper(cutter), result.cut, result.owner, bottom, marks, progress);

    double removed = 0.0;
    for (float& h : result.cut.heights()) {
        h = std::max(h, static_cast<float>(bottom));
        removed += -static_cast<double>(h);
    }
    result.stats.removed_mm3 = (removed - removed_before) * stock.pixel * stock.pixel;
    collect_warnings(program, cutter, MotionMarks::merge(marks), options, result);
    return result;
}

} // namespace basso::sim

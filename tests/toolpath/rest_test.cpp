// Rest finishing against brute force: the rest region is the set where the
// brute-force openings of the earlier and this tool differ by more than
// rest_min, grown by the margin; rest passes stay inside it (plus one cell),
// cover it, and come in nearest-neighbour order.
#include "toolpath_fixtures.hpp"

#include "basso/core/error.hpp"
#include "basso/morph/brute_force.hpp"
#include "basso/toolpath/contour.hpp"
#include "basso/toolpath/links.hpp"
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/raster.hpp"
#include "basso/toolpath/rest.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Rest cells by definition, grown by looking at every pair of cells.
std::vector<unsigned char> brute_region(const HeightField& left, const HeightField& opened,
                                        double min_mm, double margin_mm)
{
    const int rows = left.rows(), cols = left.cols();
    std::vector<unsigned char> rest(left.size()), out(left.size());
    for (std::size_t i = 0; i < rest.size(); ++i)
        rest[i] = double(left.heights()[i]) - double(opened.heights()[i]) > min_mm;
    const double m = margin_mm / left.pixel();
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            for (int rr = 0; rr < rows && !out[left.index(r, c)]; ++rr)
                for (int cc = 0; cc < cols; ++cc)
                    if (rest[left.index(rr, cc)] &&
                        double(rr - r) * (rr - r) + double(cc - c) * (cc - c) <= m * m + 1e-9) {
                        out[left.index(r, c)] = 1;
                        break;
                    }
    return out;
}

/// Smooth hills plus fine noise: detail a large ball cannot reach.
HeightField detailed_relief(int rows, int cols, double pixel, std::uint32_t seed)
{
    HeightField f = test::analytic_relief(rows, cols, pixel);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-0.3f, 0.0f);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            if (c > cols / 2 && r > rows / 3 && (r / 4 + c / 5) % 3 == 0) // one corner only
                f.at(r, c) += u(rng);
    return test::lowered_to_z0(std::move(f));
}

/// Whether (x, y) lies in a region cell or one of its 8 neighbours' region cells.
bool within_one_cell(const RestRegion& region, double x, double y)
{
    const double px = region.pixel();
    for (double dx : {-px, 0.0, px})
        for (double dy : {-px, 0.0, px})
            if (region.inside(x + dx, y + dy))
                return true;
    return false;
}

double segment_distance(double px, double py, const Vec3& a, const Vec3& b)
{
    const double vx = b.x - a.x, vy = b.y - a.y;
    const double len2 = vx * vx + vy * vy;
    const double t =
        len2 > 0 ? std::clamp(((px - a.x) * vx + (py - a.y) * vy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(a.x + t * vx - px, a.y + t * vy - py);
}

/// The rest region of `tool` after a 1.6 mm ball, tolerance 0.01 mm.
RestRegion region_after_big_ball(const HeightField& relief, const tool::Cutter& tool)
{
    RestSettings s;
    s.enabled = true;
    s.from = {tool::Cutter::ball(1.6)};
    return rest_region_for(relief, tool, s, 0.01);
}

/// Grid-line rasters 0.15 mm apart clipped to `region`, tolerance 0.01 mm.
RasterParams rest_raster(const HeightField& relief, const RestRegion& region)
{
    RasterParams r;
    r.stepover_mm = 0.15;
    r.on_grid = true;
    r.profile = profile_params(0.01, relief.pixel());
    r.region = &region;
    return r;
}

} // namespace

TEST_CASE("rest region equals brute-force openings thresholded and grown")
{
    const std::uint32_t seed = GENERATE(1u, 2u, 3u);
    const double margin = GENERATE(0.0, 0.25, 0.6);
    const HeightField relief = detailed_relief(36, 44, 0.1, seed);
    const tool::Cutter big = tool::Cutter::ball(1.6), small = tool::Cutter::ball(0.5);
    const double min_mm = 0.02;
    const HeightField left = morph::brute_force_opening(relief, big);
    const HeightField opened = morph::brute_force_opening(relief, small);
    const auto expected = brute_region(left, opened, min_mm, margin);
    RestSettings s;
    s.enabled = true;
    s.from = {big};
    s.min_mm = min_mm;
    s.margin_mm = margin;
    const RestRegion region = rest_region_for(relief, small, s, 0.01);
    INFO("seed " << seed << " margin " << margin);
    REQUIRE(region.count() > 0);
    REQUIRE(region.count() < relief.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < expected.size(); ++i)
        differ += (region.cells()[i] != 0) != (expected[i] != 0);
    CHECK(differ == 0);
    CHECK(rest_region(left, opened, min_mm, margin).cells() == region.cells());
}

TEST_CASE("rest region: two earlier tools, the lower of their openings")
{
    const HeightField relief = detailed_relief(30, 30, 0.1, 7);
    const tool::Cutter a = tool::Cutter::ball(2.0), b = tool::Cutter::flat(1.0);
    HeightField left = morph::brute_force_opening(relief, a);
    const HeightField ob = morph::brute_force_opening(relief, b);
    for (std::size_t i = 0; i < left.size(); ++i)
        left.heights()[i] = std::min(left.heights()[i], ob.heights()[i]);
    const HeightField low = surface_left_by(relief, {a, b});
    for (std::size_t i = 0; i < left.size(); ++i)
        REQUIRE(low.heights()[i] == Approx(left.heights()[i]).margin(1e-5));
    CHECK_THROWS_AS(surface_left_by(relief, {}), InputError);
    const HeightField opened = morph::brute_force_opening(relief, tool::Cutter::ball(0.4));
    CHECK_THROWS_AS(rest_region(left, opened, -1.0, 0.0), InputError);
    CHECK_THROWS_AS(rest_region(left, opened, 0.02, std::nan("")), InputError);
}

TEST_CASE("RestRegion::grown and clip agree with brute force on random masks")
{
    std::mt19937 rng(11);
    std::bernoulli_distribution coin(0.04);
    const int rows = 25, cols = 31;
    std::vector<unsigned char> cells(static_cast<std::size_t>(rows * cols));
    for (auto& v : cells)
        v = coin(rng);
    const RestRegion base(rows, cols, 0.2, cells);
    HeightField zero(rows, cols, 0.2, 0.0f), one(rows, cols, 0.2, 0.0f);
    for (std::size_t i = 0; i < cells.size(); ++i)
        one.heights()[i] = cells[i] ? 1.0f : 0.0f;
    for (double margin : {0.1, 0.2, 0.35, 0.9})
        CHECK(base.grown(margin).cells() == brute_region(one, zero, 0.5, margin));
    const RestRegion region = base.grown(0.5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 40; ++k) {
        const double a = 2 * 3.141592653589793 * u(rng);
        const double dx = k % 4 == 0 ? 1.0 : std::cos(a), dy = k % 4 == 0 ? 0.0 : std::sin(a);
        // Axis lines on cell-centre rows and on cell edges, other lines anywhere.
        const double ox = u(rng) * 6.2,
                     oy = k % 4 == 0 ? 0.2 * (k / 4) + (k % 8 ? 0.1 : 0.0) : u(rng) * 5.0;
        const auto spans = region.clip(ox, oy, dx, dy, -8.0, 8.0);
        for (double t = -8.0; t <= 8.0; t += 0.0013) {
            bool in_span = false, near_end = false;
            for (const auto& [t0, t1] : spans) {
                in_span = in_span || (t >= t0 && t <= t1);
                near_end = near_end || std::fabs(t - t0) < 1e-5 || std::fabs(t - t1) < 1e-5;
            }
            if (!near_end)
                REQUIRE(in_span == region.inside(ox + t * dx, oy + t * dy));
        }
    }
}

TEST_CASE("rest raster and contour passes stay in the region and cover it")
{
    const HeightField relief = detailed_relief(50, 60, 0.1, 4);
    const tool::Cutter big = tool::Cutter::ball(1.6), small = tool::Cutter::ball(0.5);
    RestSettings s;
    s.enabled = true;
    s.from = {big};
    const double tol = 0.01;
    const RestRegion region = rest_region_for(relief, small, s, tol);
    // The rest cells without the margin, for coverage.
    s.margin_mm = 0.0;
    const RestRegion core = rest_region_for(relief, small, s, tol);
    REQUIRE(core.count() > 20);
    const Boundary boundary(relief, {});
    const DropCutter drop(relief, small);
    const double stepover = 0.15;
    const auto kind = GENERATE(0, 1, 2);
    INFO("kind " << kind);
    std::vector<Pass> passes;
    if (kind < 2) {
        RasterParams r;
        r.stepover_mm = stepover;
        r.angle_deg = kind == 0 ? 0.0 : 30.0;
        r.on_grid = kind == 0;
        r.profile = profile_params(tol, relief.pixel());
        r.region = &region;
        passes = raster_passes(drop, boundary, r);
        // Clipping the whole raster afterwards gives the same pieces' cells.
        r.region = nullptr;
        const auto clipped = clip_passes(raster_passes(drop, boundary, r), region);
        REQUIRE(clipped.size() == passes.size());
    } else {
        ContourParams c;
        c.z_step_mm = 0.08;
        c.tolerance_mm = tol;
        passes = clip_passes(contour_passes(drop, boundary, c), region);
    }
    const std::size_t before = passes.size();
    passes = order_nearest(std::move(passes), kind < 2);
    REQUIRE(passes.size() == before);
    REQUIRE(!passes.empty());
    for (const Pass& pass : passes) {
        REQUIRE(pass.points.size() >= 2);
        for (std::size_t k = 0; k < pass.points.size(); ++k) {
            const Vec3& p = pass.points[k];
            REQUIRE(within_one_cell(region, p.x, p.y));
            if (k > 0) { // and between the points
                const Vec3& q = pass.points[k - 1];
                for (double t = 0.1; t < 1.0; t += 0.1)
                    REQUIRE(within_one_cell(region, q.x + t * (p.x - q.x), q.y + t * (p.y - q.y)));
            }
        }
    }
    if (kind == 2)
        return; // contours cover levels, not the plane
    // Every rest cell is within half a line spacing (and a cell) of a pass.
    const double reach = (kind == 0 ? stepover : stepover) / 2 + relief.pixel();
    for (int r = 0; r < core.rows(); ++r)
        for (int c = 0; c < core.cols(); ++c) {
            if (!core.cell(r, c))
                continue;
            const double x = relief.x_of(c), y = relief.y_of(r);
            double best = 1e9;
            for (const Pass& pass : passes)
                for (std::size_t k = 1; k < pass.points.size(); ++k)
                    best =
                        std::min(best, segment_distance(x, y, pass.points[k - 1], pass.points[k]));
            INFO("cell " << r << " " << c);
            REQUIRE(best <= reach);
        }
}

TEST_CASE("order_nearest takes the nearest remaining pass end each time")
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 50.0);
    std::vector<Pass> passes(300);
    for (auto& p : passes) {
        const double x = u(rng), y = u(rng);
        p.points = {{x, y, 0.0}, {x + u(rng) / 10, y + u(rng) / 25, 0.0}};
    }
    for (bool reversible : {false, true}) {
        const auto ordered = order_nearest(passes, reversible);
        REQUIRE(ordered.size() == passes.size());
        std::vector<char> used(passes.size(), 0);
        auto find = [&](const Pass& p) {
            for (std::size_t k = 0; k < passes.size(); ++k)
                if (!used[k] && ((passes[k].points.front() == p.points.front() &&
                                  passes[k].points.back() == p.points.back()) ||
                                 (reversible && passes[k].points.front() == p.points.back() &&
                                  passes[k].points.back() == p.points.front())))
                    return k;
            return passes.size();
        };
        used[find(ordered[0])] = 1;
        for (std::size_t n = 1; n < ordered.size(); ++n) {
            const Vec3 at = ordered[n - 1].points.back();
            double best = 1e9;
            for (std::size_t k = 0; k < passes.size(); ++k) {
                if (used[k])
                    continue;
                best = std::min(best, std::hypot(passes[k].points.front().x - at.x,
                                                 passes[k].points.front().y - at.y));
                if (reversible)
                    best = std::min(best, std::hypot(passes[k].points.back().x - at.x,
                                                     passes[k].points.back().y - at.y));
            }
            const Vec3 s = ordered[n].points.front();
            REQUIRE(std::hypot(s.x - at.x, s.y - at.y) == Approx(best).margin(1e-12));
            const std::size_t k = find(ordered[n]);
            REQUIRE(k < passes.size());
            used[k] = 1;
        }
    }
}

TEST_CASE("plan_mill rest finishing cuts only the rest region, much less than a full pass")
{
    const HeightField relief = detailed_relief(60, 70, 0.1, 9);
    MillJob job;
    job.finish_tool = tool::Cutter::tapered_ball(0.5, 10.0, 3.175);
    job.stepover_mm = 0.1;
    const MillPlan full = plan_mill(relief, job);
    job.rest.enabled = true;
    job.rest.from = {tool::Cutter::ball(1.6)};
    const MillPlan rest = plan_mill(relief, job);
    CHECK(rest.stats.rest_cells > 0);
    CHECK(rest.stats.rest_cells < relief.size());
    CHECK(rest.stats.cut_length_mm > 0);
    CHECK(rest.stats.cut_length_mm < 0.8 * full.stats.cut_length_mm);
    // Nothing left: an empty operation, not an error.
    job.rest.from = {job.finish_tool};
    const MillPlan none = plan_mill(relief, job);
    CHECK(none.stats.rest_cells == 0);
    CHECK(none.stats.cut_length_mm == 0);
    // Settings.
    job.rest.from.clear();
    CHECK_THROWS_AS(plan_mill(relief, job), InputError);
    job.rest.from = {tool::Cutter::ball(1.6)};
    job.rough_tool = tool::Cutter::flat(2.0);
    CHECK_THROWS_AS(validate_mill_job(job), InputError);
    job.rough_tool.reset();
    job.rest.min_mm = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(validate_mill_job(job), InputError);
}

TEST_CASE("a straight link is allowed only where it stays on or above the drop-cutter")
{
    const HeightField relief = detailed_relief(40, 40, 0.1, 5);
    const DropCutter drop(relief, tool::Cutter::tapered_ball(0.5, 10.0, 3.175));
    LinkParams p;
    p.direct_max_mm = 1.0;
    p.below_mm = 0.0007;
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(0.5, 3.5), d(-0.4, 0.4);
    int allowed = 0, refused = 0;
    for (int k = 0; k < 400; ++k) {
        const double ax = u(rng), ay = u(rng), bx = ax + d(rng), by = ay + d(rng);
        // Ends on the surface (as pass ends are), lifted a little like raster points.
        const Vec3 a{ax, ay, drop.at(ax, ay) + 0.0025}, b{bx, by, drop.at(bx, by) + 0.0025};
        if (!can_link_direct(drop, a, b, p)) {
            ++refused;
            continue;
        }
        ++allowed;
        for (double t = 0; t <= 1.0; t += 0.002) {
            const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
            REQUIRE(a.z + t * (b.z - a.z) >= drop.at(x, y) - p.below_mm - 1e-9);
        }
    }
    INFO(allowed << " allowed, " << refused << " refused");
    CHECK(allowed > 20);
    CHECK(refused > 20);
    p.direct_max_mm = 0.1; // longer links never go straight
    CHECK(!can_link_direct(drop, {1, 1, 0}, {1.5, 1, 0}, p));
}

TEST_CASE("split_by_runs sends each region piece to the axis with fewer runs")
{
    const int rows = 30, cols = 40;
    std::vector<unsigned char> cells(static_cast<std::size_t>(rows * cols), 0);
    for (int c = 2; c < 30; ++c) // a bar along X, 2 cells high
        for (int r = 3; r < 5; ++r)
            cells[static_cast<std::size_t>(r * cols + c)] = 1;
    for (int r = 10; r < 28; ++r) // a bar along Y, 3 cells wide
        for (int c = 33; c < 36; ++c)
            cells[static_cast<std::size_t>(r * cols + c)] = 1;
    const RestRegion region(rows, cols, 0.2, cells);
    const RestSplit split = split_by_runs(region);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            REQUIRE(!(split.along_rows.cell(r, c) && split.along_cols.cell(r, c)));
            REQUIRE((split.along_rows.cell(r, c) || split.along_cols.cell(r, c)) ==
                    region.cell(r, c));
        }
    CHECK(split.along_rows.cell(3, 10));
    CHECK(split.along_cols.cell(20, 34));
}

TEST_CASE("bridge_gaps joins the rest pieces of a line over short gaps on the drop-cutter")
{
    const HeightField relief = detailed_relief(50, 60, 0.1, 4);
    const tool::Cutter small = tool::Cutter::ball(0.5);
    const RestRegion region = region_after_big_ball(relief, small);
    const DropCutter drop(relief, small);
    const RasterParams r = rest_raster(relief, region);
    const std::vector<Pass> pieces = raster_passes(drop, Boundary(relief, {}), r);
    const std::vector<Pass> joined = bridge_gaps(pieces, drop, 1.0, r.profile);
    REQUIRE(joined.size() < pieces.size());
    std::size_t points = 0, kept = 0;
    for (const Pass& p : pieces)
        points += p.points.size();
    for (const Pass& p : joined) {
        kept += p.points.size();
        const double y = p.points.front().y;
        for (const Vec3& q : p.points) { // one line, never below the drop-cutter
            REQUIRE(q.y == Approx(y).margin(1e-9));
            REQUIRE(q.z >= drop.at(q.x, q.y) - 1e-9); // above it only at a jump
        }
        for (std::size_t k = 1; k < p.points.size(); ++k) // no gap longer than 1 mm left out
            REQUIRE(std::fabs(p.points[k].x - p.points[k - 1].x) <= 1.0 + 1e-9);
    }
    CHECK(kept >= points);
}

TEST_CASE("close_gaps fills the gaps of a row or column up to the length given")
{
    const int rows = 3, cols = 12;
    // Row 1: cells 1, 3 (gap 1), 7 (gap 3), 11 (gap 3); column 0 empty.
    std::vector<unsigned char> cells(static_cast<std::size_t>(rows * cols), 0);
    for (int c : {1, 3, 7, 11})
        cells[static_cast<std::size_t>(cols + c)] = 1;
    const RestRegion region(rows, cols, 0.5, cells);
    const RestRegion one = close_gaps(region, true, 0.5), three = close_gaps(region, true, 1.5);
    for (int c = 0; c < cols; ++c) {
        INFO("col " << c);
        CHECK(one.cell(1, c) == (c == 1 || c == 2 || c == 3 || c == 7 || c == 11));
        CHECK(three.cell(1, c) == (c >= 1));
        CHECK(!three.cell(0, c));
    }
    // Along columns nothing joins: every column holds one cell at most.
    CHECK(close_gaps(region, false, 10.0).cells() == region.cells());
}

TEST_CASE("join_on_surface goes on between close rest pieces on the drop-cutter")
{
    const HeightField relief = detailed_relief(50, 60, 0.1, GENERATE(4u, 11u));
    const tool::Cutter small = tool::Cutter::ball(0.5);
    const RestRegion region = region_after_big_ball(relief, small);
    const DropCutter drop(relief, small);
    const RasterParams r = rest_raster(relief, region);
    const std::vector<Pass> pieces =
        order_nearest(raster_passes(drop, Boundary(relief, {}), r), true);
    // Each piece as straight moves through its points (no fit).
    std::vector<FittedPass> fitted;
    std::size_t moves = 0;
    for (const Pass& p : pieces) {
        FittedPass f{p.points.front(), {}};
        for (std::size_t k = 1; k < p.points.size(); ++k)
            f.moves.push_back(Line{p.points[k]});
        moves += f.moves.size();
        fitted.push_back(std::move(f));
    }
    const double max_mm = 0.6, lift = 0.002;
    const std::vector<FittedPass> joined = join_on_surface(fitted, drop, max_mm, r.profile, lift);
    REQUIRE(joined.size() < fitted.size());
    // Brute force: the ball's tip over every cell centre within its radius.
    const double radius = small.radius();
    const auto brute = [&](double x, double y) {
        double z = -1e9;
        for (int row = 0; row < relief.rows(); ++row)
            for (int c = 0; c < relief.cols(); ++c) {
                const double d = std::hypot(relief.x_of(c) - x, relief.y_of(row) - y);
                if (d <= radius)
                    z = std::max(z,
                                 relief.at(row, c) + std::sqrt(radius * radius - d * d) - radius);
            }
        return z;
    };
    std::size_t kept = 0;
    for (std::size_t k = 0; k < joined.size(); ++k) {
        kept += joined[k].moves.size();
        if (k + 1 < joined.size()) { // what is left unjoined is farther than max_mm
            const Vec3 a = joined[k].end(), b = joined[k + 1].start;
            CHECK(std::hypot(b.x - a.x, b.y - a.y) > max_mm);
        }
        // Never below the drop-cutter beyond the profile's own chord budget.
        test::sample_pass(joined[k], 0.05, [&](const Vec3& p) {
            REQUIRE(p.z >= brute(p.x, p.y) - r.profile.below_mm - 1e-9);
        });
    }
    CHECK(kept >= moves); // every piece's moves are still there
    std::size_t k = 0;    // and in order: the first piece's moves open the first joined pass
    for (const Move& m : fitted.front().moves)
        CHECK(std::get<Line>(m).end == std::get<Line>(joined.front().moves[k++]).end);
}

// Scallop height -> flat-ground stepover against brute force: the cusp of two
// tool profiles s apart, sampled finely across the cuts, for random heights
// and every shape that leaves a scallop.
#include "basso/core/error.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/toolpath/plan.hpp"
#include "basso/toolpath/scallop.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Highest point of what two cuts s apart leave, sampled across them.
double brute_cusp(const tool::Cutter& c, double s)
{
    double top = 0.0;
    const int n = 4000;
    for (int k = 0; k <= n; ++k) {
        const double x = s * k / n;
        top = std::max(top, std::min(c.height_at(x), c.height_at(s - x)));
    }
    return top;
}

/// The largest s <= diameter with brute_cusp(s) <= h, by bisection.
double brute_stepover(const tool::Cutter& c, double h)
{
    double lo = 0.0, hi = c.diameter();
    if (brute_cusp(c, hi) <= h)
        return hi;
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (brute_cusp(c, mid) <= h ? lo : hi) = mid;
    }
    return lo;
}

} // namespace

TEST_CASE("stepover_for_scallop matches the brute-force cusp of two cuts", "[scallop]")
{
    const std::vector<tool::Cutter> cutters = {
        tool::Cutter::ball(3.175),          tool::Cutter::ball(6.0),
        tool::Cutter::bull(6.0, 1.0),       tool::Cutter::vbit(6.0, 60.0),
        tool::Cutter::vbit(6.0, 90.0, 0.5), tool::Cutter::tapered_ball(0.5, 10.0, 3.175),
    };
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> log_h(-4.0, 0.3); // 0.0001 .. 2 mm
    for (const auto& c : cutters) {
        for (int trial = 0; trial < 20; ++trial) {
            const double h = std::pow(10.0, log_h(rng));
            const double s = stepover_for_scallop(c, h);
            INFO(c.describe() << " h " << h << " s " << s);
            REQUIRE(s > 0.0);
            REQUIRE(s <= c.diameter());
            // The cusp it leaves is within h, and no wider spacing keeps it.
            CHECK(brute_cusp(c, s) <= h * (1.0 + 1e-9) + 1e-12);
            CHECK(s == Approx(brute_stepover(c, h)).epsilon(2e-3).margin(1e-6));
            if (s < c.diameter())
                CHECK(scallop_for_stepover(c, s) == Approx(h).epsilon(1e-9));
        }
    }
    // Ball in closed form.
    const auto ball = tool::Cutter::ball(6.0);
    CHECK(stepover_for_scallop(ball, 0.01) == Approx(2.0 * std::sqrt(2 * 3.0 * 0.01 - 1e-4)));
    // Bull: the flat plus the corner's chord.
    const auto bull = tool::Cutter::bull(6.0, 1.0);
    CHECK(stepover_for_scallop(bull, 0.01) == Approx(2.0 * (2.0 + std::sqrt(2 * 0.01 - 1e-4))));
}

TEST_CASE("stepover_for_scallop rejects a flat end mill and non-positive heights", "[scallop]")
{
    CHECK_THROWS_AS(stepover_for_scallop(tool::Cutter::flat(6.0), 0.01), InputError);
    CHECK_THROWS_AS(stepover_for_scallop(tool::Cutter::ball(6.0), 0.0), InputError);
    CHECK_THROWS_AS(stepover_for_scallop(tool::Cutter::ball(6.0), -0.1), InputError);
    CHECK_THROWS_AS(stepover_for_scallop(tool::Cutter::ball(6.0), std::nan("")), InputError);
    try {
        stepover_for_scallop(tool::Cutter::flat(6.0), 0.01);
    } catch (const InputError& e) {
        CHECK(e.source() == "scallop");
    }
}

TEST_CASE("steep_cells marks where the along-surface spacing's cusp exceeds the allowance",
          "[scallop]")
{
    // Seeded random relief: a few random bumps; brute force: the slope and
    // the curvature across the lines by differences along the grid axis
    // (rasters along X or Y), the cusp by sampling the two profiles.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 24;
    const double px = 0.25;
    HeightField f(n, n, px, 0.0f);
    for (int k = 0; k < 4; ++k) {
        const double cx = u(rng) * n, cy = u(rng) * n, s = 2 + 4 * u(rng), h = 3 * u(rng);
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c)
                f.at(r, c) += static_cast<float>(
                    h * std::exp(-((c - cx) * (c - cx) + (r - cy) * (r - cy)) / (s * s)));
    }
    const std::vector<tool::Cutter> cutters = {
        tool::Cutter::ball(3.0), tool::Cutter::bull(4.0, 1.0), tool::Cutter::vbit(6.0, 90.0),
        tool::Cutter::tapered_ball(0.5, 10.0, 3.175)};
    for (const auto& c : cutters)
        for (const double angle : {0.0, 90.0}) {
            const double h = 0.01;
            const double s = stepover_for_scallop(c, h);
            const auto steep = steep_cells(f, c, s, 2 * h, angle);
            std::size_t marked = 0;
            for (int r = 0; r < n; ++r)
                for (int col = 0; col < n; ++col) {
                    double g = 0.0;
                    if (angle == 0.0) { // lines along X: across is +Y = up the rows
                        const int r0 = std::max(0, r - 1), r1 = std::min(n - 1, r + 1);
                        g = (double(f.at(r0, col)) - double(f.at(r1, col))) / ((r1 - r0) * px);
                    } else { // lines along Y: across is -X
                        const int c0 = std::max(0, col - 1), c1 = std::min(n - 1, col + 1);
                        g = -(double(f.at(r, c1)) - double(f.at(r, c0))) / ((c1 - c0) * px);
                    }
                    const double stretch = std::sqrt(1 + g * g);
                    const double along = s * stretch;
                    // Concave across the lines: the cusp grows by 1 + R k.
                    double bend = 1.0;
                    if (r > 0 && col > 0 && r < n - 1 && col < n - 1) {
                        const double z2 = angle == 0.0
                                              ? double(f.at(r - 1, col)) + double(f.at(r + 1, col))
                                              : double(f.at(r, col - 1)) + double(f.at(r, col + 1));
                        const double znn = (z2 - 2 * double(f.at(r, col))) / (px * px);
                        const double tip =
                            c.shape() == tool::Shape::tapered_ball ? c.tip_radius() : c.radius();
                        bend = std::max(0.0, 1 + tip * znn / (stretch * stretch * stretch));
                    }
                    const bool brute =
                        along > c.diameter() || brute_cusp(c, along) * stretch * bend > 2 * h;
                    INFO(c.describe()
                         << " angle " << angle << " cell " << r << "," << col << " g " << g);
                    CHECK(bool(steep[f.index(r, col)]) == brute);
                    marked += brute;
                }
            CHECK(marked > 0);        // the bumps are steep somewhere
            CHECK(marked < f.size()); // and flat elsewhere
        }
    // A plane sloping along the lines only is never steep.
    HeightField ramp(8, 8, 0.5, 0.0f);
    for (int r = 0; r < 8; ++r)
        for (int col = 0; col < 8; ++col)
            ramp.at(r, col) = static_cast<float>(col);
    const auto ball = tool::Cutter::ball(3.0);
    const double s = stepover_for_scallop(ball, 0.01);
    for (const unsigned char v : steep_cells(ramp, ball, s, 0.011, 0.0))
        CHECK(v == 0);
    for (const unsigned char v : steep_cells(ramp, ball, s, 0.011, 90.0))
        CHECK(v == 1);
}

TEST_CASE("plan_mill with a scallop adds a cross pass on ground steep across the lines only",
          "[scallop]")
{
    // Two ramps: one rising across the X raster (north-south), one along it.
    const int n = 40;
    const double px = 0.25;
    HeightField across(n, n, px, 0.0f), along(n, n, px, 0.0f);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            across.at(r, c) = static_cast<float>(-1.2 * px * r);
            along.at(r, c) = static_cast<float>(-1.2 * px * c);
        }
    MillJob job;
    job.finish_tool = tool::Cutter::ball(2.0);
    job.scallop_mm = 0.01;
    job.stepover_mm = stepover_for_scallop(job.finish_tool, job.scallop_mm);
    const MillPlan flat = plan_mill(along, job);
    const MillPlan steep = plan_mill(across, job);
    // The CL follows the ramp inside (slope 1.2 across: a cusp of about 3.8 h >
    // h + tolerance); near the stock edges the CL flattens over the rim.
    CHECK(steep.stats.steep_cells > across.size() / 2);
    CHECK(steep.stats.passes > flat.stats.passes);
    CHECK(flat.stats.steep_cells < along.size() / 4);
    CHECK(steep.stats.cut_length_mm > 1.5 * flat.stats.cut_length_mm);
}

TEST_CASE("the scallop cross pass runs within half a line spacing of every steep cell", "[scallop]")
{
    // Random bumps: steep cells in patches of every shape. Brute force: for
    // each steep cell (steep_cells at the plan's spacing), some cross-pass
    // move along Y crosses the cell centre's Y within spacing / 2 of its X,
    // so the cross lines on both sides of it are there (scallop_margin_mm).
    std::mt19937 rng(GENERATE(1u, 2u, 3u));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 48;
    const double px = 0.25;
    HeightField relief(n, n, px, 0.0f);
    for (int k = 0; k < 6; ++k) {
        const double bx = u(rng) * n * px, by = u(rng) * n * px, br = 1.0 + 2.0 * u(rng);
        const double bh = 0.5 + 1.5 * u(rng);
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c) {
                const double d = std::hypot(relief.x_of(c) - bx, relief.y_of(r) - by) / br;
                relief.at(r, c) += static_cast<float>(bh * std::exp(-d * d));
            }
    }
    float top = 0.0f;
    for (float v : relief.heights())
        top = std::max(top, v);
    for (float& v : relief.heights())
        v -= top;
    MillJob job;
    job.finish_tool = tool::Cutter::ball(2.0);
    job.scallop_mm = 0.01;
    job.stepover_mm = stepover_for_scallop(job.finish_tool, job.scallop_mm);
    const MillPlan plan = plan_mill(relief, job);
    const double s = plan.stats.line_spacing_mm;
    REQUIRE(s > 0);
    const std::vector<unsigned char> steep =
        steep_cells(morph::cl_surface(relief, job.finish_tool), job.finish_tool, s,
                    job.scallop_mm + job.tolerance_mm, 0.0);
    // Feed moves along Y: lines, and arcs in the YZ plane (X constant).
    struct Run {
        double x, y0, y1;
    };
    std::vector<Run> runs;
    for (const Operation& op : plan.program.operations) {
        Vec3 at{0, 0, 0};
        for (const Move& m : op.path.moves) {
            const Vec3* end = motion_end(m);
            if (!end)
                continue;
            const bool feed =
                std::holds_alternative<Line>(m) ||
                (std::holds_alternative<Arc>(m) && std::get<Arc>(m).plane == Plane::yz);
            if (feed && std::fabs(end->x - at.x) < 1e-9 && std::fabs(end->y - at.y) > 1e-9)
                runs.push_back({at.x, std::min(at.y, end->y), std::max(at.y, end->y)});
            at = *end;
        }
    }
    std::size_t steep_inside = 0, missed = 0;
    const int edge = static_cast<int>(std::ceil(job.finish_tool.radius() / px));
    for (int r = edge; r < n - edge; ++r)
        for (int c = edge; c < n - edge; ++c) {
            if (!steep[relief.index(r, c)])
                continue;
            ++steep_inside;
            const double x = relief.x_of(c), y = relief.y_of(r);
            const bool near = std::any_of(runs.begin(), runs.end(), [&](const Run& run) {
                return std::fabs(run.x - x) <= 0.5 * s + 1e-9 && run.y0 <= y + 1e-9 &&
                       y - 1e-9 <= run.y1;
            });
            missed += near ? 0 : 1;
        }
    INFO(steep_inside << " steep cells, spacing " << s);
    CHECK(steep_inside > 0);
    CHECK(missed == 0);
}

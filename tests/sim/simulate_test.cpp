#include "basso/sim/simulate.hpp"

#include "basso/core/error.hpp"

#include "sim_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <omp.h>

using namespace basso;
using namespace basso::sim;

using basso::test::stock_spec;

namespace {

SimResult run(const std::string& text, const tool::Cutter& cutter, const StockSpec& s)
{
    return simulate(gcode::parse_program(text, "test.nc"), cutter, s);
}

bool has_warning(const SimResult& r, WarningKind kind, int line)
{
    for (const SimWarning& w : r.warnings)
        if (w.kind == kind && w.line == line)
            return true;
    return false;
}

} // namespace

TEST_CASE("stock sizes parse and give whole cells")
{
    const StockSpec s = parse_stock_size("80x54.5x10", "--stock");
    CHECK(s.width == 80);
    CHECK(s.height == 54.5);
    CHECK(s.thickness == 10);
    StockSpec g = s;
    g.pixel = 0.125;
    CHECK(g.cols() == 640);
    CHECK(g.rows() == 436);
    CHECK_THROWS_AS(parse_stock_size("80x54", "--stock"), InputError);
    CHECK_THROWS_AS(parse_stock_size("80x-1x3", "--stock"), InputError);
    CHECK_THROWS_AS(parse_stock_size("80x1x3x4", "--stock"), InputError);
}

TEST_CASE("a flat end mill cuts a groove of exact depth and width")
{
    const SimResult r = run("G0 Z1\nS1000 M3\nG0 X2 Y5\nG1 Z-1 F100\nG1 X8\nG0 Z5\n",
                            tool::Cutter::flat(2.0), stock_spec(10, 10, 5, 0.1));
    const HeightField& h = r.cut;
    // Cell centres at Y = (rows - r - 0.5) * 0.1: row 50 is Y 4.95, inside the groove.
    CHECK(h.at(50, 50) == Approx(-1));
    CHECK(h.at(50, 5) == 0.0f);        // X 0.55: outside (the groove starts at X 1)
    CHECK(h.at(50, 15) == Approx(-1)); // X 1.55
    CHECK(h.at(38, 50) == 0.0f);       // Y 6.15
    // Volume: a 6 x 2 rectangle plus two half disks of radius 1, 1 mm deep.
    CHECK(r.stats.removed_mm3 == Approx(12 + std::numbers::pi).epsilon(0.02));
    CHECK(r.stats.lowest_z == Approx(-1));
    CHECK(r.warnings.empty());
}

TEST_CASE("an arc cut equals a brute-force sweep of the exact arc within 1 um")
{
    const tool::Cutter ball = tool::Cutter::ball(3.0);
    const std::string program = "G0 X8 Y4 Z1\nM3 S10000\nG1 Z-0.5 F500\n"
                                "G3 X4 Y8 Z-1.5 I-4 J0\nG2 X2 Y4 R3\n";
    const SimResult r = run(program, ball, stock_spec(12, 12, 5, 0.1));
    const gcode::Program p = gcode::parse_program(program, "t");
    const HeightField& h = r.cut;
    double worst = 0.0, vertical_flat = 0.0;
    for (int row = 1; row + 1 < h.rows(); row += 3)
        for (int col = 1; col + 1 < h.cols(); col += 3) {
            const double qx = h.x_of(col), qy = h.y_of(row);
            double best = 0.0;
            for (const gcode::Motion& m : p.motions) {
                if (m.kind == gcode::MotionKind::rapid)
                    continue;
                // Dense samples of the exact path (arcs at 1e-5 mm chords).
                const auto pts = gcode::linearize(m, 1e-6);
                Vec3 a = m.start;
                for (const auto& b : pts) {
                    for (int k = 0; k <= 4; ++k) {
                        const double t = k / 4.0;
                        const double x = a.x + (b.x - a.x) * t, y = a.y + (b.y - a.y) * t;
                        const double d = std::hypot(qx - x, qy - y);
                        if (d <= ball.radius())
                            best = std::min(best, a.z + (b.z - a.z) * t + ball.height_at(d));
                    }
                    a = b;
                }
            }
            // Chords of 1 um in XY move steep walls further in Z: measure the
            // error across the surface (vertical error over sqrt(1 + slope^2)).
            const double gx = (h.at(row, col + 1) - h.at(row, col - 1)) / (2 * h.pixel());
            const double gy = (h.at(row + 1, col) - h.at(row - 1, col)) / (2 * h.pixel());
            const double across =
                std::abs(best - h.at(row, col)) / std::sqrt(1 + gx * gx + gy * gy);
            worst = std::max(worst, across);
            vertical_flat = std::max(
                vertical_flat, std::hypot(gx, gy) < 1.0 ? std::abs(best - h.at(row, col)) : 0.0);
        }
    CHECK(worst <= 1e-3);
    CHECK(vertical_flat <= 1e-3); // where the surface is not steep, 1 um in Z too
}

TEST_CASE("warnings: rapid through material, spindle off, below the stock bottom")
{
    const SimResult r = run("G0 X5 Y5 Z-1\nG0 X7\nM3 S1000\nG1 Z-3 F100\nM5\nG1 X3\nM3\n"
                            "G1 Z-6\nG0 Z5\nG0 X1\nG0 Z-0.5\n",
                            tool::Cutter::flat(2.0), stock_spec(10, 10, 5, 0.1));
    CHECK(has_warning(r, WarningKind::rapid_cut, 1));
    CHECK(has_warning(r, WarningKind::rapid_cut, 2));
    CHECK(has_warning(r, WarningKind::spindle_off, 6));
    CHECK(has_warning(r, WarningKind::below_stock, 8));
    CHECK(has_warning(r, WarningKind::rapid_cut, 11));
    CHECK_FALSE(has_warning(r, WarningKind::rapid_cut, 9)); // retracting in its own groove
    CHECK_FALSE(has_warning(r, WarningKind::spindle_off, 4));
    CHECK(r.cut.foreground_range().min == Approx(-5)); // the cut stops at the bottom
}

TEST_CASE("the result does not depend on the number of threads")
{
    std::string program = "G0 Z1\nM3 S1000\nG0 X0 Y0\nG1 Z-1 F1000\n";
    for (int i = 0; i < 40; ++i)
        program += "G1 X" + std::to_string(1 + (i * 37) % 19) + " Y" +
                   std::to_string((i * 53) % 17) + " Z" + std::to_string(-0.1 * (i % 9)) + "\n";
    const gcode::Program p = gcode::parse_program(program, "t");
    const tool::Cutter cutter = tool::Cutter::ball(3.0);
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const SimResult one = simulate(p, cutter, stock_spec(20, 18, 5, 0.2));
    omp_set_num_threads(std::max(2, threads));
    const SimResult two = simulate(p, cutter, stock_spec(20, 18, 5, 0.2));
    omp_set_num_threads(threads);
    CHECK(one.cut.heights() == two.cut.heights());
    CHECK(one.owner == two.owner);
}

TEST_CASE("time estimates: feed rate, rapids, dwells, acceleration")
{
    const gcode::Program p = gcode::parse_program("G1 X100 F600\nG4 P2\nG0 X0\nG1 Y10 F60\n", "t");
    TimeOptions options;
    options.rapid_mm_min = 6000;
    options.acceleration_mm_s2 = 1e9;
    TimeEstimate t = estimate_time(p, options);
    CHECK(t.feed_s == Approx(10 + 10));
    CHECK(t.rapid_s == Approx(1));
    CHECK(t.dwell_s == 2);
    CHECK(t.total_s == Approx(23));
    CHECK(t.accelerated_s == Approx(23).epsilon(1e-3));
    CHECK(t.feed_mm == Approx(110));
    options.acceleration_mm_s2 = 100; // 10 mm/s from rest takes 0.1 s over 0.5 mm
    t = estimate_time(p, options);
    CHECK(t.accelerated_s > t.total_s);
    CHECK(t.accelerated_s < t.total_s + 3);
    options.acceleration_mm_s2 = 0;
    CHECK_THROWS_AS(estimate_time(p, options), InputError);
}

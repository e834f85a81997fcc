// A chain of segments sweeps only the cells its neighbours do not already cut
// as low (Sweeper::needed_row): the surface must be the one every segment's
// whole footprint gives (SimOptions::whole_footprints), cell by cell.
#include "basso/sim/simulate.hpp"
#include "basso/sim/sweep.hpp"

#include "sim_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace basso;
using namespace basso::sim;

using basso::test::stock_spec;

namespace {

std::vector<tool::Cutter> all_cutters()
{
    return {tool::Cutter::flat(2.0),
            tool::Cutter::ball(3.0),
            tool::Cutter::bull(3.0, 0.5),
            tool::Cutter::vbit(3.0, 60.0),
            tool::Cutter::vbit(3.0, 90.0, 0.4),
            tool::Cutter::tapered_ball(0.5, 5.0, 3.175),
            tool::Cutter::tapered_ball(1.0, 20.0, 3.0)};
}

std::string fmt(const char* format, double a, double b, double c)
{
    char line[128];
    std::snprintf(line, sizeof line, format, a, b, c);
    return line;
}

// A random program on a 12 x 10 mm stock: polylines of short and long G1
// moves (level, sloped, steep, repeated points, plunges), arcs, rapids between
// them and sometimes through the material, a part with the spindle off.
std::string random_program(std::mt19937& rng)
{
    std::uniform_real_distribution<double> ux(1.0, 11.0), uy(1.0, 9.0), uz(-2.5, 0.2),
        unit(0.0, 1.0), angle(0.0, 6.283185307179586);
    std::string text = "G21 G90 G17\nG0 Z3\nM3 S10000\nF1000\n";
    double x = ux(rng), y = uy(rng), z = uz(rng);
    text += fmt("G0 X%.4f Y%.4f Z3\n", x, y, 0) + fmt("G1 Z%.4f\n", z, 0, 0);
    const int polylines = 6;
    for (int p = 0; p < polylines; ++p) {
        const int moves = 20 + static_cast<int>(unit(rng) * 60);
        double heading = angle(rng);
        const bool along_axis = unit(rng) < 0.5;
        if (along_axis) // a raster line
            heading = std::round(heading / 1.5707963267948966) * 1.5707963267948966;
        for (int i = 0; i < moves; ++i) {
            const double u = unit(rng);
            const double step = u < 0.6 ? 0.02 + 0.1 * unit(rng) : 0.2 + 1.5 * unit(rng);
            const double dir = along_axis ? heading : heading + 0.6 * (unit(rng) - 0.5);
            double nx = x + step * std::cos(dir), ny = y + step * std::sin(dir);
            if (nx < 0.5 || nx > 11.5 || ny < 0.5 || ny > 9.5) { // turn back
                heading += 3.141592653589793;
                nx = x - step * std::cos(dir);
                ny = y - step * std::sin(dir);
            }
            double nz = z;
            const double kind = unit(rng);
            if (kind < 0.25) {
                // level
            } else if (kind < 0.85) {
                nz = std::clamp(z + (unit(rng) - 0.5) * 1.2 * step, -2.5, 0.3);
            } else if (kind < 0.9) {
                nz = std::clamp(z + (unit(rng) - 0.5) * 6.0 * step, -2.5, 0.3); // steep
            } else if (kind < 0.94) {
                nx = x; // plunge or lift
                ny = y;
                nz = uz(rng);
            } else if (kind < 0.96) {
                nx = x; // the same point again
                ny = y;
            } else if (step > 0.05) {
                // an arc to the next point, through a centre to the side
                const double cx = (x + nx) / 2 - (ny - y) * 0.8, cy = (y + ny) / 2 + (nx - x) * 0.8;
                text += fmt(unit(rng) < 0.5 ? "G2 X%.4f Y%.4f Z%.4f" : "G3 X%.4f Y%.4f Z%.4f", nx,
                            ny, nz) +
                        fmt(" I%.4f J%.4f\n", cx - x, cy - y, 0);
                x = nx;
                y = ny;
                continue;
            }
            text += fmt("G1 X%.4f Y%.4f Z%.4f\n", nx, ny, nz);
            x = nx;
            y = ny;
            z = nz;
        }
        const double r = unit(rng);
        if (r < 0.3) { // retract, move, plunge
            x = ux(rng);
            y = uy(rng);
            z = uz(rng);
            text += "G0 Z3\n" + fmt("G0 X%.4f Y%.4f\n", x, y, 0) + fmt("G1 Z%.4f\n", z, 0, 0);
        } else if (r < 0.45) { // a rapid through the material, then on cutting
            x = ux(rng);
            y = uy(rng);
            text += fmt("G0 X%.4f Y%.4f Z%.4f\n", x, y, z);
        } else if (r < 0.55) { // the spindle stops and the tool keeps going
            text += p % 2 ? "M5\n" : "M3\n";
        }
    }
    text += "G0 Z3\nM5\nM30\n";
    return text;
}

/// A random chained pair of segments (short and long, level, sloped and
/// steep, along the axes and not, corners and straight on, the second a
/// plunge now and then), each end shared or not: the chains the simulator
/// links. `short_max` and `long_min` (mm) set the two kinds of length.
struct ChainedPair {
    Segment s, t;
    Sweeper::Frame f, n;
    Sweeper::Links links;
};

ChainedPair random_pair(std::mt19937& rng, const Sweeper& sweeper, double short_max,
                        double long_min)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0), signed_unit(-1.0, 1.0);
    auto random_step = [&](double x, double y, double z, double heading) {
        const double length =
            unit(rng) < 0.5 ? 0.01 + short_max * unit(rng) : long_min + 3.0 * unit(rng);
        const double slope = unit(rng) < 0.3 ? 0.0 : 2.0 * signed_unit(rng) * unit(rng);
        return Segment{x,
                       y,
                       z,
                       x + length * std::cos(heading),
                       y + length * std::sin(heading),
                       z + slope * length,
                       0};
    };
    ChainedPair p;
    double heading = 6.283185307179586 * unit(rng);
    if (unit(rng) < 0.5)
        heading = std::round(heading / 1.5707963267948966) * 1.5707963267948966;
    p.s = random_step(unit(rng), unit(rng), 0.0, heading);
    const double turn = unit(rng) < 0.4 ? 0.0 : signed_unit(rng) * 3.0;
    p.t = random_step(p.s.x1, p.s.y1, p.s.z1, heading + turn);
    if (unit(rng) < 0.1) { // a plunge next
        p.t.x1 = p.t.x0;
        p.t.y1 = p.t.y0;
    }
    p.f = sweeper.prepare(p.s);
    p.n = sweeper.prepare(p.t);
    p.links.start_shared = unit(rng) < 0.7;
    p.links.end_shared = unit(rng) < 0.7;
    return p;
}

} // namespace

TEST_CASE("a chain sweeps the same surface as every segment's whole footprint", "[chain]")
{
    std::mt19937 rng(2026);
    const StockSpec stock = stock_spec(12, 10, 2, 0.05);
    int program_number = 0;
    for (const tool::Cutter& cutter : all_cutters()) {
        for (int trial = 0; trial < 4; ++trial, ++program_number) {
            const std::string text = random_program(rng);
            INFO(cutter.describe() << ", program " << program_number << ":\n" << text);
            const gcode::Program program = gcode::parse_program(text, "random.nc");
            test::check_same_as_whole_footprints(program, cutter, stock);
        }
    }
}

TEST_CASE("max_offset bounds the offset of the lowest point, every cutter shape", "[chain]")
{
    // A level cell row across a sloped segment: the lowest cut at each cell is
    // at most max_offset away from the cell's foot on the segment.
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> slope(-3.0, 3.0), unit(0.0, 1.0);
    for (const tool::Cutter& cutter : all_cutters()) {
        INFO(cutter.describe());
        const Sweeper sweeper(cutter);
        const double r = cutter.radius();
        for (int trial = 0; trial < 60; ++trial) {
            const double m = trial % 10 == 0 ? 0.0 : slope(rng);
            // A long segment along X from x = -20 to 20, rising by m per mm.
            const Segment s{-20, 0, -20 * m, 20, 0, 20 * m, 0};
            const Sweeper::Frame f = Sweeper::frame(s);
            const double bound = sweeper.max_offset(m);
            CHECK(bound <= r);
            const double v = r * unit(rng);
            // The sweep at (0, v) against the tool standing at every x nearby.
            const double z = sweeper.lowest_tip(f, 0.0, v);
            double best = std::numeric_limits<double>::infinity(), best_x = 0;
            for (int i = -4000; i <= 4000; ++i) {
                const double x = r * i / 4000.0;
                const double d = std::hypot(x, v);
                if (d > r)
                    continue;
                const double zi = m * x + cutter.height_at(d);
                if (zi < best) {
                    best = zi;
                    best_x = x;
                }
            }
            CHECK(z <= best + 1e-9);
            // Off a level move the bracket has a single minimum (but for a
            // cone exactly as steep as the move).
            if (m != 0.0)
                CHECK(std::abs(best_x) <= bound + 2.0 * r / 4000.0);
        }
    }
}

TEST_CASE("needed_rows holds every line on which needed_row finds cells", "[chain]")
{
    // Random chained pairs (short and long, level, sloped and steep, along the
    // axes and not, corners and straight on): needed_row is false on every
    // line outside needed_rows, scanned finely across the footprint.
    std::mt19937 rng(4242);
    for (const tool::Cutter& cutter : all_cutters()) {
        INFO(cutter.describe());
        const Sweeper sweeper(cutter);
        const double r = cutter.radius();
        for (int trial = 0; trial < 300; ++trial) {
            ChainedPair p = random_pair(rng, sweeper, 0.1, 0.2);
            if (p.links.end_shared && p.n.length > 0.0)
                p.links.next = &p.n;
            const Segment& s = p.s;
            const Sweeper::Frame& f = p.f;
            const Sweeper::Links& links = p.links;
            double y_lo = 0, y_hi = 0;
            const bool any = sweeper.needed_rows(f, links, y_lo, y_hi);
            const double from = std::min(s.y0, s.y1) - r - 0.01,
                         to = std::max(s.y0, s.y1) + r + 0.01;
            for (int i = 0; i <= 4000; ++i) {
                const double y = from + (to - from) * i / 4000.0;
                double lo, hi;
                if (!sweeper.needed_row(f, links, y, lo, hi))
                    continue;
                INFO("trial " << trial << ", y " << y << " outside [" << y_lo << ", " << y_hi
                              << "]");
                CHECK(any);
                CHECK(y >= y_lo);
                CHECK(y <= y_hi);
            }
        }
    }
}

TEST_CASE("needed_row_ranges gives needed_row's very ranges", "[chain]")
{
    // Its branch-free form against needed_row on random chained pairs (level,
    // sloped, along the axes and not, the next a plunge or not, each end
    // shared or not, the whole radius and a reach within it): the same lines
    // found, and on them the same lo and hi to the bit (the cells swept, so
    // the simulated surface, depend on them).
    std::mt19937 rng(777);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const tool::Cutter& cutter : all_cutters()) {
        INFO(cutter.describe());
        const Sweeper sweeper(cutter);
        const double r = cutter.radius();
        for (int trial = 0; trial < 300; ++trial) {
            ChainedPair p = random_pair(rng, sweeper, 0.5, 0.5);
            if (p.links.end_shared && p.n.length > 0.0)
                p.links.next = &p.n;
            const Segment& s = p.s;
            const Sweeper::Frame& f = p.f;
            const Sweeper::Links& links = p.links;
            const double radius = unit(rng) < 0.5 ? r : r * unit(rng);
            const double from = std::min(s.y0, s.y1) - r - 0.01,
                         to = std::max(s.y0, s.y1) + r + 0.01;
            const int lines = 1 + static_cast<int>(unit(rng) * 80.0);
            std::vector<double> y(static_cast<std::size_t>(lines)), lo(y.size()), hi(y.size());
            std::vector<unsigned char> found(y.size());
            for (int k = 0; k < lines; ++k)
                y[static_cast<std::size_t>(k)] = from + (to - from) * k / lines;
            sweeper.needed_row_ranges(f, links, y.data(), lines, radius, lo.data(), hi.data(),
                                      found.data());
            for (std::size_t k = 0; k < y.size(); ++k) {
                double l = 0, h = 0;
                const bool any = sweeper.needed_row(f, links, y[k], l, h, radius);
                INFO("trial " << trial << ", y " << y[k]);
                REQUIRE(static_cast<bool>(found[k]) == any);
                if (any) {
                    CHECK(lo[k] == l);
                    CHECK(hi[k] == h);
                }
            }
        }
    }
}

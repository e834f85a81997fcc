#pragma once
// Shared by the sim tests (header-only: the test glob compiles *_test.cpp files only).
#include "basso/core/linearize.hpp"
#include "basso/gcode/parser.hpp"
#include "basso/sim/simulate.hpp"
#include "basso/sim/stock.hpp"
#include "basso/sim/sweep.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace basso::test {

/// min over s of z(s) + t(|q - xy(s)|) along segment `s`, sampled at
/// `samples` + 1 points: the brute force the sweeps are checked against.
inline double brute_force_lowest(const tool::Cutter& cutter, const sim::Segment& s, double qx,
                                 double qy, int samples)
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= samples; ++i) {
        const double t = static_cast<double>(i) / samples;
        const double x = s.x0 + (s.x1 - s.x0) * t, y = s.y0 + (s.y1 - s.y0) * t;
        const double z = s.z0 + (s.z1 - s.z0) * t;
        const double d = std::hypot(qx - x, qy - y);
        if (d <= cutter.radius())
            best = std::min(best, z + cutter.height_at(d));
    }
    return best;
}

/// A stock of w x h x t mm on cells of `pixel` mm.
inline sim::StockSpec stock_spec(double w, double h, double t, double pixel)
{
    sim::StockSpec s;
    s.width = w;
    s.height = h;
    s.thickness = t;
    s.pixel = pixel;
    return s;
}

/// The lowest tip of motion `index` at (qx, qy): its segments as the
/// simulator splits them (arcs and splines linearised to `tolerance`).
inline double motion_lowest(const gcode::Program& program, std::size_t index,
                            const sim::Sweeper& sweeper, double tolerance, double qx, double qy)
{
    const gcode::Motion& m = program.motions[index];
    double best = std::numeric_limits<double>::infinity();
    auto sweep = [&](const Vec3& a, const Vec3& b) {
        const sim::Sweeper::Frame f = sim::Sweeper::frame({a.x, a.y, a.z, b.x, b.y, b.z, 0});
        best = std::min(best, sweeper.lowest_tip(f, qx, qy));
    };
    if (m.kind == gcode::MotionKind::rapid || m.kind == gcode::MotionKind::feed) {
        sweep(m.start, m.end);
        return best;
    }
    Vec3 previous = m.start;
    for (const Vec3& p : gcode::linearize(m, tolerance, 1 << 20)) {
        sweep(previous, p);
        previous = p;
    }
    return best;
}

/// Equal heights, up to one float step.
inline bool same_height(float a, float b)
{
    return std::abs(static_cast<double>(a) - b) <= 1e-9 || std::nextafter(a, b) == b;
}

/// CHECKs that a fast simulation cut the reference's surface, cell by cell;
/// where the owners differ (a tie) both motions must reach the cell's
/// height. Also the material removed and the warnings. Returns the cells
/// the reference cut.
inline std::size_t check_same_cut(const gcode::Program& program, const tool::Cutter& cutter,
                                  const sim::StockSpec& stock, const sim::SimResult& fast,
                                  const sim::SimResult& reference)
{
    REQUIRE(fast.cut.size() == reference.cut.size());
    const sim::Sweeper sweeper(cutter);
    std::size_t differences = 0, cut = 0;
    for (std::size_t i = 0; i < fast.cut.size(); ++i) {
        const float a = fast.cut.heights()[i], b = reference.cut.heights()[i];
        cut += reference.owner[i] >= 0;
        if (!same_height(a, b)) {
            if (differences++ < 5)
                FAIL_CHECK("cell " << i << ": " << a << " instead of " << b);
            continue;
        }
        if (fast.owner[i] == reference.owner[i])
            continue;
        // A tie (a level chain of a flat-bottomed tool ties on every cell;
        // the last segment evaluated there owns them).
        REQUIRE(fast.owner[i] >= 0);
        REQUIRE(reference.owner[i] >= 0);
        const int row = static_cast<int>(i / static_cast<std::size_t>(fast.cut.cols()));
        const int col = static_cast<int>(i % static_cast<std::size_t>(fast.cut.cols()));
        const double qx = (col + 0.5) * stock.pixel, qy = fast.cut.y_of(row);
        for (const std::int32_t m : {fast.owner[i], reference.owner[i]}) {
            const double z = motion_lowest(program, static_cast<std::size_t>(m), sweeper,
                                           sim::SimOptions{}.arc_tolerance, qx, qy);
            CHECK(std::abs(std::max(z, -stock.thickness) - a) <= 2e-6);
        }
    }
    CHECK(differences == 0);
    CHECK(fast.stats.removed_mm3 == Approx(reference.stats.removed_mm3).epsilon(1e-9));
    for (int kind = 0; kind < 5; ++kind)
        CHECK(fast.stats.warning_counts[kind] == reference.stats.warning_counts[kind]);
    REQUIRE(fast.warnings.size() == reference.warnings.size());
    for (std::size_t w = 0; w < fast.warnings.size(); ++w) {
        CHECK(fast.warnings[w].kind == reference.warnings[w].kind);
        CHECK(fast.warnings[w].line == reference.warnings[w].line);
    }
    return cut;
}

/// `program` simulated as the simulator does and with every segment's
/// whole footprint, compared by check_same_cut (whose count it returns).
inline std::size_t check_same_as_whole_footprints(const gcode::Program& program,
                                                  const tool::Cutter& cutter,
                                                  const sim::StockSpec& stock)
{
    sim::SimOptions whole;
    whole.whole_footprints = true;
    const sim::SimResult fast = sim::simulate(program, cutter, stock);
    const sim::SimResult reference = sim::simulate(program, cutter, stock, whole);
    return check_same_cut(program, cutter, stock, fast, reference);
}

} // namespace basso::test

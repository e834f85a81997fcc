// The deviation's contract (sim/deviation.hpp) against brute force: the
// target placed as `basso mill` places it, the cell-by-cell comparison of a
// cut with a target on another grid, the statistics, the blame on program
// lines and the heat map's colours. Cuts and owners are made by hand (seeded
// random), so every expected number is computed here from the contract.
#include "basso/sim/deviation.hpp"

#include "basso/core/error.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <string>

using namespace basso;
using namespace basso::sim;

using basso::test::error_source;

namespace {

/// A program of `lines.size()` motions, motion i on program line lines[i].
gcode::Program program_on_lines(const std::vector<int>& lines)
{
    gcode::Program p;
    for (int line : lines) {
        gcode::Motion m;
        m.kind = gcode::MotionKind::feed;
        m.line = line;
        p.motions.push_back(m);
    }
    return p;
}

struct Fixture {
    SimResult result;
    gcode::Program program;
    HeightField target;
};

/// A cut on a 0.1 mm grid, a target on a coarser grid that reaches past the
/// cut on the right and top (those cells compare with Z = 0), random owners.
Fixture random_fixture(std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> cut_z(-2.0f, 0.0f), target_z(-2.2f, 0.3f);
    Fixture f;
    f.program = program_on_lines({3, 5, 5, 9, 12, 12, 20});
    f.result.cut = HeightField(37, 45, 0.1, 0.0f);
    std::uniform_int_distribution<int> owner(-1, static_cast<int>(f.program.motions.size()) - 1);
    for (float& z : f.result.cut.heights())
        z = cut_z(rng);
    f.result.owner.resize(f.result.cut.size());
    for (std::int32_t& o : f.result.owner)
        o = owner(rng);
    f.target = HeightField(29, 33, 0.15, 0.0f); // 4.95 x 4.35 mm over a 4.5 x 3.7 mm cut
    for (float& z : f.target.heights())
        z = target_z(rng);
    return f;
}

/// cut Z and owner at the simulated cell that holds the target cell's centre.
std::pair<double, int> sample(const SimResult& r, const HeightField& target, int tr, int tc)
{
    const double x = (tc + 0.5) * target.pixel();
    const double y = (target.rows() - tr - 0.5) * target.pixel(); // from the bottom edge
    const double p = r.cut.pixel();
    const int col = static_cast<int>(std::floor(x / p));
    const int row = r.cut.rows() - 1 - static_cast<int>(std::floor(y / p));
    if (col < 0 || col >= r.cut.cols() || row < 0 || row >= r.cut.rows())
        return {0.0, -1};
    return {r.cut.at(row, col), r.owner[r.cut.index(row, col)]};
}

} // namespace

TEST_CASE("place_target puts the top at 0 and the bottom and background at -depth", "[deviation]")
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> h(3.0f, 11.0f);
    HeightField relief(17, 23, 0.25, 0.0f);
    float lo = 1e9f, hi = -1e9f;
    for (int r = 0; r < relief.rows(); ++r)
        for (int c = 0; c < relief.cols(); ++c) {
            relief.at(r, c) = h(rng);
            if ((r * 7 + c * 3) % 5 == 0) {
                relief.set_foreground(r, c, false);
                relief.at(r, c) = 100.0f; // a background height counts for nothing
            } else {
                lo = std::min(lo, relief.at(r, c));
                hi = std::max(hi, relief.at(r, c));
            }
        }
    const double depth = 2.5;
    const HeightField placed = place_target(relief, depth);
    REQUIRE(placed.rows() == relief.rows());
    REQUIRE(placed.cols() == relief.cols());
    CHECK(placed.pixel() == relief.pixel());
    float top = -1e9f, bottom = 1e9f;
    for (int r = 0; r < relief.rows(); ++r)
        for (int c = 0; c < relief.cols(); ++c) {
            if (!relief.foreground(r, c)) {
                REQUIRE(placed.at(r, c) == Approx(-depth));
                continue;
            }
            const double expected = -depth + (relief.at(r, c) - lo) / (hi - lo) * depth;
            REQUIRE(placed.at(r, c) == Approx(expected).margin(1e-5));
            top = std::max(top, placed.at(r, c));
            bottom = std::min(bottom, placed.at(r, c));
        }
    CHECK(top == Approx(0.0).margin(1e-6));
    CHECK(bottom == Approx(-depth).margin(1e-6));

    // A flat relief sits at 0; its background still at -depth.
    HeightField flat(5, 6, 1.0, 7.0f);
    flat.set_foreground(0, 0, false);
    const HeightField placed_flat = place_target(flat, 1.0);
    CHECK(placed_flat.at(0, 0) == -1.0f);
    CHECK(placed_flat.at(2, 3) == 0.0f);
    CHECK(placed_flat.at(4, 5) == 0.0f);
}

TEST_CASE("place_target rejects a bad depth and an empty relief", "[deviation]")
{
    const HeightField relief(4, 4, 1.0, 1.0f);
    for (double depth : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity()}) {
        INFO("depth " << depth);
        CHECK(error_source([&] { place_target(relief, depth); }) == "depth");
    }
    CHECK(error_source([] { place_target(HeightField(), 1.0); }) == "target");
}

TEST_CASE("compare_with_target matches a brute-force comparison cell by cell", "[deviation]")
{
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        const Fixture f = random_fixture(seed);
        const double tol = 0.05 * seed;
        INFO("seed " << seed << " tolerance " << tol);
        const Deviation d = compare_with_target(f.result, f.program, f.target, tol);
        REQUIRE(d.gouge.rows() == f.target.rows());
        REQUIRE(d.gouge.cols() == f.target.cols());
        REQUIRE(d.leftover.rows() == f.target.rows());
        REQUIRE(d.leftover.cols() == f.target.cols());
        CHECK(d.gouge.pixel() == f.target.pixel());
        CHECK(d.tolerance == tol);
        double max_gouge = 0, max_left = 0, sum_left = 0, sum_sq = 0;
        std::size_t gouged = 0, left = 0, outside = 0;
        std::map<int, GougeLine> lines;
        for (int r = 0; r < f.target.rows(); ++r)
            for (int c = 0; c < f.target.cols(); ++c) {
                const auto [cut, owner] = sample(f.result, f.target, r, c);
                outside += cut == 0.0 && owner == -1;
                const double diff = cut - f.target.at(r, c);
                const double g = std::max(0.0, -diff), l = std::max(0.0, diff);
                REQUIRE(d.gouge.at(r, c) == Approx(g).margin(1e-6));
                REQUIRE(d.leftover.at(r, c) == Approx(l).margin(1e-6));
                max_gouge = std::max(max_gouge, g);
                max_left = std::max(max_left, l);
                sum_left += l;
                sum_sq += diff * diff;
                gouged += g > tol;
                left += l > tol;
                if (g > tol && owner >= 0) {
                    const int line = f.program.motions[static_cast<std::size_t>(owner)].line;
                    GougeLine& e = lines[line];
                    e.line = line;
                    e.depth = std::max(e.depth, g);
                    ++e.cells;
                }
            }
        REQUIRE(outside > 50); // the fixture does reach past the cut
        const double n = static_cast<double>(f.target.size());
        CHECK(d.cells == f.target.size());
        CHECK(d.max_gouge == Approx(max_gouge).margin(1e-9));
        CHECK(d.max_leftover == Approx(max_left).margin(1e-9));
        CHECK(d.mean_leftover == Approx(sum_left / n).epsilon(1e-9));
        CHECK(d.rms == Approx(std::sqrt(sum_sq / n)).epsilon(1e-9));
        CHECK(d.gouged_cells == gouged);
        CHECK(d.leftover_cells == left);
        // Lines that gouge, deepest first; two motions on one line count as one.
        std::vector<GougeLine> expected;
        for (const auto& e : lines)
            expected.push_back(e.second);
        std::sort(expected.begin(), expected.end(),
                  [](const GougeLine& a, const GougeLine& b) { return a.depth > b.depth; });
        REQUIRE(d.lines.size() == expected.size());
        REQUIRE(expected.size() >= 4);
        for (std::size_t i = 0; i < expected.size(); ++i) {
            INFO("entry " << i);
            CHECK(d.lines[i].line == expected[i].line);
            CHECK(d.lines[i].depth == Approx(expected[i].depth).margin(1e-9));
            CHECK(d.lines[i].cells == expected[i].cells);
        }
    }
}

TEST_CASE("a cut exactly on target has no deviation", "[deviation]")
{
    HeightField target(10, 12, 0.2, -1.0f);
    target.at(3, 4) = -0.25f;
    SimResult result;
    result.cut = target; // same grid: every centre samples its own cell
    result.owner.assign(target.size(), 0);
    const Deviation d = compare_with_target(result, program_on_lines({1}), target, 0.0);
    CHECK(d.max_gouge == 0.0);
    CHECK(d.max_leftover == 0.0);
    CHECK(d.rms == 0.0);
    CHECK(d.gouged_cells == 0);
    CHECK(d.leftover_cells == 0);
    CHECK(d.lines.empty());
    for (std::uint8_t v : heat_map_rgb(d))
        REQUIRE(v == 255); // all white
}

TEST_CASE("the heat map is white on target, red where gouged, blue where left", "[deviation]")
{
    const Fixture f = random_fixture(9);
    const double tol = 0.1;
    const Deviation d = compare_with_target(f.result, f.program, f.target, tol);
    for (double scale : {0.0, 0.8}) {
        INFO("scale " << scale);
        const std::vector<std::uint8_t> rgb = heat_map_rgb(d, scale);
        REQUIRE(rgb.size() == d.gouge.size() * 3);
        const double full = scale > 0 ? scale : std::max(d.max_gouge, d.max_leftover);
        // Per colour, the fade (the channels below 255) never grows with the amount.
        std::vector<std::pair<double, int>> red, blue;
        std::size_t full_colour = 0;
        for (std::size_t i = 0; i < d.gouge.size(); ++i) {
            const double g = d.gouge.heights()[i], l = d.leftover.heights()[i];
            const std::uint8_t* p = &rgb[3 * i];
            const double amount = std::max(g, l);
            if (amount <= tol) {
                REQUIRE((p[0] == 255 && p[1] == 255 && p[2] == 255));
                continue;
            }
            if (g > l) {
                REQUIRE(p[0] == 255);
                REQUIRE(p[1] == p[2]);
                REQUIRE(p[1] < 255);
                red.emplace_back(amount, p[1]);
            } else {
                REQUIRE(p[2] == 255);
                REQUIRE(p[0] == p[1]);
                REQUIRE(p[0] < 255);
                blue.emplace_back(amount, p[0]);
            }
            if (amount >= full) {
                REQUIRE(p[0] + p[1] + p[2] == 255); // full red or full blue
                ++full_colour;
            }
        }
        CHECK(full_colour >= 1);
        CHECK(red.size() > 20);
        CHECK(blue.size() > 20);
        for (auto* colour : {&red, &blue}) {
            std::sort(colour->begin(), colour->end());
            for (std::size_t i = 1; i < colour->size(); ++i)
                REQUIRE((*colour)[i].second <= (*colour)[i - 1].second);
        }
    }
}

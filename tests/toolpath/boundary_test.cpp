// The boundary's contract (toolpath/boundary.hpp) against brute force on
// seeded random points and lines: inside() for each kind (stock inset,
// silhouette grown by the margin, circle), clip() against inside() sampled
// along the line, parsing and the errors.
#include "basso/toolpath/boundary.hpp"

#include "basso/core/error.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

using namespace basso;
using namespace basso::toolpath;

using basso::test::error_source;

namespace {

BoundaryParams params(BoundaryKind kind, double margin, double diameter = 0.0)
{
    BoundaryParams p;
    p.kind = kind;
    p.margin_mm = margin;
    p.circle_diameter_mm = diameter;
    return p;
}

/// A 31 x 47 relief of 0.2 mm (9.4 x 6.2 mm) whose foreground is two blobs
/// and a thin bar, the rest background.
HeightField blob_relief()
{
    HeightField f(31, 47, 0.2, 0.0f);
    for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c) {
            const double x = f.x_of(c), y = f.y_of(r);
            const bool a = std::hypot(x - 2.5, y - 3.0) < 1.6;
            const bool b = std::hypot(x - 7.0, y - 4.0) < 1.0;
            const bool bar = y > 0.8 && y < 1.2 && x > 4.0 && x < 8.5;
            f.set_foreground(r, c, a || b || bar);
        }
    return f;
}

/// The silhouette rule by brute force: (x, y) is in when the cell holding it
/// has a foreground cell centre within `margin` of its own centre.
bool brute_silhouette(const HeightField& f, double margin, double x, double y)
{
    if (x < 0 || y < 0 || x > f.width_mm() || y > f.height_mm())
        return false;
    const int c = std::min(f.cols() - 1, static_cast<int>(std::floor(x / f.pixel())));
    const int r =
        std::min(f.rows() - 1, f.rows() - 1 - static_cast<int>(std::floor(y / f.pixel())));
    for (int rr = 0; rr < f.rows(); ++rr)
        for (int cc = 0; cc < f.cols(); ++cc)
            if (f.foreground(rr, cc) &&
                std::hypot(f.x_of(cc) - f.x_of(c), f.y_of(rr) - f.y_of(r)) <= margin + 1e-9)
                return true;
    return false;
}

/// Distance of (x, y) from the nearest cell edge (where inside() may flip
/// for the silhouette); sampled points closer than this are left out.
double edge_distance(double pixel, double x, double y)
{
    const double fx = x / pixel - std::floor(x / pixel), fy = y / pixel - std::floor(y / pixel);
    return pixel * std::min({fx, 1 - fx, fy, 1 - fy});
}

bool in_intervals(const std::vector<std::pair<double, double>>& v, double t)
{
    for (const auto& [a, b] : v)
        if (t >= a && t <= b)
            return true;
    return false;
}

/// clip() against inside() at points 0.01 mm apart along random lines:
/// intervals ordered, disjoint, within [t_min, t_max], and a sampled point
/// more than `slack` from every interval end is in an interval exactly
/// when it is inside — except, with sliver > 0, where inside() changes
/// within `sliver` on both sides (a cell corner the line only grazes, which
/// a walk in steps of that size may miss).
void check_clip(const Boundary& b, std::uint32_t seed, double slack, double sliver = 0.0)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-2.0, b.width() + 2.0), y(-2.0, b.height() + 2.0),
        angle(0, 2 * M_PI), span(0.5, 15.0);
    int crossings = 0;
    for (int line = 0; line < 300; ++line) {
        const double ox = x(rng), oy = y(rng), a = angle(rng);
        // Axis-parallel lines too (the stock edges' special case).
        const double dir = line % 5 == 0 ? std::round(a / (M_PI / 2)) * (M_PI / 2) : a;
        const double dx = std::cos(dir), dy = std::sin(dir);
        const double t_min = -span(rng), t_max = span(rng);
        const auto intervals = b.clip(ox, oy, dx, dy, t_min, t_max);
        INFO("line " << line << " o " << ox << " " << oy << " d " << dx << " " << dy << " t "
                     << t_min << " .. " << t_max);
        for (std::size_t i = 0; i < intervals.size(); ++i) {
            REQUIRE(intervals[i].first <= intervals[i].second);
            REQUIRE(intervals[i].first >= t_min - 1e-12);
            REQUIRE(intervals[i].second <= t_max + 1e-12);
            if (i > 0)
                REQUIRE(intervals[i].first > intervals[i - 1].second);
        }
        crossings += static_cast<int>(intervals.size());
        for (double t = t_min; t <= t_max; t += 0.01) {
            bool near_end = false;
            for (const auto& [s, e] : intervals)
                near_end = near_end || std::fabs(t - s) <= slack || std::fabs(t - e) <= slack;
            if (near_end)
                continue;
            const auto in = [&](double u) { return b.inside(ox + u * dx, oy + u * dy); };
            if (in_intervals(intervals, t) == in(t))
                continue;
            INFO("t " << t << " inside " << in(t));
            REQUIRE(sliver > 0);
            REQUIRE((in(t - sliver) != in(t) || in(t + sliver) != in(t)));
        }
    }
    CHECK(crossings > 40);
}

} // namespace

TEST_CASE("parse_boundary reads the kinds and circle diameters", "[boundary]")
{
    CHECK(parse_boundary("stock").kind == BoundaryKind::stock);
    CHECK(parse_boundary("silhouette").kind == BoundaryKind::silhouette);
    const BoundaryParams circle = parse_boundary("circle");
    CHECK(circle.kind == BoundaryKind::circle);
    CHECK(circle.circle_diameter_mm == 0.0);
    const BoundaryParams sized = parse_boundary("circle:42.5");
    CHECK(sized.kind == BoundaryKind::circle);
    CHECK(sized.circle_diameter_mm == 42.5);
    for (const char* bad : {"", "square", "Stock", "circle:", "circle:0", "circle:-3", "circle:abc",
                            "circle:nan", "circle:inf", "circle 5"}) {
        INFO("'" << bad << "'");
        CHECK(error_source([&] { parse_boundary(bad); }) == "boundary");
    }
}

TEST_CASE("stock boundary: the stock rectangle inset by the margin", "[boundary]")
{
    const HeightField relief(30, 50, 0.2, 0.0f); // 10 x 6 mm
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(-1.0, 11.0), y(-1.0, 7.0);
    for (double margin : {0.0, 0.5, -0.3}) {
        const Boundary b(relief, params(BoundaryKind::stock, margin));
        INFO("margin " << margin);
        CHECK(b.width() == Approx(10.0));
        CHECK(b.height() == Approx(6.0));
        CHECK(b.kind() == BoundaryKind::stock);
        // Never beyond the stock, even with a negative inset.
        const double m = std::max(0.0, margin);
        for (int i = 0; i < 20000; ++i) {
            const double px = x(rng), py = y(rng);
            const bool expected = px >= m && px <= 10.0 - m && py >= m && py <= 6.0 - m;
            REQUIRE(b.inside(px, py) == expected);
        }
        check_clip(b, 10 + static_cast<std::uint32_t>(10 * margin), 1e-9);
    }
    // A line along the stock: exactly the inset extent.
    const Boundary inset(relief, params(BoundaryKind::stock, 0.5));
    const auto v = inset.clip(-5.0, 3.0, 1.0, 0.0, 0.0, 100.0);
    REQUIRE(v.size() == 1);
    CHECK(v[0].first == Approx(5.5));
    CHECK(v[0].second == Approx(14.5));
    CHECK(inset.clip(-5.0, 0.2, 1.0, 0.0, 0.0, 100.0).empty()); // in the inset strip
}

TEST_CASE("circle boundary: a disk on the stock centre, grown by the margin, clipped to the stock",
          "[boundary]")
{
    const HeightField relief(40, 60, 0.25, 0.0f); // 15 x 10 mm
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> x(-1.0, 16.0), y(-1.0, 11.0);
    struct Case {
        double diameter, margin;
    };
    for (const Case k : {Case{8.0, 0.0}, Case{8.0, 0.7}, Case{10.0, 1.5}, Case{6.0, -1.0}}) {
        INFO("diameter " << k.diameter << " margin " << k.margin);
        const Boundary b(relief, params(BoundaryKind::circle, k.margin, k.diameter));
        const double radius = k.diameter / 2 + k.margin;
        for (int i = 0; i < 20000; ++i) {
            const double px = x(rng), py = y(rng);
            const bool expected = std::hypot(px - 7.5, py - 5.0) <= radius && px >= 0 &&
                                  px <= 15.0 && py >= 0 && py <= 10.0;
            // Points on the circle itself may go either way.
            if (std::fabs(std::hypot(px - 7.5, py - 5.0) - radius) < 1e-9)
                continue;
            REQUIRE(b.inside(px, py) == expected);
        }
        check_clip(b, 20 + static_cast<std::uint32_t>(k.diameter), 1e-9);
    }
    // The default diameter is the stock width: too large for a 15 x 10 stock.
    CHECK(error_source([&] { Boundary(relief, params(BoundaryKind::circle, 0.0)); }) == "boundary");
    CHECK(error_source([&] { Boundary(relief, params(BoundaryKind::circle, 0.0, 10.5)); }) ==
          "boundary");
    CHECK_NOTHROW(Boundary(relief, params(BoundaryKind::circle, 0.0, 10.0)));
    CHECK(error_source([&] { Boundary(relief, params(BoundaryKind::circle, -5.0, 10.0)); }) ==
          "margin");
    // A square stock takes the default: a disk touching all four sides.
    const HeightField square(20, 20, 0.5, 0.0f);
    const Boundary disk(square, params(BoundaryKind::circle, 0.0));
    CHECK(disk.inside(5.0, 0.01));
    CHECK_FALSE(disk.inside(0.5, 0.5));
}

TEST_CASE("silhouette boundary: foreground cells grown by the margin", "[boundary]")
{
    const HeightField relief = blob_relief();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(-0.5, relief.width_mm() + 0.5),
        y(-0.5, relief.height_mm() + 0.5);
    for (double margin : {0.0, 0.3, 0.65, 1.1}) {
        INFO("margin " << margin);
        const Boundary b(relief, params(BoundaryKind::silhouette, margin));
        int in = 0, out = 0;
        for (int i = 0; i < 4000; ++i) {
            const double px = x(rng), py = y(rng);
            if (edge_distance(relief.pixel(), px, py) < 1e-6)
                continue; // on a cell edge: either cell
            const bool expected = brute_silhouette(relief, margin, px, py);
            REQUIRE(b.inside(px, py) == expected);
            (expected ? in : out) += 1;
        }
        CHECK(in > 300);
        CHECK(out > 300);
        // clip finds the crossings of the cell edges to bisection accuracy.
        check_clip(b, 30 + static_cast<std::uint32_t>(10 * margin), 1e-6, relief.pixel() / 4);
    }
}

TEST_CASE("boundary margins that are not finite or leave nothing are errors", "[boundary]")
{
    const HeightField relief(10, 10, 0.5, 0.0f); // 5 x 5 mm
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (BoundaryKind kind : {BoundaryKind::stock, BoundaryKind::silhouette, BoundaryKind::circle})
        for (double margin : {nan, inf, -inf}) {
            INFO(static_cast<int>(kind) << " margin " << margin);
            CHECK(error_source([&] { Boundary(relief, params(kind, margin, 4.0)); }) == "margin");
        }
    CHECK(error_source([&] { Boundary(relief, params(BoundaryKind::stock, 2.5)); }) == "margin");
    CHECK(error_source([&] { Boundary(relief, params(BoundaryKind::stock, 3.0)); }) == "margin");
    CHECK_NOTHROW(Boundary(relief, params(BoundaryKind::stock, 2.4)));
}

// The arc-fitting contract (gcode/arc_fit.hpp: fit_arc_centre, fit_arc_radius)
// against brute force on seeded random arcs whose end points were rounded to
// the output grid, as the writer rounds them: the centre it picks is one the
// controller's radius check accepts, keeps the sweep, and no accepted centre
// on the offset grid lies nearer the true one. (The linearisers of the same
// header are tested with the geometry kernel they move to.)
#include "basso/gcode/arc_fit.hpp"

#include "basso/gcode/number_format.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>

using namespace basso;
using namespace basso::gcode;
using basso::PlaneCoords;

namespace {

constexpr double pi = std::numbers::pi;

double quantum(int decimals)
{
    return std::pow(10.0, -decimals);
}
double grid(double v, int decimals)
{
    return std::round(v / quantum(decimals)) * quantum(decimals);
}

/// The sweep from s to e around (ca, cb), in the direction of `intended`'s sign.
double sweep_of(const PlaneCoords& s, const PlaneCoords& e, double ca, double cb, double intended)
{
    double d = std::atan2(e.v - cb, e.u - ca) - std::atan2(s.v - cb, s.u - ca);
    while (intended > 0 && d <= 0)
        d += 2 * pi;
    while (intended < 0 && d >= 0)
        d -= 2 * pi;
    while (intended > 0 && d > 2 * pi)
        d -= 2 * pi;
    while (intended < 0 && d < -2 * pi)
        d += 2 * pi;
    return d;
}

struct RandomArc {
    PlaneCoords start, end, centre; // start and end on the grid
    double sweep = 0.0;
};

RandomArc random_arc(std::mt19937& rng, int decimals)
{
    std::uniform_real_distribution<double> where(-40.0, 40.0), radius(0.05, 25.0), angle(-pi, pi),
        sweep(0.02, 2 * pi - 0.02);
    std::bernoulli_distribution clockwise(0.5);
    RandomArc a;
    a.centre = {where(rng), where(rng), 0.0};
    const double r = radius(rng), a0 = angle(rng);
    a.sweep = clockwise(rng) ? -sweep(rng) : sweep(rng);
    a.start = {grid(a.centre.u + r * std::cos(a0), decimals),
               grid(a.centre.v + r * std::sin(a0), decimals), 0.0};
    a.end = {grid(a.centre.u + r * std::cos(a0 + a.sweep), decimals),
             grid(a.centre.v + r * std::sin(a0 + a.sweep), decimals), 0.0};
    return a;
}

struct Candidate {
    bool valid = false;
    double distance = INFINITY; // of the written centre from the true one
};

/// Whether offsets (qa, qb) pass the radius check and keep the sweep.
Candidate judge(const RandomArc& a, std::int64_t qa, std::int64_t qb, int decimals,
                double tolerance, double* radius = nullptr, double* error = nullptr)
{
    const double oa = dequantize(qa, decimals), ob = dequantize(qb, decimals);
    const double pa = a.start.u + oa, pb = a.start.v + ob;
    const double r1 = std::hypot(oa, ob), r2 = std::hypot(a.end.u - pa, a.end.v - pb);
    if (radius)
        *radius = r1;
    if (error)
        *error = std::fabs(r1 - r2);
    Candidate c;
    c.valid = std::fabs(r1 - r2) <= tolerance &&
              std::fabs(sweep_of(a.start, a.end, pa, pb, a.sweep) - a.sweep) <= 0.01;
    c.distance = std::hypot(pa - a.centre.u, pb - a.centre.v);
    return c;
}

/// fit_arc_centre's search judged in full: every one of the 2 x 25 centres
/// around the projected and the true centre, each sweep by its arctangents
/// (what fit_arc_centre's bounds and skipped repeats must reproduce exactly).
CentreFit exhaustive_fit(const RandomArc& a, int decimals, double tolerance)
{
    CentreFit best;
    if (a.start.u == a.end.u && a.start.v == a.end.v)
        return best;
    const double ma = 0.5 * (a.start.u + a.end.u), mb = 0.5 * (a.start.v + a.end.v);
    const double da = a.end.u - a.start.u, db = a.end.v - a.start.v;
    const double t = ((a.centre.u - ma) * da + (a.centre.v - mb) * db) / (da * da + db * db);
    const double ca = a.centre.u - t * da, cb = a.centre.v - t * db;
    double best_score = INFINITY;
    for (const auto& [base_a, base_b] : {std::pair{ca, cb}, std::pair{a.centre.u, a.centre.v}}) {
        const std::int64_t qa0 = quantize(base_a - a.start.u, decimals);
        const std::int64_t qb0 = quantize(base_b - a.start.v, decimals);
        for (int i = -2; i <= 2; ++i)
            for (int j = -2; j <= 2; ++j) {
                const std::int64_t qa = qa0 + i, qb = qb0 + j;
                const double oa = dequantize(qa, decimals), ob = dequantize(qb, decimals);
                const double pa = a.start.u + oa, pb = a.start.v + ob;
                const double r1 = std::hypot(oa, ob);
                const double error = std::fabs(r1 - std::hypot(a.end.u - pa, a.end.v - pb));
                double sweep = std::atan2(a.end.v - pb, a.end.u - pa) -
                               std::atan2(a.start.v - pb, a.start.u - pa);
                while (a.sweep > 0 && sweep <= 0.0)
                    sweep += 2 * pi;
                while (!(a.sweep > 0) && sweep >= 0.0)
                    sweep -= 2 * pi;
                if (std::fabs(sweep - a.sweep) > 0.01)
                    continue;
                const bool ok = error <= tolerance;
                const double score = ok ? std::hypot(pa - a.centre.u, pb - a.centre.v) : error;
                if (best.ok > ok || (best.ok == ok && score >= best_score))
                    continue;
                best_score = score;
                best = {ok, qa, qb, r1, error};
            }
    }
    return best;
}

} // namespace

TEST_CASE("fit_arc_centre gives what judging every centre in full gives", "[arc_fit]")
{
    std::mt19937 rng(1225);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int differing = 0, trials = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const int decimals = trial % 3 == 0 ? 4 : 3;
        RandomArc a = random_arc(rng, decimals);
        if (trial % 2 == 1) { // tiny arcs (a few quanta) and sweeps next to 0 and a full turn
            const double r = quantum(decimals) * (1.0 + 60.0 * unit(rng));
            const double a0 = 2 * pi * unit(rng);
            const double near = 0.02 * unit(rng);
            a.sweep = (trial % 4 == 1 ? near : 2 * pi - near) * (unit(rng) < 0.5 ? -1.0 : 1.0);
            a.start = {grid(a.centre.u + r * std::cos(a0), decimals),
                       grid(a.centre.v + r * std::sin(a0), decimals), 0.0};
            a.end = {grid(a.centre.u + r * std::cos(a0 + a.sweep), decimals),
                     grid(a.centre.v + r * std::sin(a0 + a.sweep), decimals), 0.0};
        }
        const double tolerance = quantum(decimals) * (0.5 + trial % 4);
        const CentreFit fast =
            fit_arc_centre(a.start, a.end, a.centre, a.sweep, decimals, decimals, tolerance);
        const CentreFit full = exhaustive_fit(a, decimals, tolerance);
        ++trials;
        differing += fast.ok != full.ok || fast.qa != full.qa || fast.qb != full.qb ||
                     fast.radius != full.radius || fast.radius_error != full.radius_error;
    }
    INFO(differing << " of " << trials << " arcs differ");
    CHECK(differing == 0);
}

TEST_CASE("fit_arc_centre picks the accepted grid centre nearest the true one", "[arc_fit]")
{
    std::mt19937 rng(2024);
    int fitted = 0, refused = 0, far_only = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const int decimals = trial % 3 == 0 ? 4 : 3;
        const RandomArc a = random_arc(rng, decimals);
        if (a.start.u == a.end.u && a.start.v == a.end.v)
            continue;
        const double tolerance = quantum(decimals) * (0.5 + trial % 4);
        const CentreFit fit =
            fit_arc_centre(a.start, a.end, a.centre, a.sweep, decimals, decimals, tolerance);
        // Every grid centre within 8 quanta of the true one.
        const std::int64_t qa0 = quantize(a.centre.u - a.start.u, decimals);
        const std::int64_t qb0 = quantize(a.centre.v - a.start.v, decimals);
        Candidate best;
        bool near_one = false; // an accepted centre within one quantum of the true offsets
        for (std::int64_t i = -8; i <= 8; ++i)
            for (std::int64_t j = -8; j <= 8; ++j) {
                const Candidate c = judge(a, qa0 + i, qb0 + j, decimals, tolerance);
                if (c.valid && c.distance < best.distance)
                    best = c;
                near_one = near_one || (c.valid && std::abs(i) <= 1 && std::abs(j) <= 1);
            }
        INFO("trial " << trial << " start " << a.start.u << " " << a.start.v << " end " << a.end.u
                      << " " << a.end.v << " centre " << a.centre.u << " " << a.centre.v
                      << " sweep " << a.sweep << " tolerance " << tolerance);
        // It searches a few quanta around the true centre only: an accepted
        // centre next to it is always found, one further along the bisector
        // (tight tolerances) may not be (then lines are written).
        if (near_one)
            REQUIRE(fit.ok);
        if (!fit.ok) {
            ++refused;
            far_only += best.valid;
            continue;
        }
        ++fitted;
        double radius = 0, error = 0;
        const Candidate mine = judge(a, fit.qa, fit.qb, decimals, tolerance, &radius, &error);
        REQUIRE(mine.valid);
        REQUIRE(fit.radius == Approx(radius).margin(1e-12));
        REQUIRE(fit.radius_error == Approx(error).margin(1e-12));
        REQUIRE(mine.distance <= best.distance + 1e-12);
    }
    INFO("fitted " << fitted << " refused " << refused
                   << ", of them with an accepted centre "
                      "further away "
                   << far_only);
    CHECK(fitted > 2000);
    CHECK(refused > 0); // tight tolerances at half a quantum
}

TEST_CASE("fit_arc_centre works in each axis' own decimals", "[arc_fit]")
{
    // A quarter circle of radius 5 about (0, 0), from (5, 0) to (0, 5): the
    // centre offsets are (-5, 0) exactly, in 3 and in 2 decimals.
    const CentreFit fit = fit_arc_centre({5, 0, 0}, {0, 5, 0}, {0, 0, 0}, pi / 2, 3, 2, 1e-6);
    REQUIRE(fit.ok);
    CHECK(fit.qa == -5000);
    CHECK(fit.qb == 0);
    CHECK(fit.radius == Approx(5.0));
    CHECK(fit.radius_error == Approx(0.0).margin(1e-12));
    // The same arc clockwise the long way round keeps its -3/2 pi sweep.
    const CentreFit cw = fit_arc_centre({5, 0, 0}, {0, 5, 0}, {0, 0, 0}, -1.5 * pi, 3, 3, 1e-6);
    REQUIRE(cw.ok);
    CHECK(cw.qa == -5000);
    CHECK(cw.qb == 0);
    // No chord, no centre.
    CHECK_FALSE(fit_arc_centre({1, 1, 0}, {1, 1, 0}, {0, 0, 0}, 2 * pi, 3, 3, 0.01).ok);
}

TEST_CASE("fit_arc_radius writes the nearest R the controller can use", "[arc_fit]")
{
    std::mt19937 rng(77);
    int bumped = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const int decimals = trial % 2 == 0 ? 3 : 4;
        const RandomArc a = random_arc(rng, decimals);
        const double chord = std::hypot(a.end.u - a.start.u, a.end.v - a.start.v);
        const RadiusFit fit = fit_arc_radius(a.start, a.end, a.centre, a.sweep, decimals);
        INFO("trial " << trial << " chord " << chord << " sweep " << a.sweep);
        if (chord == 0) {
            REQUIRE_FALSE(fit.ok);
            continue;
        }
        REQUIRE(fit.ok);
        // Negative R for the long way round.
        REQUIRE((fit.q < 0) == (std::fabs(a.sweep) > pi));
        const double written = dequantize(fit.q < 0 ? -fit.q : fit.q, decimals);
        REQUIRE(written >= 0.5 * chord);
        const double r =
            std::max(std::hypot(a.centre.u - a.start.u, a.centre.v - a.start.v), 0.5 * chord);
        // The nearest grid value to the radius, or, where that is below half
        // the chord, the smallest grid value above it.
        const double q = quantum(decimals);
        if (std::fabs(written - r) > 0.5 * q + 1e-12) {
            ++bumped;
            REQUIRE(written - 0.5 * chord < q);
            REQUIRE(written - q < 0.5 * chord);
        }
    }
    INFO("bumped " << bumped);
    // Half a circle whose half chord, 1.0005, is not on the grid: R 1.001
    // (1.000 would be too short for the controller to find a centre).
    CHECK(fit_arc_radius({0, 0, 0}, {2.001, 0, 0}, {1.0005, 0, 0}, pi, 3).q == 1001);
    CHECK(fit_arc_radius({0, 0, 0}, {2.001, 0, 0}, {1.0, 0, 0}, -pi, 3).q == 1001);
    // Hand-computed: a half circle of radius 2.5 from (0, 0) to (5, 0).
    const RadiusFit half = fit_arc_radius({0, 0, 0}, {5, 0, 0}, {2.5, 0, 0}, pi, 3);
    REQUIRE(half.ok);
    CHECK(half.q == 2500);
    // 3/4 of a circle of radius 1: R -1.
    const RadiusFit three_quarters = fit_arc_radius({1, 0, 0}, {0, -1, 0}, {0, 0, 0}, 1.5 * pi, 3);
    CHECK(three_quarters.q == -1000);
    CHECK_FALSE(fit_arc_radius({1, 2, 0}, {1, 2, 0}, {0, 0, 0}, pi, 3).ok);
}

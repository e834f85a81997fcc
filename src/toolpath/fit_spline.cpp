// G5 cubic splines for contour passes: a Bezier from p[i] to p[k] whose end
// tangents are the polyline's own (estimated over about a pixel on both
// sides, so consecutive splines join with one tangent), the two control
// distances by least squares (Schneider, Graphics Gems 1990) with Newton
// reparametrisation, accepted only within the bounds and clear of the
// drop-cutter.
#include "fit_contour.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace basso::toolpath::detail {

namespace {

struct V2 {
    double x = 0, y = 0;
};
V2 operator+(V2 a, V2 b)
{
    return {a.x + b.x, a.y + b.y};
}
V2 operator-(V2 a, V2 b)
{
    return {a.x - b.x, a.y - b.y};
}
V2 operator*(double s, V2 a)
{
    return {s * a.x, s * a.y};
}
double dot(V2 a, V2 b)
{
    return a.x * b.x + a.y * b.y;
}
double norm(V2 a)
{
    return std::hypot(a.x, a.y);
}
V2 xy(const Vec3& p)
{
    return {p.x, p.y};
}

using Bezier = std::array<V2, 4>;

V2 point(const Bezier& b, double t)
{
    const double u = 1 - t;
    return (u * u * u) * b[0] + (3 * u * u * t) * b[1] + (3 * u * t * t) * b[2] +
           (t * t * t) * b[3];
}
V2 first_derivative(const Bezier& b, double t)
{
    const double u = 1 - t;
    return (3 * u * u) * (b[1] - b[0]) + (6 * u * t) * (b[2] - b[1]) + (3 * t * t) * (b[3] - b[2]);
}
V2 second_derivative(const Bezier& b, double t)
{
    return (6 * (1 - t)) * (b[2] - 2.0 * b[1] + b[0]) + (6 * t) * (b[3] - 2.0 * b[2] + b[1]);
}

/// Unit tangent of the polyline at j (in cutting direction), from the points
/// about a pixel before and after it within the run.
V2 tangent(const ContourRun& run, std::size_t j)
{
    const std::vector<Vec3>& p = run.p;
    const double reach = run.params.drop->relief().pixel();
    std::size_t a = j, b = j;
    while (a > run.first && std::hypot(p[a - 1].x - p[j].x, p[a - 1].y - p[j].y) <= reach)
        --a;
    while (b < run.last && std::hypot(p[b + 1].x - p[j].x, p[b + 1].y - p[j].y) <= reach)
        ++b;
    if (a == b) {
        a = std::max(run.first, j > 0 ? j - 1 : j);
        b = std::min(run.last, j + 1);
    }
    const V2 d = xy(p[b]) - xy(p[a]);
    const double len = norm(d);
    return len > 0 ? (1.0 / len) * d : V2{};
}

/// Least-squares control distances for fixed end tangents t0 (forward at
/// the start) and t1 (backward at the end).
Bezier solve(const std::vector<V2>& q, const std::vector<double>& u, V2 t0, V2 t1)
{
    const V2 a = q.front(), d = q.back();
    double c11 = 0, c12 = 0, c22 = 0, x1 = 0, x2 = 0;
    for (std::size_t j = 0; j < q.size(); ++j) {
        const double s = u[j], w = 1 - s;
        const V2 a1 = (3 * w * w * s) * t0, a2 = (3 * w * s * s) * t1;
        const V2 rest = q[j] - ((w * w * w + 3 * w * w * s) * a + (3 * w * s * s + s * s * s) * d);
        c11 += dot(a1, a1);
        c12 += dot(a1, a2);
        c22 += dot(a2, a2);
        x1 += dot(rest, a1);
        x2 += dot(rest, a2);
    }
    const double det = c11 * c22 - c12 * c12;
    const double chord = norm(d - a);
    double al = chord / 3, ar = chord / 3;
    if (std::fabs(det) > 1e-12 * std::max(1.0, c11 * c22)) {
        al = (x1 * c22 - x2 * c12) / det;
        ar = (c11 * x2 - c12 * x1) / det;
    }
    if (!(al > 1e-3 * chord) || !(ar > 1e-3 * chord) || al > 2 * chord || ar > 2 * chord)
        al = ar = chord / 3; // degenerate least squares: the usual third of the chord
    return {a, a + al * t0, d + ar * t1, d};
}

/// One Newton step per point towards the parameter of its closest curve point.
void reparametrise(const Bezier& b, const std::vector<V2>& q, std::vector<double>& u)
{
    for (std::size_t j = 1; j + 1 < q.size(); ++j) {
        const V2 e = point(b, u[j]) - q[j], d1 = first_derivative(b, u[j]);
        const double den = dot(d1, d1) + dot(e, second_derivative(b, u[j]));
        if (den > 1e-12)
            u[j] = std::clamp(u[j] - dot(e, d1) / den, 0.0, 1.0);
    }
}

/// Within above_mm: every point of its curve point, the parameters in order,
/// and the curve between two points near the chord joining them.
bool within_bounds(const Bezier& b, const std::vector<V2>& q, const std::vector<double>& u,
                   const ContourRun& run, std::size_t i)
{
    const double d = run.params.above_mm;
    for (std::size_t j = 1; j < q.size(); ++j) {
        if (u[j] < u[j - 1] || norm(point(b, u[j]) - q[j]) > d)
            return false;
        for (const double t : {0.25, 0.5, 0.75}) {
            const V2 c = point(b, u[j - 1] + t * (u[j] - u[j - 1]));
            if (segment_distance(c.x, c.y, run.p[i + j - 1], run.p[i + j]) > d)
                return false;
        }
    }
    return true;
}

/// Points along the curve, chords of at most `sag` sagitta: on [t, t + h]
/// a cubic leaves its chord by at most h^2 / 8 * max |B''|.
std::vector<Vec3> spline_chords(const Bezier& b, double z, double sag)
{
    const double m = 6.0 * std::max(norm(b[2] - 2.0 * b[1] + b[0]), norm(b[3] - 2.0 * b[2] + b[1]));
    const int n = std::clamp(static_cast<int>(std::ceil(std::sqrt(m / (8.0 * sag)))), 1, 200000);
    std::vector<Vec3> out;
    out.reserve(n + 1);
    for (int k = 0; k <= n; ++k) {
        const V2 c = point(b, static_cast<double>(k) / n);
        out.push_back({c.x, c.y, z});
    }
    return out;
}

} // namespace

SplineFit fit_spline(const ContourRun& run, std::size_t i, std::size_t k, bool verify)
{
    SplineFit out;
    std::vector<V2> q;
    std::vector<double> u{0.0};
    for (std::size_t j = i; j <= k; ++j) {
        q.push_back(xy(run.p[j]));
        if (j > i)
            u.push_back(u.back() + norm(q.back() - q[q.size() - 2]));
    }
    if (!(u.back() > 1e-9))
        return out;
    for (double& s : u)
        s /= u.back();
    const V2 t0 = tangent(run, i), t1 = -1.0 * tangent(run, k);
    if (norm(t0) == 0 || norm(t1) == 0)
        return out;
    Bezier b = solve(q, u, t0, t1);
    for (int pass = 0; pass < 3; ++pass) {
        reparametrise(b, q, u);
        b = solve(q, u, t0, t1);
    }
    reparametrise(b, q, u);
    if (!within_bounds(b, q, u, run, i))
        return out;
    if (verify && !chords_clear(run, spline_chords(b, run.z(), run.params.chord_sag_mm)))
        return out;
    out.spline = Spline{
        run.p[k], {b[1].x - b[0].x, b[1].y - b[0].y, 0.0}, {b[2].x - b[3].x, b[2].y - b[3].y, 0.0}};
    out.ok = true;
    return out;
}

} // namespace basso::toolpath::detail

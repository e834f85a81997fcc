// Grid-line profiles: samples at every cell centre, bisected until a
// rigorous bound (not a spot check) shows each chord within the bounds.
#include "basso/toolpath/grid_line.hpp"

#include "basso/toolpath/grid_line_scan.hpp"

#include <algorithm>
#include <cmath>

namespace basso::toolpath {

namespace {

constexpr double minus_inf = GridLineScan::minus_inf;
constexpr double plus_inf = -minus_inf;
/// Secant length (mm) standing in for a tangent: rounding adds ~1e-14 mm / 1e-6 mm
/// = 1e-8 to a slope, ~1e-9 mm over a bracket.
constexpr double secant_mm = 1e-6;

/// max over [0, len] of min over the lines (value at 0, slope) minus the
/// chord (value c0 at 0, slope cs): concave and piecewise linear, so at an
/// end or where two lines cross.
double min_lines_minus_chord(const double* v, const double* k, int count, double len, double c0,
                             double cs)
{
    auto g = [&](double x) {
        double m = plus_inf;
        for (int i = 0; i < count; ++i)
            m = std::min(m, v[i] + k[i] * x);
        return m - (c0 + cs * x);
    };
    double best = std::max(g(0.0), g(len));
    for (int i = 0; i < count; ++i)
        for (int j = i + 1; j < count; ++j)
            if (k[i] != k[j]) {
                const double x = (v[j] - v[i]) / (k[i] - k[j]);
                if (x > 0.0 && x < len)
                    best = std::max(best, g(x));
            }
    return best;
}

} // namespace

double GridLineScan::cell_dip(int p, int a, double s0, double s1, double z0, double slope) const
{
    // The cell's contribution f is concave and monotone on [s0, s1]: below
    // max(f(s0), f(s1)), and below the secants just outside either end
    // extended inwards (a concave function lies under its secants outside them).
    const double f0 = contribution(p, a, s0), f1 = contribution(p, a, s1);
    const double len = s1 - s0;
    double v[3], k[3];
    int count = 0;
    v[count] = std::max(f0, f1);
    k[count++] = 0.0;
    if (f0 > minus_inf) {
        const double fm = contribution(p, a, s0 - secant_mm);
        if (fm > minus_inf) {
            v[count] = f0;
            k[count++] = (f0 - fm) / secant_mm;
        }
    }
    if (f1 > minus_inf) {
        const double fp = contribution(p, a, s1 + secant_mm);
        if (fp > minus_inf) {
            const double kk = (fp - f1) / secant_mm;
            v[count] = f1 - kk * len;
            k[count++] = kk;
        }
    }
    return min_lines_minus_chord(v, k, count, len, z0, slope);
}

double GridLineScan::dip_bound(double s0, const Hit& h0, double s1, const Hit& h1,
                               double prune) const
{
    // On triangles every cell centre is a vertex of a face, and a face's
    // contribution is >= its vertices' (they are points of it): the faces
    // alone bound the drop. (The cells' own bound is no help there: a cell's
    // contribution jumps where it comes within reach, a face's does not.)
    if (m_faces_cover)
        return face_dip(s0, h0.z, s1, h1.z, prune);
    const double points = point_dip(s0, h0, s1, h1, prune);
    if (!m_tri || points > prune)
        return points;
    return std::max(points, face_dip(s0, h0.z, s1, h1.z, prune));
}

double GridLineScan::face_dip(double s0, double z0, double s1, double z1, double prune) const
{
    if (!m_tri)
        return minus_inf;
    const Vec3 a = point(s0, 0.0), b = point(s1, 0.0);
    const int br = bracket_of(0.5 * (s0 + s1));
    if (!tabled(br, s0, s1))
        return m_tri->dip(a.x, a.y, b.x, b.y, z0, z1, prune);
    // Only the blocks whose faces the row tables cannot keep under the
    // chord's lower end plus `prune` (the chord is above that end).
    const morph::TriangleDrop::Segment seg = m_tri->segment(a.x, a.y, b.x, b.y, z0, z1, prune);
    thread_local std::vector<std::pair<int, double>> blocks;
    blocks_above(br, s0, s1, seg.low, blocks, &seg);
    double worst = minus_inf;
    for (const auto& kb : blocks) {
        int r = 0, c = 0;
        field_block(kb.first, r, c);
        worst = m_tri->dip_block(r, c, seg, worst);
        if (worst > prune)
            return worst;
    }
    return worst;
}

double GridLineScan::point_dip(double s0, const Hit& h0, double s1, const Hit& h1,
                               double prune) const
{
    // drop - chord over [s0, s1]: only rows and cells that can get more than
    // `prune` above the chord's lower end are bounded one by one.
    // Every contribution is monotone here, so no point is above max(z0, z1):
    // a chord whose ends are close cannot dip further than their difference.
    if (std::fabs(h1.z - h0.z) <= prune)
        return std::fabs(h1.z - h0.z);
    const int b = bracket_of(0.5 * (s0 + s1));
    const double slope = (h1.z - h0.z) / (s1 - s0);
    // The cells winning at the ends bulge above the chord most often: a
    // failing chord is usually found by them alone.
    for (const Hit* h : {&h0, &h1})
        if (h->p >= 0) {
            const double d = cell_dip(h->p, h->a, s0, s1, h0.z, slope);
            if (d > prune)
                return d;
        }
    const double floor_level = std::min(h0.z, h1.z) + prune;
    const int n = m_g.m_along_n;
    // A cell falls from its own column on: one behind the chord's low
    // end (a column at or beyond it) stays under that end, hence under
    // the chord. One ahead stays under its value at the high end, and
    // (no column inside the bracket) under its value at the bracket's
    // centre on that side: the row's maximum there bounds all of them.
    const bool rising = slope >= 0.0;
    const double s_high = rising ? s1 : s0;
    const int a_side = rising ? b : b - 1;
    const double len = s1 - s0;
    double worst = 0.0;
    for (int jj = 0; jj < m_rows; ++jj) {
        if (!(bound(jj, b) > floor_level))
            continue;
        if (a_side >= 0 && a_side < n && !(F(jj, a_side) + m_g.m_pad > floor_level))
            continue;
        int lo = 0, hi = 0;
        row_range(jj, b, lo, hi);
        const int p = m_p0 + jj;
        const float* row = m_g.m_data + static_cast<std::size_t>(p) * n;
        for (int a = lo; a <= hi; ++a) {
            if (!(row[a] > floor_level)) // t >= 0: the cell is never above its height
                continue;
            if (rising ? along(a) <= s0 : along(a) >= s1)
                continue;
            const double f_high = contribution(p, a, s_high);
            if (!(f_high > floor_level))
                continue;
            // Quick bound first: the cell lies under its secant just beyond
            // the high end, extended over the bracket (cell_dip's own line;
            // chord - that line is linear, so its worst is at an end).
            const double f_out = contribution(p, a, rising ? s1 + secant_mm : s0 - secant_mm);
            if (f_out > minus_inf) {
                const double k =
                    rising ? (f_out - f_high) / secant_mm : (f_high - f_out) / secant_mm;
                // The line at the low end and at the high end, minus the chord there.
                const double at_low = rising ? f_high - k * len - h0.z : f_high + k * len - h1.z;
                const double at_high = f_high - (rising ? h1.z : h0.z);
                const double quick = std::max(at_low, at_high);
                if (quick <= prune) {
                    worst = std::max(worst, quick);
                    continue;
                }
            }
            worst = std::max(worst, cell_dip(p, a, s0, s1, h0.z, slope));
            if (worst > prune)
                return worst;
        }
    }
    return worst;
}

double GridLineScan::rise_bound(double s0, const Hit& h0, double s1, const Hit& h1) const
{
    // drop >= each end's winning cell, which is concave: above the line
    // through its values at s0 and s1. chord - that line is linear: the
    // end's lift at its own end, alpha (beta) at the other; the lower of the
    // two lines is highest at an end or where they cross.
    const double f01 = winner(h0, s1); // what wins at s0, seen at s1
    const double f10 = winner(h1, s0);
    const double alpha = f01 > minus_inf ? std::max(0.0, h1.z - f01) : plus_inf;
    const double beta = f10 > minus_inf ? std::max(0.0, h0.z - f10) : plus_inf;
    const double l0 = h0.lift, l1 = h1.lift;
    if (alpha == plus_inf)
        return beta == plus_inf ? plus_inf : std::max(beta, l1);
    if (beta == plus_inf)
        return std::max(l0, alpha);
    // chord - line 0 runs l0 -> alpha, chord - line 1 beta -> l1.
    const double d0 = l0 - beta, d1 = alpha - l1; // line 0 minus line 1 at either end
    double worst = std::max(std::min(l0, beta), std::min(alpha, l1));
    if ((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0)) {
        const double u = d0 / (d0 - d1);
        worst = std::max(worst, l0 + (alpha - l0) * u);
    }
    return worst;
}

namespace {

/// Bisection of one line's sample intervals until each chord provably stays
/// within below_mm under and above_mm over the drop-cutter.
struct GridRefiner {
    const GridLineScan& line;
    const ProfileParams& p;
    std::vector<Vec3>& out;

    using Hit = GridLineScan::Hit;

    bool fits(double s0, const Hit& h0, double s1, const Hit& h1) const
    {
        return line.rise_bound(s0, h0, s1, h1) <= p.above_mm &&
               line.dip_bound(s0, h0, s1, h1, p.below_mm) <= p.below_mm;
    }

    void refine(double s0, const Hit& h0, double s1, const Hit& h1, int depth)
    {
        if (fits(s0, h0, s1, h1)) {
            out.push_back(line.point(s1, h1.z));
            return;
        }
        const double z0 = h0.z, z1 = h1.z;
        if (s1 - s0 <= p.min_step_mm || depth > 40) {
            // A jump the bisection could not resolve: go over it at the
            // higher end's height (no cell peaks inside), raised by what a
            // face may peak above that (triangles), vertically on the low side.
            double top = std::max(z0, z1);
            // face_dip stops at the first face above the level: raise the
            // level by it until none is (each face at most once).
            // (Rounding may leave a face 1e-15 above: a nanometre more ends it.)
            for (int i = 0; i < 100000; ++i) {
                const double faces = line.face_dip(s0, top, s1, top, 0.0);
                if (!(faces > 0.0))
                    break;
                top += faces + 1e-9;
            }
            if (top > z0 + p.below_mm)
                out.push_back(line.point(s0, top));
            if (top > z1 + p.below_mm)
                out.push_back(line.point(s1, top));
            out.push_back(line.point(s1, z1));
            return;
        }
        const double sm = 0.5 * (s0 + s1);
        const Hit hm = line.at(sm, p.lift_mm);
        refine(s0, h0, sm, hm, depth + 1);
        refine(sm, hm, s1, h1, depth + 1);
    }
};

} // namespace

std::vector<Vec3> GridRaster::profile_at(double perp_mm, double s_from, double s_to,
                                         const ProfileParams& params) const
{
    const GridLineScan line(*this, perp_mm);
    const bool reverse = s_to < s_from;
    const double s_lo = std::min(s_from, s_to), s_hi = std::max(s_from, s_to);
    std::vector<Vec3> out;
    GridRefiner refiner{line, params, out};
    GridLineScan::Hit h0 = line.at(s_lo, params.lift_mm);
    out.push_back(line.point(s_lo, h0.z));
    if (s_hi > s_lo) {
        // Base samples: every cell centre strictly inside, then the far end,
        // so that no interval has a cell's column inside it.
        const int a_first = std::max(0, static_cast<int>(std::floor(s_lo / m_px - 0.5)) + 1);
        double s0 = s_lo;
        for (int a = a_first; a < m_along_n && line.along(a) < s_hi; ++a) {
            const double s1 = line.along(a);
            if (!(s1 > s0))
                continue;
            const GridLineScan::Hit h1 = line.at(s1, params.lift_mm);
            refiner.refine(s0, h0, s1, h1, 0);
            s0 = s1;
            h0 = h1;
        }
        refiner.refine(s0, h0, s_hi, line.at(s_hi, params.lift_mm), 0);
    }
    if (reverse)
        std::reverse(out.begin(), out.end());
    return out;
}

} // namespace basso::toolpath

// Sweeper::excluded_middle: the bull's cells inside needed_row's range that a
// neighbour cuts as low (see sweep.hpp, "Chains").
//
// A bull's lowest point on a sloped move lies up to R - rc + rc m / sqrt(1 +
// m^2) ahead of a cell's foot (1.23 mm for bull:3.175:0.5 at slope 0.31), and
// the further the smaller |v|. When the moves run across the rows, |v|
// changes along a row, so the one range per row of needed_row holds the whole
// chord of the rows near a shared end, though only a crescent of it has its
// minimum inside the segment: the middle of the chord has it at the shared
// end, and the neighbour sweeps it. That middle is found here per row, so the
// torus roots of its cells are not computed at all.
#include "basso/sim/sweep.hpp"

#include <algorithm>
#include <cmath>

namespace basso::sim {

namespace {

// mm: how far the offsets and distances here are kept from the exact bounds
// (as needed_row's slack; the cell kernels compute them by other formulas).
constexpr double margin = 1e-9;

// A bull: flat radius b, tube radius a, outer radius R.
struct Bull {
    double a, b, R;
};

// The offset alpha(v) of the lowest point (best_offset) is the root of
// phi(alpha) = t'(rho) alpha / rho = m, rho = sqrt(alpha^2 + v^2), and phi
// grows with alpha, so alpha(v) >= A where phi(A, v) <= m, that is where
// t'(rho) / rho <= m / A at rho = sqrt(A^2 + v^2) (on the flat piece t' = 0),
// and alpha(v) <= A where it is >= m / A. t'(rho) / rho grows with rho on the
// torus ((t'/rho)' has the sign of b + a u^3), so both split at the rho*
// where t'/rho = m / A. With u = (rho - b) / a, t' = u / sqrt(1 - u^2), rho*
// is b + a u for the root u of g(u) = u - k (b + a u) sqrt(1 - u^2), k = m /
// A > 0, g(0) < 0 < g(1), or of Q(u) = u^2 - k^2 (b + a u)^2 (1 - u^2) = g(u)
// (u + k (b + a u) sqrt(1 - u^2)), of g's sign and without a square root:
// found by Newton steps kept in the bracket (4-5 of them). The callers step
// 1e-9 off it and check Q's sign there.
double ratio_q(const Bull& t, double k, double u)
{
    const double rho = t.b + t.a * u;
    return u * u - k * k * rho * rho * (1.0 - u * u);
}

double ratio_root(const Bull& t, double k)
{
    // A row's lines ask for one k again and again (a move along Y: every x).
    thread_local double last_a = -1.0, last_b = 0.0, last_k = 0.0, last_u = 0.0;
    if (last_a == t.a && last_b == t.b && last_k == k)
        return last_u;
    const double k2 = k * k;
    double lo = 0.0, hi = 1.0;
    double u = k * t.b / std::sqrt(1.0 + k2 * t.b * t.b); // the root for a = 0
    for (int i = 0; i < 60; ++i) {
        const double rho = t.b + t.a * u, w = 1.0 - u * u;
        const double value = u * u - k2 * rho * rho * w;
        if (value < 0.0)
            lo = u;
        else
            hi = u;
        const double slope = 2.0 * u - k2 * (2.0 * t.a * rho * w - 2.0 * u * rho * rho);
        double next = u - value / slope;
        // At the root the step lands on the end just moved: still Newton's.
        const bool newton = next >= lo && next <= hi;
        if (!newton)
            next = 0.5 * (lo + hi);
        // After a Newton step of 1e-7 the root is good to about 1e-14, far
        // inside the 1e-9 the callers step off it (4.7 steps a root -> 3.7).
        const bool done = (newton && std::abs(next - u) <= 1e-7) || hi - lo <= 1e-13;
        u = next;
        if (done)
            break;
    }
    last_a = t.a;
    last_b = t.b;
    last_k = k;
    last_u = u;
    return u;
}

// A distance V such that every cell with |v| < V has alpha(|v|) >= A +
// margin (at slope m), or -1 if there may be none.
double inner_reach(const Bull& t, double m, double A)
{
    A += margin;
    if (A <= 0.0)
        return t.R;
    if (A >= t.b + t.a * m / std::sqrt(1.0 + m * m)) // alpha(0), the largest
        return -1.0;
    double rho = t.b; // the flat piece's, if the root is not confirmed
    const double u = ratio_root(t, m / A) - 1e-9;
    if (u > 0.0 && ratio_q(t, m / A, u) < 0.0)
        rho = t.b + t.a * u;
    return rho > A ? std::sqrt(rho * rho - A * A) - margin : -1.0;
}

// A distance W such that every cell with |v| > W has alpha(|v|) <= A -
// margin (at slope m); R if there may be none.
double outer_reach(const Bull& t, double m, double A)
{
    A -= margin;
    if (A <= 0.0)
        return t.R;
    if (A >= t.b + t.a * m / std::sqrt(1.0 + m * m))
        return 0.0;
    const double u = ratio_root(t, m / A) + 1e-9;
    if (!(u < 1.0 && ratio_q(t, m / A, u) > 0.0))
        return t.R;
    const double rho = t.b + t.a * u;
    return rho < t.R ? std::sqrt(rho * rho - A * A) + margin : t.R;
}

// A line Y = y across a segment: A(x) = k x + c0 (the offset a cell's
// minimum must beat), v(x) = -uy x + c2.
struct Line {
    double k, c0, uy, c2;
};

// The x range inside [lo, hi] where |v| < V(A(x)) (V = inner_reach, non-
// increasing in A): the cells within V of the segment's line for the
// largest A over that range. V0 from the foot (v = 0) alone may be too wide;
// V1 = V(max A over |v| < V0) <= V0 is not, as the range only narrows.
// False if there is none.
bool middle_of(const Bull& t, double m, const Line& l, double lo, double hi, double& m_lo,
               double& m_hi)
{
    if (l.uy == 0.0)
        return false; // |v| is the same along the line: needed_row's range is exact
    const double foot = l.c2 / l.uy;
    const auto range = [&](double V, double& r0, double& r1) {
        const double half = V / std::abs(l.uy);
        r0 = std::max(lo, foot - half);
        r1 = std::min(hi, foot + half);
        return V >= 0.0 && r0 <= r1;
    };
    const auto largest_A = [&](double r0, double r1) {
        return std::max(l.k * r0 + l.c0, l.k * r1 + l.c0);
    };
    double r0 = std::clamp(foot, lo, hi), r1 = r0;
    if (!range(inner_reach(t, m, largest_A(r0, r1)), r0, r1))
        return false;
    return range(inner_reach(t, m, largest_A(r0, r1)), m_lo, m_hi);
}

// The x range inside [lo, hi] out of which |v| > W(A(x)) (W = outer_reach,
// non-increasing in A), with A's least over [lo, hi]: kept [k_lo, k_hi].
void outer_of(const Bull& t, double m, const Line& l, double lo, double hi, double& k_lo,
              double& k_hi)
{
    k_lo = lo;
    k_hi = hi;
    if (l.uy == 0.0)
        return;
    const double W = outer_reach(t, m, std::min(l.k * lo + l.c0, l.k * hi + l.c0));
    if (W >= t.R)
        return; // (|v| <= R on the whole range: no cell to leave out)
    const double foot = l.c2 / l.uy, half = W / std::abs(l.uy);
    k_lo = std::max(lo, foot - half);
    k_hi = std::min(hi, foot + half);
}

} // namespace

bool Sweeper::excluded_middle(const Frame& f, const Links& links, double y, double& lo, double& hi,
                              double& m_lo, double& m_hi) const
{
    if (!m_bull || f.length == 0.0 || f.slope == 0.0)
        return false;
    const Bull t{m_pieces.back().a, m_pieces.back().b, m_radius};
    const double m = std::abs(f.slope);
    // On this line along(x) = ux x + c1 and v(x) = -uy x + c2 (needed_row's).
    const double dy = y - f.y0;
    const double c1 = dy * f.uy - f.x0 * f.ux;
    const double c2 = dy * f.ux + f.x0 * f.uy;
    const Sweeper::Frame* n = links.next;
    Line next{0, 0, 0, 0};
    if (n) {
        const double ny = y - n->y0;
        next = {n->ux, ny * n->uy - n->x0 * n->ux, n->uy, ny * n->ux + n->x0 * n->uy};
    }
    if (f.slope > 0.0) {
        // Rising: a = -alpha. The minimum is at the start where along - alpha
        // <= 0: the middle, cut by the previous segment (needed_row leaves a
        // shared start's cells out). At the end where along - alpha >= L:
        // the outside, cut by the next segment unless it is at the next
        // one's start too (along' - alpha' <= 0, alpha' >= along': inside
        // for a rising next; a plunge sweeps its whole disc).
        if (links.end_shared && (!n || n->slope > 0.0)) {
            double k_lo, k_hi;
            outer_of(t, m, {f.ux, c1 - f.length, f.uy, c2}, lo, hi, k_lo, k_hi);
            if (n) {
                double n_lo, n_hi;
                outer_of(t, std::abs(n->slope), next, lo, hi, n_lo, n_hi);
                k_lo = std::min(k_lo, n_lo); // kept: either one's cells
                k_hi = std::max(k_hi, n_hi);
            }
            lo = k_lo;
            hi = k_hi;
        }
        return lo <= hi && links.start_shared &&
               middle_of(t, m, {f.ux, c1, f.uy, c2}, lo, hi, m_lo, m_hi);
    }
    // Falling: a = alpha. The minimum is at the start where along + alpha <=
    // 0: the outside, cut by the previous segment. At the end where along +
    // alpha >= L: the middle, cut as low by the next segment (the tool at the
    // end is its start) unless its minimum on it is at that start too: those
    // this segment owns. A plunge next sweeps its whole disc; a falling next
    // has its minimum past its start where alpha'(v') > -along', a middle
    // again; a level or rising one is left alone.
    if (links.start_shared) {
        double k_lo, k_hi;
        outer_of(t, m, {-f.ux, -c1, f.uy, c2}, lo, hi, k_lo, k_hi);
        lo = k_lo;
        hi = k_hi;
    }
    if (!(lo <= hi && links.end_shared))
        return false;
    if (!middle_of(t, m, {-f.ux, f.length - c1, f.uy, c2}, lo, hi, m_lo, m_hi))
        return false;
    if (!n)
        return true;
    if (!(n->slope < 0.0))
        return false;
    double n_lo, n_hi;
    if (!middle_of(t, std::abs(n->slope), {-next.k, -next.c0, next.uy, next.c2}, m_lo, m_hi, n_lo,
                   n_hi))
        return false;
    m_lo = n_lo;
    m_hi = n_hi;
    return true;
}

} // namespace basso::sim

#include "basso/toolpath/pencil.hpp"

#include "basso/core/error.hpp"
#include "basso/morph/cl_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace basso::toolpath {

namespace {

constexpr std::array<std::pair<int, int>, 4> directions{{{0, 1}, {1, 0}, {1, 1}, {1, -1}}};

void require_same_grid(const HeightField& a, const HeightField& b)
{
    if (a.rows() != b.rows() || a.cols() != b.cols() ||
        std::fabs(a.pixel() - b.pixel()) > 1e-9 * b.pixel())
        throw InputError("rest", "the surface left before is not on the relief's grid");
}

} // namespace

std::vector<unsigned char> crease_cells(const HeightField& left, const HeightField& opened,
                                        double min_mm, double width_mm)
{
    require_same_grid(left, opened);
    const int rows = left.rows(), cols = left.cols();
    std::vector<double> d(left.size());
    for (std::size_t i = 0; i < d.size(); ++i)
        d[i] = static_cast<double>(left.heights()[i]) - static_cast<double>(opened.heights()[i]);
    const auto at = [&](int r, int c) {
        return d[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                 static_cast<std::size_t>(c)];
    };
    const auto inside = [&](int r, int c) { return r >= 0 && c >= 0 && r < rows && c < cols; };
    std::vector<unsigned char> out(d.size(), 0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double v = at(r, c);
            if (!(v > min_mm))
                continue;
            // The direction d bends down the most (diagonal steps are sqrt(2) long).
            int best = -1;
            double bend = 0.0;
            for (int k = 0; k < 4; ++k) {
                const auto [dr, dc] = directions[static_cast<std::size_t>(k)];
                if (!inside(r - dr, c - dc) || !inside(r + dr, c + dc))
                    continue;
                const double second = (at(r - dr, c - dc) + at(r + dr, c + dc) - 2 * v) /
                                      (dr != 0 && dc != 0 ? 2.0 : 1.0);
                if (second < bend)
                    bend = second, best = k;
            }
            if (best < 0)
                continue;
            const auto [dr, dc] = directions[static_cast<std::size_t>(best)];
            if (at(r - dr, c - dc) > v || at(r + dr, c + dc) > v)
                continue;
            const double step = left.pixel() * (dr != 0 && dc != 0 ? std::sqrt(2.0) : 1.0);
            const int s = std::max(1, static_cast<int>(std::lround(width_mm / step)));
            double flank = 0.0; // off the grid: nothing left there
            for (int side : {-1, 1}) {
                const int rr = r + side * s * dr, cc = c + side * s * dc;
                flank = std::max(flank, inside(rr, cc) ? at(rr, cc) : 0.0);
            }
            out[left.index(r, c)] = v - flank > min_mm ? 1 : 0;
        }
    return out;
}

std::vector<unsigned char> thinned(std::vector<unsigned char> m, int rows, int cols)
{
    const auto get = [&](int r, int c) -> int {
        return r >= 0 && c >= 0 && r < rows && c < cols
                   ? m[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                       static_cast<std::size_t>(c)] != 0
                   : 0;
    };
    std::vector<std::size_t> remove;
    for (bool changed = true; changed;) {
        changed = false;
        for (int pass = 0; pass < 2; ++pass) {
            remove.clear();
            for (int r = 0; r < rows; ++r)
                for (int c = 0; c < cols; ++c) {
                    if (!get(r, c))
                        continue;
                    // P2..P9 clockwise from north.
                    const int p[8] = {get(r - 1, c),     get(r - 1, c + 1), get(r, c + 1),
                                      get(r + 1, c + 1), get(r + 1, c),     get(r + 1, c - 1),
                                      get(r, c - 1),     get(r - 1, c - 1)};
                    int b = 0, a = 0;
                    for (int k = 0; k < 8; ++k) {
                        b += p[k];
                        a += p[k] == 0 && p[(k + 1) % 8] == 1;
                    }
                    if (b < 2 || b > 6 || a != 1)
                        continue;
                    const bool ok = pass == 0
                                        ? (p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0)
                                        : (p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0);
                    if (ok)
                        remove.push_back(static_cast<std::size_t>(r) *
                                             static_cast<std::size_t>(cols) +
                                         static_cast<std::size_t>(c));
                }
            for (std::size_t i : remove)
                m[i] = 0;
            changed = changed || !remove.empty();
        }
    }
    return m;
}

std::vector<std::vector<std::pair<int, int>>>
trace_chains(const std::vector<unsigned char>& mask, int rows, int cols, std::size_t min_cells)
{
    std::vector<unsigned char> left = mask;
    const auto idx = [&](int r, int c) {
        return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
               static_cast<std::size_t>(c);
    };
    const auto on = [&](int r, int c) {
        return r >= 0 && c >= 0 && r < rows && c < cols && left[idx(r, c)] != 0;
    };
    // Edge neighbours first, then diagonal ones.
    static constexpr int nr[8] = {-1, 0, 1, 0, -1, -1, 1, 1};
    static constexpr int nc[8] = {0, 1, 0, -1, -1, 1, 1, -1};
    const auto neighbours = [&](int r, int c) {
        int n = 0;
        for (int k = 0; k < 8; ++k)
            n += on(r + nr[k], c + nc[k]);
        return n;
    };
    std::vector<std::vector<std::pair<int, int>>> out;
    const auto walk = [&](int r, int c) {
        std::vector<std::pair<int, int>> chain;
        for (bool more = true; more;) {
            chain.emplace_back(r, c);
            left[idx(r, c)] = 0;
            more = false;
            for (int k = 0; k < 8 && !more; ++k)
                if (on(r + nr[k], c + nc[k]))
                    r += nr[k], c += nc[k], more = true;
        }
        if (chain.size() >= min_cells)
            out.push_back(std::move(chain));
    };
    for (int ends_only = 1; ends_only >= 0; --ends_only)
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c)
                if (on(r, c) && (!ends_only || neighbours(r, c) <= 1))
                    walk(r, c);
    return out;
}

namespace {

/// Three passes of [1 2 1] / 4 over the interior points.
void smooth(std::vector<std::pair<double, double>>& xy)
{
    for (int pass = 0; pass < 3 && xy.size() > 2; ++pass) {
        std::vector<std::pair<double, double>> next = xy;
        for (std::size_t k = 1; k + 1 < xy.size(); ++k) {
            next[k].first = 0.25 * (xy[k - 1].first + 2 * xy[k].first + xy[k + 1].first);
            next[k].second = 0.25 * (xy[k - 1].second + 2 * xy[k].second + xy[k + 1].second);
        }
        xy = std::move(next);
    }
}

/// Douglas-Peucker in XY: the points to keep so that every dropped point
/// lies within `tol` of the chord that replaces it.
void simplify(const std::vector<std::pair<double, double>>& xy, std::size_t i, std::size_t k,
              double tol, std::vector<char>& keep)
{
    if (k <= i + 1)
        return;
    const double dx = xy[k].first - xy[i].first, dy = xy[k].second - xy[i].second;
    const double len = std::hypot(dx, dy);
    std::size_t worst = i;
    double far = tol;
    for (std::size_t j = i + 1; j < k; ++j) {
        const double ex = xy[j].first - xy[i].first, ey = xy[j].second - xy[i].second;
        const double d = len > 0 ? std::fabs(ex * dy - ey * dx) / len : std::hypot(ex, ey);
        if (d > far)
            far = d, worst = j;
    }
    if (worst == i)
        return;
    keep[worst] = 1;
    simplify(xy, i, worst, tol, keep);
    simplify(xy, worst, k, tol, keep);
}

} // namespace

std::vector<Pass> pencil_passes(const DropCutter& drop, const HeightField& left,
                                const HeightField& opened, const PencilParams& params)
{
    const int rows = left.rows(), cols = left.cols();
    const auto mask =
        thinned(crease_cells(left, opened, params.min_mm, params.width_mm), rows, cols);
    const auto min_cells =
        static_cast<std::size_t>(std::max(2.0, std::ceil(params.min_length_mm / left.pixel())));
    std::vector<Pass> out;
    for (const auto& chain : trace_chains(mask, rows, cols, min_cells)) {
        std::vector<std::pair<double, double>> xy;
        xy.reserve(chain.size());
        for (const auto& [r, c] : chain)
            xy.emplace_back(left.x_of(c), left.y_of(r));
        smooth(xy);
        std::vector<char> keep(xy.size(), 0);
        keep.front() = keep.back() = 1;
        simplify(xy, 0, xy.size() - 1, 0.25 * left.pixel(), keep);
        std::size_t from = 0;
        for (std::size_t k = 1; k < xy.size(); ++k) {
            if (!keep[k])
                continue;
            Pass pass; // straight in XY: the fit's vertical rule measures along it
            pass.points = drop_profile(drop, xy[from].first, xy[from].second, xy[k].first,
                                       xy[k].second, params.profile);
            if (pass.points.size() >= 2)
                out.push_back(std::move(pass));
            from = k;
        }
    }
    return out;
}

void cut_along(HeightField& left, const std::vector<Pass>& passes, const tool::Cutter& cutter)
{
    const double px = left.pixel(), radius = cutter.radius();
    const int reach = static_cast<int>(std::ceil(radius / px));
    const int rows = left.rows(), cols = left.cols();
    for (const Pass& pass : passes)
        for (const Vec3& p : pass.points) {
            const int c0 = static_cast<int>(std::floor(p.x / px - 0.5));
            const int r0 = rows - 1 - static_cast<int>(std::floor(p.y / px - 0.5));
            for (int r = std::max(0, r0 - reach); r <= std::min(rows - 1, r0 + reach + 1); ++r)
                for (int c = std::max(0, c0 - reach); c <= std::min(cols - 1, c0 + reach + 1);
                     ++c) {
                    const double dist = std::hypot(left.x_of(c) - p.x, left.y_of(r) - p.y);
                    if (dist > radius)
                        continue;
                    const double z = p.z + cutter.height_at(dist);
                    float& v = left.at(r, c);
                    if (z < v)
                        v = static_cast<float>(z);
                }
        }
}

PencilPlan plan_pencil(const HeightField& relief, const DropCutter& drop, const RestSettings& rest,
                       double tolerance_mm, const ProfileParams& profile)
{
    const tool::Cutter& cutter = drop.cutter();
    const double min_mm =
        rest.min_mm < 0 ? default_rest_min_tolerances * tolerance_mm : rest.min_mm;
    const double margin = rest.margin_mm < 0 ? rest_default_margin(cutter) : rest.margin_mm;
    HeightField left = rest.left ? *rest.left : surface_left_by(relief, rest.from);
    const HeightField opened = morph::opening(relief, cutter);
    require_same_grid(left, opened);
    PencilParams p;
    p.min_mm = min_mm;
    p.width_mm = std::max(rest_default_margin(cutter), relief.pixel());
    p.min_length_mm = std::max(2.0 * p.width_mm, 3.0 * relief.pixel());
    p.profile = profile;
    PencilPlan plan;
    plan.passes = pencil_passes(drop, left, opened, p);
    for (std::size_t k = 0; k < plan.passes.size(); ++k)
        plan.creases += k == 0 || distance(plan.passes[k - 1].points.back(),
                                           plan.passes[k].points.front()) > 1e-9;
    cut_along(left, plan.passes, cutter);
    plan.remaining = rest_region(left, opened, min_mm, margin);
    return plan;
}

} // namespace basso::toolpath

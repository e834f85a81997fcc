#include "basso/toolpath/roughing.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::toolpath {

namespace {

/// Intervals [t0, t1] of the X line at `y` (within [x0, x1]) where the tool
/// may stand at `z`: drop + allowance <= z all along, not only at samples —
/// a cell entering the cutter's rim between two samples (a narrow peak, a
/// wall corner) would otherwise be cut through.
class SpanScan {
public:
    SpanScan(const DropCutter& drop, double y, double z, const RoughParams& p)
        : m_drop(drop), m_y(y), m_z(z), m_p(p)
    {
    }

    std::vector<std::pair<double, double>> run(double x0, double x1)
    {
        const int n = std::max(1, static_cast<int>(std::ceil((x1 - x0) / m_p.sample_mm)));
        bool was = free(x0);
        if (was)
            open(x0);
        double prev = x0;
        for (int k = 1; k <= n; ++k) {
            const double x = k == n ? x1 : x0 + (x1 - x0) * k / n;
            const bool now = free(x);
            if (was && now) {
                free_run(prev, x, 0);
            } else if (now) {
                const double e = edge(prev, x, false);
                open(e);
                free_run(e, x, 0);
            } else if (was) {
                const double e = edge(prev, x, true);
                free_run(prev, e, 0);
                close(e);
            }
            was = now;
            prev = x;
        }
        close(x1);
        return std::move(m_out);
    }

private:
    bool free(double x) const { return m_drop.at(x, m_y) + m_p.allowance_mm <= m_z; }

    /// The transition between lo and hi (one free, one not) by bisection; returns the free side.
    double edge(double lo, double hi, bool lo_free) const
    {
        for (int k = 0; k < 40 && hi - lo > 1e-4; ++k) {
            const double mid = 0.5 * (lo + hi);
            (free(mid) == lo_free ? lo : hi) = mid;
        }
        return lo_free ? lo : hi;
    }

    /// a and b are free and the span is open: proves the tool free between
    /// (DropCutter::segment_bound) or splits and closes around what blocks it.
    void free_run(double a, double b, int depth)
    {
        if (m_drop.segment_bound(a, m_y, b, m_y) + m_p.allowance_mm <= m_z)
            return;
        if (b - a <= 1e-4 || depth > 40) { // a sliver that cannot be proven free: skip it
            close(a);
            open(b);
            return;
        }
        const double m = 0.5 * (a + b);
        if (free(m)) {
            free_run(a, m, depth + 1);
            free_run(m, b, depth + 1);
            return;
        }
        const double e1 = edge(a, m, true), e2 = edge(m, b, false);
        free_run(a, e1, depth + 1);
        close(e1);
        open(e2);
        free_run(e2, b, depth + 1);
    }

    void open(double x)
    {
        m_start = x;
        m_open = true;
    }
    void close(double x)
    {
        if (m_open && x > m_start)
            m_out.emplace_back(m_start, x);
        m_open = false;
    }

    const DropCutter& m_drop;
    double m_y, m_z;
    const RoughParams& m_p;
    std::vector<std::pair<double, double>> m_out;
    double m_start = 0.0;
    bool m_open = false;
};

std::vector<std::pair<double, double>> free_spans(const DropCutter& drop, double y, double x0,
                                                  double x1, double z, const RoughParams& p)
{
    return SpanScan(drop, y, z, p).run(x0, x1);
}

/// Passes of one layer, unordered.
std::vector<Pass> layer_passes(const DropCutter& drop, const Boundary& boundary, double z,
                               const RoughParams& p)
{
    const double h = boundary.height();
    const int lines = std::max(1, static_cast<int>(std::ceil(h / p.stepover_mm - 1e-9)) + 1);
    std::vector<std::vector<Pass>> per_line(static_cast<std::size_t>(lines));
#pragma omp parallel for schedule(dynamic, 4)
    for (int k = 0; k < lines; ++k) {
        const double y = lines > 1 ? h * k / (lines - 1) : 0.5 * h;
        for (auto [b0, b1] : boundary.clip(0.0, y, 1.0, 0.0, 0.0, boundary.width()))
            for (auto [t0, t1] : free_spans(drop, y, b0, b1, z, p)) {
                Pass pass;
                pass.plane = PassPlane::vertical_xz;
                pass.points = {{t0, y, z}, {t1, y, z}};
                per_line[static_cast<std::size_t>(k)].push_back(std::move(pass));
            }
    }
    std::vector<Pass> out;
    for (auto& line : per_line)
        for (auto& pass : line)
            out.push_back(std::move(pass));
    return out;
}

/// Greedy nearest-end ordering (reversing passes as needed).
void order_greedy(std::vector<Pass>& passes, Vec3 from)
{
    for (std::size_t i = 0; i < passes.size(); ++i) {
        std::size_t best = i;
        bool flip = false;
        double best_d = std::numeric_limits<double>::infinity();
        for (std::size_t j = i; j < passes.size(); ++j) {
            const Vec3& s = passes[j].points.front();
            const Vec3& e = passes[j].points.back();
            const double ds = std::hypot(s.x - from.x, s.y - from.y);
            const double de = std::hypot(e.x - from.x, e.y - from.y);
            if (ds < best_d) {
                best_d = ds;
                best = j;
                flip = false;
            }
            if (de < best_d) {
                best_d = de;
                best = j;
                flip = true;
            }
        }
        std::swap(passes[i], passes[best]);
        if (flip)
            std::reverse(passes[i].points.begin(), passes[i].points.end());
        from = passes[i].points.back();
    }
}

} // namespace

std::vector<Pass> roughing_passes(const DropCutter& drop, const Boundary& boundary,
                                  const RoughParams& params)
{
    if (!(params.stepdown_mm > 0) || !std::isfinite(params.stepdown_mm))
        throw InputError("stepdown", "must be a depth > 0 mm");
    if (!(params.allowance_mm >= 0) || !std::isfinite(params.allowance_mm))
        throw InputError("allowance", "must be 0 mm or more");
    if (!(params.stepover_mm > 0))
        throw InputError("rough stepover", "roughing stepover must be > 0");
    const double bottom = drop.floor_z() + params.allowance_mm;
    std::vector<Pass> out;
    if (bottom >= params.top_z_mm)
        return out; // the allowance leaves nothing to rough
    Vec3 from{0, 0, params.top_z_mm};
    for (int k = 1;; ++k) {
        const double z = std::max(bottom, params.top_z_mm - k * params.stepdown_mm);
        std::vector<Pass> layer = layer_passes(drop, boundary, z, params);
        order_greedy(layer, from);
        if (!layer.empty())
            from = layer.back().points.back();
        for (auto& pass : layer)
            out.push_back(std::move(pass));
        if (z <= bottom)
            break;
    }
    return out;
}

} // namespace basso::toolpath

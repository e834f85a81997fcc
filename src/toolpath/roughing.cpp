#include "basso/toolpath/roughing.hpp"

#include "basso/core/error.hpp"

#include "basso/toolpath/grid_line_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::toolpath {

namespace {

/// One roughing line (an X line at `y`) for every layer: the exact
/// drop-cutter at its ends and at every cell centre's X between them
/// (GridLineScan), from which each layer's free intervals follow exactly.
/// Between two neighbouring samples no cell's column lies strictly inside,
/// so each cell's contribution is monotone there: drop <= the higher end
/// (both ends free: free all along), and with one end free the blocked part
/// is a single interval reaching the other end (the contributions falling
/// from the free end stay below the level), found by bisection to 1e-4 mm.
/// Both ends blocked counts as blocked (a gap narrower than a cell is left).
/// On triangles a face may peak inside an interval (GridLineScan): there an
/// interval counts as free only where GridLineScan::face_dip proves every
/// face below the level, bisected down to 1e-4 mm (what it cannot prove is
/// left as blocked).
class LineScan {
public:
    LineScan(const GridRaster& grid, double y, double x0, double x1)
        : m_line(grid, y), m_triangles(grid.drop().surface() == Surface::triangles)
    {
        m_s.push_back(x0);
        const double px = grid.drop().relief().pixel();
        const int cols = grid.drop().relief().cols();
        for (int a = std::max(0, static_cast<int>(std::floor(x0 / px - 0.5)) + 1); a < cols; ++a) {
            const double s = m_line.along(a);
            if (!(s < x1))
                break;
            if (s > x0)
                m_s.push_back(s);
        }
        if (x1 > x0)
            m_s.push_back(x1);
        for (double s : m_s)
            m_z.push_back(m_line.at(s).z);
    }

    /// Intervals [t0, t1] where the tool may stand at z: drop + allowance <= z all along.
    std::vector<std::pair<double, double>> free_spans(double z, double allowance) const
    {
        std::vector<std::pair<double, double>> out;
        if (m_triangles) {
            for (std::size_t i = 1; i < m_s.size(); ++i)
                face_spans(m_s[i - 1], m_z[i - 1] + allowance <= z, m_s[i], m_z[i] + allowance <= z,
                           z - allowance, 0, out);
            return out;
        }
        bool open = false;
        double start = 0.0;
        for (std::size_t i = 0; i < m_s.size(); ++i) {
            const bool now = m_z[i] + allowance <= z;
            if (i == 0) {
                if (now) {
                    open = true;
                    start = m_s[0];
                }
                continue;
            }
            const bool was = m_z[i - 1] + allowance <= z;
            if (was && !now) {
                const double e = edge(m_s[i - 1], m_s[i], true, z, allowance);
                if (e > start)
                    out.emplace_back(start, e);
                open = false;
            } else if (!was && now) {
                start = edge(m_s[i - 1], m_s[i], false, z, allowance);
                open = true;
            }
        }
        if (open && m_s.back() > start)
            out.emplace_back(start, m_s.back());
        return out;
    }

private:
    /// The free parts of [lo, hi] on triangles, appended to out (merged with
    /// a span ending at lo).
    void face_spans(double lo, bool lo_free, double hi, bool hi_free, double level, int depth,
                    std::vector<std::pair<double, double>>& out) const
    {
        if (lo_free && hi_free && !(m_line.face_dip(lo, level, hi, level, 0.0) > 0.0)) {
            if (!out.empty() && out.back().second == lo)
                out.back().second = hi;
            else if (hi > lo)
                out.emplace_back(lo, hi);
            return;
        }
        if ((!lo_free && !hi_free) || hi - lo <= 1e-4 || depth > 40)
            return;
        const double mid = 0.5 * (lo + hi);
        const bool mid_free = m_line.at(mid).z <= level;
        face_spans(lo, lo_free, mid, mid_free, level, depth + 1, out);
        face_spans(mid, mid_free, hi, hi_free, level, depth + 1, out);
    }

    /// The transition between lo and hi (one free at z, one not); returns the free side.
    double edge(double lo, double hi, bool lo_free, double z, double allowance) const
    {
        for (int k = 0; k < 40 && hi - lo > 1e-4; ++k) {
            const double mid = 0.5 * (lo + hi);
            const bool free = m_line.at(mid).z + allowance <= z;
            (free == lo_free ? lo : hi) = mid;
        }
        return lo_free ? lo : hi;
    }

    GridLineScan m_line;
    bool m_triangles;
    std::vector<double> m_s, m_z; // samples and the exact drop-cutter there
};

/// Passes of every layer (layers[i] the Z of layer i), unordered within a layer.
std::vector<std::vector<Pass>> layer_passes(const DropCutter& drop, const Boundary& boundary,
                                            const std::vector<double>& layers, const RoughParams& p)
{
    const GridRaster grid(drop, GridAxis::x);
    const double h = boundary.height();
    const int lines = std::max(1, static_cast<int>(std::ceil(h / p.stepover_mm - 1e-9)) + 1);
    // per_line[k][layer]: the passes of line k in that layer.
    std::vector<std::vector<std::vector<Pass>>> per_line(
        static_cast<std::size_t>(lines), std::vector<std::vector<Pass>>(layers.size()));
#pragma omp parallel for schedule(dynamic, 4)
    for (int k = 0; k < lines; ++k) {
        const double y = lines > 1 ? h * k / (lines - 1) : 0.5 * h;
        for (auto [b0, b1] : boundary.clip(0.0, y, 1.0, 0.0, 0.0, boundary.width())) {
            const LineScan scan(grid, y, b0, b1);
            for (std::size_t l = 0; l < layers.size(); ++l)
                for (auto [t0, t1] : scan.free_spans(layers[l], p.allowance_mm)) {
                    Pass pass;
                    pass.plane = PassPlane::vertical_xz;
                    pass.points = {{t0, y, layers[l]}, {t1, y, layers[l]}};
                    per_line[static_cast<std::size_t>(k)][l].push_back(std::move(pass));
                }
        }
    }
    std::vector<std::vector<Pass>> out(layers.size());
    for (auto& line : per_line)
        for (std::size_t l = 0; l < layers.size(); ++l)
            for (auto& pass : line[l])
                out[l].push_back(std::move(pass));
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
    std::vector<double> layers;
    for (int k = 1;; ++k) {
        layers.push_back(std::max(bottom, params.top_z_mm - k * params.stepdown_mm));
        if (layers.back() <= bottom)
            break;
    }
    Vec3 from{0, 0, params.top_z_mm};
    for (std::vector<Pass>& layer : layer_passes(drop, boundary, layers, params)) {
        order_greedy(layer, from);
        if (!layer.empty())
            from = layer.back().points.back();
        for (auto& pass : layer)
            out.push_back(std::move(pass));
    }
    return out;
}

} // namespace basso::toolpath

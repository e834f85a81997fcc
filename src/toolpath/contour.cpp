#include "basso/toolpath/contour.hpp"

#include "basso/core/error.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/morph/cl_triangles.hpp"
#include "basso/toolpath/profile.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

namespace basso::toolpath {

namespace {

/// Marching squares on the grid of cell centres at level z: segments between
/// edge ids (edge id = 2 * (r * cols + c) + {0: horizontal to c+1, 1: vertical to r+1}).
struct Segments {
    std::vector<std::pair<long, long>> seg;
};

/// Where the drop-cutter crosses level z between `out` (drop <= z) and `in`
/// (drop > z): regula falsi (Illinois) down to 1e-5 mm, returning the outer
/// end, so the point is within 1e-5 mm of the level and never inside it.
Vec3 crossing(const DropCutter& drop, Vec3 out, double f_out, Vec3 in, double f_in, double z)
{
    for (int it = 0; it < 60 && std::hypot(in.x - out.x, in.y - out.y) > 1e-5; ++it) {
        const double t = std::clamp(f_out / (f_out - f_in), 0.05, 0.95);
        const Vec3 m{out.x + t * (in.x - out.x), out.y + t * (in.y - out.y), z};
        const double f = drop.at(m.x, m.y) - z;
        if (f <= 0) {
            out = m, f_out = f;
            f_in *= 0.5; // Illinois: keeps the far end moving
        } else {
            in = m, f_in = f;
            f_out *= 0.5;
        }
    }
    return {out.x, out.y, z};
}

/// The contour point on grid edge `id`: on the exact level of the
/// drop-cutter when the cell centres bracket it (they do unless the rim
/// margin shifts a value across z), else linearly interpolated (and lifted
/// later if it lies inside).
Vec3 edge_point(const DropCutter& drop, const HeightField& cl, long id, double z)
{
    const long cell = id / 2;
    const int r = static_cast<int>(cell / cl.cols()), c = static_cast<int>(cell % cl.cols());
    const int r2 = (id % 2) ? r + 1 : r, c2 = (id % 2) ? c : c + 1;
    const double a = cl.at(r, c), b = cl.at(r2, c2);
    const double t = std::clamp((z - a) / (b - a), 0.0, 1.0);
    const Vec3 pa{cl.x_of(c), cl.y_of(r), z}, pb{cl.x_of(c2), cl.y_of(r2), z};
    const double fa = drop.at(pa.x, pa.y) - z, fb = drop.at(pb.x, pb.y) - z;
    if (fa <= 0 && fb > 0)
        return crossing(drop, pa, fa, pb, fb, z);
    if (fb <= 0 && fa > 0)
        return crossing(drop, pb, fb, pa, fa, z);
    return {pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y), z};
}

std::vector<std::vector<long>> chains_at(const HeightField& cl, double z)
{
    const int rows = cl.rows(), cols = cl.cols();
    auto id = [cols](int r, int c, int v) { return 2L * (static_cast<long>(r) * cols + c) + v; };
    std::unordered_map<long, std::vector<long>> adj;
    for (int r = 0; r + 1 < rows; ++r)
        for (int c = 0; c + 1 < cols; ++c) {
            const bool a = cl.at(r, c) > z, b = cl.at(r, c + 1) > z;
            const bool d = cl.at(r + 1, c) > z, e = cl.at(r + 1, c + 1) > z;
            // Crossed edges: top (r, c)-(r, c+1), bottom (r+1, c)-(r+1, c+1), left, right.
            std::vector<long> x;
            if (a != b)
                x.push_back(id(r, c, 0));
            if (b != e)
                x.push_back(id(r, c + 1, 1));
            if (d != e)
                x.push_back(id(r + 1, c, 0));
            if (a != d)
                x.push_back(id(r, c, 1));
            for (std::size_t k = 0; k + 1 < x.size(); k += 2) {
                adj[x[k]].push_back(x[k + 1]);
                adj[x[k + 1]].push_back(x[k]);
            }
        }
    std::vector<std::vector<long>> chains;
    while (!adj.empty()) {
        // Start at an open end if there is one, so open chains come out whole.
        long start = adj.begin()->first;
        for (const auto& [k, v] : adj)
            if (v.size() == 1) {
                start = k;
                break;
            }
        std::vector<long> chain{start};
        long cur = start;
        while (true) {
            auto it = adj.find(cur);
            if (it == adj.end() || it->second.empty())
                break;
            const long next = it->second.back();
            it->second.pop_back();
            if (it->second.empty())
                adj.erase(it);
            auto jt = adj.find(next);
            if (jt != adj.end()) {
                auto& v = jt->second;
                v.erase(std::find(v.begin(), v.end(), cur));
                if (v.empty())
                    adj.erase(jt);
            }
            chain.push_back(next);
            cur = next;
        }
        adj.erase(start);
        if (chain.size() > 1)
            chains.push_back(std::move(chain));
    }
    return chains;
}

/// The old way for a chord the level cannot follow: the drop-cutter
/// profile from points.back() to p, each point lifted to max(z, drop).
void lifted_profile(const DropCutter& drop, std::vector<Vec3>& points, const Vec3& p, double z,
                    const ContourParams& params)
{
    ProfileParams pp;
    pp.step_mm = std::max(0.01, drop.relief().pixel() / 2);
    pp.below_mm = 0.03 * params.tolerance_mm;
    pp.above_mm = 0.3 * params.tolerance_mm;
    pp.min_step_mm = 0.002;
    const Vec3 a = points.back();
    const std::vector<Vec3> prof = drop_profile(drop, a.x, a.y, p.x, p.y, pp);
    for (std::size_t k = 1; k < prof.size(); ++k)
        points.push_back({prof[k].x, prof[k].y, std::max(z, prof[k].z)});
}

/// The level-z point nearest the chord a-b's midpoint along its normal,
/// searched out to a pixel on either side; nullopt when there is none.
std::optional<Vec3> level_midpoint(const DropCutter& drop, const Vec3& a, const Vec3& b, double z)
{
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (!(len > 0))
        return std::nullopt;
    const Vec3 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), z};
    const double nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len;
    const double fm = drop.at(m.x, m.y) - z;
    const double reach = drop.relief().pixel();
    for (double s = reach / 16; s <= reach * 1.0001; s *= 2)
        for (const double sign : {1.0, -1.0}) {
            const Vec3 q{m.x + sign * s * nx, m.y + sign * s * ny, z};
            const double fq = drop.at(q.x, q.y) - z;
            if ((fq <= 0) != (fm <= 0))
                return fm <= 0 ? crossing(drop, m, fm, q, fq, z) : crossing(drop, q, fq, m, fm, z);
        }
    return fm <= 0 ? std::optional<Vec3>(m) : std::nullopt;
}

/// Appends the contour from points.back() to p (both on the level): chords
/// are split at level points while the drop-cutter along them rises more
/// than below_mm over z or the level curve strays more than above_mm from
/// them; a chord that cannot be split (a wall a flat end mill meets edge on,
/// a level point off the chord's normal) follows the drop-cutter profile
/// instead, each point lifted to max(z, drop-cutter).
void append_segment(const DropCutter& drop, const DropCutter& level, std::vector<Vec3>& points,
                    const Vec3& p, double z, const ContourParams& params)
{
    if (points.empty()) {
        points.push_back({p.x, p.y, std::max(z, drop.at(p.x, p.y))});
        return;
    }
    const double below = 0.03 * params.tolerance_mm, above = 0.3 * params.tolerance_mm;
    std::vector<Vec3> todo{p};
    while (!todo.empty()) {
        const Vec3 a = points.back(), b = todo.back();
        const bool on_level = a.z == z && b.z == z;
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        std::optional<Vec3> m =
            on_level && len > 0.002 ? level_midpoint(level, a, b, z) : std::nullopt;
        const double off = m ? std::hypot(m->x - 0.5 * (a.x + b.x), m->y - 0.5 * (a.y + b.y)) : 0;
        if (off > 0.5 * len || todo.size() > 40)
            m.reset(); // the level turns away from the chord: splitting would not converge
        const bool clear = drop.segment_bound(a.x, a.y, b.x, b.y) <= z + below;
        if (on_level && clear && off <= above) {
            points.push_back(b);
            todo.pop_back();
        } else if (m) {
            todo.push_back(*m);
        } else {
            todo.pop_back();
            lifted_profile(drop, points, b, z, params);
        }
    }
}

} // namespace

std::vector<Pass> contour_passes(const DropCutter& drop, const Boundary& boundary,
                                 const ContourParams& params)
{
    if (!(params.z_step_mm > 0) || !std::isfinite(params.z_step_mm))
        throw InputError("stepdown", "contour spacing must be > 0 mm");
    // The drop-cutter at the cell centres, of the surface the drop-cutter models.
    const HeightField cl = drop.surface() == Surface::triangles
                               ? morph::cl_surface_triangles(drop.relief(), drop.cutter())
                               : morph::cl_surface(drop.relief(), drop.cutter());
    const DropCutter level(drop.relief(), drop.cutter(), params.level_margin_mm, drop.surface());
    const auto range = std::minmax_element(cl.heights().begin(), cl.heights().end());
    const double top = *range.second, floor = *range.first;
    std::vector<Pass> out;
    for (double z = top - params.z_step_mm; z > floor + 1e-6; z -= params.z_step_mm)
        for (const auto& chain : chains_at(cl, z)) {
            Pass pass;
            pass.plane = PassPlane::horizontal;
            for (long e : chain) {
                Vec3 p = edge_point(level, cl, e, z);
                if (!boundary.inside(p.x, p.y)) {
                    if (pass.points.size() > 1)
                        out.push_back(pass);
                    pass.points.clear();
                    continue;
                }
                append_segment(drop, level, pass.points, p, z, params);
            }
            if (pass.points.size() > 1)
                out.push_back(std::move(pass));
        }
    return out;
}

} // namespace basso::toolpath

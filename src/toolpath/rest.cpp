#include "basso/toolpath/rest.hpp"

#include "basso/core/error.hpp"
#include "basso/core/linearize.hpp"
#include "basso/morph/cl_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::toolpath {

double rest_default_margin(const tool::Cutter& cutter)
{
    // A tapered ball's radius is its shank's: growing a detail region by
    // that would turn most of a relief into "rest".
    return cutter.shape() == tool::Shape::tapered_ball ? cutter.tip_radius() : cutter.radius();
}

HeightField surface_left_by(const HeightField& relief, const std::vector<tool::Cutter>& tools)
{
    if (tools.empty())
        throw InputError("rest", "needs the tools that finished the relief before");
    HeightField left = morph::opening(relief, tools.front());
    for (std::size_t k = 1; k < tools.size(); ++k) {
        const HeightField other = morph::opening(relief, tools[k]);
        for (std::size_t i = 0; i < left.size(); ++i)
            left.heights()[i] = std::min(left.heights()[i], other.heights()[i]);
    }
    return left;
}

RestRegion rest_region(const HeightField& left, const HeightField& opened, double min_mm,
                       double margin_mm)
{
    if (!(min_mm >= 0) || !std::isfinite(min_mm))
        throw InputError("rest min", "must be 0 mm or more");
    if (!(margin_mm >= 0) || !std::isfinite(margin_mm))
        throw InputError("rest margin", "must be 0 mm or more");
    if (left.rows() != opened.rows() || left.cols() != opened.cols() ||
        std::fabs(left.pixel() - opened.pixel()) > 1e-9 * opened.pixel())
        throw InputError("rest", "the surface left before is not on the relief's grid");
    std::vector<unsigned char> cells(opened.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
        // The comparison in double: float differences of nearby heights are exact.
        const double excess =
            static_cast<double>(left.heights()[i]) - static_cast<double>(opened.heights()[i]);
        cells[i] = excess > min_mm ? 1 : 0;
    }
    return RestRegion(opened.rows(), opened.cols(), opened.pixel(), std::move(cells))
        .grown(margin_mm);
}

RestRegion rest_region_for(const HeightField& relief, const tool::Cutter& cutter,
                           const RestSettings& settings, double tolerance_mm)
{
    const double min_mm =
        settings.min_mm < 0 ? default_rest_min_tolerances * tolerance_mm : settings.min_mm;
    const double margin = settings.margin_mm < 0 ? rest_default_margin(cutter) : settings.margin_mm;
    const HeightField opened = morph::opening(relief, cutter);
    if (settings.left)
        return rest_region(*settings.left, opened, min_mm, margin);
    return rest_region(surface_left_by(relief, settings.from), opened, min_mm, margin);
}

std::vector<Pass> clip_passes(const std::vector<Pass>& passes, const RestRegion& region)
{
    std::vector<Pass> out;
    for (const Pass& pass : passes) {
        Pass piece;
        piece.plane = pass.plane;
        auto flush = [&] {
            if (piece.points.size() >= 2)
                out.push_back(std::move(piece));
            piece = Pass{};
            piece.plane = pass.plane;
        };
        const auto& pts = pass.points;
        if (pts.size() == 1 && region.inside(pts[0].x, pts[0].y))
            out.push_back(pass);
        for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
            const Vec3 a = pts[k], b = pts[k + 1];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            auto at = [&](double t) {
                const double s = len > 0 ? t / len : 0.0;
                return Vec3{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)};
            };
            if (len <= 0) { // vertical move: keep it with its cell
                if (region.inside(a.x, a.y) && !piece.points.empty())
                    piece.points.push_back(b);
                continue;
            }
            const auto spans =
                region.clip(a.x, a.y, (b.x - a.x) / len, (b.y - a.y) / len, 0.0, len);
            for (const auto& [t0, t1] : spans) {
                const bool continues =
                    t0 <= 1e-9 && !piece.points.empty() && distance(piece.points.back(), a) < 1e-9;
                if (!continues) {
                    flush();
                    piece.points.push_back(at(t0));
                }
                piece.points.push_back(t1 >= len - 1e-9 ? b : at(t1));
            }
            if (spans.empty() || spans.back().second < len - 1e-9)
                flush();
        }
        flush();
    }
    std::erase_if(out, [](const Pass& p) {
        double len = 0.0;
        for (std::size_t k = 1; k < p.points.size(); ++k)
            len += distance(p.points[k - 1], p.points[k]);
        return len < 1e-6;
    });
    return out;
}

namespace {

/// The part of segment a-b (3D length) over region cells.
double length_inside(const RestRegion& region, const Vec3& a, const Vec3& b)
{
    const double len3 = distance(a, b), len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < 1e-12)
        return region.inside(a.x, a.y) ? len3 : 0.0;
    double in = 0.0;
    for (const auto& [t0, t1] : region.clip(a.x, a.y, (b.x - a.x) / len, (b.y - a.y) / len, 0, len))
        in += t1 - t0;
    return len3 * in / len;
}

} // namespace

RegionUse use_inside(const Toolpath& path, const RestRegion& region)
{
    RegionUse use;
    Vec3 at{0, 0, 0};
    bool known = false;
    double feed = 0.0;
    std::vector<Vec3> pts;
    for (const Move& m : path.moves) {
        if (const auto* f = std::get_if<FeedRate>(&m))
            feed = f->mm_per_min;
        const Vec3* end = motion_end(m);
        if (!end)
            continue;
        if (known && !std::holds_alternative<Rapid>(m)) {
            pts.clear();
            if (const auto* a = std::get_if<Arc>(&m))
                linearize(curve(at, *a), 0.001, pts);
            else if (const auto* sp = std::get_if<Spline>(&m))
                linearize(curve(at, *sp), 0.001, pts);
            else
                pts.push_back(*end);
            double in = 0.0;
            Vec3 from = at;
            for (const Vec3& p : pts) {
                in += length_inside(region, from, p);
                from = p;
            }
            use.cut_mm += in;
            if (feed > 0)
                use.feed_s += 60.0 * in / feed;
        }
        at = *end;
        known = true;
    }
    return use;
}

namespace {

/// Whether b continues a along one XY line, the same way, within max_gap.
bool continues_line(const Pass& a, const Pass& b, double max_gap)
{
    const Vec3 &a0 = a.points.front(), &a1 = a.points.back();
    const Vec3 &b0 = b.points.front(), &b1 = b.points.back();
    const double ux = a1.x - a0.x, uy = a1.y - a0.y, vx = b1.x - b0.x, vy = b1.y - b0.y;
    const double la = std::hypot(ux, uy), lb = std::hypot(vx, vy);
    const double gx = b0.x - a1.x, gy = b0.y - a1.y, gap = std::hypot(gx, gy);
    if (la < 1e-9 || lb < 1e-9 || gap > max_gap || gap < 1e-9)
        return false;
    // Same direction, and the gap along it (1e-6 mm across: lines are exact).
    return (ux * vx + uy * vy) > (1 - 1e-12) * la * lb && (ux * gx + uy * gy) > 0 &&
           std::fabs(ux * gy - uy * gx) / la < 1e-6 &&
           std::fabs(ux * (b1.y - a0.y) - uy * (b1.x - a0.x)) / la < 1e-6;
}

} // namespace

std::vector<Pass> bridge_gaps(std::vector<Pass> passes, const DropCutter& drop, double max_gap_mm,
                              const ProfileParams& profile)
{
    std::vector<Pass> out;
    for (Pass& pass : passes) {
        if (pass.points.empty())
            continue;
        if (out.empty() || !continues_line(out.back(), pass, max_gap_mm)) {
            out.push_back(std::move(pass));
            continue;
        }
        Pass& into = out.back();
        const Vec3 a = into.points.back(), b = pass.points.front();
        const std::vector<Vec3> over = drop_profile(drop, a.x, a.y, b.x, b.y, profile);
        for (std::size_t k = 1; k + 1 < over.size(); ++k)
            into.points.push_back(over[k]);
        into.points.insert(into.points.end(), pass.points.begin(), pass.points.end());
    }
    return out;
}

std::vector<FittedPass> join_on_surface(std::vector<FittedPass> passes, const DropCutter& drop,
                                        double max_mm, const ProfileParams& profile, double lift_mm)
{
    std::vector<FittedPass> out;
    for (FittedPass& pass : passes) {
        if (out.empty()) {
            out.push_back(std::move(pass));
            continue;
        }
        FittedPass& into = out.back();
        const Vec3 a = into.end(), b = pass.start;
        if (std::hypot(b.x - a.x, b.y - a.y) > max_mm) {
            out.push_back(std::move(pass));
            continue;
        }
        const std::vector<Vec3> over = drop_profile(drop, a.x, a.y, b.x, b.y, profile);
        for (std::size_t k = 1; k + 1 < over.size(); ++k)
            into.moves.push_back(Line{{over[k].x, over[k].y, over[k].z + lift_mm}});
        if (distance(into.end(), b) > 0)
            into.moves.push_back(Line{b});
        into.moves.insert(into.moves.end(), std::make_move_iterator(pass.moves.begin()),
                          std::make_move_iterator(pass.moves.end()));
    }
    return out;
}

namespace {

/// Pass ends in buckets of a square grid, for nearest-neighbour queries.
class EndBuckets {
public:
    struct End {
        std::size_t pass;
        bool at_end; ///< the pass's last point (entering there reverses it)
    };

    EndBuckets(const std::vector<Pass>& passes, bool reversible) : m_passes(passes)
    {
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (const Pass& p : passes)
            for (const Vec3* v : {&p.points.front(), &p.points.back()}) {
                x0 = std::min(x0, v->x), x1 = std::max(x1, v->x);
                y0 = std::min(y0, v->y), y1 = std::max(y1, v->y);
            }
        const double n = static_cast<double>(std::max<std::size_t>(1, passes.size()));
        m_size = std::max({(x1 - x0) / std::sqrt(n), (y1 - y0) / std::sqrt(n), 1e-3});
        m_x0 = x0, m_y0 = y0;
        m_nx = static_cast<int>((x1 - x0) / m_size) + 1;
        m_ny = static_cast<int>((y1 - y0) / m_size) + 1;
        m_buckets.resize(static_cast<std::size_t>(m_nx) * static_cast<std::size_t>(m_ny));
        for (std::size_t k = 0; k < passes.size(); ++k) {
            add(passes[k].points.front(), {k, false});
            if (reversible)
                add(passes[k].points.back(), {k, true});
        }
    }

    /// The nearest end of an unused pass to `p`; false when none is left.
    bool nearest(const Vec3& p, const std::vector<char>& used, End& best) const
    {
        const int bx = cell(p.x, m_x0, m_nx), by = cell(p.y, m_y0, m_ny);
        double best_d = std::numeric_limits<double>::infinity();
        const int rings = std::max(m_nx, m_ny);
        for (int k = 0; k <= rings; ++k) {
            // Every end in ring k + 1 is at least k bucket sizes away.
            if (best_d < (k - 1) * m_size)
                break;
            for (int y = by - k; y <= by + k; ++y)
                for (int x = bx - k; x <= bx + k; x += (y == by - k || y == by + k) ? 1 : 2 * k) {
                    if (x < 0 || y < 0 || x >= m_nx || y >= m_ny)
                        continue;
                    for (const End& e : bucket(x, y)) {
                        if (used[e.pass])
                            continue;
                        const Pass& pass = m_passes[e.pass];
                        const Vec3& q = e.at_end ? pass.points.back() : pass.points.front();
                        const double d = std::hypot(q.x - p.x, q.y - p.y);
                        if (d < best_d)
                            best_d = d, best = e;
                    }
                    if (k == 0)
                        break;
                }
        }
        return std::isfinite(best_d);
    }

    /// Forgets the used ends of bucket (x, y)'s neighbourhood lazily.
    void prune(const std::vector<char>& used)
    {
        for (auto& b : m_buckets)
            std::erase_if(b, [&](const End& e) { return used[e.pass] != 0; });
    }

private:
    int cell(double v, double v0, int n) const
    {
        return std::clamp(static_cast<int>((v - v0) / m_size), 0, n - 1);
    }
    void add(const Vec3& p, End e)
    {
        m_buckets[static_cast<std::size_t>(cell(p.y, m_y0, m_ny)) * static_cast<std::size_t>(m_nx) +
                  static_cast<std::size_t>(cell(p.x, m_x0, m_nx))]
            .push_back(e);
    }
    const std::vector<End>& bucket(int x, int y) const
    {
        return m_buckets[static_cast<std::size_t>(y) * static_cast<std::size_t>(m_nx) +
                         static_cast<std::size_t>(x)];
    }

    const std::vector<Pass>& m_passes;
    double m_x0 = 0, m_y0 = 0, m_size = 1;
    int m_nx = 1, m_ny = 1;
    std::vector<std::vector<End>> m_buckets;
};

} // namespace

std::vector<Pass> order_nearest(std::vector<Pass> passes, bool reversible)
{
    std::erase_if(passes, [](const Pass& p) { return p.points.empty(); });
    if (passes.size() < 3)
        return passes;
    EndBuckets buckets(passes, reversible);
    std::vector<char> used(passes.size(), 0);
    std::vector<Pass> out;
    out.reserve(passes.size());
    used[0] = 1;
    out.push_back(std::move(passes[0]));
    for (std::size_t n = 1; n < passes.size(); ++n) {
        if (n % 256 == 0) // keeps the buckets of a finished area from slowing every query
            buckets.prune(used);
        EndBuckets::End next{0, false};
        if (!buckets.nearest(out.back().points.back(), used, next))
            break;
        used[next.pass] = 1;
        Pass pass = std::move(passes[next.pass]);
        if (next.at_end)
            std::reverse(pass.points.begin(), pass.points.end());
        out.push_back(std::move(pass));
    }
    return out;
}

} // namespace basso::toolpath

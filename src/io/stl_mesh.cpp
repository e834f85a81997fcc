#include "stl_mesh.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace basso::io::detail {

namespace {

/// Bit of the direction (dr, dc) in {-1, 0, 1}^2 without (0, 0).
int direction_bit(int dr, int dc) noexcept
{
    const int k = (dr + 1) * 3 + (dc + 1);
    return k < 4 ? k : k - 1;
}

} // namespace

ReliefMesh::ReliefMesh(const HeightField& field, double base_thickness, const std::string& source)
    : m_field(field)
{
    if (!std::isfinite(base_thickness) || base_thickness < 0.0)
        throw InputError(source, "base thickness must be a finite number of mm >= 0, not " +
                                     std::to_string(base_thickness));
    m_base = base_thickness > 0.0;
    build_top();
    if (!m_base)
        return;
    double lowest = 0.0;
    for (const Tri& t : m_top)
        for (std::uint32_t v : t)
            lowest = std::min(lowest, double(field.heights()[v]));
    m_bottom_z = static_cast<float>(lowest - base_thickness);
    // Each pass only removes triangles, so this ends; one or two passes are usual.
    while (drop_pinches_once()) {
    }
    mark_edges();
}

void ReliefMesh::build_top()
{
    const HeightField& f = m_field;
    const auto solid = [&](std::uint32_t id) {
        return f.mask()[id] != 0 && std::isfinite(f.heights()[id]);
    };
    for (int r = 0; r + 1 < f.rows(); ++r) {
        for (int c = 0; c + 1 < f.cols(); ++c) {
            const auto nw = static_cast<std::uint32_t>(f.index(r, c));
            const auto ne = nw + 1;
            const auto sw = static_cast<std::uint32_t>(f.index(r + 1, c));
            const auto se = sw + 1;
            // Counter-clockwise seen from above (X east, Y north).
            const std::uint32_t ring[4] = {sw, se, ne, nw};
            int missing = -1;
            int count = 0;
            for (int k = 0; k < 4; ++k) {
                if (solid(ring[k]))
                    ++count;
                else
                    missing = k;
            }
            if (count == 3) {
                Tri t{};
                for (int k = 0, j = 0; k < 4; ++k)
                    if (k != missing)
                        t[j++] = ring[k];
                m_top.push_back(t);
            } else if (count == 4) {
                // Split along the diagonal whose ends differ less: a ridge
                // across the block stays a ridge instead of being cut.
                const auto& h = f.heights();
                if (std::abs(h[sw] - h[ne]) <= std::abs(h[nw] - h[se])) {
                    m_top.push_back({sw, se, ne});
                    m_top.push_back({sw, ne, nw});
                } else {
                    m_top.push_back({sw, se, nw});
                    m_top.push_back({se, ne, nw});
                }
            }
        }
    }
}

namespace {

/// For every cell, the triangles that use it (compressed rows).
struct Incidence {
    std::vector<std::uint32_t> start; // cells + 1 offsets into `triangles`
    std::vector<std::uint32_t> triangles;
};

Incidence incidence(const std::vector<std::array<std::uint32_t, 3>>& tris, std::size_t cells)
{
    Incidence inc;
    inc.start.assign(cells + 1, 0);
    for (const auto& t : tris)
        for (std::uint32_t v : t)
            ++inc.start[v + 1];
    std::partial_sum(inc.start.begin(), inc.start.end(), inc.start.begin());
    inc.triangles.resize(inc.start.back());
    std::vector<std::uint32_t> next(inc.start.begin(), inc.start.end() - 1);
    for (std::uint32_t i = 0; i < tris.size(); ++i)
        for (std::uint32_t v : tris[i])
            inc.triangles[next[v]++] = i;
    return inc;
}

} // namespace

bool ReliefMesh::drop_minor_groups(std::uint32_t v, const std::uint32_t* around, int n,
                                   std::vector<std::uint8_t>& dead) const
{
    int group[8];
    std::iota(group, group + n, 0);
    const auto root = [&](int i) {
        while (group[i] != i)
            i = group[i];
        return i;
    };
    // Two triangles around v are joined when they share an edge from v,
    // i.e. a second corner.
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            const Tri& a = m_top[around[i]];
            const Tri& b = m_top[around[j]];
            for (std::uint32_t x : a)
                if (x != v && std::find(b.begin(), b.end(), x) != b.end())
                    group[root(j)] = root(i);
        }
    int size[8] = {};
    for (int i = 0; i < n; ++i)
        ++size[root(i)];
    const int keep = int(std::max_element(size, size + n) - size);
    if (size[keep] == n)
        return false;
    for (int i = 0; i < n; ++i)
        if (root(i) != keep)
            dead[around[i]] = 1;
    return true;
}

/// A vertex whose triangles fall into groups that share no edge is a pinch:
/// its walls would meet in one line shared by four faces. Keep the biggest
/// group and drop the others. Returns whether anything was dropped.
bool ReliefMesh::drop_pinches_once()
{
    const Incidence inc = incidence(m_top, m_field.size());
    std::vector<std::uint8_t> dead(m_top.size(), 0);
    bool changed = false;
    for (std::uint32_t v = 0; v + 1 < inc.start.size(); ++v) {
        std::uint32_t around[8]; // a cell is a corner of at most 8 triangles
        int n = 0;
        for (std::uint32_t k = inc.start[v]; k < inc.start[v + 1] && n < 8; ++k)
            if (!dead[inc.triangles[k]])
                around[n++] = inc.triangles[k];
        if (n >= 2 && drop_minor_groups(v, around, n, dead))
            changed = true;
    }
    if (changed) {
        std::size_t out = 0;
        for (std::size_t i = 0; i < m_top.size(); ++i)
            if (!dead[i])
                m_top[out++] = m_top[i];
        m_top.resize(out);
    }
    return changed;
}

void ReliefMesh::mark_edges()
{
    const auto cols = static_cast<std::uint32_t>(m_field.cols());
    m_out_edges.assign(m_field.size(), 0);
    for (const Tri& t : m_top) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t from = t[k];
            const std::uint32_t to = t[(k + 1) % 3];
            const int dr = int(to / cols) - int(from / cols);
            const int dc = int(to % cols) - int(from % cols);
            m_out_edges[from] |= std::uint8_t(1u << direction_bit(dr, dc));
        }
    }
    m_boundary_edges = 0;
    for (const Tri& t : m_top)
        for (int k = 0; k < 3; ++k)
            if (!has_edge(t[(k + 1) % 3], t[k]))
                ++m_boundary_edges;
}

bool ReliefMesh::has_edge(std::uint32_t from, std::uint32_t to) const noexcept
{
    const auto cols = static_cast<std::uint32_t>(m_field.cols());
    const int dr = int(to / cols) - int(from / cols);
    const int dc = int(to % cols) - int(from % cols);
    return (m_out_edges[from] >> direction_bit(dr, dc)) & 1u;
}

std::uint64_t ReliefMesh::triangle_count() const noexcept
{
    const std::uint64_t top = m_top.size();
    return m_base ? 2 * top + 2 * m_boundary_edges : top;
}

std::array<float, 3> ReliefMesh::top_point(std::uint32_t id) const noexcept
{
    const auto cols = static_cast<std::uint32_t>(m_field.cols());
    return {static_cast<float>(m_field.x_of(int(id % cols))),
            static_cast<float>(m_field.y_of(int(id / cols))), m_field.heights()[id]};
}

std::array<float, 3> ReliefMesh::bottom_point(std::uint32_t id) const noexcept
{
    std::array<float, 3> p = top_point(id);
    p[2] = m_bottom_z;
    return p;
}

void ReliefMesh::for_each_triangle(const std::function<void(const StlTriangle&)>& emit) const
{
    for (const Tri& t : m_top)
        emit(StlTriangle{{top_point(t[0]), top_point(t[1]), top_point(t[2])}});
    if (!m_base)
        return;
    for (const Tri& t : m_top) // seen from below, so the order flips
        emit(StlTriangle{{bottom_point(t[0]), bottom_point(t[2]), bottom_point(t[1])}});
    for (const Tri& t : m_top) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t p = t[k];
            const std::uint32_t q = t[(k + 1) % 3];
            if (has_edge(q, p))
                continue; // an inner edge: the neighbouring triangle covers it
            // The outside is to the right of p -> q; these face it.
            emit(StlTriangle{{top_point(p), bottom_point(p), bottom_point(q)}});
            emit(StlTriangle{{top_point(p), bottom_point(q), top_point(q)}});
        }
    }
}

} // namespace basso::io::detail

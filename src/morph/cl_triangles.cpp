// The drop-cutter on the triangulated height field at every cell centre
// (cl_triangles.hpp): vertices from cl_surface, then every edge and facet
// scattered to the few cell centres where its interior is the contact.
#include "basso/morph/cl_triangles.hpp"

#include "basso/morph/cl_surface.hpp"
#include "basso/morph/contact_profile.hpp"

#include "dilate.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace basso::morph {

namespace {

using Profile = ContactProfile;

/// Scatters candidate tool-tip heights into one thread's buffer.
class Scatter {
public:
    Scatter(const HeightField& field, const float* heights, const Profile& profile, float* out)
        : m_rows(field.rows()), m_cols(field.cols()), m_px(field.pixel()), m_h(heights),
          m_profile(profile), m_out(out)
    {
    }

    double height(int c, int r) const { return m_h[static_cast<std::size_t>(r) * m_cols + c]; }

    void offer(int c, int r, double z)
    {
        if (c < 0 || r < 0 || c >= m_cols || r >= m_rows)
            return;
        float& cell = m_out[static_cast<std::size_t>(r) * m_cols + c];
        cell = std::max(cell, static_cast<float>(z));
    }

    /// The segment from centre (pc, pr) to (pc + dc, pr + dr), (dc, dr) one of
    /// (1, 0), (0, 1), (1, 1), (1, -1). With N a lattice vector, cross(D, N)
    /// = 1, every centre is Q = P + j N + k D: at distance |j| / L from the
    /// segment's line, the segment starting at s0 = (-j N.D - k L^2) / L
    /// along it (index units, L = |D|).
    void segment(int pc, int pr, int dc, int dr)
    {
        const double z0 = height(pc, pr), z1 = height(pc + dc, pr + dr);
        const int nc = dc == 0 ? -1 : 0, nr = dc == 0 ? 0 : 1;
        const int nd = nc * dc + nr * dr, l2 = dc * dc + dr * dr;
        const double len = std::sqrt(static_cast<double>(l2)), len_mm = len * m_px;
        const double m = (z1 - z0) / len_mm, big_r = m_profile.radius();
        const int j_max = static_cast<int>(std::floor(big_r * len / m_px * (1.0 + 1e-12)));
        for (int j = -j_max; j <= j_max; ++j) {
            const double p = std::abs(j) * m_px / len;
            const double w = std::sqrt(std::max(big_r * big_r - p * p, 0.0));
            const double s = m_profile.along_line(m, p, w); // mm from the foot
            // s0 <= s <= s0 + L (index units) <=> k in [a, a + 1].
            const double a = (-j * nd - s / m_px * len) / l2;
            const int k_lo = static_cast<int>(std::ceil(a - 1e-9));
            const int k_hi = static_cast<int>(std::floor(a + 1.0 + 1e-9));
            for (int k = k_lo; k <= k_hi; ++k) {
                const double s0 = (-j * nd - k * l2) / len * m_px; // mm
                const double at = std::clamp(std::clamp(s, s0, s0 + len_mm), -w, w);
                const double u = std::clamp((at - s0) / len_mm, 0.0, 1.0);
                offer(pc + j * nc + k * dc, pr + j * nr + k * dr,
                      z0 + u * (z1 - z0) - m_profile.t(std::sqrt(at * at + p * p)));
            }
        }
    }

    /// The triangle with vertices (c[i], r[i]) (index units): the facet
    /// contact, d* uphill of the axis, for the centres q with q + offset in it.
    void facet(const int (&c)[3], const int (&r)[3])
    {
        const double z0 = height(c[0], r[0]);
        const double ux = c[1] - c[0], uy = r[1] - r[0], vx = c[2] - c[0], vy = r[2] - r[0];
        const double det = ux * vy - uy * vx;
        const double dz1 = height(c[1], r[1]) - z0, dz2 = height(c[2], r[2]) - z0;
        const double gx = (dz1 * vy - dz2 * uy) / det, gy = (dz2 * ux - dz1 * vx) / det;
        const double g_index = std::hypot(gx, gy);
        if (g_index == 0.0)
            return; // the best points of a flat facet are on its edges
        const double d = m_profile.along_ray(g_index / m_px); // mm
        const double ox = d / m_px * gx / g_index, oy = d / m_px * gy / g_index;
        const double lift = d * (g_index / m_px) - m_profile.t(d);
        const int c_lo = static_cast<int>(std::ceil(std::min({c[0], c[1], c[2]}) - ox - 1e-9));
        const int c_hi = static_cast<int>(std::floor(std::max({c[0], c[1], c[2]}) - ox + 1e-9));
        const int r_lo = static_cast<int>(std::ceil(std::min({r[0], r[1], r[2]}) - oy - 1e-9));
        const int r_hi = static_cast<int>(std::floor(std::max({r[0], r[1], r[2]}) - oy + 1e-9));
        for (int qr = r_lo; qr <= r_hi; ++qr)
            for (int qc = c_lo; qc <= c_hi; ++qc) {
                const double wx = qc + ox - c[0], wy = qr + oy - r[0];
                const double l1 = (wx * vy - wy * vx) / det, l2 = (ux * wy - uy * wx) / det;
                constexpr double eps = 1e-9;
                if (l1 >= -eps && l2 >= -eps && l1 + l2 <= 1.0 + eps)
                    offer(qc, qr, z0 + gx * (qc - c[0]) + gy * (qr - r[0]) + lift);
            }
    }

    /// Every edge and facet that starts in row r.
    void row(int r)
    {
        for (int c = 0; c + 1 < m_cols; ++c)
            segment(c, r, 1, 0);
        if (r + 1 >= m_rows)
            return;
        for (int c = 0; c < m_cols; ++c)
            segment(c, r, 0, 1);
        for (int c = 0; c + 1 < m_cols; ++c) {
            const double nw = height(c, r), ne = height(c + 1, r);
            const double sw = height(c, r + 1), se = height(c + 1, r + 1);
            if (std::abs(sw - ne) <= std::abs(nw - se)) {
                segment(c, r + 1, 1, -1);
                facet({c, c + 1, c + 1}, {r + 1, r + 1, r});
                facet({c, c + 1, c}, {r + 1, r, r});
            } else {
                segment(c, r, 1, 1);
                facet({c, c + 1, c}, {r + 1, r + 1, r});
                facet({c + 1, c + 1, c}, {r + 1, r, r});
            }
        }
    }

private:
    int m_rows, m_cols;
    double m_px;
    const float* m_h;
    const Profile& m_profile;
    float* m_out;
};

} // namespace

HeightField cl_surface_triangles(const HeightField& field, const tool::Cutter& cutter)
{
    HeightField cl = cl_surface(field, cutter); // the vertices; throws as documented
    std::vector<float> storage;
    const float* heights = detail::material_heights(field, "cl surface", storage);
    const Profile profile(cutter);
    const int threads = omp_get_max_threads();
    std::vector<std::vector<float>> buffers(static_cast<std::size_t>(threads));
    float* out = cl.heights().data();
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(cl.size());
#pragma omp parallel num_threads(threads)
    {
        std::vector<float>& mine = buffers[static_cast<std::size_t>(omp_get_thread_num())];
        mine.assign(cl.size(), -std::numeric_limits<float>::infinity());
        Scatter scatter(field, heights, profile, mine.data());
#pragma omp for schedule(dynamic, 4)
        for (int r = 0; r < field.rows(); ++r)
            scatter.row(r);
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < size; ++i)
            for (const std::vector<float>& b : buffers)
                if (!b.empty())
                    out[i] = std::max(out[i], b[static_cast<std::size_t>(i)]);
    }
    return cl;
}

} // namespace basso::morph

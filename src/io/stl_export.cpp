#include "basso/io/stl_export.hpp"

#include "basso/core/error.hpp"
#include "basso/core/output_file.hpp"
#include "stl_mesh.hpp"

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace basso::io {

namespace fs = std::filesystem;

std::vector<StlTriangle> relief_mesh(const HeightField& field, const StlOptions& options)
{
    const detail::ReliefMesh mesh(field, options.base_thickness, "stl");
    std::vector<StlTriangle> triangles;
    triangles.reserve(static_cast<std::size_t>(mesh.triangle_count()));
    mesh.for_each_triangle([&](const StlTriangle& t) { triangles.push_back(t); });
    return triangles;
}

namespace {

std::array<float, 3> unit_normal(const StlTriangle& t)
{
    const auto& [a, b, c] = t.corner;
    const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
    const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(length > 0.0))
        return {0.0f, 0.0f, 0.0f};
    return {float(n[0] / length), float(n[1] / length), float(n[2] / length)};
}

/// Streams triangles into a FILE, binary or ASCII; remembers the first failure.
class StlWriter {
public:
    StlWriter(std::FILE* file, bool binary) : m_file(file), m_binary(binary) {}

    void header(std::uint32_t count)
    {
        if (!m_binary) {
            m_ok = std::fputs("solid basso\n", m_file) >= 0;
            return;
        }
        char head[80] = {};
        std::snprintf(head, sizeof head, "basso relief, mm");
        unsigned char n[4] = {std::uint8_t(count), std::uint8_t(count >> 8),
                              std::uint8_t(count >> 16), std::uint8_t(count >> 24)};
        m_ok = std::fwrite(head, 1, 80, m_file) == 80 && std::fwrite(n, 1, 4, m_file) == 4;
    }

    void triangle(const StlTriangle& t)
    {
        const std::array<float, 3> n = unit_normal(t);
        if (m_binary) {
            float values[12] = {n[0], n[1], n[2]};
            for (int k = 0; k < 3; ++k)
                for (int j = 0; j < 3; ++j)
                    values[3 + 3 * k + j] = t.corner[k][j];
            unsigned char record[50] = {}; // STL is little endian on every host
            for (int k = 0; k < 12; ++k) {
                const auto word = std::bit_cast<std::uint32_t>(values[k]);
                for (int b = 0; b < 4; ++b)
                    record[4 * k + b] = static_cast<unsigned char>(word >> (8 * b));
            }
            m_ok = m_ok && std::fwrite(record, 1, 50, m_file) == 50;
            return;
        }
        m_ok = m_ok && std::fprintf(m_file, "facet normal %.9g %.9g %.9g\n outer loop\n", n[0],
                                    n[1], n[2]) > 0;
        for (const auto& p : t.corner)
            m_ok = m_ok && std::fprintf(m_file, "  vertex %.9g %.9g %.9g\n", p[0], p[1], p[2]) > 0;
        m_ok = m_ok && std::fputs(" endloop\nendfacet\n", m_file) >= 0;
    }

    void footer()
    {
        if (!m_binary)
            m_ok = m_ok && std::fputs("endsolid basso\n", m_file) >= 0;
    }
    bool ok() const noexcept { return m_ok; }

private:
    std::FILE* m_file;
    bool m_binary;
    bool m_ok = true;
};

} // namespace

void write_stl(const fs::path& path, const HeightField& field, const StlOptions& options)
{
    const detail::ReliefMesh mesh(field, options.base_thickness, path.string());
    const std::uint64_t count = mesh.triangle_count();
    if (count == 0)
        throw InputError(path.string(),
                         "nothing to export: no 2x2 block of foreground cells in the height field");
    if (count > std::numeric_limits<std::uint32_t>::max())
        throw InputError(path.string(),
                         "mesh of " + std::to_string(count) + " triangles is too large for STL");
    basso::OutputFile out(path);
    std::FILE* file = std::fopen(out.temp_path().c_str(), options.binary ? "wb" : "w");
    if (!file)
        throw InputError(path.string(), std::string("cannot write: ") + std::strerror(errno));
    StlWriter writer(file, options.binary);
    writer.header(static_cast<std::uint32_t>(count));
    mesh.for_each_triangle([&](const StlTriangle& t) { writer.triangle(t); });
    writer.footer();
    const bool closed = std::fclose(file) == 0;
    if (!writer.ok() || !closed)
        throw InputError(path.string(), "cannot write (disk full?)");
    out.commit();
}

} // namespace basso::io

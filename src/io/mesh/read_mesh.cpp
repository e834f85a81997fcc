// read_mesh: read the bytes, pre-check the format, let CGAL parse, then check
// that what CGAL produced matches what the file stated and is usable.
#include "basso/io/mesh.hpp"

#include "basso/core/error.hpp"
#include "mesh/polygon_soup.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>

namespace basso::io {

namespace fs = std::filesystem;
using detail::Expected;
using detail::MeshFormat;
using detail::PolygonSoup;

namespace {

std::string read_bytes(const fs::path& path, const std::string& source)
{
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw InputError(source, "is a folder, not a mesh file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(source, std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.bad())
        throw InputError(source, "cannot read the file");
    return std::move(bytes).str();
}

Expected precheck(const std::string& extension, const std::string& bytes, const std::string& source)
{
    if (extension == ".stl")
        return detail::precheck_stl(bytes, source);
    if (extension == ".obj")
        return detail::precheck_obj(bytes, source);
    if (extension == ".off")
        return detail::precheck_off(bytes, source);
    if (extension == ".ply")
        return detail::precheck_ply(bytes, source);
    throw InputError(source,
                     "unknown mesh extension '" + extension + "' (use .stl, .obj, .off or .ply)");
}

void check_counts(const Expected& expected, const PolygonSoup& soup, const std::string& source)
{
    if (expected.vertices != SIZE_MAX && soup.points.size() != expected.vertices)
        throw InputError(source, "file states " + std::to_string(expected.vertices) +
                                     " vertices but holds " + std::to_string(soup.points.size()) +
                                     " (truncated or corrupt)");
    if (expected.faces != SIZE_MAX && soup.polygons.size() != expected.faces)
        throw InputError(source, "file states " + std::to_string(expected.faces) +
                                     " faces but holds " + std::to_string(soup.polygons.size()) +
                                     " (truncated or corrupt)");
    if (soup.points.size() > std::numeric_limits<std::uint32_t>::max())
        throw InputError(source, "more than 2^32 - 1 vertices");
}

/// Splits each polygon into a fan of triangles around its first vertex.
Mesh fan_triangulate(PolygonSoup& soup, const std::string& source)
{
    Mesh mesh;
    mesh.vertices = std::move(soup.points);
    const std::size_t n = mesh.vertices.size();
    for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
        const auto& polygon = soup.polygons[f];
        if (polygon.size() < 3)
            throw InputError(source, "face " + std::to_string(f),
                             "has " + std::to_string(polygon.size()) + " vertices, needs 3");
        for (std::size_t index : polygon)
            if (index >= n)
                throw InputError(source, "face " + std::to_string(f),
                                 "vertex index " + std::to_string(index) + " is out of range (" +
                                     std::to_string(n) + " vertices)");
        for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
            mesh.triangles.push_back({static_cast<std::uint32_t>(polygon[0]),
                                      static_cast<std::uint32_t>(polygon[k]),
                                      static_cast<std::uint32_t>(polygon[k + 1])});
    }
    return mesh;
}

} // namespace

void validate_mesh(const Mesh& mesh, const std::string& source)
{
    if (mesh.triangles.empty())
        throw InputError(source, "mesh has no triangles");
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        for (double coordinate : mesh.vertices[i])
            if (!std::isfinite(coordinate))
                throw InputError(source, "vertex " + std::to_string(i),
                                 "coordinate is not a finite number");
    const std::size_t n = mesh.vertices.size();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (std::uint32_t index : mesh.triangles[t])
            if (index >= n)
                throw InputError(source, "triangle " + std::to_string(t),
                                 "vertex index " + std::to_string(index) + " is out of range");
}

Mesh read_mesh(const fs::path& path)
{
    const std::string source = path.string();
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const std::string bytes = read_bytes(path, source);
    const Expected expected = precheck(extension, bytes, source);
    PolygonSoup soup;
    bool ok = false;
    try {
        ok = detail::cgal_read_soup(expected.format, bytes, soup);
    } catch (const std::bad_alloc&) {
        throw InputError(source, "corrupt mesh file (it asks for more memory than it could hold)");
    } catch (const std::exception&) {
        // CGAL reports some broken input through its assertion exceptions,
        // whose multi-line text is no use to the user.
        throw InputError(source, "corrupt mesh file (the parser gave up)");
    }
    if (!ok)
        throw InputError(source, "malformed or truncated mesh file");
    check_counts(expected, soup, source);
    Mesh mesh = fan_triangulate(soup, source);
    validate_mesh(mesh, source);
    return mesh;
}

} // namespace basso::io

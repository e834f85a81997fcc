// The one translation unit that includes CGAL: its STL / OBJ / OFF / PLY
// readers, run over a file already held in memory and already pre-checked.
#include "mesh/polygon_soup.hpp"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <streambuf>

namespace basso::io::detail {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;

// A polygon whose resize refuses sizes no file of this length could hold:
// CGAL's OFF / OBJ / PLY readers resize a polygon to whatever count the file
// states, so a corrupt "4000000000 0 1 2" would otherwise allocate 32 GB.
thread_local std::size_t polygon_size_limit = 0;

struct BoundedPolygon : std::vector<std::size_t> {
    void resize(std::size_t n)
    {
        if (n > polygon_size_limit)
            throw std::length_error("polygon has more vertices than the file can hold");
        std::vector<std::size_t>::resize(n);
    }
};

// Discards everything: CGAL prints diagnostics to std::cerr even with
// verbose(false) in a few places, and library code must not print.
class NullBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// Swapping std::cerr's buffer is process-wide, so readers take turns.
std::mutex cerr_mutex;

class MutedCerr {
public:
    MutedCerr() : m_lock(cerr_mutex), m_saved(std::cerr.rdbuf(&m_null)) {}
    ~MutedCerr() { std::cerr.rdbuf(m_saved); }
    MutedCerr(const MutedCerr&) = delete;
    MutedCerr& operator=(const MutedCerr&) = delete;

private:
    std::lock_guard<std::mutex> m_lock;
    NullBuffer m_null;
    std::streambuf* m_saved;
};

template <typename Polygons>
void copy_out(const std::vector<Point>& points, const Polygons& polygons, PolygonSoup& soup)
{
    soup.points.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        soup.points[i] = {points[i].x(), points[i].y(), points[i].z()};
    soup.polygons.resize(polygons.size());
    for (std::size_t i = 0; i < polygons.size(); ++i)
        soup.polygons[i].assign(polygons[i].begin(), polygons[i].end());
}

bool read_stl(bool binary, std::istream& in, PolygonSoup& soup)
{
    // CGAL's read_STL guesses ASCII vs binary from the word "solid" and on
    // failure re-parses the other way, appending to what it already read.
    // basso decided the encoding from the file size (precheck_stl), so it
    // calls the two parsers behind read_STL directly.
    std::vector<Point> points;
    std::vector<std::array<std::size_t, 3>> triangles;
    const bool ok = binary ? CGAL::IO::internal::parse_binary_STL(in, points, triangles, false)
                           : CGAL::IO::internal::parse_ASCII_STL(in, points, triangles, false);
    if (ok)
        copy_out(points, triangles, soup);
    return ok;
}

template <typename Reader> bool read_polygons(std::istream& in, PolygonSoup& soup, Reader reader)
{
    std::vector<Point> points;
    std::vector<BoundedPolygon> polygons;
    const bool ok = reader(in, points, polygons);
    if (ok)
        copy_out(points, polygons, soup);
    return ok;
}

} // namespace

bool cgal_read_soup(MeshFormat format, const std::string& bytes, PolygonSoup& soup)
{
    polygon_size_limit = bytes.size() / 2 + 3;
    std::istringstream in(bytes, std::ios::in | std::ios::binary);
    const auto quiet = CGAL::parameters::verbose(false);
    MutedCerr muted;
    switch (format) {
    case MeshFormat::stl_ascii:
        return read_stl(false, in, soup);
    case MeshFormat::stl_binary:
        return read_stl(true, in, soup);
    case MeshFormat::obj:
        return read_polygons(in, soup, [&](std::istream& is, auto& points, auto& polygons) {
            return CGAL::IO::read_OBJ(is, points, polygons, quiet);
        });
    case MeshFormat::off:
        return read_polygons(in, soup, [&](std::istream& is, auto& points, auto& polygons) {
            return CGAL::IO::read_OFF(is, points, polygons, quiet);
        });
    case MeshFormat::ply:
        return read_polygons(in, soup, [&](std::istream& is, auto& points, auto& polygons) {
            return CGAL::IO::read_PLY(is, points, polygons, quiet);
        });
    }
    return false;
}

} // namespace basso::io::detail

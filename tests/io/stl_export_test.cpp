#include "basso/core/error.hpp"
#include "basso/io/stl_export.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <sstream>

using namespace basso;
using io::StlTriangle;

namespace {

using Point = std::array<float, 3>;

/// Every edge is used once in each direction: closed, edge-manifold and
/// consistently oriented. Returns the number of bad edges.
int bad_edges(const std::vector<StlTriangle>& mesh)
{
    std::map<std::pair<Point, Point>, int> directed;
    for (const auto& t : mesh)
        for (int k = 0; k < 3; ++k)
            ++directed[{t.corner[k], t.corner[(k + 1) % 3]}];
    int bad = 0;
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1)
            ++bad;
    }
    return bad;
}

double signed_volume(const std::vector<StlTriangle>& mesh)
{
    double volume = 0.0;
    for (const auto& t : mesh) {
        const auto& [a, b, c] = t.corner;
        volume += (double(a[0]) * (double(b[1]) * c[2] - double(b[2]) * c[1]) -
                   double(a[1]) * (double(b[0]) * c[2] - double(b[2]) * c[0]) +
                   double(a[2]) * (double(b[0]) * c[1] - double(b[1]) * c[0])) /
                  6.0;
    }
    return volume;
}

std::vector<StlTriangle> read_binary_stl(const std::string& bytes)
{
    REQUIRE(bytes.size() >= 84);
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    REQUIRE(bytes.size() == 84 + 50 * std::size_t(count));
    std::vector<StlTriangle> mesh(count);
    for (std::uint32_t i = 0; i < count; ++i)
        std::memcpy(mesh[i].corner.data(), bytes.data() + 84 + 50 * i + 12, 36);
    return mesh;
}

} // namespace

TEST_CASE("STL of a full grid with a base: counts, closure, volume", "[io][stl]")
{
    const int rows = 4, cols = 5;
    const HeightField field(rows, cols, 0.5, 1.0f);
    const auto mesh = io::relief_mesh(field, {2.0, true});
    const int top = 2 * (rows - 1) * (cols - 1);
    const int outline = 2 * (rows - 1) + 2 * (cols - 1);
    CHECK(mesh.size() == std::size_t(2 * top + 2 * outline));
    CHECK(bad_edges(mesh) == 0);
    // A slab of (cols-1) x (rows-1) pixels between z = -2 and z = 1.
    CHECK(signed_volume(mesh) == Approx(4 * 0.5 * 3 * 0.5 * 3.0));
    float lo_x = 1e9f, hi_y = -1e9f, lo_z = 1e9f;
    for (const auto& t : mesh)
        for (const auto& p : t.corner) {
            lo_x = std::min(lo_x, p[0]);
            hi_y = std::max(hi_y, p[1]);
            lo_z = std::min(lo_z, p[2]);
        }
    CHECK(lo_x == 0.25f);                     // (0 + 0.5) * pixel
    CHECK(hi_y == float((rows - 0.5) * 0.5)); // row 0 is north
    CHECK(lo_z == -2.0f);
}

TEST_CASE("STL top surface follows the heights and faces up", "[io][stl]")
{
    HeightField field(3, 3, 1.0);
    field.heights() = {0, 1, 2, 1, 2, 3, 2, 3, 4};
    const auto mesh = io::relief_mesh(field);
    REQUIRE(mesh.size() == 8);
    for (const auto& t : mesh) {
        const auto& [a, b, c] = t.corner;
        const float nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        CHECK(nz > 0.0f);
        for (const auto& p : t.corner) {
            const int col = int(p[0] - 0.5f), row = 2 - int(p[1] - 0.5f);
            CHECK(p[2] == field.at(row, col));
        }
    }
}

TEST_CASE("STL without a base leaves background cells out", "[io][stl]")
{
    HeightField field(3, 3, 1.0, 1.0f);
    field.set_foreground(1, 1, false);
    const auto mesh = io::relief_mesh(field);
    CHECK(mesh.size() == 4); // one triangle per 2x2 block with three foreground cells
    for (const auto& t : mesh)
        for (const auto& p : t.corner)
            CHECK_FALSE((p[0] == 1.5f && p[1] == 1.5f));
}

TEST_CASE("STL with a base is watertight for random masks", "[io][stl]")
{
    // Includes pinches (blocks touching at one corner) and rings around holes.
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
        HeightField field = test::random_field(11, 14, 0.7, 0.0f, 3.0f, seed);
        std::mt19937 rng(seed);
        const double keep = 0.45 + 0.5 * (seed % 5) / 5.0;
        for (int r = 0; r < field.rows(); ++r)
            for (int c = 0; c < field.cols(); ++c)
                field.set_foreground(r, c, std::uniform_real_distribution<>(0, 1)(rng) < keep);
        const auto mesh = io::relief_mesh(field, {1.5, true});
        INFO("seed " << seed);
        CHECK(bad_edges(mesh) == 0);
        if (!mesh.empty())
            CHECK(signed_volume(mesh) > 0.0);
    }
    // A ring of four triangles around a hole pinches at every corner.
    HeightField ring(3, 3, 1.0, 1.0f);
    ring.set_foreground(1, 1, false);
    const auto mesh = io::relief_mesh(ring, {1.0, true});
    CHECK_FALSE(mesh.empty());
    CHECK(bad_edges(mesh) == 0);
}

TEST_CASE("STL files: binary and ASCII", "[io][stl]")
{
    test::TempDir dir;
    const HeightField field = test::random_field(6, 7, 0.5, 0.0f, 2.0f, 3);
    io::write_stl(dir / "b.stl", field, {1.0, true});
    const auto binary = read_binary_stl(test::read_file(dir / "b.stl"));
    CHECK(binary.size() == io::relief_mesh(field, {1.0, true}).size());
    CHECK(bad_edges(binary) == 0);
    io::write_stl(dir / "a.stl", field, {0.0, false});
    const std::string text = test::read_file(dir / "a.stl");
    CHECK(text.rfind("solid basso\n", 0) == 0);
    CHECK(text.find("endsolid basso") != std::string::npos);
    std::size_t facets = 0;
    for (std::size_t pos = 0; (pos = text.find("facet normal", pos)) != std::string::npos; ++pos)
        ++facets;
    CHECK(facets == std::size_t(2 * 5 * 6));
    CHECK(dir.listing() == "a.stl\nb.stl\n");
}

TEST_CASE("STL export rejects bad options and empty fields, leaving no file", "[io][stl]")
{
    test::TempDir dir;
    const HeightField field(3, 3, 1.0, 1.0f);
    CHECK_THROWS_AS(io::write_stl(dir / "a.stl", field, {-1.0, true}), InputError);
    CHECK_THROWS_AS(io::write_stl(dir / "a.stl", field, {std::nan(""), true}), InputError);
    HeightField empty(3, 3);
    std::fill(empty.mask().begin(), empty.mask().end(), std::uint8_t{0});
    CHECK_THROWS_WITH(io::write_stl(dir / "a.stl", empty, {1.0, true}),
                      Catch::Contains("nothing to export"));
    CHECK(dir.listing().empty());
}

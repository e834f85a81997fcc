#include "basso/core/error.hpp"
#include "basso/io/mesh.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

using namespace basso;
using basso::io::Mesh;

namespace basso::test::mesh_fixtures {

// A box with distinct extents on each axis (all coordinates exact in float
// and in decimal) and six quad faces, outward orientation.
const std::vector<std::array<double, 3>> box_vertices = {
    {0, -1, 0.25}, {2, -1, 0.25}, {2, 0.5, 0.25}, {0, 0.5, 0.25},
    {0, -1, 3},    {2, -1, 3},    {2, 0.5, 3},    {0, 0.5, 3}};
const std::vector<std::array<int, 4>> box_quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                   {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

/// The box's quads split into fans, as read_mesh must produce them.
std::vector<std::array<int, 3>> box_triangles()
{
    std::vector<std::array<int, 3>> out;
    for (const auto& q : box_quads) {
        out.push_back({q[0], q[1], q[2]});
        out.push_back({q[0], q[2], q[3]});
    }
    return out;
}

std::string number(double x)
{
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
}

std::string vertex_text(const std::array<double, 3>& v)
{
    return number(v[0]) + " " + number(v[1]) + " " + number(v[2]);
}

std::string ascii_stl()
{
    std::string s = "solid box\n";
    for (const auto& t : box_triangles()) {
        s += "  facet normal 0 0 0\n    outer loop\n";
        for (int i : t)
            s += "      vertex " + vertex_text(box_vertices[static_cast<std::size_t>(i)]) + "\n";
        s += "    endloop\n  endfacet\n";
    }
    return s + "endsolid box\n";
}

void put_u32(std::string& s, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        s += static_cast<char>((v >> (8 * i)) & 0xff);
}

void put_f32(std::string& s, float f, bool big_endian = false)
{
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    if (big_endian)
        for (int i = 3; i >= 0; --i)
            s += static_cast<char>((bits >> (8 * i)) & 0xff);
    else
        put_u32(s, bits);
}

std::string binary_stl()
{
    // Binary files whose header starts with "solid" exist in the wild; they
    // must still be read as binary.
    std::string s = "solid but actually a binary file";
    s.resize(80, ' ');
    const auto triangles = box_triangles();
    put_u32(s, static_cast<std::uint32_t>(triangles.size()));
    for (const auto& t : triangles) {
        for (int k = 0; k < 3; ++k)
            put_f32(s, 0.0f);
        for (int i : t)
            for (double x : box_vertices[static_cast<std::size_t>(i)])
                put_f32(s, static_cast<float>(x));
        s += std::string(2, '\0');
    }
    return s;
}

std::string obj()
{
    std::string s = "# a box\nmtllib none.mtl\no box\n";
    for (const auto& v : box_vertices)
        s += "v " + vertex_text(v) + "\n";
    s += "vt 0 0\nvn 0 0 1\ng sides\n";
    for (std::size_t f = 0; f < box_quads.size(); ++f) {
        const auto& q = box_quads[f];
        s += "f";
        for (int i : q) {
            if (f % 3 == 0) // plain indices
                s += " " + std::to_string(i + 1);
            else if (f % 3 == 1) // vertex/texture/normal
                s += " " + std::to_string(i + 1) + "/1/1";
            else // negative (relative to the vertices so far)
                s += " " + std::to_string(i - 8);
        }
        s += "\n";
    }
    return s;
}

std::string off()
{
    std::string s = "OFF\n# a box\n8 6 12\n";
    for (const auto& v : box_vertices)
        s += vertex_text(v) + "\n";
    for (const auto& q : box_quads)
        s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
             " " + std::to_string(q[3]) + "\n";
    return s;
}

std::string ply_header(const std::string& format)
{
    return "ply\nformat " + format +
           " 1.0\ncomment a box\nelement vertex 8\nproperty float x\nproperty float y\n"
           "property float z\nelement face 6\nproperty list uchar int vertex_indices\n"
           "end_header\n";
}

std::string ply_ascii()
{
    std::string s = ply_header("ascii");
    for (const auto& v : box_vertices)
        s += vertex_text(v) + "\n";
    for (const auto& q : box_quads)
        s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
             " " + std::to_string(q[3]) + "\n";
    return s;
}

std::string ply_binary(bool big_endian)
{
    std::string s = ply_header(big_endian ? "binary_big_endian" : "binary_little_endian");
    for (const auto& v : box_vertices)
        for (double x : v)
            put_f32(s, static_cast<float>(x), big_endian);
    for (const auto& q : box_quads) {
        s += static_cast<char>(4);
        for (int i : q) {
            const auto u = static_cast<std::uint32_t>(i);
            for (int b = 0; b < 4; ++b) {
                const int shift = big_endian ? 8 * (3 - b) : 8 * b;
                s += static_cast<char>((u >> shift) & 0xff);
            }
        }
    }
    return s;
}

/// Every fixture: file name and bytes.
std::vector<std::pair<std::string, std::string>> all_formats()
{
    return {{"ascii.stl", ascii_stl()},  {"binary.stl", binary_stl()},
            {"box.obj", obj()},          {"box.off", off()},
            {"ascii.ply", ply_ascii()},  {"le.ply", ply_binary(false)},
            {"be.ply", ply_binary(true)}};
}

} // namespace basso::test::mesh_fixtures

namespace {

namespace fx = basso::test::mesh_fixtures;
using Triangle = std::array<std::array<double, 3>, 3>;

/// Triangles by coordinates, each rotated to start at its smallest corner
/// (orientation kept), sorted: equal for the same surface however the
/// vertices are numbered.
std::vector<Triangle> canonical(const std::vector<std::array<double, 3>>& vertices,
                                const std::vector<std::array<int, 3>>& triangles)
{
    std::vector<Triangle> out;
    for (const auto& t : triangles) {
        Triangle tri = {vertices[static_cast<std::size_t>(t[0])],
                        vertices[static_cast<std::size_t>(t[1])],
                        vertices[static_cast<std::size_t>(t[2])]};
        std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
        out.push_back(tri);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Triangle> canonical(const Mesh& mesh)
{
    std::vector<std::array<int, 3>> triangles;
    for (const auto& t : mesh.triangles)
        triangles.push_back(
            {static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
    return canonical(mesh.vertices, triangles);
}

} // namespace

TEST_CASE("the same box reads identically from every mesh format")
{
    test::TempDir dir;
    const auto expected = canonical(fx::box_vertices, fx::box_triangles());
    for (const auto& [name, bytes] : fx::all_formats()) {
        INFO(name);
        test::write_file(dir / name, bytes);
        const Mesh mesh = io::read_mesh(dir / name);
        CHECK(mesh.triangles.size() == 12);
        CHECK(canonical(mesh) == expected);
    }
}

TEST_CASE("mesh extensions are case-insensitive and unknown ones are refused")
{
    test::TempDir dir;
    test::write_file(dir / "BOX.OFF", fx::off());
    CHECK(io::read_mesh(dir / "BOX.OFF").triangles.size() == 12);
    test::write_file(dir / "box.Stl", fx::binary_stl());
    CHECK(io::read_mesh(dir / "box.Stl").triangles.size() == 12);
    test::write_file(dir / "box.3ds", fx::off());
    CHECK_THROWS_AS(io::read_mesh(dir / "box.3ds"), InputError);
    CHECK_THROWS_AS(io::read_mesh(dir / "missing.stl"), InputError);
    CHECK_THROWS_AS(io::read_mesh(dir.path()), InputError);
}

TEST_CASE("read_mesh errors name the file")
{
    test::TempDir dir;
    test::write_file(dir / "bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    try {
        io::read_mesh(dir / "bad.off");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.source() == (dir / "bad.off").string());
        CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
}

TEST_CASE("write_mesh_stl round-trips through read_mesh")
{
    test::TempDir dir;
    Mesh mesh;
    mesh.vertices = fx::box_vertices;
    for (const auto& t : fx::box_triangles())
        mesh.triangles.push_back({static_cast<std::uint32_t>(t[0]),
                                  static_cast<std::uint32_t>(t[1]),
                                  static_cast<std::uint32_t>(t[2])});
    io::write_mesh_stl(dir / "out.stl", mesh);
    CHECK(dir.listing() == "out.stl\n");
    CHECK(std::filesystem::file_size(dir / "out.stl") == 84 + 50 * 12);
    CHECK(canonical(io::read_mesh(dir / "out.stl")) == canonical(mesh));

    Mesh empty;
    CHECK_THROWS_AS(io::write_mesh_stl(dir / "empty.stl", empty), InputError);
    CHECK(dir.listing() == "out.stl\n");
}

TEST_CASE("the armadillo reads with the counts its OFF header states")
{
    const Mesh mesh = io::read_mesh(test::cgal_data_path("armadillo.off"));
    CHECK(mesh.vertices.size() == 26002);
    CHECK(mesh.triangles.size() == 52000);
    for (const auto& t : mesh.triangles)
        for (auto i : t)
            REQUIRE(i < mesh.vertices.size());
}

TEST_CASE("the other CGAL demo models read")
{
    for (const char* name : {"bunny00.off", "elephant.off", "sphere.off"}) {
        INFO(name);
        const Mesh mesh = io::read_mesh(test::cgal_data_path(name));
        CHECK(!mesh.triangles.empty());
    }
}

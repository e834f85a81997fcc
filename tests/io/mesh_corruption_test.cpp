// Broken mesh files: truncated at every length, bytes overwritten at random
// (seeded), hostile headers. read_mesh must give InputError or, when the
// damage happened to leave a valid file, a valid mesh; never crash, never
// another exception, never print.
#include "basso/core/error.hpp"
#include "basso/io/mesh.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <sstream>

using namespace basso;

namespace basso::test::mesh_fixtures {
// Defined in mesh_test.cpp.
std::vector<std::pair<std::string, std::string>> all_formats();
std::string binary_stl();
std::string ply_ascii();
std::string ply_binary(bool big_endian);
std::string off();
std::string obj();
} // namespace basso::test::mesh_fixtures

namespace {

namespace fx = basso::test::mesh_fixtures;

enum class Outcome { valid, input_error };

/// Reads `bytes` as file `name`; FAILs on anything but a valid mesh or an
/// InputError, and if anything was printed to std::cerr.
Outcome try_read(const test::TempDir& dir, const std::string& name, const std::string& bytes)
{
    test::write_file(dir / name, bytes);
    std::ostringstream captured;
    std::streambuf* saved = std::cerr.rdbuf(captured.rdbuf());
    Outcome outcome = Outcome::valid;
    std::string other;
    try {
        const io::Mesh mesh = io::read_mesh(dir / name);
        io::validate_mesh(mesh, name);
    } catch (const InputError&) {
        outcome = Outcome::input_error;
    } catch (const std::exception& e) {
        other = e.what();
    }
    std::cerr.rdbuf(saved);
    if (!other.empty())
        FAIL(name << ": unexpected exception: " << other);
    if (!captured.str().empty())
        FAIL(name << ": printed to std::cerr: " << captured.str());
    return outcome;
}

} // namespace

TEST_CASE("truncated mesh files give InputError or a valid mesh, never a crash")
{
    test::TempDir dir;
    for (const auto& [name, bytes] : fx::all_formats()) {
        INFO(name);
        // Every length of the small files, every third of the long ones (a
        // stride prime to the line lengths still cuts everywhere in a line).
        const std::size_t stride = bytes.size() > 1000 ? 3 : 1;
        int errors = 0, cuts = 0;
        for (std::size_t length = 0; length < bytes.size(); length += stride, ++cuts)
            errors += try_read(dir, name, bytes.substr(0, length)) == Outcome::input_error;
        // Most cuts must be caught; a few text cuts leave a shorter valid file.
        CHECK(errors > cuts / 2);
        CHECK(try_read(dir, name, bytes.substr(0, 0)) == Outcome::input_error);
    }
}

TEST_CASE("truncated binary files are always caught")
{
    test::TempDir dir;
    const std::pair<std::string, std::string> binaries[] = {{"b.stl", fx::binary_stl()},
                                                            {"le.ply", fx::ply_binary(false)},
                                                            {"be.ply", fx::ply_binary(true)}};
    for (const auto& [name, bytes] : binaries)
        for (std::size_t length = 0; length < bytes.size(); ++length) {
            INFO(name << " cut at " << length);
            CHECK(try_read(dir, name, bytes.substr(0, length)) == Outcome::input_error);
        }
}

TEST_CASE("randomly corrupted mesh files never crash")
{
    test::TempDir dir;
    std::mt19937 rng(20261213);
    for (const auto& [name, original] : fx::all_formats()) {
        INFO(name);
        std::uniform_int_distribution<std::size_t> where(0, original.size() - 1);
        std::uniform_int_distribution<int> how_many(1, 8);
        std::uniform_int_distribution<int> byte(0, 255);
        for (int trial = 0; trial < 300; ++trial) {
            std::string bytes = original;
            for (int k = how_many(rng); k > 0; --k)
                bytes[where(rng)] = static_cast<char>(byte(rng));
            try_read(dir, name, bytes);
        }
        // Random garbage of the same length.
        for (int trial = 0; trial < 20; ++trial) {
            std::string bytes(original.size(), '\0');
            for (char& c : bytes)
                c = static_cast<char>(byte(rng));
            try_read(dir, name, bytes);
        }
    }
}

TEST_CASE("hostile headers and counts are refused without huge allocations")
{
    test::TempDir dir;
    const std::pair<const char*, std::string> cases[] = {
        {"huge.off", "OFF\n4000000000 4000000000 0\n0 0 0\n"},
        {"huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"},
        {"negative.off", "OFF\n3 -1 0\n0 0 0\n1 0 0\n0 1 0\n"},
        {"binary.off", "OFF BINARY\n"},
        {"huge_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4000000000\n"},
        {"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"},
        {"two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"},
        {"past_end.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"},
        {"early.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"},
        {"huge.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                     "property float y\nproperty float z\nelement face 1\n"
                     "property list uint int vertex_indices\nend_header\n"
                     "0 0 0\n1 0 0\n0 1 0\n4294967295 0 1 2\n"},
        {"empty_element.ply", "ply\nformat ascii 1.0\nelement junk 99999999999\n"
                              "element vertex 0\nproperty float x\nproperty float y\n"
                              "property float z\nend_header\n"},
        {"no_xyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                       "end_header\n0\n"},
        {"short.stl", std::string(83, 'x')},
        {"wrong_size.stl",
         std::string(80, ' ') + std::string("\x02\0\0\0", 4) + std::string(50, '\0')},
    };
    for (const auto& [name, bytes] : cases) {
        INFO(name);
        CHECK(try_read(dir, name, bytes) == Outcome::input_error);
    }
}

TEST_CASE("meshes without triangles or with non-finite vertices are refused")
{
    test::TempDir dir;
    std::string empty_binary(80, ' ');
    empty_binary += std::string(4, '\0');
    std::string nan_binary = fx::binary_stl();
    const float nan = std::nanf("");
    std::memcpy(&nan_binary[84 + 12 + 4], &nan, 4); // first facet, first vertex, y
    const std::pair<const char*, std::string> cases[] = {
        {"empty.stl", empty_binary},
        {"empty_ascii.stl", "solid empty\nendsolid empty\n"},
        {"empty.off", "OFF\n0 0 0\n"},
        {"points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"},
        {"empty.obj", "# nothing\n"},
        {"nan.stl", nan_binary},
        {"nan_ascii.stl", "solid s\nfacet normal 0 0 0\nouter loop\nvertex nan 0 0\n"
                          "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n"},
        {"nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
        {"inf.obj", "v inf 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
        {"overflow.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
        {"w0.off", "4OFF\n3 1 0\n0 0 0 0\n1 0 0 1\n0 1 0 1\n3 0 1 2\n"},
    };
    for (const auto& [name, bytes] : cases) {
        INFO(name);
        CHECK(try_read(dir, name, bytes) == Outcome::input_error);
    }

    io::Mesh mesh;
    CHECK_THROWS_AS(io::validate_mesh(mesh, "m"), InputError);
    mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}};
    mesh.triangles = {{0, 1, 2}};
    CHECK_THROWS_AS(io::validate_mesh(mesh, "m"), InputError);
    mesh.vertices[2] = {0, 1, 0};
    io::validate_mesh(mesh, "m");
    mesh.triangles = {{0, 1, 3}};
    CHECK_THROWS_AS(io::validate_mesh(mesh, "m"), InputError);
}

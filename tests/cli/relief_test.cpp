// Command-line runs of `basso relief`: exit codes, messages, outputs, and no
// partial output files on failure.
#include "basso/io/depth_image.hpp"
#include "basso/io/exr.hpp"
#include "basso/io/mesh.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace basso;
using test::run_basso;

namespace {

/// A dome with a bump on a disk, background around it.
HeightField dome_field(int n)
{
    HeightField field(n, n, 0.5);
    field.set_pixel_known(true);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) / n * 2 - 1, y = (r + 0.5) / n * 2 - 1;
            const double d2 = x * x + y * y;
            field.set_foreground(r, c, d2 < 0.8);
            field.at(r, c) =
                d2 < 0.8 ? static_cast<float>(10 * std::sqrt(1 - d2) + 0.3 * std::sin(20 * x))
                         : 0.0f;
        }
    return field;
}

/// A tetrahedron-like pyramid as an indexed mesh.
io::Mesh pyramid()
{
    io::Mesh mesh;
    mesh.vertices = {{0, 0, 0}, {10, 0, 0}, {10, 8, 0}, {0, 8, 0}, {5, 4, 6}};
    mesh.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 2, 1}, {0, 3, 2}};
    return mesh;
}

} // namespace

TEST_CASE("relief of a depth image writes every requested output")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", dome_field(64));
    const auto result = run_basso(
        "-q relief '" + (dir / "in.exr").string() + "' -o '" + (dir / "out.exr").string() +
        "' --depth 3 --preview '" + (dir / "p.png").string() + "' --preview-compare --png '" +
        (dir / "r16.png").string() + "' --stl '" + (dir / "r.stl").string() + "'");
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    CHECK(result.out.find("depth 3 mm") != std::string::npos);
    CHECK(result.out.find("detail: shade gain ") != std::string::npos);
    CHECK(dir.listing() == "in.exr\nout.exr\np.png\nr.stl\nr16.png\n");
    const HeightField relief = io::read_depth_image(dir / "out.exr");
    CHECK(relief.rows() == 64);
    CHECK(relief.cols() == 64);
    CHECK(relief.pixel() == Approx(0.5));
    CHECK(relief.foreground_range().span() == Approx(3.0).epsilon(1e-4));
    CHECK(relief.foreground_range().min == Approx(0.0).margin(1e-6));
    CHECK(relief.at(0, 0) == 0.0f); // background exactly 0
}

TEST_CASE("relief of a mesh in every format, linear method, ratio")
{
    test::TempDir dir;
    io::write_mesh_stl(dir / "m.stl", pyramid());
    const auto result =
        run_basso("-q relief '" + (dir / "m.stl").string() + "' -o '" + (dir / "out.pfm").string() +
                  "' --method linear --ratio 0.5 --width-px 50");
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    const HeightField relief = io::read_depth_image(dir / "out.pfm");
    CHECK(relief.cols() == 50);
    CHECK(relief.foreground_range().span() == Approx(3.0).epsilon(0.06));
    // A linear relief is the yardstick of the detail measure.
    CHECK(result.out.find("detail: shade gain 1.00 (linear relief 1), shade fidelity 1.00") !=
          std::string::npos);
}

TEST_CASE("bad relief parameters exit 2 with one line and leave no file")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", dome_field(32));
    const std::string base =
        "relief '" + (dir / "in.exr").string() + "' -o '" + (dir / "out.exr").string() + "' ";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--ratio 0", "--ratio"},    {"--ratio 1.5", "--ratio"},     {"--depth -1", "--depth"},
        {"--sigma1 0", "--sigma1"},  {"--alpha 0", "--alpha"},       {"--alpha -2", "--alpha"},
        {"--tau nonsense", "--tau"}, {"--method cubic", "--method"}, {"--b 0", "--b"},
        {"--view +z", "--view"},
    };
    for (const auto& [args, word] : cases) {
        const auto result = run_basso(base + args);
        INFO(args << " -> " << result.err);
        CHECK(result.exit_code == 2);
        CHECK(result.err.find(word) != std::string::npos);
        CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
        CHECK(dir.listing() == "in.exr\n");
    }
}

TEST_CASE("bad relief inputs and outputs exit 2 naming the file")
{
    test::TempDir dir;
    test::write_file(dir / "broken.exr", "this is not an EXR file");
    test::write_file(dir / "broken.stl", "solid x\nfacet normal 0 0 1\nouter loop\n");
    io::write_exr(dir / "in.exr", dome_field(16));
    HeightField empty(8, 8, 1.0);
    std::fill(empty.mask().begin(), empty.mask().end(), std::uint8_t{0});
    io::write_exr(dir / "empty.exr", empty);
    const std::string out = "' -o '" + (dir / "out.exr").string() + "'";
    for (const std::string name : {"broken.exr", "broken.stl", "missing.png", "empty.exr"}) {
        const auto result = run_basso("relief '" + (dir / name).string() + out);
        INFO(name << " -> " << result.err);
        CHECK(result.exit_code == 2);
        CHECK(result.err.find(name) != std::string::npos);
        CHECK(!std::filesystem::exists(dir / "out.exr"));
    }
    const auto no_folder = run_basso("relief '" + (dir / "in.exr").string() + "' -o '" +
                                     (dir / "nowhere" / "out.exr").string() + "'");
    CHECK(no_folder.exit_code == 2);
    CHECK(no_folder.err.find("does not exist") != std::string::npos);
}

TEST_CASE("usage errors exit 2")
{
    CHECK(run_basso("").exit_code == 2);
    CHECK(run_basso("frobnicate").exit_code == 2);
    CHECK(run_basso("relief").exit_code == 2);
    CHECK(run_basso("--help").exit_code == 0);
    CHECK(run_basso("relief --help").out.find("--tau") != std::string::npos);
}

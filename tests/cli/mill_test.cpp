// Command-line runs of `basso mill`: outputs and summary, bad input (exit 2,
// one line, no file), and the programs run through LinuxCNC's rs274 with
// the cut they make checked against the relief.
#include "../gcode/rs274_support.hpp"
#include "test_support.hpp"

#include "basso/io/exr.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/toolpath/drop_cutter.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace basso;
using test::run_basso;

namespace {

/// A medal-like relief: a dome with ripples and a sharp rim, heights >= 0 mm.
HeightField medal(int n, double pixel)
{
    HeightField f(n, n, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) / n * 2 - 1, y = (r + 0.5) / n * 2 - 1;
            const double d2 = x * x + y * y;
            const bool in = d2 < 0.7;
            f.set_foreground(r, c, in);
            f.at(r, c) = in ? static_cast<float>(1.0 + 2.0 * std::sqrt(1 - d2) +
                                                 0.3 * std::sin(9 * x) * std::cos(7 * y))
                            : 0.0f;
        }
    return f;
}

std::string q(const std::filesystem::path& p)
{
    return "'" + p.string() + "'";
}

/// One clear line on stderr, exit 2, nothing but the input in the folder.
void expect_bad(const test::TempDir& dir, const std::string& args, const std::string& word)
{
    const auto result = run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "out.ngc") +
                                  " --post linuxcnc " + args);
    INFO(args << "\nstderr: " << result.err);
    CHECK(result.exit_code == 2);
    CHECK(result.err.find(word) != std::string::npos);
    CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
    CHECK(dir.listing() == "in.exr\n");
}

} // namespace

TEST_CASE("mill writes a program, a toolpath preview and a summary")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", medal(60, 0.25));
    const auto result = run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "out.ngc") +
                                  " --post linuxcnc --tool ball:2 --stepover 20% --toolpath-png " +
                                  q(dir / "tp.png"));
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    CHECK(result.out.find("moves") != std::string::npos);
    CHECK(dir.listing() == "in.exr\nout.ngc\ntp.png\n");
    const std::string text = test::read_file(dir / "out.ngc");
    CHECK(text.find("M3 S18000") != std::string::npos);
    CHECK(text.find("stock") != std::string::npos);
    CHECK(text.find("estimated") != std::string::npos);
    CHECK(text.find("G18") != std::string::npos); // arcs in the XZ scan plane
}

TEST_CASE("mill --depth makes the whole relief that deep, wherever the image starts its levels")
{
    // A depth image whose object starts well above its background (a 16-bit
    // PNG's levels, say): --depth 2 must give a 2 mm relief, not 1002 mm.
    test::TempDir dir;
    HeightField f = medal(40, 0.25);
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f.mask()[i])
            f.heights()[i] += 1000.0f;
    io::write_exr(dir / "in.exr", f);
    const auto result = run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "out.ngc") +
                                  " --post linuxcnc --tool ball:2 --depth 2");
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    const std::string text = test::read_file(dir / "out.ngc");
    CHECK(text.find("(stock: 10 x 10 x 2 mm)") != std::string::npos);
    double lowest = 0.0;
    for (std::size_t at = text.find("Z-"); at != std::string::npos; at = text.find("Z-", at + 1))
        lowest = std::min(lowest, -std::stod(text.substr(at + 2)));
    // On the floor the ball rides the cell centres at -2 and dips between
    // them by at most t(pixel / sqrt 2) = 1 - sqrt(1 - 0.25^2 / 2) (the
    // point model, README "The surface between samples").
    CHECK(lowest >= -2.0 - (1.0 - std::sqrt(1.0 - 0.25 * 0.25 / 2.0)) - 1e-3);
    CHECK(lowest < -1.99); // the floor is cut
}

TEST_CASE("mill with a roughing tool on a post without tool changes writes one file per tool")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", medal(48, 0.25));
    const auto result = run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "out.nc") +
                                  " --post grbl --tool ball:1.5 --rough-tool flat:3 --stepdown 1");
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    CHECK(dir.listing() == "in.exr\nout_T1.nc\nout_T2.nc\n");
}

TEST_CASE("mill rejects bad input with exit 2, one line and no output")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", medal(40, 0.25)); // 10 x 10 mm, ~3 mm deep
    expect_bad(dir, "--tool ball:2 --stepover 0", "--stepover");
    expect_bad(dir, "--tool ball:2 --stepover -1", "--stepover");
    expect_bad(dir, "--tool ball:2 --stepover 2.5", "--stepover");
    expect_bad(dir, "--tool ball:2 --stepover 150%", "--stepover");
    expect_bad(dir, "--tool flat:12", "larger than the stock");
    expect_bad(dir, "--tool ball:2 --boundary circle:11", "larger than the stock");
    expect_bad(dir, "--tool ball:2 --tolerance 0", "--tolerance");
    // linuxcnc writes 3 decimals: 1e-9 mm would make a huge program it cannot hold.
    expect_bad(dir, "--tool ball:2 --tolerance 1e-9",
               "--tolerance: 1e-09 mm is finer than post 'linuxcnc' can write "
               "(coordinates in steps of 0.001 mm)");
    expect_bad(dir, "--tool ball:2 --tolerance 0.0005", "use at least 0.001");
    test::write_file(
        dir / "tools.toml",
        "[[tool]]\nname = \"short\"\nshape = \"ball\"\ndiameter = 2.0\nflute_length = 1.0\n");
    const auto result =
        run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "out.ngc") +
                  " --post linuxcnc --tools " + q(dir / "tools.toml") + " --tool short");
    CHECK(result.exit_code == 2);
    CHECK(result.err.find("flute length") != std::string::npos);
    const auto forced =
        run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "out.ngc") +
                  " --post linuxcnc --tools " + q(dir / "tools.toml") + " --tool short --force");
    CHECK(forced.exit_code == 0);
}

namespace {

/// Samples every canonical motion and checks the tool tip against the exact
/// drop-cutter of the relief (placed in machine Z): the cut is never below
/// the relief by more than `tol`.
double worst_gouge(const std::vector<test::Canon>& commands, const toolpath::DropCutter& drop)
{
    double worst = -1e9;
    double x = 0, y = 0, z = 1e9;
    std::string plane = "CANON_PLANE_XY";
    std::string where;
    auto check = [&](double px, double py, double pz) {
        if (pz < 0.5 && drop.at(px, py) - pz > worst) { // above the stock top nothing is cut
            worst = drop.at(px, py) - pz;
            where = std::to_string(px) + " " + std::to_string(py) + " " + std::to_string(pz) +
                    " in " + plane + " x " + std::to_string(x) + " z " + std::to_string(z);
        }
    };
    for (const test::Canon& c : commands) {
        if (c.name == "SELECT_PLANE" && !c.words.empty())
            plane = c.words[0];
        if (c.name == "NURBS_FEED")
            z = 1e9; // a G5 spline: rs274 prints no end point, so skip the next segment
                     // (contour_curves_test checks the splines themselves)
        if ((c.name == "STRAIGHT_FEED" || c.name == "STRAIGHT_TRAVERSE") && c.args.size() >= 3) {
            const double len = std::hypot(c.args[0] - x, c.args[1] - y);
            const int n = z > 1e8 ? 0 : std::max(1, static_cast<int>(len / 0.01));
            for (int k = 1; k <= n; ++k) {
                const double t = static_cast<double>(k) / n;
                check(x + t * (c.args[0] - x), y + t * (c.args[1] - y), z + t * (c.args[2] - z));
            }
            x = c.args[0], y = c.args[1], z = c.args[2];
        } else if (c.name == "ARC_FEED" && c.args.size() >= 6) {
            // first/second axes of the plane: XY -> (x, y), XZ -> (z, x), YZ -> (y, z)
            auto get = [&](double& a, double& b, double& n) {
                if (plane == "CANON_PLANE_XZ") {
                    a = z;
                    b = x;
                    n = y;
                } else if (plane == "CANON_PLANE_YZ") {
                    a = y;
                    b = z;
                    n = x;
                } else {
                    a = x;
                    b = y;
                    n = z;
                }
            };
            double a0, b0, n0;
            get(a0, b0, n0);
            const double ca = c.args[2], cb = c.args[3], rot = c.args[4];
            const double r = std::hypot(a0 - ca, b0 - cb);
            const double t0 = std::atan2(b0 - cb, a0 - ca);
            double t1 = std::atan2(c.args[1] - cb, c.args[0] - ca);
            double sweep = t1 - t0;
            if (rot > 0) {
                while (sweep <= 1e-12)
                    sweep += 2 * std::numbers::pi;
            } else {
                while (sweep >= -1e-12)
                    sweep -= 2 * std::numbers::pi;
            }
            const int n = z > 1e8 ? 0 : std::max(1, static_cast<int>(std::fabs(sweep) * r / 0.01));
            for (int k = 1; k <= n; ++k) {
                const double t = static_cast<double>(k) / n;
                const double a = ca + r * std::cos(t0 + t * sweep),
                             b = cb + r * std::sin(t0 + t * sweep);
                const double nn = n0 + t * (c.args[5] - n0);
                if (plane == "CANON_PLANE_XZ")
                    check(b, nn, a);
                else if (plane == "CANON_PLANE_YZ")
                    check(nn, a, b);
                else
                    check(a, b, nn);
            }
            const double a = c.args[0], b = c.args[1], nn = c.args[5];
            if (plane == "CANON_PLANE_XZ") {
                z = a;
                x = b;
                y = nn;
            } else if (plane == "CANON_PLANE_YZ") {
                y = a;
                z = b;
                x = nn;
            } else {
                x = a;
                y = b;
                z = nn;
            }
        }
    }
    UNSCOPED_INFO("worst gouge at " << where);
    return worst;
}

} // namespace

TEST_CASE("mill programs pass rs274 and never cut below the relief by more than the tolerance")
{
    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    const std::string pattern = GENERATE(std::string("zigzag"), std::string("oneway --angle 30"),
                                         std::string("cross"), std::string("contour"));
    const std::string extra =
        GENERATE(std::string(""), std::string(" --rough-tool flat:3 --stepdown 1.5"));
    INFO(pattern << extra);
    test::TempDir dir;
    const HeightField relief = medal(64, 0.25);
    io::write_exr(dir / "in.exr", relief);
    const double tol = 0.02;
    const auto result =
        run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "out.ngc") +
                  " --post linuxcnc --tool ball:2 --stepover 0.4 --tolerance 0.02 --pattern " +
                  pattern + extra);
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    const test::Rs274Result run = test::run_rs274(rs274, dir / "out.ngc");
    INFO("rs274: " << run.errors);
    REQUIRE(run.errors.empty());
    REQUIRE(run.exit_code == 0);
    // The relief in machine Z, as mill places it.
    HeightField placed = relief;
    float top = 0;
    for (float v : placed.heights())
        top = std::max(top, v);
    for (float& v : placed.heights())
        v -= top;
    const toolpath::DropCutter finish(placed, tool::Cutter::ball(2.0));
    const double gouge = worst_gouge(run.commands, finish);
    CHECK(gouge <= tol);
}

TEST_CASE("mill takes a user post file that inherits a shipped one")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", medal(40, 0.25));
    // Inch output and line numbers on top of grbl: both must show in the program.
    test::write_file(dir / "mine.toml",
                     "inherits = \"grbl\"\nname = \"mine\"\nextension = \".gc\"\n"
                     "[units]\noutput = \"inch\"\n"
                     "[line_numbers]\nenabled = true\n");
    const auto result = run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "out.gc") +
                                  " --post " + q(dir / "mine.toml") + " --tool ball:2");
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    const std::string text = test::read_file(dir / "out.gc");
    CHECK(text.find("G20") != std::string::npos);
    CHECK(text.find("G21") == std::string::npos);
    CHECK(text.find("\nN") != std::string::npos);
    // A broken user post is refused before anything is written.
    test::write_file(dir / "bad.toml", "inherits = \"grbl\"\n[arcs]\nmode = \"spiral\"\n");
    const auto bad = run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "bad.gc") +
                               " --post " + q(dir / "bad.toml") + " --tool ball:2");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("bad.toml") != std::string::npos);
    CHECK(bad.err.find("arcs.mode") != std::string::npos);
    CHECK(!std::filesystem::exists(dir / "bad.gc"));
}

TEST_CASE("mill --surface triangles plans its finishing on the triangulated surface")
{
    test::TempDir dir;
    io::write_exr(dir / "in.exr", medal(40, 0.25));
    auto mill = [&](const std::string& surface) {
        const auto result =
            run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / (surface + ".ngc")) +
                      " --post linuxcnc --tool ball:2 --stepover 0.5 --surface " + surface);
        INFO(result.err);
        REQUIRE(result.exit_code == 0);
        return test::read_file(dir / (surface + ".ngc"));
    };
    // The triangles lie above the points between cell centres: another program.
    CHECK(mill("triangles") != mill("points"));
    const auto bad = run_basso("-q mill " + q(dir / "in.exr") + " -o " + q(dir / "x.ngc") +
                               " --post linuxcnc --tool ball:2 --surface mesh");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("--surface") != std::string::npos);
}

// The parser against a real interpreter: LinuxCNC's rs274 prints the
// canonical machining commands of a program; every move we make must match.
// Without rs274 the test is skipped, except under CI=true where it fails.
#include "basso/gcode/parser.hpp"

#include "rs274_support.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace basso;
using namespace basso::gcode;

namespace {

struct Canon {
    std::string name;
    std::vector<double> args;
    Plane plane = Plane::xy;
};

std::vector<Canon> run_rs274(const std::string& rs274, const std::filesystem::path& program)
{
    std::vector<Canon> out;
    // A HOME of its own: rs274 maps its tool table to $HOME/.tool.mmap.
    const test::TempDir home;
    const std::string command =
        "HOME='" + home.path().string() + "' " + rs274 + " -g '" + program.string() + "' 2>&1";
    std::FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe);
    char buffer[512];
    Plane plane = Plane::xy;
    while (std::fgets(buffer, sizeof buffer, pipe)) {
        const std::string line = buffer;
        if (line.find("CANON_PLANE_XZ") != std::string::npos)
            plane = Plane::zx;
        else if (line.find("CANON_PLANE_YZ") != std::string::npos)
            plane = Plane::yz;
        else if (line.find("CANON_PLANE_XY") != std::string::npos)
            plane = Plane::xy;
        for (const char* name : {"STRAIGHT_TRAVERSE(", "STRAIGHT_FEED(", "ARC_FEED("}) {
            const auto at = line.find(name);
            if (at == std::string::npos)
                continue;
            Canon c{name, {}, plane};
            std::string args = line.substr(at + std::string(name).size());
            for (char& ch : args)
                if (ch == ',' || ch == ')')
                    ch = ' ';
            std::istringstream in(args);
            for (double v; in >> v;)
                c.args.push_back(v);
            out.push_back(c);
        }
    }
    pclose(pipe);
    return out;
}

Vec3 plane_point(double u, double v, double w, Plane plane)
{
    switch (plane) {
    case Plane::zx:
        return {v, w, u};
    case Plane::yz:
        return {w, u, v};
    default:
        return {u, v, w};
    }
}

void compare_with_rs274(const std::string& rs274, const std::string& fixture)
{
    INFO(fixture);
    const std::filesystem::path path = test::data_path("programs/" + fixture);
    const Program program = parse_program(test::read_file(path), fixture);
    std::vector<Motion> moves;
    for (const Motion& m : program.motions)
        if (m.kind != MotionKind::dwell)
            moves.push_back(m);
    std::vector<Canon> canon;
    Vec3 position;
    for (const Canon& c : run_rs274(rs274, path)) {
        // rs274 also prints moves that go nowhere; the parser drops them.
        const Vec3 end = c.name == "ARC_FEED("
                             ? plane_point(c.args[0], c.args[1], c.args[5], c.plane)
                             : Vec3{c.args[0], c.args[1], c.args[2]};
        if (c.name != "ARC_FEED(" && end.x == position.x && end.y == position.y &&
            end.z == position.z)
            continue;
        position = end;
        canon.push_back(c);
    }
    REQUIRE(moves.size() == canon.size());
    for (std::size_t i = 0; i < moves.size(); ++i) {
        const Motion& m = moves[i];
        const Canon& c = canon[i];
        INFO("line " << m.line);
        if (c.name == "ARC_FEED(") {
            REQUIRE(m.kind == MotionKind::arc);
            CHECK(m.plane == c.plane);
            const Vec3 end = plane_point(c.args[0], c.args[1], c.args[5], c.plane);
            const Vec3 centre = plane_point(c.args[2], c.args[3], 0.0, c.plane);
            CHECK(m.end.x == Approx(end.x).margin(1e-4));
            CHECK(m.end.y == Approx(end.y).margin(1e-4));
            CHECK(m.end.z == Approx(end.z).margin(1e-4));
            const int axis = m.plane == Plane::xy ? 2 : m.plane == Plane::zx ? 1 : 0;
            const double mine[3] = {m.centre.x, m.centre.y, m.centre.z};
            const double theirs[3] = {centre.x, centre.y, centre.z};
            for (int k = 0; k < 3; ++k)
                if (k != axis)
                    CHECK(mine[k] == Approx(theirs[k]).margin(1e-4));
            const int turns = (m.clockwise ? -1 : 1) * (m.extra_turns + 1);
            CHECK(turns == static_cast<int>(c.args[4]));
        } else {
            CHECK((m.kind == MotionKind::rapid) == (c.name == "STRAIGHT_TRAVERSE("));
            CHECK(m.end.x == Approx(c.args[0]).margin(1e-4));
            CHECK(m.end.y == Approx(c.args[1]).margin(1e-4));
            CHECK(m.end.z == Approx(c.args[2]).margin(1e-4));
        }
    }
}

} // namespace

TEST_CASE("moves match LinuxCNC's rs274 interpreter", "[rs274]")
{
    const std::string rs274 = test::find_rs274(); // FAILs under CI=true when missing
    if (rs274.empty())
        return;
    compare_with_rs274(rs274, "all_planes.ngc");
    compare_with_rs274(rs274, "image_to_gcode_dome.ngc");
    compare_with_rs274(rs274, "vectric_profile.nc");
}

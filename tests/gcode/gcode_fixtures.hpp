#pragma once
/// Shared fixtures for the G-code writer tests: the golden program and the
/// shipped post folder.
#include "basso/gcode/post.hpp"
#include "basso/toolpath/toolpath.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace basso::test {

inline std::filesystem::path post_dir()
{
    return std::filesystem::path(BASSO_SOURCE_DIR) / "postprocessors";
}

inline std::vector<std::filesystem::path> post_search()
{
    return {post_dir()};
}

inline gcode::Post shipped_post(const std::string& name)
{
    return gcode::load_post(name, post_search());
}

inline const std::vector<std::string>& shipped_post_names()
{
    static const std::vector<std::string> names = {"fanuc",    "grbl",  "grblhal",
                                                   "linuxcnc", "mach3", "marlin"};
    return names;
}

/// The golden program: rapids, feeds, arcs in each plane (one of them a
/// helix, one a full circle), a spline, a tool change, a dwell, coolant,
/// spindle and comments, in two operations.
inline toolpath::Program golden_program()
{
    using namespace toolpath;
    Program program;
    program.name = "golden";
    program.stock = {100.0, 80.0, 12.5};
    program.safe_z_mm = 5.0;
    program.estimated_seconds = 754.4;
    program.tools = {{1, "flat:6 (roughing)", 6.0}, {2, "ball:3", 3.0}};

    Operation rough{"roughing", {}};
    rough.path.tool(1)
        .spindle(SpindleDirection::clockwise, 18000)
        .coolant(Coolant::flood)
        .rapid({0, 0, 5})
        .rapid({10, 10, 5})
        .feed_rate(300)
        .line({10, 10, -1.25})
        .feed_rate(1200)
        .line({50.0004, 10, -1.25})      // rounds to 50.000
        .line({50.0001, 10.0002, -1.25}) // shorter than 1 um: dropped
        .line({50, 30, -1.25})
        .arc(Plane::xy, ArcDirection::counterclockwise, {40, 30, 0}, {30, 30, -1.25})
        .arc(Plane::xy, ArcDirection::clockwise, {30, 40, 0}, {30, 40 + 10, -2.5}) // helix
        .comment("full circle (r = 5 mm) around X30 Y55")
        .arc(Plane::xy, ArcDirection::counterclockwise, {30, 55, 0}, {30, 50, -2.5})
        .dwell(0.5)
        .rapid({30, 50, 5});

    Operation finish{"finishing", {}};
    finish.path.tool(2)
        .spindle(SpindleDirection::clockwise, 24000)
        .rapid({60, 20, 5})
        .feed_rate(800)
        .line({60, 20, -0.5})
        .arc(Plane::zx, ArcDirection::clockwise, {65, 0, -0.5}, {70, 20, -0.5})
        .arc(Plane::yz, ArcDirection::counterclockwise, {0, 25, -0.5}, {70, 30, -0.5})
        .line({70, 30, -1})
        .spline({90, 40, -1}, {5, 0, 0}, {0, -5, 0})
        .line({90, 40, -1.5}) // Z only: X Y come from the spline's end
        .line({90.3333333, 40.6666667, -1.5})
        .spindle(SpindleDirection::off, 0)
        .coolant(Coolant::off)
        .rapid({90.3333333, 40.6666667, 5});
    program.operations = {rough, finish};
    return program;
}

namespace random_detail {
using namespace toolpath;

/// A random arc from `pos` (any radius from 3 um to 300 mm, any plane, up to
/// two turns, helical half the time); `pos` becomes its end.
inline void random_arc(Toolpath& p, Vec3& pos, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Plane plane = static_cast<Plane>(static_cast<int>(u(rng) * 3) % 3);
    const double r = std::exp(std::log(0.003) + u(rng) * std::log(300.0 / 0.003));
    const double a0 = u(rng) * 2 * std::numbers::pi;
    const double sweep = (u(rng) - 0.5) * 4 * std::numbers::pi;
    const PlaneCoords s = to_plane(pos, plane);
    const PlaneCoords c{s.u - r * std::cos(a0), s.v - r * std::sin(a0), 0};
    const double dn = u(rng) < 0.5 ? 0.0 : (u(rng) - 0.5) * 2.0;
    const PlaneCoords e{c.u + r * std::cos(a0 + sweep), c.v + r * std::sin(a0 + sweep), s.w + dn};
    pos = from_plane(e, plane);
    p.arc(plane, sweep > 0 ? ArcDirection::counterclockwise : ArcDirection::clockwise,
          from_plane(c, plane), pos);
}

/// A random flat spline from `pos`, up to 5 mm away; `pos` becomes its end.
inline void random_spline(Toolpath& p, Vec3& pos, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec3 end{pos.x + 10 * (u(rng) - 0.5), pos.y + 10 * (u(rng) - 0.5), pos.z};
    p.spline(end, {3 * (u(rng) - 0.5), 3 * (u(rng) - 0.5), 0},
             {3 * (u(rng) - 0.5), 3 * (u(rng) - 0.5), 0});
    pos = end;
}

/// A random program: long and tiny lines, arcs of every size in every plane
/// (helical too), splines, values with many decimals. Fixed seed.
inline Program random_program(std::uint32_t seed, int moves)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Program program;
    program.name = "random" + std::to_string(seed);
    program.tools = {{1, "ball:3", 3.0}};
    program.stock = {100, 100, 10};
    Operation op{"random", {}};
    Toolpath& p = op.path;
    p.tool(1).spindle(SpindleDirection::clockwise, 12000).rapid({50, 50, 5}).feed_rate(1000);
    Vec3 pos{50, 50, -1};
    p.line(pos);
    for (int i = 0; i < moves; ++i) {
        const double kind = u(rng);
        if (kind < 0.25) {
            const double step = u(rng) < 0.2 ? 1e-4 : 20.0;
            pos = {pos.x + step * (u(rng) - 0.5), pos.y + step * (u(rng) - 0.5),
                   -3.0 * u(rng) - 1e-4 * u(rng)};
            p.line(pos);
        } else if (kind < 0.85) {
            random_arc(p, pos, rng);
        } else {
            random_spline(p, pos, rng);
        }
    }
    p.rapid({pos.x, pos.y, 5});
    program.operations = {op};
    return program;
}

} // namespace random_detail
using random_detail::random_program;

} // namespace basso::test

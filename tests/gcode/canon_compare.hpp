#pragma once
/// Comparing basso's canonical motion (gcode::Program) with what LinuxCNC's
/// `rs274 -g` prints for the same program, move by move, in mm (header-only:
/// the test glob compiles *_test.cpp files only).
#include "rs274_support.hpp"

#include "basso/gcode/parser.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace basso::test {

/// One motion in mm: rapid 'r', feed 'f', arc 'a', dwell 'd'.
struct CanonMove {
    char kind = 'r';
    Vec3 end;
    Plane plane = Plane::xy;
    double centre_u = 0.0, centre_v = 0.0; ///< arcs: the centre in the plane's axes
    int turns = 0;                         ///< arcs: + counter-clockwise, - clockwise
    double seconds = 0.0;                  ///< dwells
    int line = 0;                          ///< basso's moves: the program's line
};

inline Vec3 from_axes(double first, double second, double axis, Plane plane)
{
    switch (plane) {
    case Plane::zx:
        return {second, axis, first};
    case Plane::yz:
        return {axis, first, second};
    default:
        return {first, second, axis};
    }
}

/// Straight moves shorter than `tolerance` (mm, along every axis) are
/// dropped from both lists: rs274 prints moves of length 0 that basso drops,
/// and basso keeps moves of 1e-15 mm that rs274 prints as length 0 (and in
/// inches its 4 decimals make moves of 0.001 mm of none).
inline bool null_move(const Vec3& a, const Vec3& b, double tolerance)
{
    return std::fabs(a.x - b.x) <= tolerance && std::fabs(a.y - b.y) <= tolerance &&
           std::fabs(a.z - b.z) <= tolerance;
}

/// rs274's motion in mm, without null moves.
inline std::vector<CanonMove> rs274_moves(const std::vector<Canon>& commands, double tolerance)
{
    std::vector<CanonMove> out;
    double scale = 1.0;
    Plane plane = Plane::xy;
    Vec3 at;
    // rs274 prints program coordinates: machine = (printed + G92) turned by
    // the XY rotation, + G5x + tool length offsets, as LinuxCNC's canon maps
    // them (offsets printed in the units of their time, kept in mm here).
    Vec3 g5x, g92, tlo;
    double rotation = 0.0; // degrees
    for (const Canon& c : commands) {
        const auto offset = [&](const Vec3& p) {
            const double t = rotation * (3.14159265358979323846 / 180.0);
            const double x = p.x + g92.x, y = p.y + g92.y;
            return Vec3{x * std::cos(t) - y * std::sin(t) + g5x.x + tlo.x,
                        x * std::sin(t) + y * std::cos(t) + g5x.y + tlo.y,
                        p.z + g5x.z + g92.z + tlo.z};
        };
        if (c.name == "SET_XY_ROTATION" && !c.args.empty())
            rotation = c.args[0];
        if (c.name == "USE_TOOL_LENGTH_OFFSET" && c.args.size() >= 3)
            tlo = {c.args[0] * scale, c.args[1] * scale, c.args[2] * scale};
        if (c.name == "SET_G92_OFFSET" && c.args.size() >= 3)
            g92 = {c.args[0] * scale, c.args[1] * scale, c.args[2] * scale};
        if (c.name == "SET_G5X_OFFSET" && c.args.size() >= 4)
            g5x = {c.args[1] * scale, c.args[2] * scale, c.args[3] * scale};
        const auto word = [&](const char* w) {
            return !c.words.empty() && c.words[0].find(w) != std::string::npos;
        };
        if (c.name == "USE_LENGTH_UNITS")
            scale = word("INCHES") ? 25.4 : 1.0;
        else if (c.name == "SELECT_PLANE")
            plane = word("XZ") ? Plane::zx : word("YZ") ? Plane::yz : Plane::xy;
        if (c.name == "DWELL" && !c.args.empty()) {
            CanonMove m;
            m.kind = 'd';
            m.seconds = c.args[0];
            m.end = at;
            out.push_back(m);
        }
        const bool straight = c.name == "STRAIGHT_TRAVERSE" || c.name == "STRAIGHT_FEED";
        if (straight && c.args.size() >= 3) {
            const Vec3 end = offset({c.args[0] * scale, c.args[1] * scale, c.args[2] * scale});
            if (null_move(end, at, tolerance))
                continue;
            CanonMove m;
            m.kind = c.name == "STRAIGHT_FEED" ? 'f' : 'r';
            m.end = at = end;
            out.push_back(m);
        } else if (c.name == "ARC_FEED" && c.args.size() >= 6) {
            CanonMove m;
            m.kind = 'a';
            m.plane = plane;
            m.end = at =
                offset(from_axes(c.args[0] * scale, c.args[1] * scale, c.args[5] * scale, plane));
            const PlaneCoords centre = to_plane(
                offset(from_axes(c.args[2] * scale, c.args[3] * scale, 0.0, plane)), plane);
            m.centre_u = centre.u;
            m.centre_v = centre.v;
            m.turns = static_cast<int>(c.args[4]);
            out.push_back(m);
        }
    }
    return out;
}

inline std::vector<CanonMove> basso_moves(const gcode::Program& program, double tolerance)
{
    std::vector<CanonMove> out;
    Vec3 at;
    for (const gcode::Motion& g : program.motions) {
        const bool straight =
            g.kind == gcode::MotionKind::rapid || g.kind == gcode::MotionKind::feed;
        if (straight && null_move(g.end, at, tolerance))
            continue;
        at = g.end;
        CanonMove m;
        m.end = g.end;
        m.line = g.line;
        switch (g.kind) {
        case gcode::MotionKind::rapid:
            m.kind = 'r';
            break;
        case gcode::MotionKind::feed:
            m.kind = 'f';
            break;
        case gcode::MotionKind::arc: {
            m.kind = 'a';
            m.plane = g.plane;
            const PlaneCoords c = to_plane(g.centre, g.plane);
            m.centre_u = c.u;
            m.centre_v = c.v;
            m.turns = (g.clockwise ? -1 : 1) * (g.extra_turns + 1);
            break;
        }
        case gcode::MotionKind::dwell:
            m.kind = 'd';
            m.seconds = g.dwell_s;
            break;
        default:
            m.kind = 's';
            break;
        }
        out.push_back(m);
    }
    return out;
}

inline std::string describe(const CanonMove& m)
{
    std::string s(1, m.kind);
    s += " (" + std::to_string(m.end.x) + ", " + std::to_string(m.end.y) + ", " +
         std::to_string(m.end.z) + ")";
    if (m.kind == 'a')
        s += " centre (" + std::to_string(m.centre_u) + ", " + std::to_string(m.centre_v) +
             ") turns " + std::to_string(m.turns);
    if (m.kind == 'd')
        s += " " + std::to_string(m.seconds) + " s";
    if (m.line)
        s += " [line " + std::to_string(m.line) + "]";
    return s;
}

/// "" or the first difference; `tolerance` in mm (rs274 prints 4 decimals
/// in the program's units: 0.0001 inch is 0.00254 mm).
inline std::string compare_moves(const std::vector<CanonMove>& ours,
                                 const std::vector<CanonMove>& theirs, double tolerance)
{
    const auto near = [&](double a, double b) { return std::fabs(a - b) <= tolerance; };
    const std::size_t n = std::min(ours.size(), theirs.size());
    for (std::size_t i = 0; i < n; ++i) {
        const CanonMove& a = ours[i];
        const CanonMove& b = theirs[i];
        bool same = a.kind == b.kind && near(a.end.x, b.end.x) && near(a.end.y, b.end.y) &&
                    near(a.end.z, b.end.z);
        if (same && a.kind == 'a')
            same = a.plane == b.plane && near(a.centre_u, b.centre_u) &&
                   near(a.centre_v, b.centre_v) && a.turns == b.turns;
        if (same && a.kind == 'd')
            same = std::fabs(a.seconds - b.seconds) <= 1e-4;
        if (!same)
            return "move " + std::to_string(i) + ": basso " + describe(a) + ", rs274 " +
                   describe(b) +
                   (i > 0 ? " (after basso " + describe(ours[i - 1]) + ", rs274 " +
                                describe(theirs[i - 1]) + ")"
                          : "");
    }
    if (ours.size() != theirs.size())
        return "basso has " + std::to_string(ours.size()) + " moves, rs274 " +
               std::to_string(theirs.size()) +
               (ours.size() > n ? ", first extra: basso " + describe(ours[n])
                                : ", first extra: rs274 " + describe(theirs[n]));
    return "";
}

/// The tool table the rs274 runs get unless a program brings its own: T0-T20, D3, Z0.
inline std::string default_tool_table()
{
    std::string table;
    for (int t = 0; t <= 20; ++t)
        table += "T" + std::to_string(t) + " P" + std::to_string(t) + " Z0 D3 ;\n";
    return table;
}

/// Runs `rs274 -g FILE` in `folder` (where LinuxCNC looks for subroutine
/// files), with a tool table (`table`'s text, or default_tool_table()), and,
/// if not empty, that INI file and a copy of that parameter file (rs274
/// rewrites it).
inline Rs274Result run_rs274_in(const std::string& rs274, const std::filesystem::path& folder,
                                const std::string& file, const std::string& ini = "",
                                const std::string& table = "", const std::string& var = "")
{
    const std::filesystem::path tools = folder / "tools.tbl";
    write_file(tools, table.empty() ? default_tool_table() : table);
    std::string var_option;
    if (!var.empty()) {
        write_file(folder / "rs274.var", var);
        var_option = " -v rs274.var";
    }
    const std::filesystem::path err = folder / "rs274.err";
    // HOME: the installed rs274 maps its tool table to $HOME/.tool.mmap, and
    // two runs side by side (ctest -j2) sharing it die with a bus error.
    const std::string command = "cd '" + folder.string() + "' && HOME='" + folder.string() + "' " +
                                rs274 + (ini.empty() ? "" : " -i '" + ini + "'") + var_option +
                                " -t tools.tbl -g '" + file + "' 2>rs274.err </dev/null";
    return rs274_result(command, err);
}

} // namespace basso::test

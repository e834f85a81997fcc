#pragma once
/// Running LinuxCNC's standalone interpreter `rs274 -g` on a program and
/// comparing its canonical commands with the toolpath (header-only: the
/// test glob compiles *_test.cpp files only).
#include "test_support.hpp"

#include "basso/toolpath/toolpath.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace basso::test {

/// One canonical command: STRAIGHT_FEED(1.0000, 2.0000, ...) ->
/// {"STRAIGHT_FEED", {1, 2, ...}}; text arguments (CANON_PLANE_XY) in `words`.
struct Canon {
    std::string name;
    std::vector<double> args;
    std::vector<std::string> words;
};

struct Rs274Result {
    int exit_code = -1;
    std::vector<Canon> commands;
    std::string errors; ///< stderr without its "executing" line
};

inline bool ci()
{
    return std::getenv("CI") && std::string(std::getenv("CI")) == "true";
}

/// Path of rs274, or "" (then the caller skips; under CI=true it FAILs).
inline std::string find_rs274()
{
    for (const char* p : {"/usr/bin/rs274", "/usr/local/bin/rs274"})
        if (std::filesystem::exists(p))
            return p;
    if (ci())
        FAIL("rs274 (LinuxCNC's interpreter, Debian package linuxcnc-uspace) is missing");
    WARN("rs274 not installed: skipping the LinuxCNC interpreter check");
    return "";
}

inline Canon parse_canon(const std::string& line)
{
    Canon c;
    // "   12 N..... NAME(args)"
    const std::size_t open = line.find('(');
    std::size_t start = line.rfind(' ', open);
    start = start == std::string::npos ? 0 : start + 1;
    c.name = line.substr(start, open == std::string::npos ? std::string::npos : open - start);
    if (open == std::string::npos)
        return c;
    std::string args = line.substr(open + 1, line.rfind(')') - open - 1);
    for (char& ch : args)
        if (ch == ',')
            ch = ' ';
    std::istringstream in(args);
    std::string token;
    while (in >> token) {
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end && *end == '\0')
            c.args.push_back(v);
        else
            c.words.push_back(token);
    }
    return c;
}

/// Runs the shell `command` (an rs274 -g call whose stderr goes to `err`)
/// and reads its canonical commands, exit code and error lines.
inline Rs274Result rs274_result(const std::string& command, const std::filesystem::path& err)
{
    Rs274Result result;
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string out;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
        out.append(buffer, n);
    const int status = pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::istringstream lines(out);
    std::string line;
    while (std::getline(lines, line))
        if (!line.empty())
            result.commands.push_back(parse_canon(line));
    std::istringstream errors(read_file(err));
    while (std::getline(errors, line))
        if (line != "executing" && !line.empty())
            result.errors += line + "\n";
    return result;
}

/// Runs `rs274 -t TOOLTABLE -g program`.
inline Rs274Result run_rs274(const std::string& rs274, const std::filesystem::path& program)
{
    // Files of their own for every call: ctest runs test processes side by
    // side, and two rs274 runs sharing one tool table (rewritten while the
    // other reads it) died with a bus error.
    static int calls = 0;
    const std::string tag = std::to_string(getpid()) + "-" + std::to_string(++calls);
    const std::filesystem::path folder = program.parent_path();
    const std::filesystem::path tools = folder / ("tools-" + tag + ".tbl");
    const std::filesystem::path err = folder / ("rs274-" + tag + ".err");
    std::string table;
    for (int t = 0; t <= 20; ++t)
        table += "T" + std::to_string(t) + " P" + std::to_string(t) + " Z0 D3 ;\n";
    write_file(tools, table);
    // HOME too: the installed rs274 maps the tool table to $HOME/.tool.mmap.
    const std::string command = "HOME='" + folder.string() + "' " + rs274 + " -t '" +
                                tools.string() + "' -g '" + program.string() + "' 2>'" +
                                err.string() + "' </dev/null";
    Rs274Result result = rs274_result(command, err);
    std::filesystem::remove(tools);
    std::filesystem::remove(err);
    return result;
}

/// Walks the toolpath and rs274's motion side by side.
class MotionComparer {
public:
    MotionComparer(const std::vector<Canon>& commands, double precision, double scale,
                   double safe_z)
        : m_precision(precision), m_scale(scale), m_safe_z(safe_z * scale)
    {
        for (const Canon& c : commands)
            if (c.name == "STRAIGHT_TRAVERSE" || c.name == "STRAIGHT_FEED" ||
                c.name == "ARC_FEED" || c.name == "NURBS_FEED")
                m_motion.push_back(c);
    }

    /// "" or the first difference.
    std::string compare(const toolpath::Program& program)
    {
        for (const toolpath::Operation& op : program.operations)
            for (const toolpath::Move& m : op.path.moves) {
                ++m_move;
                std::visit([this](const auto& v) { step(v); }, m);
                if (!m_problem.empty())
                    return m_problem;
            }
        skip_retracts();
        if (m_next != m_motion.size())
            return "rs274 has " + std::to_string(m_motion.size() - m_next) +
                   " motion commands more than the toolpath, first " + m_motion[m_next].name;
        return "";
    }

private:
    using Vec3 = basso::Vec3;

    Vec3 out(const Vec3& p) const { return {p.x * m_scale, p.y * m_scale, p.z * m_scale}; }
    double round(double v) const { return std::round(v / m_precision) * m_precision; }
    Vec3 rounded(const Vec3& p) const
    {
        const Vec3 o = out(p);
        return {round(o.x), round(o.y), round(o.z)};
    }
    bool near(double a, double b, double tol) const { return std::fabs(a - b) <= tol; }
    bool at(const std::vector<double>& a, const Vec3& p) const
    {
        // canonical prints 4 decimals: allow half of its last digit too
        const double tol = 0.5 * m_precision + 6e-5;
        return a.size() >= 3 && near(a[0], p.x, tol) && near(a[1], p.y, tol) &&
               near(a[2], p.z, tol);
    }
    const Canon* next()
    {
        skip_retracts();
        return m_next < m_motion.size() ? &m_motion[m_next] : nullptr;
    }
    /// Rapids the templates add (retract to safe Z above the current point).
    void skip_retracts()
    {
        while (m_next < m_motion.size() && m_motion[m_next].name == "STRAIGHT_TRAVERSE" &&
               near(m_motion[m_next].args[2], m_safe_z, 1e-4) &&
               near(m_motion[m_next].args[0], m_written.x, 1e-4) &&
               near(m_motion[m_next].args[1], m_written.y, 1e-4)) {
            m_written.z = m_motion[m_next].args[2];
            ++m_next;
        }
    }
    void fail(const std::string& what)
    {
        if (m_problem.empty()) {
            m_problem = "move " + std::to_string(m_move - 1) + ", canonical command " +
                        std::to_string(m_next) + ": " + what;
            for (std::size_t i = m_next > 3 ? m_next - 3 : 0; i <= m_next && i < m_motion.size();
                 ++i) {
                m_problem += "\n  [" + std::to_string(i) + " " + m_motion[i].name;
                for (double a : m_motion[i].args)
                    m_problem += " " + std::to_string(a);
                m_problem += "]";
            }
        }
    }
    bool dropped(const Vec3& end) const
    {
        const Vec3 r = rounded(end);
        return m_written_valid && near(r.x, m_written.x, 1e-9) && near(r.y, m_written.y, 1e-9) &&
               near(r.z, m_written.z, 1e-9);
    }
    void straight(const Vec3& end, const char* name)
    {
        if (dropped(end))
            return;
        // The move itself may look like a template's retract: try it first.
        const Canon* c = m_next < m_motion.size() ? &m_motion[m_next] : nullptr;
        if (!c || c->name != name || !at(c->args, out(end)))
            c = next();
        if (!c || c->name != name || !at(c->args, out(end))) {
            fail(std::string("expected ") + name + " to " + std::to_string(end.x) + " " +
                 std::to_string(end.y) + " " + std::to_string(end.z) + ", got " +
                 (c ? c->name : "nothing"));
            return;
        }
        ++m_next;
        m_written = rounded(end);
        m_written_valid = true;
    }
    void step(const toolpath::Rapid& r) { straight(r.end, "STRAIGHT_TRAVERSE"); }
    void step(const toolpath::Line& l) { straight(l.end, "STRAIGHT_FEED"); }
    void step(const toolpath::Arc& arc);
    void step(const toolpath::Spline& s)
    {
        if (dropped(s.end))
            return;
        const Canon* c = next();
        if (c && c->name == "NURBS_FEED") {
            ++m_next;
            m_written = rounded(s.end);
            return;
        }
        feeds_until(s.end);
    }
    template <typename T> void step(const T&) {}

    /// Straight feeds (a linearized curve) up to `end`.
    void feeds_until(const Vec3& end)
    {
        const Vec3 target = out(end);
        for (int guard = 0; guard < 100000; ++guard) {
            const Canon* c = next();
            if (!c || c->name != "STRAIGHT_FEED")
                return fail("expected straight feeds up to the curve's end");
            ++m_next;
            if (at(c->args, target)) {
                m_written = rounded(end);
                return;
            }
        }
    }

    std::vector<Canon> m_motion;
    std::size_t m_next = 0;
    std::size_t m_move = 0;
    double m_precision;
    double m_scale;
    double m_safe_z;
    Vec3 m_written;
    bool m_written_valid = false;
    std::string m_problem;
};

inline void MotionComparer::step(const toolpath::Arc& arc)
{
    using namespace toolpath;
    const PlaneCoords c = to_plane(out(arc.centre), arc.plane);
    const PlaneCoords e = to_plane(out(arc.end), arc.plane);
    PlaneCoords p = to_plane(m_written, arc.plane);
    const double r = std::hypot(p.u - c.u, p.v - c.v);
    if (dropped(arc.end)) {
        // Kept only as a whole turn; an arc below the post's minimum radius
        // became a line, which rounding may have dropped.
        const Canon* k = next();
        if (!k || k->name != "ARC_FEED" || !near(k->args[2], c.u, 3 * m_precision) ||
            !near(k->args[3], c.v, 3 * m_precision))
            return;
    }
    // Every point rs274 moves through must lie on the toolpath's circle: the
    // post's rounding and arc tolerance plus the linearization's chord error.
    const double path_tol = 3.0 * m_precision + 0.003 * m_scale;
    const double rotation = arc.direction == ArcDirection::counterclockwise ? 1.0 : -1.0;
    const double tol = 0.5 * m_precision + 6e-5;
    for (int pieces = 0; pieces < 100000; ++pieces) {
        const Canon* k = next();
        if (!k || (k->name != "ARC_FEED" && k->name != "STRAIGHT_FEED"))
            return fail("expected the arc's ARC_FEEDs, got " +
                        (k ? k->name : std::string("nothing")));
        PlaneCoords q;
        if (k->name == "ARC_FEED") {
            const std::vector<double>& a = k->args;
            if (a[4] * rotation <= 0)
                return fail("arc direction differs");
            // Sample the written arc (a quarter turn at most, as written).
            const double r0 = std::hypot(p.u - a[2], p.v - a[3]);
            const double t0 = std::atan2(p.v - a[3], p.u - a[2]);
            double dt = std::atan2(a[1] - a[3], a[0] - a[2]) - t0;
            while (dt * rotation <= 0)
                dt += rotation * 2 * M_PI;
            for (int i = 1; i <= 16; ++i) {
                const double t = t0 + dt * i / 16.0;
                const double d =
                    std::hypot(a[2] + r0 * std::cos(t) - c.u, a[3] + r0 * std::sin(t) - c.v);
                if (!near(d, r, path_tol))
                    return fail("the written arc leaves the circle by " + std::to_string(d - r));
            }
            q = {a[0], a[1], a[5]};
        } else {
            const Vec3 v{k->args[0], k->args[1], k->args[2]};
            q = to_plane(v, arc.plane);
            if (!near(std::hypot(q.u - c.u, q.v - c.v), r, path_tol))
                return fail("a line of the linearized arc ends off the circle");
        }
        ++m_next;
        p = q;
        if (near(q.u, e.u, tol) && near(q.v, e.v, tol) && near(q.w, e.w, tol)) {
            m_written = rounded(arc.end);
            return;
        }
    }
    fail("arc never reaches its end");
}

inline std::string compare_motion(const toolpath::Program& program,
                                  const std::vector<Canon>& commands, double precision,
                                  double scale)
{
    return MotionComparer(commands, precision, scale, program.safe_z_mm).compare(program);
}

} // namespace basso::test

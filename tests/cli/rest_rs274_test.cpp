// The rest and pencil programs through LinuxCNC's rs274 (issue 14, "your
// simulator, plus LinuxCNC's rs274 for the program"): rs274 accepts them,
// moves as basso's interpreter reads them, and its moves, simulated tool by
// tool on the stock, cut what basso's own simulation cuts: the same leftover,
// the same max gouge, within the tolerance. Without rs274 the rs274 part is
// skipped, except under CI=true where it fails.
#include "../gcode/canon_compare.hpp"
#include "test_support.hpp"

#include "basso/gcode/parser.hpp"
#include "basso/io/exr.hpp"
#include "basso/sim/simulate.hpp"
#include "basso/tool/cutter.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>

using namespace basso;
using test::quoted;
using test::run_basso;
namespace fs = std::filesystem;

namespace {

/// rs274's canonical commands as the motions of a gcode::Program (mm,
/// machine coordinates, the tool the last CHANGE_TOOL put in, the last feed).
gcode::Program rs274_program(const std::vector<test::Canon>& commands)
{
    gcode::Program out;
    double scale = 1.0, feed = 0.0;
    int tool = 0, selected = 0, splines = 0;
    bool spindle = false;
    Plane plane = Plane::xy;
    Vec3 at, g5x, g92;
    for (const test::Canon& c : commands) {
        const auto word = [&](const char* w) {
            return !c.words.empty() && c.words[0].find(w) != std::string::npos;
        };
        const auto offset = [&](const Vec3& p) {
            return Vec3{p.x + g5x.x + g92.x, p.y + g5x.y + g92.y, p.z + g5x.z + g92.z};
        };
        if (c.name == "USE_LENGTH_UNITS")
            scale = word("INCHES") ? 25.4 : 1.0;
        else if (c.name == "SELECT_PLANE")
            plane = word("XZ") ? Plane::zx : word("YZ") ? Plane::yz : Plane::xy;
        else if (c.name == "SET_FEED_RATE" && !c.args.empty())
            feed = c.args[0] * scale;
        else if (c.name == "SELECT_TOOL" && !c.args.empty())
            selected = static_cast<int>(c.args[0]); // CHANGE_TOOL prints the pocket
        else if (c.name == "CHANGE_TOOL")
            tool = selected;
        else if (c.name == "START_SPINDLE_CLOCKWISE" || c.name == "START_SPINDLE_COUNTERCLOCKWISE")
            spindle = true;
        else if (c.name == "STOP_SPINDLE_TURNING")
            spindle = false;
        else if (c.name == "SET_G92_OFFSET" && c.args.size() >= 3)
            g92 = {c.args[0] * scale, c.args[1] * scale, c.args[2] * scale};
        else if (c.name == "SET_G5X_OFFSET" && c.args.size() >= 4)
            g5x = {c.args[1] * scale, c.args[2] * scale, c.args[3] * scale};
        gcode::Motion m;
        m.start = at;
        m.feed = feed;
        m.tool = tool;
        m.spindle_on = spindle;
        const bool straight = c.name == "STRAIGHT_TRAVERSE" || c.name == "STRAIGHT_FEED";
        if (straight && c.args.size() >= 3) {
            m.kind = c.name == "STRAIGHT_FEED" ? gcode::MotionKind::feed : gcode::MotionKind::rapid;
            m.end = offset({c.args[0] * scale, c.args[1] * scale, c.args[2] * scale});
        } else if (c.name == "ARC_FEED" && c.args.size() >= 6) {
            m.kind = gcode::MotionKind::arc;
            m.plane = plane;
            m.end = offset(
                test::from_axes(c.args[0] * scale, c.args[1] * scale, c.args[5] * scale, plane));
            m.centre = offset(test::from_axes(c.args[2] * scale, c.args[3] * scale, 0.0, plane));
            const int turns = static_cast<int>(c.args[4]);
            m.clockwise = turns < 0;
            m.extra_turns = std::abs(turns) - 1;
        } else {
            splines += c.name == "NURBS_FEED" ? 1 : 0;
            continue;
        }
        at = m.end;
        out.motions.push_back(m);
    }
    CHECK(splines == 0); // rest and pencil passes are lines and arcs
    return out;
}

/// The motions of `program` in runs of one tool, in program order.
std::vector<std::pair<int, gcode::Program>> by_tool(const gcode::Program& program)
{
    std::vector<std::pair<int, gcode::Program>> out;
    for (const gcode::Motion& m : program.motions) {
        if (out.empty() || out.back().first != m.tool)
            out.push_back({m.tool, {}});
        out.back().second.motions.push_back(m);
    }
    return out;
}

/// The stock after every tool's motions of `program`, each tool on the stock
/// the previous one left; motions before the first tool change cut nothing
/// (rapids above the stock) and are simulated with the first tool.
sim::SimResult simulate_in_turn(const gcode::Program& program,
                                const std::map<int, tool::Cutter>& cutters,
                                const sim::StockSpec& stock, const HeightField* start = nullptr)
{
    sim::SimResult result;
    HeightField cut;
    sim::SimOptions options;
    options.start = start;
    for (const auto& [tool, part] : by_tool(program)) {
        const auto it = tool ? cutters.find(tool) : cutters.begin();
        REQUIRE(it != cutters.end());
        result = sim::simulate(part, it->second, stock, options);
        cut = result.cut;
        options.start = &cut;
    }
    return result;
}

double max_difference(const HeightField& a, const HeightField& b)
{
    REQUIRE(a.rows() == b.rows());
    REQUIRE(a.cols() == b.cols());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::fabs(double{a.heights()[i]} - double{b.heights()[i]}));
    return worst;
}

struct Outcome {
    double max_gouge = 0.0;
    double p95_leftover = 0.0;
};

/// Max gouge and p95 leftover of `cut` (a stock map) against `target` (same
/// pixel, every cell inside the boundary), as the job report counts them.
Outcome outcome(const HeightField& cut, const HeightField& target)
{
    Outcome o;
    std::vector<float> left;
    for (int r = 0; r < target.rows(); ++r)
        for (int c = 0; c < target.cols(); ++c) {
            const int sc =
                std::clamp(static_cast<int>(target.x_of(c) / cut.pixel()), 0, cut.cols() - 1);
            const int sj =
                std::clamp(static_cast<int>(target.y_of(r) / cut.pixel()), 0, cut.rows() - 1);
            const double d = cut.at(cut.rows() - 1 - sj, sc) - target.at(r, c);
            o.max_gouge = std::max(o.max_gouge, -d);
            left.push_back(static_cast<float>(std::max(0.0, d)));
        }
    const auto at =
        left.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(left.size() - 1));
    std::nth_element(left.begin(), at, left.end());
    o.p95_leftover = *at;
    return o;
}

/// rs274 runs `program` without an error and moves as basso's interpreter
/// reads it; returns rs274's motions.
gcode::Program check_with_rs274(const std::string& rs274, const fs::path& program)
{
    const test::Rs274Result run = test::run_rs274(rs274, program);
    INFO(program << "\nrs274: " << run.errors);
    REQUIRE(run.exit_code == 0);
    REQUIRE(run.errors.empty());
    const gcode::Program ours = gcode::parse_program(test::read_file(program), program.string());
    const double tolerance = 1.2e-4; // rs274 prints 4 decimals of mm
    CHECK(test::compare_moves(test::basso_moves(ours, tolerance),
                              test::rs274_moves(run.commands, tolerance), tolerance) == "");
    return rs274_program(run.commands);
}

/// A number of report.json's final "deviation" object.
double final_deviation(const std::string& json, const std::string& key)
{
    const std::size_t from = json.rfind("\"deviation\":{");
    REQUIRE(from != std::string::npos);
    std::smatch m;
    const std::string rest = json.substr(from);
    REQUIRE(std::regex_search(rest, m, std::regex("\"" + key + "\":([0-9.e+-]+)")));
    return std::stod(m[1]);
}

/// Two crossing V-grooves in a low dome: creases a 3 mm ball cannot enter.
HeightField grooved(int n, double pixel)
{
    HeightField f(n, n, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double x = (c + 0.5) * pixel, y = (r + 0.5) * pixel, w = n * pixel;
            const double dome =
                1.5 - 0.02 * ((x - w / 2) * (x - w / 2) + (y - w / 2) * (y - w / 2));
            const double groove =
                std::min(std::fabs(x - 0.4 * w - 0.3 * y), std::fabs(y - 0.55 * w));
            f.at(r, c) = static_cast<float>(std::max(0.0, dome - std::max(0.0, 0.8 - groove)));
        }
    return f;
}

} // namespace

TEST_CASE("the plaque rest example (reduced) runs and rs274 moves and cuts as basso does")
{
    test::TempDir dir;
    const fs::path examples = fs::path(BASSO_SOURCE_DIR) / "examples";
    std::string text = test::read_file(examples / "plaque_rest.toml");
    REQUIRE(text.find("width_px = 400") != std::string::npos);
    text.replace(text.find("width_px = 400"), 14, "width_px = 100");
    for (const std::string key : {"mesh = \"", "tools = \""})
        text.insert(text.find(key) + key.size(), examples.string() + "/");
    test::write_file(dir / "plaque_rest.toml", text);
    const auto run =
        run_basso("-q run " + quoted(dir / "plaque_rest.toml") + " -o " + quoted(dir / "out"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const std::string json = test::read_file(dir / "out" / "report.json");
    CHECK(json.find("\"rest_cells\"") != std::string::npos);

    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    const fs::path program = dir / "out" / "plaque_rest.ngc";
    const gcode::Program theirs = check_with_rs274(rs274, program);
    const gcode::Program ours = gcode::parse_program(test::read_file(program), program.string());
    // The job's tools in the order they first cut (examples/tools.toml).
    const std::map<int, tool::Cutter> cutters = {
        {1, tool::Cutter::flat(3.175)},
        {2, tool::Cutter::ball(3.175)},
        {3, tool::parse_cutter_spec("taper:0.5:10", "test")}};
    const auto parts = by_tool(theirs);
    CHECK(std::count_if(parts.begin(), parts.end(),
                        [](const auto& part) { return part.first != 0; }) == 3);
    const HeightField job_cut = io::read_exr(dir / "out" / "cut.exr");
    const sim::StockSpec stock{84.0, 75.0, 8.0, job_cut.pixel()};
    const HeightField cut_theirs = simulate_in_turn(theirs, cutters, stock).cut;
    const HeightField cut_ours = simulate_in_turn(ours, cutters, stock).cut;
    CHECK(max_difference(cut_theirs, cut_ours) <= 1e-4);
    CHECK(max_difference(cut_theirs, job_cut) <= 1e-4);

    // The relief as the job places it: its top at Z 0, centred on the stock,
    // the border at its floor (Z = -depth_mm).
    const HeightField relief = io::read_exr(dir / "out" / "relief.exr");
    float top = -1e9f;
    for (int r = 0; r < relief.rows(); ++r)
        for (int c = 0; c < relief.cols(); ++c)
            if (relief.foreground(r, c))
                top = std::max(top, relief.at(r, c));
    HeightField target(stock.rows(), stock.cols(), stock.pixel, -3.0f);
    const int r0 = (target.rows() - relief.rows()) / 2, c0 = (target.cols() - relief.cols()) / 2;
    for (int r = 0; r < relief.rows(); ++r)
        for (int c = 0; c < relief.cols(); ++c)
            target.at(r + r0, c + c0) = relief.foreground(r, c) ? relief.at(r, c) - top : -top;
    const Outcome a = outcome(cut_theirs, target), b = outcome(cut_ours, target);
    INFO("rs274: max gouge " << a.max_gouge << " p95 " << a.p95_leftover
                             << "; basso: " << b.max_gouge << " " << b.p95_leftover);
    // The same outcome as the job's report (so the target is placed as the job places it).
    CHECK(std::fabs(b.p95_leftover - final_deviation(json, "p95_leftover_mm")) <= 1e-4);
    CHECK(std::fabs(b.max_gouge - final_deviation(json, "max_gouge_mm")) <= 1e-4);
    CHECK(std::fabs(a.p95_leftover - b.p95_leftover) <= 1e-4);
    CHECK(std::fabs(a.max_gouge - b.max_gouge) <= 1e-4);
    CHECK(a.max_gouge <= 0.01); // the job's tolerance_mm
}

TEST_CASE("a mill pencil rest program passes rs274 and cuts as basso's simulation does")
{
    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    test::TempDir dir;
    const HeightField relief = grooved(80, 0.15);
    io::write_exr(dir / "in.exr", relief);
    const double tolerance = 0.01;
    const std::string base =
        "-q mill " + quoted(dir / "in.exr") + " --post linuxcnc --tolerance 0.01 ";
    const auto ball =
        run_basso(base + "--tool ball:3 --stepover 0.3 -o " + quoted(dir / "ball.ngc"));
    INFO(ball.err);
    REQUIRE(ball.exit_code == 0);
    const auto pencil =
        run_basso(base.substr(3) +
                  "--tool taper:0.5:10 --stepover 0.1 --pattern pencil --rest-from ball:3 -o " +
                  quoted(dir / "pencil.ngc"));
    INFO(pencil.err);
    REQUIRE(pencil.exit_code == 0);
    const std::string said = pencil.err + pencil.out;
    std::smatch creases;
    REQUIRE(std::regex_search(said, creases, std::regex("pencil ([0-9]+) passes")));
    CHECK(std::stoi(creases[1]) > 0);

    const sim::StockSpec stock{relief.width_mm(), relief.height_mm(), 3.0, relief.pixel()};
    HeightField target = relief;
    float top = 0.0f;
    for (float v : target.heights())
        top = std::max(top, v);
    for (float& v : target.heights())
        v -= top;
    const tool::Cutter taper = tool::parse_cutter_spec("taper:0.5:10", "test");
    Outcome outcomes[2];
    HeightField cuts[2];
    for (int k = 0; k < 2; ++k) { // 0: rs274's motions, 1: basso's
        const auto motions = [&](const fs::path& p) {
            return k == 0 ? check_with_rs274(rs274, p)
                          : gcode::parse_program(test::read_file(p), p.string());
        };
        const HeightField first =
            simulate_in_turn(motions(dir / "ball.ngc"), {{1, tool::Cutter::ball(3.0)}}, stock).cut;
        cuts[k] = simulate_in_turn(motions(dir / "pencil.ngc"), {{1, taper}}, stock, &first).cut;
        outcomes[k] = outcome(cuts[k], target);
        // The pencil pass leaves less than the ball alone.
        CHECK(outcomes[k].p95_leftover < outcome(first, target).p95_leftover);
    }
    INFO("rs274: max gouge " << outcomes[0].max_gouge << " p95 " << outcomes[0].p95_leftover
                             << "; basso: " << outcomes[1].max_gouge << " "
                             << outcomes[1].p95_leftover);
    CHECK(max_difference(cuts[0], cuts[1]) <= 1e-4);
    CHECK(std::fabs(outcomes[0].p95_leftover - outcomes[1].p95_leftover) <= 1e-4);
    CHECK(outcomes[0].max_gouge <= tolerance);
    CHECK(outcomes[1].max_gouge <= tolerance);
}

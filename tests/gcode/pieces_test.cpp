// The writer's pieces written ahead in parallel: whatever the piece size,
// the text (and any error) is what writing everything in order gives.
#include "gcode_fixtures.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/writer.hpp"

#include <catch2/catch.hpp>
#include <omp.h>

#include <limits>
#include <typeinfo>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// A program of several operations with everything a piece may meet at its
/// ends: tool changes (some to the tool already in), spindle and coolant
/// changes inside the motion, feed changes, dwells, comments, rapids, tiny
/// lines, arcs and splines. With `broken`, one coordinate late in the
/// program is NaN.
Program varied_program(std::uint32_t seed, int moves, bool broken)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Program program;
    program.name = "varied" + std::to_string(seed);
    program.tools = {{1, "flat:6", 6.0}, {2, "ball:3", 3.0}, {3, "vbit:6:60", 6.0}};
    program.stock = {100, 100, 10};
    Vec3 pos{50, 50, 5};
    const int operations = 1 + static_cast<int>(u(rng) * 3);
    const int broken_at = broken ? static_cast<int>((0.5 + 0.5 * u(rng)) * moves) : -1;
    for (int o = 0; o < operations; ++o) {
        Operation op{"op" + std::to_string(o), {}};
        Toolpath& p = op.path;
        if (o == 0 || u(rng) < 0.7)
            p.tool(1 + static_cast<int>(u(rng) * 3) % 3);
        p.spindle(SpindleDirection::clockwise, 10000 + 1000 * o).rapid(pos).feed_rate(800);
        for (int i = 0; i < moves; ++i) {
            const double kind = u(rng);
            if (o == operations - 1 && i == broken_at) {
                p.line({pos.x, std::numeric_limits<double>::quiet_NaN(), pos.z});
            } else if (kind < 0.35) {
                const double step = u(rng) < 0.15 ? 1e-4 : 6.0;
                pos = {pos.x + step * (u(rng) - 0.5), pos.y + step * (u(rng) - 0.5), -2.0 * u(rng)};
                p.line(pos);
            } else if (kind < 0.45) {
                pos = {pos.x + 10 * (u(rng) - 0.5), pos.y + 10 * (u(rng) - 0.5), 5.0 * u(rng)};
                p.rapid(pos);
            } else if (kind < 0.70) {
                test::random_detail::random_arc(p, pos, rng);
            } else if (kind < 0.80) {
                test::random_detail::random_spline(p, pos, rng);
            } else if (kind < 0.88) {
                p.feed_rate(u(rng) < 0.3 ? 800 : 100 + 2000 * u(rng));
            } else if (kind < 0.91) {
                p.dwell(u(rng));
            } else if (kind < 0.95) {
                p.comment("move " + std::to_string(i) + " (of " + std::to_string(moves) + ")");
            } else if (kind < 0.97) {
                p.spindle(SpindleDirection::clockwise, 8000 + 8000 * u(rng));
            } else if (kind < 0.99) {
                p.coolant(u(rng) < 0.5 ? Coolant::flood : Coolant::off);
            } else {
                p.tool(1 + static_cast<int>(u(rng) * 3) % 3);
            }
        }
        program.operations.push_back(op);
    }
    return program;
}

struct Written {
    std::vector<gcode::GcodeFile> files;
    std::string error; ///< the exception's type and message, if one was thrown
};

Written write(const Program& program, const gcode::Post& post, std::size_t piece_moves,
              std::size_t& pieces, std::size_t& taken)
{
    std::size_t p = 0, t = 0;
    Written out;
    try {
        out.files = gcode::write_gcode(program, post, {piece_moves, &p, &t});
    } catch (const std::exception& e) {
        out.error = std::string(typeid(e).name()) + ": " + e.what();
    }
    pieces += p;
    taken += t;
    return out;
}

/// The shipped posts and variants that change what a piece must get right:
/// line numbers that wrap, a line limit some lines exceed, no arcs, R arcs,
/// inch, no G5, no comments, nothing modal.
std::vector<gcode::Post> posts()
{
    std::vector<gcode::Post> out;
    for (const std::string& name : test::shipped_post_names())
        out.push_back(test::shipped_post(name));
    gcode::Post numbered = test::shipped_post("linuxcnc");
    numbered.line_numbers.enabled = true;
    numbered.line_numbers.start = 5;
    numbered.line_numbers.step = 5;
    numbered.line_numbers.max = 995;
    out.push_back(numbered);
    gcode::Post short_lines = numbered;
    short_lines.max_line_length = 36;
    out.push_back(short_lines);
    gcode::Post no_arcs = test::shipped_post("grbl");
    no_arcs.arcs.mode = gcode::ArcMode::none;
    out.push_back(no_arcs);
    gcode::Post radius = test::shipped_post("fanuc");
    radius.arcs.mode = gcode::ArcMode::r;
    radius.units = gcode::OutputUnits::inch;
    out.push_back(radius);
    gcode::Post plain = test::shipped_post("linuxcnc");
    plain.splines.mode = gcode::SplineMode::none;
    plain.comments.enabled = false;
    plain.modal_motion = false;
    plain.modal_plane = false;
    plain.tool_changes = false;
    out.push_back(plain);
    return out;
}

} // namespace

/// Pieces need two threads or more (on one the writer keeps to the order).
void at_least_two_threads()
{
    if (omp_get_max_threads() < 2)
        omp_set_num_threads(2);
}

TEST_CASE("pieces written ahead give the text written in order", "[writer][pieces]")
{
    at_least_two_threads();
    const std::vector<gcode::Post> all = posts();
    std::size_t pieces = 0, taken = 0, errors = 0;
    for (std::uint32_t seed = 1; seed <= 16; ++seed) {
        const bool broken = seed % 4 == 0;
        const Program program = varied_program(seed, 40 + 8 * static_cast<int>(seed), broken);
        for (std::size_t k = 0; k < all.size(); ++k) {
            std::size_t unused = 0;
            const Written in_order = write(program, all[k], 0, unused, unused);
            errors += in_order.error.empty() ? 0 : 1;
            for (const std::size_t piece_moves : {2, 7, 31}) {
                INFO("seed " << seed << ", post " << all[k].name << " #" << k << ", pieces of "
                             << piece_moves);
                const Written ahead = write(program, all[k], piece_moves, pieces, taken);
                REQUIRE(ahead.error == in_order.error);
                REQUIRE(ahead.files.size() == in_order.files.size());
                for (std::size_t f = 0; f < ahead.files.size(); ++f) {
                    CHECK(ahead.files[f].tool == in_order.files[f].tool);
                    CHECK(ahead.files[f].lines == in_order.files[f].lines);
                    REQUIRE(ahead.files[f].text == in_order.files[f].text);
                }
            }
        }
    }
    // Both ways of going on were taken: most pieces used, some guessed wrong
    // (and written again in order), and some programs failed part-way.
    INFO(taken << " of " << pieces << " pieces used, " << errors << " errors");
    CHECK(taken > pieces / 2);
    CHECK(taken < pieces);
    CHECK(errors > 0);
}

TEST_CASE("a long program's pieces are nearly all used", "[writer][pieces]")
{
    // A finishing-like program: the guesses hold wherever nothing unusual
    // happens at a piece's start.
    at_least_two_threads();
    const Program program = test::random_program(3, 20000);
    for (const std::string& name : test::shipped_post_names()) {
        std::size_t pieces = 0, taken = 0, unused = 0;
        const gcode::Post post = test::shipped_post(name);
        const Written ahead = write(program, post, 1000, pieces, taken);
        const Written in_order = write(program, post, 0, unused, unused);
        REQUIRE(ahead.files.size() == in_order.files.size());
        CHECK(ahead.files[0].text == in_order.files[0].text);
        INFO(name);
        CHECK(pieces == 20);
        CHECK(taken == pieces);
    }
}

TEST_CASE("on one thread the writer keeps to the order", "[writer][pieces]")
{
    const Program program = test::random_program(3, 3000);
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    std::size_t pieces = 0, taken = 0;
    const Written one = write(program, test::shipped_post("linuxcnc"), 500, pieces, taken);
    omp_set_num_threads(threads);
    CHECK(pieces == 0);
    REQUIRE(one.files.size() == 1);
    std::size_t unused = 0;
    CHECK(one.files[0].text ==
          write(program, test::shipped_post("linuxcnc"), 0, unused, unused).files[0].text);
}

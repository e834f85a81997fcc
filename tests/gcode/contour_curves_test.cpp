// Contour finishing with XY arcs, G5 splines (posts that allow them) and
// ramped entries, written by the linuxcnc post (G5 on) and the grbl post
// (no G5: arcs and lines), run through LinuxCNC's rs274: no error, and the
// motion it reports is the toolpath's.
#include "gcode_fixtures.hpp"
#include "rs274_support.hpp"
#include "test_support.hpp"

#include "basso/gcode/writer.hpp"
#include "basso/toolpath/plan.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// An oval dome with ripples, machine Z (top at 0), 12 x 12 mm.
HeightField dome()
{
    HeightField f(48, 48, 0.25, 0.0f);
    f.set_pixel_known(true);
    float top = -1e30f;
    for (int r = 0; r < 48; ++r)
        for (int c = 0; c < 48; ++c) {
            const double x = f.x_of(c) - 6.0, y = f.y_of(r) - 6.0;
            const double z = 3.0 * std::exp(-(x * x + 2.0 * y * y) / 10.0) +
                             0.15 * std::sin(1.7 * x) * std::cos(1.3 * y);
            f.at(r, c) = static_cast<float>(z);
            top = std::max(top, f.at(r, c));
        }
    for (float& v : f.heights())
        v -= top;
    return f;
}

} // namespace

TEST_CASE("contour programs with XY arcs, G5 splines and ramps pass rs274", "[rs274]")
{
    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    const std::string post_name = GENERATE(std::string("linuxcnc"), std::string("grbl"));
    const tool::Cutter cutter = GENERATE(tool::Cutter::ball(2.0), tool::Cutter::flat(2.0));
    INFO(post_name << " " << cutter.spec());
    const gcode::Post post = test::shipped_post(post_name);
    const HeightField relief = dome();
    MillJob job;
    job.name = "contour_" + post_name;
    job.finish_tool = cutter;
    job.stepover_mm = 0.4;
    job.pattern = FinishPattern::contour;
    job.stepdown_mm = 0.4;
    job.tolerance_mm = 0.02;
    job.splines = post.splines.mode == gcode::SplineMode::g5;
    const MillPlan plan = plan_mill(relief, job);
    std::size_t arcs = 0, splines = 0;
    for (const Operation& op : plan.program.operations)
        for (const Move& m : op.path.moves) {
            if (const auto* a = std::get_if<Arc>(&m))
                arcs += a->plane == Plane::xy;
            splines += std::holds_alternative<Spline>(m);
        }
    INFO("XY arcs " << arcs << " splines " << splines << " ramps " << plan.stats.links.ramps);
    CHECK(arcs > 0);
    CHECK((splines > 0) == (post_name == "linuxcnc"));
    CHECK((plan.stats.links.ramps > 0) == (cutter.shape() == tool::Shape::flat));
    const auto files = gcode::write_gcode(plan.program, post);
    REQUIRE(files.size() == 1);
    const std::string& text = files[0].text;
    CHECK((text.find("\nG5 ") != std::string::npos || text.find(" G5 ") != std::string::npos) ==
          (post_name == "linuxcnc"));
    CHECK(text.find("G17") != std::string::npos);
    test::TempDir dir;
    const auto path = dir / ("program." + post.extension);
    test::write_file(path, text);
    const test::Rs274Result result = test::run_rs274(rs274, path);
    INFO("rs274 errors: " << result.errors);
    REQUIRE(result.errors.empty());
    REQUIRE(result.exit_code == 0);
    const double precision = std::pow(10.0, -post.word('X').decimals(post.units));
    CHECK(test::compare_motion(plan.program, result.commands, precision, 1.0) == "");
}

// Links and programs: stay-down links clear the CL surface; retracts go to
// the safe height; the spindle runs before the first cut; every coordinate
// is inside the stock plus the tool radius.
#include "toolpath_fixtures.hpp"

#include "basso/core/error.hpp"
#include "basso/toolpath/links.hpp"
#include "basso/toolpath/plan.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <set>

using namespace basso;
using namespace basso::toolpath;

namespace {

/// Walks a toolpath, calling visit(from, to, kind) for every straight move.
template <typename F> void walk(const Toolpath& path, F visit)
{
    Vec3 at{0, 0, 1e9};
    for (const Move& m : path.moves) {
        if (const auto* r = std::get_if<Rapid>(&m)) {
            visit(at, r->end, 'r');
            at = r->end;
        } else if (const auto* l = std::get_if<Line>(&m)) {
            visit(at, l->end, 'l');
            at = l->end;
        } else if (const auto* a = std::get_if<Arc>(&m)) {
            visit(at, a->end, 'a');
            at = a->end;
        }
    }
}

} // namespace

TEST_CASE("stay-down links never pass below the CL surface plus half the clearance")
{
    const HeightField relief = test::analytic_relief(50, 50, 0.2);
    const DropCutter drop(relief, tool::Cutter::ball(2.0));
    LinkParams p;
    p.clearance_mm = 0.4;
    p.sample_mm = 0.05;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    int down = 0;
    for (int k = 0; k < 400; ++k) {
        const double ax = u(rng), ay = u(rng);
        const double bx = ax + 0.1 * (u(rng) - 5), by = ay + 0.1 * (u(rng) - 5);
        const Vec3 a{ax, ay, drop.at(ax, ay)}, b{bx, by, drop.at(bx, by)};
        if (!can_stay_down(drop, a, b, p))
            continue;
        ++down;
        for (int j = 0; j <= 200; ++j) {
            const double t = j / 200.0;
            const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
            REQUIRE(a.z + t * (b.z - a.z) + p.clearance_mm >=
                    drop.at(x, y) + 0.5 * p.clearance_mm - 0.02);
        }
    }
    CHECK(down > 50);
}

TEST_CASE("stay-down links are proven clear between their samples on a coarse grid")
{
    // 0.5 mm cells, a flat end mill and samples a cell apart: a cell entering
    // the cutter's rim between two samples must still stop the link.
    const HeightField relief = test::noisy_relief(41, 43, 0.5, 2.0f, 17);
    const DropCutter drop(relief, tool::Cutter::flat(3.175));
    LinkParams p;
    p.clearance_mm = 0.5;
    p.offset_mm = 0.2;
    p.sample_mm = 0.5;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(2.0, 19.0), d(-1.5, 1.5);
    int down = 0;
    for (int k = 0; k < 1000; ++k) {
        const double ax = u(rng), ay = u(rng), bx = ax + d(rng), by = ay + d(rng);
        // Both ends at a level the tool may stand at, as roughing layers are.
        const double z = std::max(drop.at(ax, ay), drop.at(bx, by)) + p.offset_mm;
        const Vec3 a{ax, ay, z}, b{bx, by, z};
        if (!can_stay_down(drop, a, b, p))
            continue;
        ++down;
        for (int j = 0; j <= 500; ++j) {
            const double t = j / 500.0;
            const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
            REQUIRE(z + p.clearance_mm >=
                    drop.at(x, y) + p.offset_mm + 0.5 * p.clearance_mm - 1e-9);
        }
    }
    CHECK(down > 30);

    // The case samples miss for certain: one tall cell just inside the rim of
    // the link's midpoint, outside the rim at both ends (the only samples).
    HeightField spike(21, 21, 0.5, -2.0f);
    spike.at(10, 10) = 0.0f;
    const DropCutter spike_drop(spike, tool::Cutter::flat(3.175));
    const double cx = spike.x_of(10), cy = spike.y_of(10);
    const double y = cy - (3.175 / 2 - 0.01);
    const Vec3 a{cx - 0.25, y, -2.0 + p.offset_mm}, b{cx + 0.25, y, -2.0 + p.offset_mm};
    REQUIRE(spike_drop.at(a.x, a.y) == -2.0);
    REQUIRE(spike_drop.at(b.x, b.y) == -2.0);
    CHECK_FALSE(can_stay_down(spike_drop, a, b, p));
}

TEST_CASE("a milling plan: spindle first, links safe, everything inside the stock")
{
    const HeightField relief = test::analytic_relief(50, 60, 0.2); // 12 x 10 mm
    MillJob job;
    job.finish_tool = tool::Cutter::ball(2.0);
    job.stepover_mm = 0.5;
    job.rough_tool = tool::Cutter::flat(3.0);
    job.stepdown_mm = 1.0;
    job.allowance_mm = 0.3;
    const MillPlan plan = plan_mill(relief, job);
    REQUIRE(plan.program.operations.size() == 2);
    REQUIRE(plan.program.tools.size() == 2);
    CHECK(plan.stats.cut_length_mm > 0);
    CHECK(plan.stats.links.stay_down > plan.stats.links.retracts);
    const Stock& s = plan.program.stock;
    CHECK(s.x_mm == Approx(12.0));
    CHECK(s.z_mm > 2.0);
    for (std::size_t op = 0; op < 2; ++op) {
        const Toolpath& path = plan.program.operations[op].path;
        const tool::Cutter cutter = op == 0 ? *job.rough_tool : job.finish_tool;
        const DropCutter drop(relief, cutter);
        const double allowance = op == 0 ? job.allowance_mm : 0.0;
        bool spindle = false;
        for (const Move& m : path.moves) {
            if (std::holds_alternative<SpindleChange>(m))
                spindle = true;
            if (std::holds_alternative<Line>(m) || std::holds_alternative<Arc>(m))
                REQUIRE(spindle);
        }
        walk(path, [&](const Vec3& from, const Vec3& to, char kind) {
            REQUIRE(to.x >= -cutter.radius());
            REQUIRE(to.x <= s.x_mm + cutter.radius());
            REQUIRE(to.y >= -cutter.radius());
            REQUIRE(to.y <= s.y_mm + cutter.radius());
            REQUIRE(to.z <= job.safe_z_mm + 1e-9);
            if (kind == 'r') {
                // Rapids: straight up, or at/above the stock top.
                const bool up = from.x == to.x && from.y == to.y && to.z >= from.z;
                REQUIRE((up || (from.z >= 0 && to.z >= 0)));
            } else if (kind == 'l') {
                REQUIRE(to.z >= drop.at(to.x, to.y) + allowance - 1e-6);
            }
        });
    }
}

TEST_CASE("bad plan parameters throw InputError naming the setting")
{
    const HeightField relief = test::analytic_relief(20, 20, 0.5);
    MillJob job;
    job.finish_tool = tool::Cutter::ball(3.0);
    job.stepover_mm = 0.0;
    CHECK_THROWS_WITH(plan_mill(relief, job), Catch::Contains("stepover"));
    job.stepover_mm = 3.5;
    CHECK_THROWS_WITH(plan_mill(relief, job), Catch::Contains("stepover"));
    job.stepover_mm = 1.0;
    job.tolerance_mm = -1;
    CHECK_THROWS_WITH(plan_mill(relief, job), Catch::Contains("tolerance"));
}

namespace {

/// The setting validate_mill_job (or plan_mill) names for `job`; "" if none.
std::string bad_setting(const MillJob& job, const HeightField* relief = nullptr)
{
    try {
        if (relief)
            plan_mill(*relief, job);
        else
            validate_mill_job(job);
    } catch (const InputError& e) {
        return e.source();
    }
    return "";
}

} // namespace

TEST_CASE("plan_mill's rules name each operation's own settings")
{
    const HeightField relief = test::analytic_relief(20, 20, 0.5); // 10 x 10 mm
    MillJob job;
    job.finish_tool = tool::Cutter::ball(3.0);
    job.stepover_mm = 1.0;
    CHECK(bad_setting(job).empty());
    job.rough_tool = tool::Cutter::vbit(6.0, 60.0);
    CHECK(bad_setting(job) == "rough tool");
    job.rough_tool = tool::Cutter::flat(4.0);
    CHECK(bad_setting(job).empty());
    job.rough_stepover_mm = 4.5;
    CHECK(bad_setting(job) == "rough stepover");
    job.rough_stepover_mm = 0.0;
    job.rough_cutting.plunge_mm_min = 0.0;
    CHECK(bad_setting(job) == "rough plunge");
    job.rough_cutting.plunge_mm_min = 300.0;
    job.finish_cutting.rpm = -1.0;
    CHECK(bad_setting(job) == "rpm");
    job.finish_cutting.rpm = 18000.0;
    job.stepdown_mm = 0.0;
    CHECK(bad_setting(job) == "stepdown");
    job.stepdown_mm.reset(); // the default: 40 % of the roughing tool
    CHECK(stepdown_of(job) == Approx(1.6));
    job.safe_z_mm = 0.0;
    CHECK(bad_setting(job) == "safe z");
    job.safe_z_mm = 5.0;
    job.rough_tool = tool::Cutter::flat(12.0);
    CHECK(bad_setting(job) == "");
    CHECK(bad_setting(job, &relief) == "rough tool"); // larger than the stock
    job.rough_tool.reset();
    job.finish_tool = tool::Cutter::flat(11.0);
    job.stepover_mm = 1.0;
    CHECK(bad_setting(job, &relief) == "finish tool");
}

TEST_CASE("plan_mill cuts each operation at its own feeds and speeds")
{
    const HeightField relief = test::analytic_relief(40, 40, 0.25);
    MillJob job;
    job.finish_tool = tool::Cutter::flat(2.0);
    job.stepover_mm = 0.5;
    job.rough_tool = tool::Cutter::flat(3.0);
    job.stepdown_mm = 1.0;
    job.rough_cutting = {2000.0, 200.0, 12000.0};
    job.finish_cutting = {5000.0, 300.0, 20000.0};
    const MillPlan plan = plan_mill(relief, job);
    REQUIRE(plan.program.operations.size() == 2);
    const double sine = std::sin(5.0 * std::numbers::pi / 180.0); // the default ramp
    for (int op = 0; op < 2; ++op) {
        const CuttingData& c = op == 0 ? job.rough_cutting : job.finish_cutting;
        const double ramp = std::min(c.feed_mm_min, c.plunge_mm_min / sine);
        std::set<double> feeds, rpms;
        for (const Move& m : plan.program.operations[op].path.moves) {
            if (const auto* f = std::get_if<FeedRate>(&m))
                feeds.insert(f->mm_per_min);
            if (const auto* s = std::get_if<SpindleChange>(&m))
                rpms.insert(s->rpm);
        }
        INFO("operation " << op);
        CHECK(rpms == std::set<double>{c.rpm});
        for (double f : feeds)
            CHECK((f == c.feed_mm_min || f == c.plunge_mm_min || f == ramp));
        if (op == 0)
            CHECK(feeds.count(ramp) == 1); // roughing ramps in
        CHECK(feeds.count(c.feed_mm_min) == 1);
    }
}

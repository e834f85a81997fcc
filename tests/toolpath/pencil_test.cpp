// Pencil passes: they follow the crease of a V-groove and of the valley
// between two spheres, stay inside the rest region (plus one cell), and never
// go below the brute-force drop-cutter by more than the budget under it.
#include "toolpath_fixtures.hpp"

#include "basso/core/error.hpp"
#include "basso/morph/cl_surface.hpp"
#include "basso/toolpath/fit.hpp"
#include "basso/toolpath/pencil.hpp"
#include "basso/toolpath/plan.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace basso;
using namespace basso::toolpath;

namespace {

const tool::Cutter big = tool::Cutter::ball(3.175);
const tool::Cutter taper = tool::Cutter::tapered_ball(0.5, 10.0, 3.175);

/// Lowest tool-tip Z at (x, y) touching no cell centre: every cell looked at.
double brute_drop(const HeightField& f, const tool::Cutter& cutter, double x, double y)
{
    double best = -1e300;
    for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c) {
            const double d = std::hypot(f.x_of(c) - x, f.y_of(r) - y);
            if (d <= cutter.radius())
                best = std::max(best, double(f.at(r, c)) - cutter.height_at(d));
        }
    return best;
}

/// A V-groove 1 mm deep, walls at slope 1.2, along the line through the
/// centre at `angle_deg`.
HeightField v_groove(int rows, int cols, double pixel, double angle_deg)
{
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    const double a = angle_deg * 3.141592653589793 / 180.0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = f.x_of(c) - 0.5 * f.width_mm(), y = f.y_of(r) - 0.5 * f.height_mm();
            const double dist = std::fabs(-std::sin(a) * x + std::cos(a) * y);
            f.at(r, c) = static_cast<float>(std::min(0.0, -1.0 + 1.2 * dist));
        }
    return f;
}

/// Two spheres of radius 3 whose centres are 3.2 mm apart in X: the valley
/// between them is the line x = width / 2.
HeightField two_spheres(int rows, int cols, double pixel)
{
    HeightField f(rows, cols, pixel, 0.0f);
    f.set_pixel_known(true);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double y = f.y_of(r) - 0.5 * f.height_mm();
            double z = -3.0;
            for (double cx : {0.5 * f.width_mm() - 1.6, 0.5 * f.width_mm() + 1.6}) {
                const double x = f.x_of(c) - cx, s = 9.0 - x * x - y * y;
                if (s > 0)
                    z = std::max(z, std::sqrt(s) - 3.0);
            }
            f.at(r, c) = static_cast<float>(z);
        }
    return test::lowered_to_z0(std::move(f));
}

std::vector<Pass> pencil_for(const HeightField& relief, const tool::Cutter& earlier)
{
    const DropCutter drop(relief, taper);
    PencilParams p;
    p.min_mm = 0.02;
    p.width_mm = rest_default_margin(taper);
    p.min_length_mm = 0.5;
    p.profile = profile_params(0.01, relief.pixel());
    return pencil_passes(drop, morph::opening(relief, earlier), morph::opening(relief, taper), p);
}

/// Within the big ball's radius of the border its opening sees nothing
/// beyond the grid, and the leftover bends there.
bool near_border(const HeightField& f, const Vec3& p)
{
    const double b = big.radius();
    return p.x < b || p.y < b || p.x > f.width_mm() - b || p.y > f.height_mm() - b;
}

double length_of(const std::vector<Pass>& passes)
{
    double len = 0.0;
    for (const Pass& p : passes)
        for (std::size_t k = 1; k < p.points.size(); ++k)
            len += std::hypot(p.points[k].x - p.points[k - 1].x, p.points[k].y - p.points[k - 1].y);
    return len;
}

} // namespace

TEST_CASE("pencil passes follow the crease of a V-groove")
{
    const double angle = GENERATE(0.0, 23.0, 90.0);
    const HeightField relief = v_groove(70, 90, 0.1, angle);
    const auto passes = pencil_for(relief, big);
    INFO("angle " << angle);
    REQUIRE(!passes.empty());
    const double a = angle * 3.141592653589793 / 180.0;
    for (const Pass& pass : passes)
        for (const Vec3& p : pass.points) {
            const double x = p.x - 0.5 * relief.width_mm(), y = p.y - 0.5 * relief.height_mm();
            if (near_border(relief, p))
                continue;
            INFO("at " << p.x << " " << p.y);
            REQUIRE(std::fabs(-std::sin(a) * x + std::cos(a) * y) <= 1.5 * relief.pixel());
        }
    // Most of the groove's length inside the grid (the ends stop short of the border).
    const double w = relief.width_mm(), h = relief.height_mm();
    const double groove = angle == 90.0 ? h : std::min(w / std::cos(a), h / std::sin(a + 1e-12));
    CHECK(length_of(passes) > 0.8 * groove);
}

TEST_CASE("pencil passes follow the valley between two spheres")
{
    const HeightField relief = two_spheres(80, 80, 0.1);
    const auto passes = pencil_for(relief, big);
    REQUIRE(!passes.empty());
    // Above the floor (where each sphere's foot is a crease too) the passes
    // are the valley between the spheres, 2 * sqrt(9 - 1.6^2) = 5 mm long.
    double valley = 0.0;
    for (const Pass& pass : passes)
        for (std::size_t k = 0; k < pass.points.size(); ++k) {
            const Vec3& p = pass.points[k];
            if (p.z < -2.0 || near_border(relief, p))
                continue; // the feet of the spheres, and the border (see above)
            INFO("at " << p.x << " " << p.y << " " << p.z);
            REQUIRE(std::fabs(p.x - 0.5 * relief.width_mm()) <= 1.5 * relief.pixel());
            if (k > 0)
                valley += std::fabs(p.y - pass.points[k - 1].y);
        }
    CHECK(valley > 3.5);
}

TEST_CASE("pencil passes stay in the rest region and never below the brute-force CL")
{
    const std::uint32_t seed = GENERATE(1u, 2u);
    HeightField relief = v_groove(40, 50, 0.1, 31.0);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-0.15f, 0.0f);
    for (float& v : relief.heights()) // fine detail the big ball cannot follow
        v += u(rng);
    relief = test::lowered_to_z0(std::move(relief));
    const double tol = 0.01;
    RestSettings s;
    s.enabled = true;
    s.from = {big};
    const RestRegion region = rest_region_for(relief, taper, s, tol);
    const DropCutter drop(relief, taper);
    const PencilPlan plan = plan_pencil(relief, drop, s, tol, profile_params(tol, relief.pixel()));
    REQUIRE(!plan.passes.empty());
    CHECK(plan.creases >= 1);
    CHECK(plan.creases <= plan.passes.size());
    CHECK(plan.remaining.count() <= region.count());
    const double px = relief.pixel();
    const FitParams fit = fit_params(tol);
    for (const Pass& pass : plan.passes) {
        for (const Vec3& p : pass.points) {
            bool near = false;
            for (double dx : {-px, 0.0, px})
                for (double dy : {-px, 0.0, px})
                    near = near || region.inside(p.x + dx, p.y + dy);
            REQUIRE(near);
            REQUIRE(p.z >= brute_drop(relief, taper, p.x, p.y) - 0.03 * tol - 1e-6);
        }
        // Fitted, the moves keep within the budget below (10 % of the tolerance).
        test::sample_pass(fit_pass(pass, fit), 0.02, [&](const Vec3& q) {
            REQUIRE(q.z >= brute_drop(relief, taper, q.x, q.y) - 0.1 * tol - 1e-6);
        });
    }
}

TEST_CASE("crease cells, thinning and chains on simple masks")
{
    // A 3-cell-wide bar thins to a one-cell line, traced as one chain.
    const int rows = 9, cols = 20;
    std::vector<unsigned char> bar(rows * cols, 0);
    for (int r = 3; r <= 5; ++r)
        for (int c = 2; c < 18; ++c)
            bar[static_cast<std::size_t>(r * cols + c)] = 1;
    const auto thin = thinned(bar, rows, cols);
    for (int c = 0; c < cols; ++c) {
        int n = 0;
        for (int r = 0; r < rows; ++r)
            n += thin[static_cast<std::size_t>(r * cols + c)];
        REQUIRE(n <= 1);
    }
    const auto chains = trace_chains(thin, rows, cols, 2);
    REQUIRE(chains.size() == 1);
    CHECK(chains[0].size() >= 12);
    CHECK(trace_chains(thin, rows, cols, 100).empty());
    // No leftover, no crease; grids that differ are refused.
    const HeightField flat(10, 10, 0.1, 0.0f);
    const auto none = crease_cells(flat, flat, 0.02, 0.25);
    CHECK(std::count(none.begin(), none.end(), 1) == 0);
    CHECK_THROWS_AS(crease_cells(flat, HeightField(10, 11, 0.1, 0.0f), 0.02, 0.25), InputError);
}

TEST_CASE("plan_mill pattern pencil: crease passes, then a zigzag over what they leave")
{
    const HeightField relief = test::lowered_to_z0(v_groove(50, 60, 0.1, 17.0));
    MillJob job;
    job.finish_tool = taper;
    job.stepover_mm = 0.1;
    job.pattern = FinishPattern::pencil;
    CHECK_THROWS_AS(validate_mill_job(job), InputError); // needs rest
    job.rest.enabled = true;
    job.rest.from = {big};
    const MillPlan pencil = plan_mill(relief, job);
    CHECK(pencil.stats.pencil_passes >= 1);
    CHECK(pencil.stats.cut_length_mm > 0);
    job.pattern = FinishPattern::zigzag;
    const MillPlan rest = plan_mill(relief, job);
    CHECK(rest.stats.pencil_passes == 0);
    // The pencil takes the bottom of the groove: the raster gets less of it.
    CHECK(pencil.stats.rest_cells == rest.stats.rest_cells);
    CHECK(pencil.stats.pencil_remaining_cells < rest.stats.rest_cells);
    CHECK(parse_pattern("pencil") == FinishPattern::pencil);
}

// DropCutter against the morph module's brute-force CL surface at cell
// centres, and against a plain loop over the cell model everywhere else.
#include "toolpath_fixtures.hpp"

#include "basso/morph/brute_force.hpp"
#include "basso/tool/cutter.hpp"

#include <catch2/catch.hpp>

using namespace basso;

namespace {

double reference(const HeightField& f, const tool::Cutter& cutter, double x, double y)
{
    double best = -1e300;
    for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c) {
            const double d = std::hypot(f.x_of(c) - x, f.y_of(r) - y);
            if (d <= cutter.radius())
                best = std::max(best, f.at(r, c) - cutter.height_at(d));
        }
    return best;
}

} // namespace

TEST_CASE("drop cutter equals the brute-force CL surface at cell centres")
{
    const HeightField f = test::noisy_relief(23, 31, 0.25, 2.0f, 7);
    for (const auto& cutter : {tool::Cutter::ball(2.0), tool::Cutter::flat(1.5),
                               tool::Cutter::vbit(3.0, 90.0), tool::Cutter::bull(2.0, 0.4)}) {
        const HeightField cl = morph::brute_force_cl_surface(f, cutter);
        const toolpath::DropCutter drop(f, cutter);
        for (int r = 0; r < f.rows(); ++r)
            for (int c = 0; c < f.cols(); ++c)
                REQUIRE(drop.at(f.x_of(c), f.y_of(r)) == Approx(cl.at(r, c)).margin(1e-5));
    }
}

TEST_CASE("drop cutter is exact between cell centres and beyond the grid")
{
    const HeightField f = test::noisy_relief(15, 12, 0.3, 1.0f, 3);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 5.0);
    for (const auto& cutter : {tool::Cutter::ball(1.3), tool::Cutter::flat(0.9)}) {
        const toolpath::DropCutter drop(f, cutter);
        for (int k = 0; k < 300; ++k) {
            const double x = u(rng), y = u(rng);
            const double ref = reference(f, cutter, x, y);
            if (ref < -1e299)
                REQUIRE(std::isinf(drop.at(x, y)));
            else
                REQUIRE(drop.at(x, y) == Approx(ref).margin(1e-9));
        }
    }
}

TEST_CASE("drop cutter lifts equal the cutter's profile bit for bit")
{
    // DropCutter computes the angle functions of the profile once; the
    // heights must stay the cutter's own (every brute-force oracle uses them).
    const HeightField f = test::noisy_relief(5, 5, 0.3, 1.0f, 3);
    for (const auto& cutter :
         {tool::Cutter::ball(2.0), tool::Cutter::flat(1.5), tool::Cutter::vbit(3.0, 90.0),
          tool::Cutter::vbit(2.0, 60.0, 0.2), tool::Cutter::bull(2.0, 0.4),
          tool::Cutter::tapered_ball(0.5, 10.0, 6.35),
          tool::Cutter::tapered_ball(1.0, 3.5, 3.175)}) {
        const toolpath::DropCutter drop(f, cutter);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(0.0, cutter.radius());
        for (int k = 0; k < 2000; ++k) {
            const double r = k == 0 ? 0.0 : k == 1 ? cutter.radius() : u(rng);
            INFO(cutter.describe() << " r " << r);
            REQUIRE(drop.lift_at(r * r) ==
                    cutter.height_at(std::min(cutter.radius(), std::sqrt(r * r))));
        }
    }
}

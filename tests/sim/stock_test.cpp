// The stock's contract (sim/stock.hpp): WxHxT parsing, the cell counts of
// the z-map (whole cells when the size is a whole number of pixels to 1e-6,
// else one more cell that overhangs), the checks and the fresh map.
#include "basso/sim/stock.hpp"

#include "basso/core/error.hpp"

#include "test_support.hpp"

#include "sim_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

using namespace basso;
using namespace basso::sim;

using basso::test::error_source;

using basso::test::stock_spec;

namespace {

} // namespace

TEST_CASE("stock sizes parse as three positive numbers in mm", "[stock]")
{
    const StockSpec s = parse_stock_size("80x54.5x10", "--stock");
    CHECK(s.width == 80.0);
    CHECK(s.height == 54.5);
    CHECK(s.thickness == 10.0);
    const StockSpec small = parse_stock_size("0.5x1e1x.25", "--stock");
    CHECK(small.width == 0.5);
    CHECK(small.height == 10.0);
    CHECK(small.thickness == 0.25);
    for (const char* bad : {"", "80", "80x54", "80x54x", "x54x10", "80x54x10x3", "80x-1x3",
                            "80x0x3", "80x54x0", "ax54x10", "80x54xnan", "80x54xinf", "80 by 54"}) {
        INFO("'" << bad << "'");
        CHECK(error_source([&] { parse_stock_size(bad, "--stock"); }) == "--stock");
    }
    // The source is the caller's, not a fixed flag name.
    CHECK(error_source([] { parse_stock_size("1x2", "job.toml stock"); }) == "job.toml stock");
}

TEST_CASE("stock cells: whole when the size is a whole number of pixels, else one more", "[stock]")
{
    std::mt19937 rng(12);
    std::uniform_int_distribution<int> count(1, 3000);
    std::uniform_real_distribution<double> pixel_of(0.01, 0.7), part(0.001, 0.999);
    for (int trial = 0; trial < 2000; ++trial) {
        const double pixel = pixel_of(rng);
        const int n = count(rng), m = count(rng);
        // n * pixel is a whole number of cells up to rounding of the product;
        // m + part pixels is not (the last cell overhangs).
        const double fraction = part(rng);
        const StockSpec s = stock_spec(n * pixel, (m - 1 + fraction) * pixel, 5.0, pixel);
        INFO("pixel " << pixel << " n " << n << " m " << m << " + " << fraction);
        REQUIRE(s.cols() == n);
        REQUIRE(s.rows() == m);
    }
    // Hand-computed: 80 / 0.125 = 640; 54.5 / 0.125 = 436; 10 / 3 = 3.33 -> 4;
    // 0.3 / 0.1 = 2.9999999999999996 is 3 (within 1e-6), not 4.
    CHECK(stock_spec(80, 54.5, 10, 0.125).cols() == 640);
    CHECK(stock_spec(80, 54.5, 10, 0.125).rows() == 436);
    CHECK(stock_spec(10, 10, 1, 3).cols() == 4);
    CHECK(stock_spec(0.3, 0.7, 1, 0.1).cols() == 3);
    CHECK(stock_spec(0.3, 0.7, 1, 0.1).rows() == 7);
    CHECK(stock_spec(1.00001, 1, 1, 0.5).cols() == 3);   // 2.00002 cells: off by more than 1e-6
    CHECK(stock_spec(1.0000001, 1, 1, 0.5).cols() == 2); // 2.0000002 cells: within 1e-6
}

TEST_CASE("check_stock rejects non-positive sizes and grids that are too large", "[stock]")
{
    CHECK_NOTHROW(check_stock(stock_spec(80, 60, 10, 0.1), "--stock"));
    CHECK(error_source([] { check_stock(stock_spec(80, 60, 10, 0.0), "--pixel"); }) == "--pixel");
    CHECK(error_source([] { check_stock(stock_spec(80, 60, 10, -0.1), "--pixel"); }) == "--pixel");
    CHECK(error_source([] { check_stock(stock_spec(80, 60, 10, NAN), "--pixel"); }) == "--pixel");
    CHECK(error_source([] { check_stock(stock_spec(0, 60, 10, 0.1), "--stock"); }) == "--stock");
    CHECK(error_source([] { check_stock(stock_spec(80, 60, -1, 0.1), "--stock"); }) == "--stock");
    // A side beyond max_grid_side cells (either side, or a fraction of a
    // cell beyond it) fails; max_grid_side a side is fine.
    const double side = static_cast<double>(max_grid_side);
    CHECK(error_source([&] { check_stock(stock_spec(side + 1, 1, 1, 1), "--stock"); }) ==
          "--stock");
    CHECK(error_source([&] { check_stock(stock_spec(1, side + 0.5, 1, 1), "--stock"); }) ==
          "--stock");
    CHECK(error_source([&] { check_stock(stock_spec(3, 2 * side, 1, 0.5), "--stock"); }) ==
          "--stock");
    CHECK_NOTHROW(check_stock(stock_spec(side, side, 1, 1), "--stock"));
    CHECK_NOTHROW(check_stock(stock_spec(0.5 * side, 1, 1, 0.5), "--stock"));
}

TEST_CASE("a fresh stock map is all foreground at Z = 0 on the stock's grid", "[stock]")
{
    const StockSpec s = stock_spec(12.3, 4.5, 2, 0.2);
    const HeightField map = make_stock_map(s);
    CHECK(map.cols() == 62); // 61.5 -> 62
    CHECK(map.rows() == 23); // 22.5 -> 23
    CHECK(map.pixel() == 0.2);
    CHECK(map.pixel_known());
    for (int r = 0; r < map.rows(); ++r)
        for (int c = 0; c < map.cols(); ++c) {
            REQUIRE(map.foreground(r, c));
            REQUIRE(map.at(r, c) == 0.0f);
        }
}

#pragma once
// Shared by the sim tests (header-only: the test glob compiles *_test.cpp files only).
#include "basso/sim/stock.hpp"

namespace basso::test {

/// A stock of w x h x t mm on cells of `pixel` mm.
inline sim::StockSpec stock_spec(double w, double h, double t, double pixel)
{
    sim::StockSpec s;
    s.width = w;
    s.height = h;
    s.thickness = t;
    s.pixel = pixel;
    return s;
}

} // namespace basso::test

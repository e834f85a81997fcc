#pragma once
/// Cutters for the tests that must hold for every shape basso knows.
#include "basso/tool/cutter.hpp"

#include <vector>

namespace basso::test {

/// Every cutter shape basso knows (a V-bit sharp and with a flat tip), each
/// of radius `radius_mm`.
inline std::vector<tool::Cutter> cutters_of_radius(double radius_mm)
{
    const double d = 2.0 * radius_mm;
    return {tool::Cutter::flat(d),
            tool::Cutter::ball(d),
            tool::Cutter::bull(d, 0.4 * radius_mm),
            tool::Cutter::vbit(d, 60.0),
            tool::Cutter::vbit(d, 120.0, 0.3 * d),
            tool::Cutter::tapered_ball(0.5 * d, 12.0, d)};
}

} // namespace basso::test

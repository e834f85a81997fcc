#include "basso/toolpath/scallop.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace basso::toolpath {

namespace {

std::string text(double v)
{
    std::ostringstream out;
    out << v;
    return out.str();
}

} // namespace

double stepover_for_scallop(const tool::Cutter& cutter, double scallop_mm)
{
    if (!std::isfinite(scallop_mm) || !(scallop_mm > 0.0))
        throw InputError("scallop", "must be a positive height in mm, got " + text(scallop_mm));
    if (cutter.shape() == tool::Shape::flat)
        throw InputError("scallop", "a flat end mill leaves no scallop on flat ground (" +
                                        cutter.describe() + "): give a stepover");
    return std::min(2.0 * cutter.radius_at(scallop_mm), cutter.diameter());
}

double scallop_for_stepover(const tool::Cutter& cutter, double stepover_mm)
{
    return cutter.height_at(0.5 * std::abs(stepover_mm));
}

} // namespace basso::toolpath

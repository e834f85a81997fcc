#include "basso/core/error.hpp"
#include "basso/core/json.hpp"
#include "basso/gcode/post.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace basso::gcode {

double coordinate_resolution_mm(const Post& post)
{
    const double unit_mm = post.units == OutputUnits::inch ? 25.4 : 1.0;
    double step = 0.0;
    for (char letter : {'X', 'Y', 'Z'}) {
        const NumberFormat& f = post.words[static_cast<std::size_t>(letter - 'A')];
        const double scale = f.scale > 0.0 ? f.scale : 1.0;
        step = std::max(step, std::pow(10.0, -f.decimals(post.units)) / scale * unit_mm);
    }
    return step;
}

namespace {

void require_writable(const Post& post, double value_mm, const char* setting)
{
    const double step = coordinate_resolution_mm(post);
    // A hair of slack so that 0.001 with 3 decimals is accepted.
    if (value_mm < step * (1.0 - 1e-9))
        throw InputError(setting, json_number(value_mm, 6) + " mm is finer than post '" +
                                      post.name + "' can write (coordinates in steps of " +
                                      json_number(step, 6) + " mm): use at least " +
                                      json_number(step, 6));
}

} // namespace

void require_writable_tolerance(const Post& post, double tolerance_mm)
{
    require_writable(post, tolerance_mm, "tolerance");
}

void require_writable_stepover(const Post& post, double stepover_mm)
{
    require_writable(post, stepover_mm, "stepover");
}

} // namespace basso::gcode

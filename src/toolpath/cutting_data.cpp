#include "basso/toolpath/cutting_data.hpp"

namespace basso::toolpath {

namespace {

double pick(const std::optional<double>& given, double from_library, double fallback)
{
    return given ? *given : (from_library > 0 ? from_library : fallback);
}

} // namespace

CuttingData cutting_data(const GivenCuttingData& given, const tool::ToolEntry& tool)
{
    return {pick(given.feed_mm_min, tool.feed, default_feed_mm_min),
            pick(given.plunge_mm_min, tool.plunge, default_plunge_mm_min),
            pick(given.rpm, tool.rpm, default_rpm)};
}

} // namespace basso::toolpath

#pragma once
/// Cutting data (feeds and spindle speed) of one operation, and basso's
/// defaults for it and for the other milling settings. `basso mill` and the
/// job files of `basso run` both take their defaults from here.
#include "basso/tool/tool_library.hpp"

#include <optional>

namespace basso::toolpath {

constexpr double default_feed_mm_min = 1000.0;            ///< cutting feed
constexpr double default_plunge_mm_min = 300.0;           ///< plunge feed
constexpr double default_rpm = 18000.0;                   ///< spindle speed
constexpr double default_tolerance_mm = 0.01;             ///< above the surface (10 % of it below)
constexpr double default_safe_z_mm = 5.0;                 ///< retract height above the stock top
constexpr double default_allowance_mm = 0.2;              ///< roughing leaves this above the relief
constexpr double default_stepover_percent = 10.0;         ///< finishing, of the tool diameter
constexpr double default_rough_stepover_percent = 40.0;   ///< roughing, of the tool diameter
constexpr double default_rough_stepdown_fraction = 0.4;   ///< roughing layers, of the diameter
constexpr double default_contour_stepdown_fraction = 0.5; ///< contour Z spacing, of the stepover

struct CuttingData {
    double feed_mm_min = default_feed_mm_min;
    double plunge_mm_min = default_plunge_mm_min;
    double rpm = default_rpm;
};

/// What the user gave for an operation; nullopt = not given.
struct GivenCuttingData {
    std::optional<double> feed_mm_min, plunge_mm_min, rpm;
};

/// Each value: the one given, else the tool library's (if > 0), else basso's
/// default. Not validated (plan_mill does that).
CuttingData cutting_data(const GivenCuttingData& given, const tool::ToolEntry& tool);

} // namespace basso::toolpath

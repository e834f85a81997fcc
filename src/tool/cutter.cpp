#include "basso/tool/cutter.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace basso::tool {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double infinity = std::numeric_limits<double>::infinity();

double radians(double degrees)
{
    return degrees * pi / 180.0;
}

/// Shortest text that reads back as the same double ("3.175", not "3.175000").
std::string format_number(double value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

void require_size(double value, const char* what)
{
    if (!std::isfinite(value) || !(value > 0.0))
        throw InputError("tool", what,
                         std::string(what) + " must be a positive number of mm, not " +
                             format_number(value));
}

/// Height of a circular arc of radius `rc` whose lowest point is at
/// horizontal distance 0: rc - sqrt(rc^2 - x^2), clamped so rounding at
/// x = rc gives exactly rc.
double arc_height(double rc, double x)
{
    const double under = rc * rc - x * x;
    return rc - std::sqrt(std::max(under, 0.0));
}

/// Horizontal distance on the same arc at height h (0 <= h <= rc).
double arc_radius(double rc, double h)
{
    const double y = rc - h;
    return std::sqrt(std::max(rc * rc - y * y, 0.0));
}

} // namespace

Cutter Cutter::flat(double diameter)
{
    require_size(diameter, "diameter");
    Cutter cutter;
    cutter.m_shape = Shape::flat;
    cutter.m_radius = diameter / 2.0;
    return cutter;
}

Cutter Cutter::ball(double diameter)
{
    require_size(diameter, "diameter");
    Cutter cutter;
    cutter.m_shape = Shape::ball;
    cutter.m_radius = diameter / 2.0;
    cutter.m_corner_radius = cutter.m_radius;
    return cutter;
}

Cutter Cutter::bull(double diameter, double corner_radius)
{
    require_size(diameter, "diameter");
    require_size(corner_radius, "corner radius");
    if (corner_radius > diameter / 2.0)
        throw InputError("tool", "corner radius",
                         "corner radius " + format_number(corner_radius) +
                             " mm is larger than the tool radius " + format_number(diameter / 2.0) +
                             " mm");
    Cutter cutter;
    cutter.m_shape = Shape::bull;
    cutter.m_radius = diameter / 2.0;
    cutter.m_corner_radius = corner_radius;
    return cutter;
}

Cutter Cutter::vbit(double diameter, double included_angle, double tip_diameter)
{
    require_size(diameter, "diameter");
    if (!std::isfinite(included_angle) || !(included_angle > 0.0) || !(included_angle < 180.0))
        throw InputError("tool", "angle",
                         "V-bit included angle must be between 0 and 180 degrees, not " +
                             format_number(included_angle));
    if (!std::isfinite(tip_diameter) || tip_diameter < 0.0 || !(tip_diameter < diameter))
        throw InputError(
            "tool", "tip diameter",
            "V-bit tip diameter must be at least 0 and smaller than the diameter, not " +
                format_number(tip_diameter));
    Cutter cutter;
    cutter.m_shape = Shape::vbit;
    cutter.m_radius = diameter / 2.0;
    cutter.m_angle = included_angle;
    cutter.m_tip_radius = tip_diameter / 2.0;
    return cutter;
}

Cutter Cutter::tapered_ball(double tip_diameter, double half_angle, double shank_diameter)
{
    require_size(tip_diameter, "tip diameter");
    require_size(shank_diameter, "shank diameter");
    if (!std::isfinite(half_angle) || !(half_angle > 0.0) || !(half_angle < 90.0))
        throw InputError("tool", "angle",
                         "taper half-angle must be between 0 and 90 degrees, not " +
                             format_number(half_angle));
    if (shank_diameter < tip_diameter)
        throw InputError("tool", "shank diameter",
                         "shank diameter " + format_number(shank_diameter) +
                             " mm is smaller than the tip diameter " + format_number(tip_diameter) +
                             " mm");
    Cutter cutter;
    cutter.m_shape = Shape::tapered_ball;
    cutter.m_radius = shank_diameter / 2.0;
    cutter.m_tip_radius = tip_diameter / 2.0;
    cutter.m_angle = half_angle;
    return cutter;
}

void Cutter::set_flute_length(double mm)
{
    if (!std::isfinite(mm) || mm < 0.0)
        throw InputError("tool", "flute length",
                         "flute length must be a finite number of mm >= 0, not " +
                             format_number(mm));
    m_flute_length = mm;
}

double Cutter::height_at(double r) const noexcept
{
    r = std::abs(r);
    if (r > m_radius)
        return infinity;
    switch (m_shape) {
    case Shape::flat:
        return 0.0;
    case Shape::ball:
        return arc_height(m_radius, r);
    case Shape::bull: {
        const double flat_radius = m_radius - m_corner_radius;
        return r <= flat_radius ? 0.0 : arc_height(m_corner_radius, r - flat_radius);
    }
    case Shape::vbit:
        return r <= m_tip_radius ? 0.0 : (r - m_tip_radius) / std::tan(radians(m_angle / 2.0));
    case Shape::tapered_ball: {
        // The cone touches the ball where the ball's normal is perpendicular
        // to the flank: at radius rb*cos(a), height rb*(1 - sin(a)).
        const double a = radians(m_angle);
        const double rb = m_tip_radius;
        const double r_tangent = rb * std::cos(a);
        if (r <= r_tangent)
            return arc_height(rb, r);
        return rb * (1.0 - std::sin(a)) + (r - r_tangent) / std::tan(a);
    }
    }
    return 0.0;
}

double Cutter::radius_at(double h) const noexcept
{
    if (!(h >= 0.0))
        return 0.0;
    double r = m_radius;
    switch (m_shape) {
    case Shape::flat:
        break;
    case Shape::ball:
        r = h >= m_radius ? m_radius : arc_radius(m_radius, h);
        break;
    case Shape::bull:
        r = h >= m_corner_radius ? m_radius
                                 : m_radius - m_corner_radius + arc_radius(m_corner_radius, h);
        break;
    case Shape::vbit:
        r = m_tip_radius + h * std::tan(radians(m_angle / 2.0));
        break;
    case Shape::tapered_ball: {
        const double a = radians(m_angle);
        const double rb = m_tip_radius;
        const double h_tangent = rb * (1.0 - std::sin(a));
        r = h <= h_tangent ? arc_radius(rb, h) : rb * std::cos(a) + (h - h_tangent) * std::tan(a);
        break;
    }
    }
    return std::min(r, m_radius);
}

std::string Cutter::describe() const
{
    const std::string d = format_number(diameter());
    switch (m_shape) {
    case Shape::flat:
        return "flat end mill " + d + " mm";
    case Shape::ball:
        return "ball nose " + d + " mm";
    case Shape::bull:
        return "bull nose " + d + " mm, corner radius " + format_number(m_corner_radius) + " mm";
    case Shape::vbit: {
        std::string text = "V-bit " + d + " mm " + format_number(m_angle) + " deg";
        if (m_tip_radius > 0.0)
            text += ", tip " + format_number(2.0 * m_tip_radius) + " mm";
        return text;
    }
    case Shape::tapered_ball:
        return "tapered ball nose tip " + format_number(2.0 * m_tip_radius) + " mm, " +
               format_number(m_angle) + " deg per side, shank " + d + " mm";
    }
    return "cutter";
}

std::string Cutter::spec() const
{
    const std::string d = format_number(diameter());
    switch (m_shape) {
    case Shape::flat:
        return "flat:" + d;
    case Shape::ball:
        return "ball:" + d;
    case Shape::bull:
        return "bull:" + d + ":" + format_number(m_corner_radius);
    case Shape::vbit:
        return "vbit:" + d + ":" + format_number(m_angle) +
               (m_tip_radius > 0.0 ? ":" + format_number(2.0 * m_tip_radius) : std::string());
    case Shape::tapered_ball:
        return "taper:" + format_number(2.0 * m_tip_radius) + ":" + format_number(m_angle) + ":" +
               d;
    }
    return std::string();
}

namespace {

std::vector<std::string> split(const std::string& text, char separator)
{
    std::vector<std::string> parts;
    std::string::size_type start = 0;
    while (true) {
        const auto end = text.find(separator, start);
        parts.push_back(text.substr(start, end == std::string::npos ? end : end - start));
        if (end == std::string::npos)
            return parts;
        start = end + 1;
    }
}

double spec_number(const std::string& text, const std::string& spec, const std::string& source)
{
    double value = 0.0;
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+')
        ++first;
    const auto [end, ec] = std::from_chars(first, last, value);
    if (first == last || ec != std::errc() || end != last || !std::isfinite(value))
        throw InputError(source, "tool '" + spec + "': '" + text + "' is not a number");
    return value;
}

Cutter make_from_parts(const std::vector<std::string>& parts, const std::vector<double>& v,
                       const std::string& spec, const std::string& source)
{
    const std::string& kind = parts[0];
    const std::size_t n = v.size();
    auto need = [&](std::size_t lo, std::size_t hi, const char* form) {
        if (n < lo || n > hi)
            throw InputError(source, "tool '" + spec + "': expected " + form);
    };
    if (kind == "flat") {
        need(1, 1, "flat:DIAMETER");
        return Cutter::flat(v[0]);
    }
    if (kind == "ball") {
        need(1, 1, "ball:DIAMETER");
        return Cutter::ball(v[0]);
    }
    if (kind == "bull") {
        need(2, 2, "bull:DIAMETER:CORNER_RADIUS");
        return Cutter::bull(v[0], v[1]);
    }
    if (kind == "vbit") {
        need(2, 3, "vbit:DIAMETER:ANGLE[:TIP_DIAMETER]");
        return Cutter::vbit(v[0], v[1], n > 2 ? v[2] : 0.0);
    }
    if (kind == "taper") {
        need(2, 3, "taper:TIP_DIAMETER:HALF_ANGLE[:SHANK_DIAMETER]");
        return Cutter::tapered_ball(v[0], v[1], n > 2 ? v[2] : default_shank_diameter);
    }
    throw InputError(source, "tool '" + spec + "': unknown shape '" + kind +
                                 "' (expected flat, ball, bull, vbit or taper)");
}

} // namespace

Cutter parse_cutter_spec(const std::string& spec, const std::string& source)
{
    const std::vector<std::string> parts = split(spec, ':');
    if (parts.size() < 2)
        throw InputError(source,
                         "tool '" + spec +
                             "' is not a SPEC (flat:D, ball:D, bull:D:r, vbit:D:ANGLE[:TIPD], "
                             "taper:TIPD:ANGLE[:SHANKD])");
    std::vector<double> values;
    for (std::size_t i = 1; i < parts.size(); ++i)
        values.push_back(spec_number(parts[i], spec, source));
    try {
        return make_from_parts(parts, values, spec, source);
    } catch (const InputError& e) {
        if (e.source() == source)
            throw;
        // A factory error names the parameter; re-issue it under the option.
        throw InputError(source, "tool '" + spec + "': " + e.problem());
    }
}

} // namespace basso::tool

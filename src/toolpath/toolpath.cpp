#include "basso/toolpath/toolpath.hpp"

namespace basso::toolpath {

ArcCurve curve(const Vec3& start, const Arc& arc) noexcept
{
    return {start, arc.end, arc.centre, arc.plane, arc.direction, 0};
}

Bezier curve(const Vec3& start, const Spline& spline) noexcept
{
    return {start,
            {start.x + spline.first_control.x, start.y + spline.first_control.y, start.z},
            {spline.end.x + spline.second_control.x, spline.end.y + spline.second_control.y,
             spline.end.z},
            spline.end};
}

const Vec3* motion_end(const Move& move) noexcept
{
    if (const auto* r = std::get_if<Rapid>(&move))
        return &r->end;
    if (const auto* l = std::get_if<Line>(&move))
        return &l->end;
    if (const auto* a = std::get_if<Arc>(&move))
        return &a->end;
    if (const auto* s = std::get_if<Spline>(&move))
        return &s->end;
    return nullptr;
}

} // namespace basso::toolpath

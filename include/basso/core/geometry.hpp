#pragma once
/// The one geometry kernel for machine motion: points, arc planes, arcs and
/// cubic Bezier curves, shared by the toolpath IR, the G-code writer and the
/// G-code parser (and through the parser the simulator). Millimetres, machine
/// coordinates (X east, Y north, Z up). linearize.hpp turns the curves into
/// lines and measures them.
#include <cmath>

namespace basso {

/// A point or offset in mm.
struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// Euclidean distance |b - a|.
double distance(const Vec3& a, const Vec3& b) noexcept;

/// |(x, y)| of millimetre values: a plain sqrt, without std::hypot's guard
/// against overflow that such values never need (several times faster in the
/// drop-cutters' inner loops on triangles).
inline double planar_length(double x, double y) noexcept
{
    return std::sqrt(x * x + y * y);
}

/// The arc plane, as G17 / G18 / G19. Each plane has axes (u, v, w) with
/// u x v = w (right-handed): xy = (X, Y, Z), zx = (Z, X, Y), yz = (Y, Z, X).
/// A counterclockwise arc (G3) turns from u towards v, seen looking down w
/// (+Z for XY, +Y for ZX, +X for YZ).
enum class Plane { xy, zx, yz };

/// G2 (clockwise) / G3 (counterclockwise), in the sense of Plane.
enum class ArcDirection { clockwise, counterclockwise };

/// Coordinates of a point in a plane's (u, v, w) axes.
struct PlaneCoords {
    double u = 0.0;
    double v = 0.0;
    double w = 0.0;
};

PlaneCoords to_plane(const Vec3& p, Plane plane) noexcept;
/// Inverse of to_plane.
Vec3 from_plane(const PlaneCoords& c, Plane plane) noexcept;

/// A circular or helical arc from `start` to `end` around `centre` (only the
/// centre's u and v matter). The w coordinate moves linearly with the angle
/// (a helix when start.w != end.w). If the start and end radii differ
/// slightly, the radius is blended linearly along the arc (as LinuxCNC does).
/// Start and end within 1e-9 mm of each other in the plane make a full turn;
/// `extra_turns` (>= 0) full turns are added (G2/G3 P word minus one).
struct ArcCurve {
    Vec3 start;
    Vec3 end;
    Vec3 centre;
    Plane plane = Plane::xy;
    ArcDirection direction = ArcDirection::counterclockwise;
    int extra_turns = 0;
};

/// Signed swept angle in radians: > 0 counterclockwise, < 0 clockwise, with
/// |sweep| in (0, 2 pi] plus 2 pi per extra turn.
double arc_sweep(const ArcCurve& arc) noexcept;

/// Radius at the start (in the plane).
double arc_radius(const ArcCurve& arc) noexcept;

/// Point of the arc at parameter t in [0, 1] (t = 0 start, t = 1 end:
/// equal to `end` up to rounding).
Vec3 arc_point(const ArcCurve& arc, double t) noexcept;

/// A cubic Bezier curve with control points p0 (start), p1, p2, p3 (end).
/// G5 writes p1 - p0 as I J and p2 - p3 as P Q.
struct Bezier {
    Vec3 p0;
    Vec3 p1;
    Vec3 p2;
    Vec3 p3;
};

/// Point of the curve at parameter t in [0, 1].
Vec3 bezier_point(const Bezier& curve, double t) noexcept;

} // namespace basso

#pragma once
/// Toolpath IR: what the machine should do, in millimetres, before any G-code
/// dialect is chosen. Plain data; gcode::write_gcode is the only code that
/// turns it into text (ARCHITECTURE.md, "Post-processors are data").
///
/// Coordinates are machine coordinates (X east, Y north, Z up) in mm with the
/// origin X0 Y0 at the stock's lower-left corner and Z0 at the stock top.
/// Feed rates are mm/min, spindle speeds rev/min, dwell times seconds.
/// Points, planes and arc directions are the geometry kernel's
/// (core/geometry.hpp): basso::Vec3, basso::Plane, basso::ArcDirection.
#include "basso/core/geometry.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace basso::toolpath {

enum class SpindleDirection { off, clockwise, counterclockwise };
enum class Coolant { off, flood, mist };

/// Straight move at rapid speed (G0) to `end`.
struct Rapid {
    Vec3 end;
};

/// Straight move at the current feed rate (G1) to `end`.
struct Line {
    Vec3 end;
};

/// Circular arc (G2/G3) from the current position to `end` around `centre`.
/// Only the two in-plane coordinates of `centre` matter. If the coordinate
/// along the plane's normal changes between start and end the arc is a helix.
/// An `end` equal to the start (in the plane) is a full circle.
/// The start and end radii should agree; the writer re-fits the centre after
/// rounding, so small differences (below the post's tolerance) are fine.
struct Arc {
    Plane plane = Plane::xy;
    ArcDirection direction = ArcDirection::counterclockwise;
    Vec3 centre;
    Vec3 end;
};

/// Cubic Bezier segment in the XY plane, in G5 form: the control points are
/// start + first_control and end + second_control (offsets in mm, so I J are
/// first_control.x/.y and P Q are second_control.x/.y). Z must not change
/// (end.z equal to the current Z); the .z of the offsets is ignored.
/// Posts without spline support get it linearized.
struct Spline {
    Vec3 end;
    Vec3 first_control;
    Vec3 second_control;
};

/// Wait without moving (G4), `seconds` >= 0.
struct Dwell {
    double seconds = 0.0;
};

/// Load tool `number` (one of Program::tools). The spindle is stopped by the
/// post's tool-change template; set it again afterwards with SpindleChange.
struct ToolChange {
    int number = 1;
};

/// Start, change or stop the spindle. rpm > 0 unless direction is off.
struct SpindleChange {
    SpindleDirection direction = SpindleDirection::clockwise;
    double rpm = 0.0;
};

/// Feed rate for the following Line / Arc / Spline moves, mm/min > 0.
struct FeedRate {
    double mm_per_min = 0.0;
};

struct CoolantChange {
    Coolant coolant = Coolant::off;
};

/// Free text for a human reading the program; the post strips characters its
/// controller cannot take in a comment.
struct Comment {
    std::string text;
};

using Move = std::variant<Rapid, Line, Arc, Spline, Dwell, ToolChange, SpindleChange, FeedRate,
                          CoolantChange, Comment>;

/// An ordered list of moves and state changes. The first motion of a program
/// must be a Rapid or a Line (an arc needs a known start point).
struct Toolpath {
    std::vector<Move> moves;

    /// Appends one move; returns *this so calls can be chained.
    Toolpath& rapid(const Vec3& end) { return add(Rapid{end}); }
    Toolpath& line(const Vec3& end) { return add(Line{end}); }
    Toolpath& arc(Plane plane, ArcDirection direction, const Vec3& centre, const Vec3& end)
    {
        return add(Arc{plane, direction, centre, end});
    }
    Toolpath& spline(const Vec3& end, const Vec3& first_control, const Vec3& second_control)
    {
        return add(Spline{end, first_control, second_control});
    }
    Toolpath& dwell(double seconds) { return add(Dwell{seconds}); }
    Toolpath& tool(int number) { return add(ToolChange{number}); }
    Toolpath& spindle(SpindleDirection direction, double rpm)
    {
        return add(SpindleChange{direction, rpm});
    }
    Toolpath& feed_rate(double mm_per_min) { return add(FeedRate{mm_per_min}); }
    Toolpath& coolant(Coolant coolant) { return add(CoolantChange{coolant}); }
    Toolpath& comment(std::string text) { return add(Comment{std::move(text)}); }
    template <typename T> Toolpath& add(T&& move)
    {
        moves.emplace_back(std::forward<T>(move));
        return *this;
    }
    bool empty() const noexcept { return moves.empty(); }
    std::size_t size() const noexcept { return moves.size(); }
};

/// A cutter the program uses, for the header and the tool-change template.
struct Tool {
    int number = 1;          ///< T word, >= 0
    std::string description; ///< e.g. "ball:3" or "3 mm ball nose"
    double diameter_mm = 0.0;
};

/// The block of material, origin at its lower-left top corner: it spans
/// X [0, x_mm], Y [0, y_mm], Z [-z_mm, 0].
struct Stock {
    double x_mm = 0.0;
    double y_mm = 0.0;
    double z_mm = 0.0;
};

/// A named part of the job ("roughing", "finishing"); its moves follow those
/// of the previous operation (state such as tool, feed and spindle carries on).
struct Operation {
    std::string name;
    Toolpath path;
};

/// Everything the writer needs for one job.
struct Program {
    std::string name = "basso"; ///< job / program name for the header
    std::vector<Tool> tools;    ///< every tool a ToolChange names
    Stock stock;
    std::vector<Operation> operations;
    double safe_z_mm = 5.0;          ///< clearance height for tool-change templates
    double estimated_seconds = -1.0; ///< machining time from the caller; < 0 unknown
};

/// The arc of `arc` starting at `start`, in the geometry kernel's terms (for
/// its sweep, points, length and linearisation: core/geometry.hpp, linearize.hpp).
ArcCurve curve(const Vec3& start, const Arc& arc) noexcept;
/// The Bezier curve of `spline` starting at `start`: control points start +
/// first_control and end + second_control, both at the Z of their end point.
Bezier curve(const Vec3& start, const Spline& spline) noexcept;

/// End point of a motion (Rapid, Line, Arc, Spline); nullptr for the moves
/// that do not move the tool (dwell, tool, spindle, feed, coolant, comment).
const Vec3* motion_end(const Move& move) noexcept;

} // namespace basso::toolpath

#include "emitter.hpp"

#include "basso/core/error.hpp"
#include "basso/core/linearize.hpp"
#include "basso/core/units.hpp"
#include "basso/gcode/arc_fit.hpp"
#include "basso/gcode/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace basso::gcode::detail {

using toolpath::Arc;

namespace {

constexpr char axis_letters[] = "XYZ";
constexpr char offset_letters[] = "IJK";

/// Axis index of the plane's (u, v, w) coordinates (see basso::to_plane).
constexpr int plane_axes[3][3] = {{0, 1, 2}, {2, 0, 1}, {1, 2, 0}};

int plane_index(Plane plane)
{
    return static_cast<int>(plane);
}

double coord(const Vec3& p, int axis)
{
    return axis == 0 ? p.x : axis == 1 ? p.y : p.z;
}

} // namespace

Emitter::Emitter(const Post& post, BlockWriter& blocks) : m_post(post), m_blocks(blocks)
{
    m_factor = post.units == OutputUnits::inch ? 1.0 / mm_per_inch : 1.0;
    for (int i = 0; i < 3; ++i) {
        m_decimals[i] = post.word(axis_letters[i]).decimals(post.units);
        m_offset_decimals[i] = post.word(offset_letters[i]).decimals(post.units);
    }
}

void Emitter::reset_modal()
{
    std::fill(std::begin(m_state.q_valid), std::end(m_state.q_valid), false);
    m_state.motion = motion_none;
    m_state.plane = -1;
    m_state.feed_valid = false;
}

void Emitter::place(const Vec3& position, bool known)
{
    reset_modal();
    m_state.position = position;
    m_state.known = known;
    quantize_point(position, m_state.q);
}

void Emitter::quantize_point(const Vec3& p, std::int64_t q[3]) const
{
    q[0] = quantize(p.x * m_factor, m_decimals[0]);
    q[1] = quantize(p.y * m_factor, m_decimals[1]);
    q[2] = quantize(p.z * m_factor, m_decimals[2]);
}

double Emitter::written(int axis) const
{
    return dequantize(m_state.q[axis], m_decimals[axis]);
}

void Emitter::require_start(const char* what) const
{
    if (!m_state.known)
        throw InputError("toolpath", std::string("a ") + what +
                                         " comes before the first rapid or line: its start "
                                         "point is unknown");
    if (what[0] != 'r' && !(m_state.feed > 0.0))
        throw InputError("toolpath", std::string("a ") + what + " comes before any feed rate");
}

void Emitter::motion_code(Motion motion)
{
    if (motion == m_state.motion && m_post.modal_motion)
        return;
    static const std::string Codes::*const codes[] = {&Codes::rapid, &Codes::line, &Codes::arc_cw,
                                                      &Codes::arc_ccw, &Codes::spline};
    m_blocks.code(m_post.codes.*codes[motion]);
    m_state.motion = motion;
}

void Emitter::axis_word(int axis, const std::int64_t q[3], bool force)
{
    const char letter = axis_letters[axis];
    if (!force && m_state.q_valid[axis] && q[axis] == m_state.q[axis] && m_post.word(letter).modal)
        return;
    m_blocks.word(letter, q[axis], m_decimals[axis]);
}

void Emitter::feed_word()
{
    const NumberFormat& f = m_post.word('F');
    if (m_state.feed_valid && f.modal)
        return;
    m_blocks.word('F', m_state.feed_q, f.decimals(m_post.units));
    m_state.feed_valid = true;
}

void Emitter::set_feed(double mm_per_min)
{
    if (!(mm_per_min > 0.0) || !std::isfinite(mm_per_min))
        throw InputError("toolpath", "feed rate", "must be a finite number > 0 mm/min");
    const NumberFormat& f = m_post.word('F');
    const std::int64_t q = quantize(mm_per_min * m_factor * f.scale, f.decimals(m_post.units));
    if (q == 0)
        throw InputError("toolpath", "feed rate", "rounds to 0 in this post's F format");
    m_state.feed = mm_per_min;
    if (!m_state.feed_valid || q != m_state.feed_q)
        m_state.feed_valid = false;
    m_state.feed_q = q;
}

void Emitter::straight(Motion motion, const Vec3& end)
{
    std::int64_t q[3];
    quantize_point(end, q);
    m_state.position = end;
    m_state.known = true;
    const bool same = m_state.q_valid[0] && m_state.q_valid[1] && m_state.q_valid[2] &&
                      q[0] == m_state.q[0] && q[1] == m_state.q[1] && q[2] == m_state.q[2];
    if (same)
        return; // shorter than the post's precision
    m_blocks.begin();
    motion_code(motion);
    for (int axis = 0; axis < 3; ++axis)
        axis_word(axis, q, false);
    if (motion != motion_rapid)
        feed_word();
    m_blocks.end();
    std::copy(q, q + 3, m_state.q);
    std::fill(std::begin(m_state.q_valid), std::end(m_state.q_valid), true);
}

void Emitter::rapid(const Vec3& end)
{
    straight(motion_rapid, end);
}

void Emitter::line(const Vec3& end)
{
    require_start("line");
    straight(motion_line, end);
}

bool Emitter::arc_writable(const Arc& arc, double radius) const
{
    const Arcs& a = m_post.arcs;
    const bool plane_ok = (arc.plane == Plane::xy && a.plane_xy) ||
                          (arc.plane == Plane::zx && a.plane_xz) ||
                          (arc.plane == Plane::yz && a.plane_yz);
    const PlaneCoords s = to_plane(m_state.position, arc.plane);
    const PlaneCoords e = to_plane(arc.end, arc.plane);
    const int normal_axis = plane_axes[plane_index(arc.plane)][2];
    const bool helix = quantize(s.w * m_factor, m_decimals[normal_axis]) !=
                       quantize(e.w * m_factor, m_decimals[normal_axis]);
    return a.mode != ArcMode::none && plane_ok && (a.helical || !helix) &&
           radius <= a.max_radius_mm;
}

void Emitter::linearize(const Arc& arc)
{
    m_points.clear();
    basso::linearize(toolpath::curve(m_state.position, arc), m_post.arcs.linearize_tolerance_mm,
                     m_points);
    for (const Vec3& p : m_points)
        straight(motion_line, p);
}

void Emitter::arc(const Arc& arc)
{
    require_start("arc");
    const PlaneCoords s = to_plane(m_state.position, arc.plane);
    const PlaneCoords c = to_plane(arc.centre, arc.plane);
    const double radius = std::hypot(s.u - c.u, s.v - c.v);
    if (!std::isfinite(radius) || !std::isfinite(arc.end.x + arc.end.y + arc.end.z))
        throw NumericalError("G-code writer: an arc has a non-finite centre or end point");
    // Smaller than the controller draws as an arc, or than the post's
    // rounding can describe: the chord is as exact as the arc would be.
    const int* axes = plane_axes[plane_index(arc.plane)];
    const double quantum =
        std::max(dequantize(1, m_decimals[axes[0]]), dequantize(1, m_decimals[axes[1]])) / m_factor;
    if (radius < std::max(m_post.arcs.min_radius_mm, 2.0 * quantum)) {
        straight(motion_line, arc.end);
        return;
    }
    if (!arc_writable(arc, radius)) {
        linearize(arc);
        return;
    }
    const ArcCurve whole = toolpath::curve(m_state.position, arc);
    const double sweep = arc_sweep(whole);
    const double max_sweep = m_post.arcs.max_sweep_deg * std::numbers::pi / 180.0;
    int pieces = static_cast<int>(std::ceil(std::fabs(sweep) / max_sweep - 1e-9));
    // A whole turn in one block is ambiguous once its ends are rounded.
    pieces = std::max(pieces, std::fabs(sweep) > std::numbers::pi ? 2 : 1);
    for (int k = 1; k <= pieces; ++k) {
        Arc piece = arc;
        if (k < pieces)
            piece.end = arc_point(whole, static_cast<double>(k) / pieces);
        arc_piece(piece, sweep / pieces);
    }
}

void Emitter::arc_piece(const Arc& piece, double sweep)
{
    const int* axes = plane_axes[plane_index(piece.plane)];
    std::int64_t q[3];
    quantize_point(piece.end, q);
    const PlaneCoords start{written(axes[0]), written(axes[1]), written(axes[2])};
    const PlaneCoords end{dequantize(q[axes[0]], m_decimals[axes[0]]),
                          dequantize(q[axes[1]], m_decimals[axes[1]]), 0.0};
    const PlaneCoords centre{coord(piece.centre, axes[0]) * m_factor,
                             coord(piece.centre, axes[1]) * m_factor, 0.0};
    const int da = m_offset_decimals[axes[0]], db = m_offset_decimals[axes[1]];
    CentreFit fit;
    RadiusFit rfit;
    const int r_decimals = m_post.word('R').decimals(m_post.units);
    if (m_post.arcs.mode == ArcMode::ijk)
        fit =
            fit_arc_centre(start, end, centre, sweep, da, db, m_post.arcs.tolerance_mm * m_factor);
    else
        rfit = fit_arc_radius(start, end, centre, sweep, r_decimals);
    if (!(m_post.arcs.mode == ArcMode::ijk ? fit.ok : rfit.ok)) {
        // Rounding left no valid centre (a tiny or degenerate arc): lines.
        linearize(piece);
        return;
    }
    const int plane = plane_index(piece.plane);
    m_blocks.begin();
    if (plane != m_state.plane || !m_post.modal_plane) {
        const std::string Codes::*const planes[] = {&Codes::plane_xy, &Codes::plane_xz,
                                                    &Codes::plane_yz};
        m_blocks.code(m_post.codes.*planes[plane]);
        m_state.plane = plane;
    }
    motion_code(piece.direction == ArcDirection::clockwise ? motion_cw : motion_ccw);
    for (int axis = 0; axis < 3; ++axis)
        axis_word(axis, q, axis != axes[2]); // in-plane words always: GRBL requires one
    if (m_post.arcs.mode == ArcMode::ijk) {
        std::int64_t offsets[3] = {0, 0, 0};
        offsets[axes[0]] = fit.qa;
        offsets[axes[1]] = fit.qb;
        for (int axis = 0; axis < 3; ++axis)
            if (axis != axes[2])
                m_blocks.word(offset_letters[axis], offsets[axis], m_offset_decimals[axis]);
    } else {
        m_blocks.word('R', rfit.q, r_decimals);
    }
    feed_word();
    m_blocks.end();
    m_state.position = piece.end;
    std::copy(q, q + 3, m_state.q);
    std::fill(std::begin(m_state.q_valid), std::end(m_state.q_valid), true);
}

void Emitter::spline(const toolpath::Spline& spline)
{
    require_start("spline");
    const bool flat = quantize(spline.end.z * m_factor, m_decimals[2]) ==
                      quantize(m_state.position.z * m_factor, m_decimals[2]);
    if (m_post.splines.mode != SplineMode::g5 || !flat || !m_state.q_valid[2]) {
        m_points.clear();
        basso::linearize(toolpath::curve(m_state.position, spline),
                         m_post.splines.linearize_tolerance_mm, m_points);
        for (const Vec3& p : m_points)
            straight(motion_line, p);
        return;
    }
    std::int64_t q[3];
    quantize_point(spline.end, q);
    q[2] = m_state.q[2];
    m_state.position = spline.end;
    if (q[0] == m_state.q[0] && q[1] == m_state.q[1])
        return;
    m_blocks.begin();
    if (m_state.plane != 0 || !m_post.modal_plane) {
        m_blocks.code(m_post.codes.plane_xy); // G5 is defined in XY only
        m_state.plane = 0;
    }
    // G5 is not modal in LinuxCNC (the next block without a G word is an
    // error): write it on every block and forget the motion mode after it.
    m_state.motion = motion_none;
    motion_code(motion_spline);
    m_state.motion = motion_none;
    axis_word(0, q, true);
    axis_word(1, q, true);
    const auto control = [&](char letter, double value) {
        const int d = m_post.word(letter).decimals(m_post.units);
        m_blocks.word(letter, quantize(value * m_factor, d), d);
    };
    control('I', spline.first_control.x);
    control('J', spline.first_control.y);
    control('P', spline.second_control.x);
    control('Q', spline.second_control.y);
    feed_word();
    m_blocks.end();
    std::copy(q, q + 3, m_state.q);
}

void Emitter::dwell(double seconds)
{
    if (!(seconds >= 0.0) || !std::isfinite(seconds))
        throw InputError("toolpath", "dwell", "must be a finite number of seconds >= 0");
    const double value =
        m_post.dwell.units == DwellUnits::milliseconds ? seconds * 1000.0 : seconds;
    const char letter = m_post.dwell.letter.empty() ? 'P' : m_post.dwell.letter[0];
    m_blocks.begin();
    m_blocks.code(m_post.codes.dwell);
    m_blocks.word(letter, quantize(value, m_post.dwell.decimals), m_post.dwell.decimals);
    m_blocks.end();
}

} // namespace basso::gcode::detail

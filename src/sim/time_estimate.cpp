#include "basso/sim/time_estimate.hpp"

#include "basso/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::sim {

namespace {

// One straight piece for the planner: length (mm), unit direction, cruise speed (mm/s).
struct Piece {
    double length = 0.0;
    double ux = 0.0, uy = 0.0, uz = 0.0;
    double speed = 0.0;
    bool stop_before = false; // a dwell precedes it
};

std::vector<Piece> plan_pieces(const gcode::Program& program, double rapid_mm_s)
{
    std::vector<Piece> pieces;
    pieces.reserve(program.motions.size());
    bool stop = false;
    for (const gcode::Motion& m : program.motions) {
        if (m.kind == gcode::MotionKind::dwell) {
            stop = true;
            continue;
        }
        const double speed = m.kind == gcode::MotionKind::rapid ? rapid_mm_s : m.feed / 60.0;
        const bool straight =
            m.kind == gcode::MotionKind::rapid || m.kind == gcode::MotionKind::feed;
        const std::size_t first = pieces.size();
        double chords = 0.0;
        Vec3 previous = m.start;
        const auto add = [&](const Vec3& p) {
            const double dx = p.x - previous.x, dy = p.y - previous.y, dz = p.z - previous.z;
            const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
            if (length > 1e-9) {
                pieces.push_back({length, dx / length, dy / length, dz / length, speed, stop});
                stop = false;
                chords += length;
            }
            previous = p;
        };
        if (straight)
            add(m.end);
        else // 10 um chords: fine enough for the speed profile of arcs and splines.
            for (const Vec3& p : gcode::linearize(m, 0.01, 1 << 16))
                add(p);
        // The chords are a little shorter than the curve: stretch them to its
        // true length, so the time is that of the path the machine follows.
        if (!straight && chords > 0.0) {
            const double scale = gcode::path_length(m) / chords;
            for (std::size_t i = first; i < pieces.size(); ++i)
                pieces[i].length *= scale;
        }
    }
    return pieces;
}

// GRBL's junction speed: the largest speed at which a circle of deviation
// `delta` tangent to both pieces is followed at acceleration a.
double junction_speed(const Piece& a, const Piece& b, double accel, double delta)
{
    if (b.stop_before)
        return 0.0;
    const double cos_theta = -(a.ux * b.ux + a.uy * b.uy + a.uz * b.uz);
    const double limit = std::min(a.speed, b.speed);
    if (cos_theta > 0.999999)
        return 0.0; // reversal
    if (cos_theta < -0.999999)
        return limit; // straight on
    const double sin_half = std::sqrt(0.5 * (1.0 - cos_theta));
    return std::min(limit, std::sqrt(accel * delta * sin_half / (1.0 - sin_half)));
}

// Time to travel `length` from speed v0 to v1 cruising at most vmax.
double trapezoid_time(double length, double v0, double v1, double vmax, double accel)
{
    const double up = (vmax * vmax - v0 * v0) / (2 * accel);
    const double down = (vmax * vmax - v1 * v1) / (2 * accel);
    if (up + down <= length)
        return (vmax - v0) / accel + (vmax - v1) / accel + (length - up - down) / vmax;
    const double peak = std::sqrt(std::max(0.0, (2 * accel * length + v0 * v0 + v1 * v1) / 2));
    return std::max(0.0, (peak - v0) / accel) + std::max(0.0, (peak - v1) / accel);
}

double accelerated_time(const std::vector<Piece>& pieces, double accel, double delta)
{
    const std::size_t n = pieces.size();
    if (n == 0)
        return 0.0;
    std::vector<double> v(n + 1, 0.0); // v[i]: speed entering piece i; v[n] = 0 at the end
    for (std::size_t i = 1; i < n; ++i)
        v[i] = junction_speed(pieces[i - 1], pieces[i], accel, delta);
    for (std::size_t i = n; i-- > 0;) // backward: be able to brake
        v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * accel * pieces[i].length));
    for (std::size_t i = 0; i < n; ++i) // forward: be able to reach
        v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2 * accel * pieces[i].length));
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        total += trapezoid_time(pieces[i].length, v[i], v[i + 1], pieces[i].speed, accel);
    return total;
}

} // namespace

TimeEstimate estimate_time(const gcode::Program& program, const TimeOptions& options)
{
    require_positive(options.rapid_mm_min, "rapid rate");
    require_positive(options.acceleration_mm_s2, "acceleration");
    require_positive(options.junction_deviation_mm, "junction deviation");
    TimeEstimate t;
    for (const gcode::Motion& m : program.motions) {
        const double length = gcode::path_length(m);
        if (m.kind == gcode::MotionKind::dwell) {
            t.dwell_s += m.dwell_s;
        } else if (m.kind == gcode::MotionKind::rapid) {
            t.rapid_mm += length;
            t.rapid_s += length / options.rapid_mm_min * 60.0;
        } else {
            t.feed_mm += length;
            t.feed_s += length / m.feed * 60.0;
        }
    }
    t.total_s = t.feed_s + t.rapid_s + t.dwell_s;
    const std::vector<Piece> pieces = plan_pieces(program, options.rapid_mm_min / 60.0);
    t.accelerated_s =
        accelerated_time(pieces, options.acceleration_mm_s2, options.junction_deviation_mm) +
        t.dwell_s;
    return t;
}

} // namespace basso::sim

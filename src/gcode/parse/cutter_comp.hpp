#pragma once
// Internal to the interpreter: cutter radius compensation (G40 G41 G42
// G41.1 G42.1) as LinuxCNC's interpreter computes it (its
// convert_straight_comp1/2, convert_arc_comp1/2 and the queue of
// interp_queue.cc), so that the compensated path is rs274's.
//
// Coordinates are the compensation plane's, in program units and the
// current coordinate system: G17 (x, y, z) = (X, Y, Z), G18 (x, y, z) =
// (Z, X, Y). A move's end is only known when the next move shows whether the
// corner between them is convex (an arc is added around it) or concave (both
// moves end at their intersection): moves wait in a queue until then.
#include "basso/gcode/motion.hpp"

#include <stdexcept>
#include <vector>

namespace basso::gcode::detail {

struct CompPoint {
    double x = 0.0, y = 0.0, z = 0.0;
};

/// A canonical call of the compensation: a move (its end in plane
/// coordinates) or something queued behind moves (a dwell) as it is.
struct CompMove {
    enum class Kind { traverse, feed, arc, other };
    Kind kind = Kind::other;
    double dx = 0.0, dy = 0.0; ///< straight: the direction it was made for (gouge check)
    CompPoint end;
    double cx = 0.0, cy = 0.0; ///< arcs: centre
    int turn = 0;              ///< arcs: +turns counter-clockwise, -turns clockwise
    double sweep = 0.0;        ///< arcs: the sweep it was made with (0: any)
    Motion motion;             ///< feed, spindle, tool, line (and a dwell's seconds)
};

/// What the compensation refuses, LinuxCNC's errors in words; the
/// interpreter adds the file and line.
class CompError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class CompSide { off, left, right };

/// An arc block's words, in the plane's coordinates and program units.
struct CompArcWords {
    bool clockwise = false;
    bool r_form = false;
    double r = 0.0;           ///< R
    double i = 0.0, j = 0.0;  ///< centre offsets of the plane's two axes
    bool ij_absolute = false; ///< G90.1
    int turns = 1;            ///< P
};

/// LinuxCNC's find_turn: the signed sweep (radians) of an arc of `turn`
/// turns from (x1, y1) to (x2, y2) around (cx, cy); 0 for turn 0.
double comp_find_turn(double x1, double y1, double cx, double cy, int turn, double x2, double y2);

class CutterComp {
public:
    bool on() const noexcept { return m_side != CompSide::off; }
    /// On with a radius: moves are compensated (a radius of 0 moves as programmed).
    bool active() const noexcept { return on() && m_radius > 0.0; }
    /// A compensated move has been made: missing axis words read the programmed point.
    bool middle() const noexcept { return on() && !m_first; }
    bool arc_not_allowed() const noexcept { return m_arc_not_allowed; }
    void allow_arcs() noexcept { m_arc_not_allowed = false; }
    bool queued() const noexcept { return !m_queue.empty(); }
    const CompPoint& programmed() const noexcept { return m_program; }
    /// The program's length units (the gouge tolerances depend on them).
    void set_inches(bool inches) noexcept { m_inches = inches; }

    /// G41/G42: a negative radius switches the side.
    void start(CompSide side, double radius);
    /// G40 at `current`: the queue ends there. True when the current point
    /// becomes the programmed one (compensated moves were made).
    bool stop(const CompPoint& current);
    /// M0 M1 M2 M30 M60: the queued moves end at `current` and go out.
    void flush(const CompPoint& current);
    /// M2/M30: compensation off.
    void reset() noexcept;
    /// G20/G21: everything kept scaled by `f`.
    void scale(double f);
    /// A dwell: behind the queued moves, or out now.
    void other(const CompMove& call);

    /// A compensated G0/G1 from `current` to the programmed `end`; returns the
    /// new current point. `call` carries the motion's state.
    CompPoint straight(bool rapid, const CompPoint& current, const CompPoint& end,
                       const CompMove& call);
    /// A compensated G2/G3; returns the new current point.
    CompPoint arc(const CompArcWords& words, const CompPoint& current, const CompPoint& end,
                  const CompMove& call);

    /// The calls that are final, in order; the caller empties it.
    std::vector<CompMove>& out() noexcept { return m_out; }

private:
    CompPoint straight_first(bool rapid, const CompPoint& c, const CompPoint& p, CompMove call);
    CompPoint straight_next(bool rapid, const CompPoint& c, const CompPoint& p, CompMove call);
    void concave_line(double beta, double theta, double gamma, const CompPoint& c,
                      const CompPoint& p);
    CompPoint arc_first(const CompArcWords& w, const CompPoint& c, const CompPoint& p,
                        CompMove call);
    CompPoint arc_next(const CompArcWords& w, const CompPoint& c, const CompPoint& p,
                       CompMove call);
    void concave_arc(double beta, double theta, double arc_radius, double centre_x, double centre_y,
                     int turn);
    void centre_of(const CompArcWords& w, const CompPoint& from, const CompPoint& to, double& cx,
                   double& cy, int& turn) const;
    bool inside(int turn) const noexcept; // the tool is inside an arc of that turn
    bool front_is_arc() const noexcept
    {
        return !m_queue.empty() && m_queue.front().kind == CompMove::Kind::arc;
    }
    void enqueue_straight(bool rapid, double dx, double dy, const CompPoint& end, CompMove call);
    void enqueue_arc(double sweep, const CompPoint& end, double cx, double cy, int turn,
                     CompMove call);
    void move_endpoint_and_flush(double x, double y);
    void dequeue();
    void set_endpoint(double x, double y) noexcept;

    CompSide m_side = CompSide::off;
    double m_radius = 0.0; // program units, >= 0
    bool m_first = true;   // the next compensated move is the entry move
    bool m_arc_not_allowed = false;
    bool m_inches = false;
    CompPoint m_program; // the programmed point (the path without compensation)
    std::vector<CompMove> m_queue;
    std::vector<CompMove> m_out;
    double m_endpoint[2] = {0.0, 0.0}; // where the first queued move starts
    bool m_endpoint_valid = false;
};

} // namespace basso::gcode::detail

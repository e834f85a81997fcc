#pragma once
/// Emitter: the motion stage between the toolpath and BlockWriter. It converts
/// units, rounds to the post's precision, drops moves shorter than it, keeps
/// the modal state, splits arcs, re-fits their centres after rounding and
/// linearizes what the post cannot take (internal to basso::gcode).
#include "block_writer.hpp"

#include "basso/gcode/post.hpp"
#include "basso/toolpath/toolpath.hpp"

#include <cstdint>
#include <vector>

namespace basso::gcode::detail {

class Emitter {
public:
    enum Motion {
        motion_none = -1,
        motion_rapid,
        motion_line,
        motion_cw,
        motion_ccw,
        motion_spline
    };

    /// All the Emitter carries from one move to the next: what it writes next
    /// depends on the post, the move and this only.
    struct Modal {
        Vec3 position;                 ///< true position, mm
        bool known = false;            ///< a first straight move happened
        std::int64_t q[3] = {0, 0, 0}; ///< written position, quanta
        bool q_valid[3] = {false, false, false};
        Motion motion = motion_none;
        int plane = -1;
        double feed = 0.0;
        std::int64_t feed_q = 0;
        bool feed_valid = false;
        friend bool operator==(const Modal&, const Modal&) = default;
    };

    Emitter(const Post& post, BlockWriter& blocks);

    void rapid(const Vec3& end);
    /// Throws InputError before any feed rate.
    void line(const Vec3& end);
    void arc(const toolpath::Arc& arc);
    void spline(const toolpath::Spline& spline);
    void dwell(double seconds);
    void set_feed(double mm_per_min);

    /// Forget what the controller knows (a new file): every word is written again.
    void reset_modal();
    /// Output units per mm (1 or 1/25.4).
    double factor() const noexcept { return m_factor; }

    const Modal& modal() const noexcept { return m_state; }
    /// Goes on from `state` (e.g. where a piece written ahead ended).
    void resume(const Modal& state) noexcept { m_state = state; }
    /// The tool at `position` (known: after a straight move), last written
    /// there, every word forgotten: the state a new file or a tool change
    /// leaves, but for the arc plane and feed rate.
    void place(const Vec3& position, bool known);

private:
    void straight(Motion motion, const Vec3& end);
    void arc_piece(const toolpath::Arc& piece, double sweep);
    void linearize(const toolpath::Arc& arc);
    bool arc_writable(const toolpath::Arc& arc, double radius) const;
    void quantize_point(const Vec3& p, std::int64_t q[3]) const;
    double written(int axis) const;
    void motion_code(Motion motion);
    void axis_word(int axis, const std::int64_t q[3], bool force);
    void feed_word();
    void require_start(const char* what) const;

    const Post& m_post;
    BlockWriter& m_blocks;
    double m_factor = 1.0;
    int m_decimals[3] = {3, 3, 3};        ///< X, Y, Z
    int m_offset_decimals[3] = {3, 3, 3}; ///< I, J, K
    Modal m_state;
    std::vector<Vec3> m_points; ///< scratch for linearization
};

} // namespace basso::gcode::detail

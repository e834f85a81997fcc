#pragma once
/// PiecesAhead: a long program's runs of motion cut into pieces that are
/// written in parallel, each from the Emitter state it should start in. The
/// ProgramWriter takes a piece's text only where its own state is the one the
/// piece was written from, and otherwise writes those moves itself, so the
/// program is byte for byte what writing everything in order gives
/// (internal to basso::gcode).
#include "block_writer.hpp"
#include "emitter.hpp"

#include "basso/toolpath/toolpath.hpp"

#include <compare>
#include <exception>
#include <string>
#include <vector>

namespace basso::gcode::detail {

/// Whether only the Emitter and BlockWriter take `move` (motion, feed rate,
/// dwell, comment): what a piece may hold.
bool is_motion(const toolpath::Move& move);
/// Writes such a move; returns whether it moves the tool.
bool write_motion(const toolpath::Move& move, Emitter& emitter, BlockWriter& blocks);

/// A move's place in a program: operation, then index in its moves.
struct MoveIndex {
    std::size_t operation = 0;
    std::size_t move = 0;
    friend auto operator<=>(const MoveIndex&, const MoveIndex&) = default;
};

/// What is known at a move without writing: the tool's position, the feed
/// rate and the last move that set the arc plane.
struct Known {
    Vec3 position;
    bool known = false; ///< a straight move came before (Emitter::Modal::known)
    double feed = 0.0;
    bool has_feed = false;
    MoveIndex plane_set; ///< the last arc, spline or tool change
    bool has_plane_set = false;
    int plane = -1; ///< the plane it set
};

/// The text of moves [begin.move, end) of one operation, written ahead.
struct Piece {
    MoveIndex begin;
    std::size_t end = 0;
    /// Where the moves replayed to find its start state begin, and what is
    /// known there.
    MoveIndex window;
    Known at_window;

    bool written = false; ///< false: the moves are written in order
    Emitter::Modal start;
    Emitter::Modal finish;
    bool moved = false;
    std::string text;
    std::vector<std::size_t> line_ends; ///< see BlockWriter::take_line_ends
    std::size_t lines = 0;
    std::exception_ptr error; ///< what writing the piece in order throws
};

class PiecesAhead {
public:
    /// Cuts the runs of motion into pieces of about `piece_moves` moves (none
    /// if 0, or if fewer than two pieces would be written ahead).
    PiecesAhead(const toolpath::Program& program, const Post& post, std::size_t piece_moves);

    /// The piece beginning at `at`, written from `state` (the writer's own
    /// state there), or nullptr: no piece begins there, or it was written
    /// from another state. Called at every move, in program order; a piece
    /// not yet written is written then, with the next ones, in parallel.
    const Piece* take(MoveIndex at, const Emitter::Modal& state);
    /// Frees a taken piece's text.
    void release(const Piece& piece);

    std::size_t pieces() const noexcept { return m_pieces.size(); }
    std::size_t taken() const noexcept { return m_taken; }

private:
    void cut(std::size_t piece_moves);
    MoveIndex window_start(MoveIndex begin) const;
    void record_what_is_known();
    void write_batch(std::size_t first, const Emitter::Modal& state);
    void write_piece(Piece& piece, const Emitter::Modal* exact, MoveIndex origin,
                     int origin_plane) const;
    bool guess_start(const Piece& piece, MoveIndex origin, int origin_plane,
                     Emitter::Modal& start) const;
    const toolpath::Move& at(MoveIndex index) const;

    const toolpath::Program& m_program;
    const Post& m_post;
    std::vector<Piece> m_pieces;
    std::size_t m_next = 0;    ///< the next piece a call to take() may reach
    std::size_t m_written = 0; ///< pieces [0, m_written) are written
    std::size_t m_taken = 0;
    std::vector<std::string> m_spare_texts; ///< released pieces' buffers, for the next batch
};

} // namespace basso::gcode::detail

#include "pieces_ahead.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <variant>

namespace basso::gcode::detail {

namespace {

/// Moves replayed before a piece to find its start state: after two that
/// move the tool, all of the state but the arc plane is the writer's
/// (position, written words, motion mode, feed word).
constexpr int window_moves = 32;
/// Pieces written in one parallel batch: enough to share among the threads,
/// few enough that their text is a small part of the program's.
constexpr std::size_t batch_pieces = 16;

bool moves_tool(const toolpath::Move& m)
{
    return std::holds_alternative<toolpath::Rapid>(m) ||
           std::holds_alternative<toolpath::Line>(m) || std::holds_alternative<toolpath::Arc>(m) ||
           std::holds_alternative<toolpath::Spline>(m);
}

/// A move that changes what the Emitter carries: motion and feed rates.
bool changes_state(const toolpath::Move& m)
{
    return moves_tool(m) || std::holds_alternative<toolpath::FeedRate>(m);
}

} // namespace

bool is_motion(const toolpath::Move& move)
{
    return !std::holds_alternative<toolpath::ToolChange>(move) &&
           !std::holds_alternative<toolpath::SpindleChange>(move) &&
           !std::holds_alternative<toolpath::CoolantChange>(move);
}

bool write_motion(const toolpath::Move& move, Emitter& emitter, BlockWriter& blocks)
{
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, toolpath::Rapid>)
                emitter.rapid(v.end);
            else if constexpr (std::is_same_v<T, toolpath::Line>)
                emitter.line(v.end);
            else if constexpr (std::is_same_v<T, toolpath::Arc>)
                emitter.arc(v);
            else if constexpr (std::is_same_v<T, toolpath::Spline>)
                emitter.spline(v);
            else if constexpr (std::is_same_v<T, toolpath::Dwell>)
                emitter.dwell(v.seconds);
            else if constexpr (std::is_same_v<T, toolpath::FeedRate>)
                emitter.set_feed(v.mm_per_min);
            else if constexpr (std::is_same_v<T, toolpath::Comment>)
                blocks.comment_line(v.text);
        },
        move);
    return moves_tool(move);
}

PiecesAhead::PiecesAhead(const toolpath::Program& program, const Post& post,
                         std::size_t piece_moves)
    : m_program(program), m_post(post)
{
    // On one thread the pieces would only cost (cutting, replays, copies):
    // in order then, also inside another parallel region (a job writes each
    // operation's program for its simulation on a thread of its own).
    if (piece_moves == 0 || omp_in_parallel() || omp_get_max_threads() < 2)
        return;
    cut(piece_moves);
    if (m_pieces.size() < 2) {
        m_pieces.clear(); // nothing to share: in order
        return;
    }
    for (Piece& p : m_pieces)
        p.window = window_start(p.begin);
    record_what_is_known();
}

const toolpath::Move& PiecesAhead::at(MoveIndex index) const
{
    return m_program.operations[index.operation].path.moves[index.move];
}

void PiecesAhead::cut(std::size_t piece_moves)
{
    for (std::size_t o = 0; o < m_program.operations.size(); ++o) {
        const std::vector<toolpath::Move>& moves = m_program.operations[o].path.moves;
        for (std::size_t i = 0; i < moves.size();) {
            std::size_t run_end = i;
            while (run_end < moves.size() && is_motion(moves[run_end]))
                ++run_end;
            const std::size_t run = run_end - i;
            if (2 * run >= piece_moves) { // shorter runs are not worth a piece
                const std::size_t count = std::max<std::size_t>(1, run / piece_moves);
                for (std::size_t k = 0; k < count; ++k) {
                    Piece& piece = m_pieces.emplace_back();
                    piece.begin = {o, i + run * k / count};
                    piece.end = i + run * (k + 1) / count;
                }
            }
            i = std::max(run_end, i + 1);
        }
    }
}

MoveIndex PiecesAhead::window_start(MoveIndex begin) const
{
    MoveIndex index = begin;
    int counted = 0;
    while (counted < window_moves) {
        if (index.move == 0) {
            if (index.operation == 0)
                return index; // the program's start: the writer's first state
            --index.operation;
            index.move = m_program.operations[index.operation].path.moves.size();
            continue;
        }
        --index.move;
        const toolpath::Move& m = at(index);
        if (std::holds_alternative<toolpath::ToolChange>(m))
            return {index.operation, index.move + 1}; // the change resets the state
        if (changes_state(m))
            ++counted;
    }
    return index;
}

void PiecesAhead::record_what_is_known()
{
    Known now;
    std::size_t k = 0;
    const auto record_up_to = [&](MoveIndex here) {
        for (; k < m_pieces.size() && m_pieces[k].window <= here; ++k)
            m_pieces[k].at_window = now;
    };
    for (std::size_t o = 0; o < m_program.operations.size() && k < m_pieces.size(); ++o) {
        const std::vector<toolpath::Move>& moves = m_program.operations[o].path.moves;
        for (std::size_t i = 0; i < moves.size() && k < m_pieces.size(); ++i) {
            const MoveIndex here{o, i};
            record_up_to(here);
            const toolpath::Move& m = moves[i];
            const auto set_plane = [&](int value) {
                now.plane = value;
                now.plane_set = here;
                now.has_plane_set = true;
            };
            if (const auto* r = std::get_if<toolpath::Rapid>(&m)) {
                now.position = r->end;
                now.known = true;
            } else if (const auto* l = std::get_if<toolpath::Line>(&m)) {
                now.position = l->end;
                now.known = true;
            } else if (const auto* a = std::get_if<toolpath::Arc>(&m)) {
                now.position = a->end;
                if (m_post.arcs.mode != ArcMode::none) // a guess: it may still become lines
                    set_plane(static_cast<int>(a->plane));
            } else if (const auto* s = std::get_if<toolpath::Spline>(&m)) {
                now.position = s->end;
                if (m_post.splines.mode == SplineMode::g5)
                    set_plane(0);
            } else if (const auto* f = std::get_if<toolpath::FeedRate>(&m)) {
                now.feed = f->mm_per_min;
                now.has_feed = true;
            } else if (std::holds_alternative<toolpath::ToolChange>(m)) {
                set_plane(-1);
            }
        }
    }
    record_up_to({m_program.operations.size(), 0});
}

const Piece* PiecesAhead::take(MoveIndex at, const Emitter::Modal& state)
{
    if (m_next >= m_pieces.size() || m_pieces[m_next].begin != at)
        return nullptr;
    if (m_next >= m_written)
        write_batch(m_next, state);
    Piece& piece = m_pieces[m_next++];
    if (!piece.written || !(piece.start == state)) {
        release(piece);
        return nullptr;
    }
    ++m_taken;
    return &piece;
}

void PiecesAhead::release(const Piece& piece)
{
    // Its text's buffer goes to a later piece: freed and allocated again by
    // the threads, a batch's buffers were given back to the system and
    // faulted in anew (2M moves: 0.12 s on two threads against 0.13 s on one).
    Piece& p = m_pieces[static_cast<std::size_t>(&piece - m_pieces.data())];
    p.text.clear();
    m_spare_texts.push_back(std::move(p.text));
    p.text = std::string();
    p.line_ends = std::vector<std::size_t>();
}

void PiecesAhead::write_batch(std::size_t first, const Emitter::Modal& state)
{
    const std::size_t last = std::min(m_pieces.size(), first + batch_pieces);
    const MoveIndex origin = m_pieces[first].begin;
    const auto count = static_cast<std::ptrdiff_t>(last - first);
    for (std::size_t k = first; k < last && !m_spare_texts.empty(); ++k) {
        m_pieces[k].text = std::move(m_spare_texts.back());
        m_spare_texts.pop_back();
    }
    // The first piece from the writer's own state, the others from guesses.
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t k = 0; k < count; ++k)
        write_piece(m_pieces[first + static_cast<std::size_t>(k)], k == 0 ? &state : nullptr,
                    origin, state.plane);
    m_written = last;
}

void PiecesAhead::write_piece(Piece& piece, const Emitter::Modal* exact, MoveIndex origin,
                              int origin_plane) const
{
    if (exact)
        piece.start = *exact;
    else if (!guess_start(piece, origin, origin_plane, piece.start))
        return;
    const std::vector<toolpath::Move>& moves =
        m_program.operations[piece.begin.operation].path.moves;
    piece.text.reserve((piece.end - piece.begin.move) * 24);
    BlockWriter blocks(m_post, BlockWriter::NumbersLater{});
    blocks.start_file(piece.text);
    Emitter emitter(m_post, blocks);
    emitter.resume(piece.start);
    try {
        for (std::size_t i = piece.begin.move; i < piece.end; ++i)
            piece.moved = write_motion(moves[i], emitter, blocks) || piece.moved;
    } catch (...) {
        piece.error = std::current_exception(); // thrown when the writer takes the piece
    }
    piece.finish = emitter.modal();
    piece.lines = blocks.lines();
    piece.line_ends = blocks.take_line_ends();
    piece.written = true;
}

bool PiecesAhead::guess_start(const Piece& piece, MoveIndex origin, int origin_plane,
                              Emitter::Modal& start) const
{
    std::string scratch;
    BlockWriter blocks(m_post, BlockWriter::NumbersLater{});
    blocks.start_file(scratch);
    Emitter emitter(m_post, blocks);
    try {
        const Known& known = piece.at_window;
        emitter.place(known.position, known.known);
        Emitter::Modal seed = emitter.modal();
        // Unless an arc or a tool change came after the origin, the plane there is the writer's.
        seed.plane = known.has_plane_set && known.plane_set >= origin ? known.plane : origin_plane;
        emitter.resume(seed);
        if (known.has_feed)
            emitter.set_feed(known.feed);
        for (MoveIndex i = piece.window; i < piece.begin;) {
            if (i.move >= m_program.operations[i.operation].path.moves.size()) {
                i = {i.operation + 1, 0};
                continue;
            }
            if (changes_state(at(i)))
                write_motion(at(i), emitter, blocks);
            ++i.move;
        }
    } catch (...) {
        return false; // e.g. a line before any feed rate: the writer will say so
    }
    start = emitter.modal();
    return true;
}

} // namespace basso::gcode::detail

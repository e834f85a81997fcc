#pragma once
/// BlockWriter: the last stage of the emitter, the only place that writes
/// lines: line numbers, word separators, number formats, comment syntax,
/// end of line and the line-length limit (internal to basso::gcode).
#include "basso/gcode/post.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace basso::gcode::detail {

class BlockWriter {
public:
    explicit BlockWriter(const Post& post);
    /// A writer for a piece written ahead of its place, whose line numbers
    /// are not known yet: if the post numbers lines, it numbers none and
    /// leaves their length check to append_piece.
    struct NumbersLater {};
    BlockWriter(const Post& post, NumbersLater);

    /// Writes from now on to the end of `out` (a new file: numbering restarts).
    void start_file(std::string& out);

    /// Starts a block (writes its line number, if the post numbers lines).
    void begin();
    /// A G/M code or other literal word ("G1", "M3").
    void code(std::string_view text);
    /// Letter + q * 10^-decimals in the letter's format.
    void word(char letter, std::int64_t q, int decimals);
    /// Ends the block. Throws JobError if it exceeds max_line_length.
    void end();

    /// A whole comment line (dropped if the post has comments disabled);
    /// cleaned of forbidden characters and cut to fit the length limits.
    void comment_line(std::string_view text);
    /// A comment in the post's syntax, without line number or end of line.
    std::string comment_text(std::string_view text) const;
    /// One line of expanded template text; blank lines are skipped.
    void template_line(std::string_view text);

    std::size_t lines() const noexcept { return m_lines; }
    /// A NumbersLater writer's lines: where each one's end of line starts
    /// (empty if the post does not number lines).
    std::vector<std::size_t> take_line_ends() noexcept { return std::move(m_line_ends); }

    /// Appends the `lines` blocks a NumbersLater writer wrote as `text`,
    /// numbering them and checking their length (JobError) where the post
    /// wants that, as if they had been written here.
    void append_piece(std::string_view text, const std::vector<std::size_t>& line_ends,
                      std::size_t lines);

private:
    void check_length() const;
    bool numbered(std::string_view text) const;

    const Post& m_post;
    std::string* m_out = nullptr;
    std::size_t m_line_start = 0;
    bool m_first_word = true;
    long m_next_number = 0;
    std::size_t m_lines = 0;
    bool m_numbers_later = false;         ///< a NumbersLater writer of a numbering post
    std::vector<std::size_t> m_line_ends; ///< its lines, for append_piece
};

} // namespace basso::gcode::detail

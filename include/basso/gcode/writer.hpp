#pragma once
/// write_gcode: a toolpath::Program through a Post to G-code text. The only
/// code in basso that knows G-code text; every dialect difference comes from
/// the Post (ARCHITECTURE.md, "Post-processors are data").
#include "basso/gcode/post.hpp"
#include "basso/toolpath/toolpath.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace basso::gcode {

/// One program file. A post that cannot change tools gets one file per tool.
struct GcodeFile {
    int tool = -1;    ///< one file per tool: the tool it runs; else -1
    std::string text; ///< the whole program, post's end of line
    std::size_t lines = 0;
};

/// How write_gcode shares its work among the threads. The text is the same
/// whatever the options.
struct WriteOptions {
    /// Long runs of motion are cut into pieces of about this many moves,
    /// written in parallel, each from the state it is guessed to start in
    /// and used where the guess was right (0: in order; so too on one
    /// OpenMP thread or inside a parallel region).
    std::size_t piece_moves = 4096;
    /// If set, how many pieces there were and how many were used.
    std::size_t* pieces = nullptr;
    std::size_t* pieces_taken = nullptr;
};

/// Writes `program` in the dialect of `post`: header (with the job's units,
/// stock, tools, origin and estimated time as comments), each operation's
/// moves, footer. Coordinates are rounded to the post's decimals only here;
/// moves shorter than that are dropped; arcs are split to the post's
/// max_sweep_deg, their centres re-fitted after rounding (within
/// arcs.tolerance_mm) or linearized; splines become G5 or lines.
/// Throws InputError("toolpath", ...) for an invalid program (a feed move
/// before any feed rate, an arc before the first straight move, a ToolChange
/// naming a tool not in program.tools, a negative dwell), NumericalError for
/// a non-finite coordinate, JobError for a line longer than the post allows.
std::vector<GcodeFile> write_gcode(const toolpath::Program& program, const Post& post,
                                   const WriteOptions& options = {});

/// Where each file goes when the user asked for `requested`: the path itself
/// for a single file, else "<stem>_T<tool><extension>" next to it.
std::vector<std::filesystem::path> gcode_file_paths(const std::filesystem::path& requested,
                                                    const std::vector<GcodeFile>& files);

/// A machining time as the header writes it ("1 h 2 min 5 s", "42 s"),
/// rounded to whole seconds; "unknown" for a negative or non-finite time.
std::string format_duration(double seconds);

} // namespace basso::gcode

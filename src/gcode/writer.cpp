// The program-level stage: files, templates, header comments and state
// changes (tool, spindle, coolant); motion goes to the Emitter.
#include "basso/gcode/writer.hpp"

#include "block_writer.hpp"
#include "emitter.hpp"
#include "pieces_ahead.hpp"
#include "template.hpp"

#include "basso/core/error.hpp"
#include "basso/core/units.hpp"
#include "basso/gcode/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace basso::gcode {

using namespace toolpath;

namespace {

/// A plain number for comments: up to 3 decimals, no trailing zeros.
std::string plain(double value)
{
    std::string out;
    append_number(out, value, 3, NumberFormat{});
    return out;
}

class ProgramWriter {
public:
    ProgramWriter(const Program& program, const Post& post, const WriteOptions& options)
        : m_program(program), m_post(post), m_blocks(post), m_emitter(post, m_blocks),
          m_ahead(program, post, options.piece_moves)
    {
    }

    std::vector<GcodeFile> run();
    const detail::PiecesAhead& ahead() const noexcept { return m_ahead; }

private:
    void write_operation(std::size_t index);
    bool take_piece(std::size_t operation, std::size_t& move);
    void begin_file(int tool);
    void end_file();
    void move(const Move& m);
    void tool_change(int number);
    void spindle(const SpindleChange& change);
    void coolant(Coolant coolant);
    /// Writes template `name` (named in errors: "... (from its header template)").
    void emit_template(const std::string& name, const std::string& text);
    std::string value(std::string_view name) const;
    std::string header_comments() const;
    std::string tool_comment() const;
    std::string number(char letter, double mm_value) const;
    const Tool* find_tool(int number) const;

    const Program& m_program;
    const Post& m_post;
    std::vector<GcodeFile> m_files;
    std::string m_text; ///< the file being written
    detail::BlockWriter m_blocks;
    detail::Emitter m_emitter;
    detail::PiecesAhead m_ahead;
    int m_tool = -1;
    int m_file_tool = -1;
    SpindleChange m_spindle{SpindleDirection::off, 0.0};
    Coolant m_coolant = Coolant::off;
    const Operation* m_operation = nullptr;
    double m_rpm = 0.0;   ///< for {rpm}
    bool m_moved = false; ///< the current file has motion
};

const Tool* ProgramWriter::find_tool(int number) const
{
    for (const Tool& t : m_program.tools)
        if (t.number == number)
            return &t;
    return nullptr;
}

std::string ProgramWriter::number(char letter, double mm_value) const
{
    const NumberFormat& f = m_post.word(letter);
    const double factor = m_post.units == OutputUnits::inch ? 1.0 / mm_per_inch : 1.0;
    std::string out;
    append_number(out, mm_value * factor, f.decimals(m_post.units), f);
    return out;
}

std::string ProgramWriter::tool_comment() const
{
    const Tool* t = find_tool(m_tool);
    if (!t)
        return "";
    return m_blocks.comment_text("T" + std::to_string(t->number) + " " + t->description + " D" +
                                 plain(t->diameter_mm) + " mm");
}

std::string ProgramWriter::header_comments() const
{
    if (!m_post.comments.enabled)
        return "";
    const Stock& s = m_program.stock;
    const bool inch = m_post.units == OutputUnits::inch;
    const double f = inch ? 1.0 / mm_per_inch : 1.0;
    const char* unit = inch ? "inch" : "mm";
    std::vector<std::string> lines = {
        "program: " + m_program.name + " (post " + m_post.name + ")",
        std::string("units: ") + unit,
        "stock: " + plain(s.x_mm * f) + " x " + plain(s.y_mm * f) + " x " + plain(s.z_mm * f) +
            " " + unit,
        "origin: X0 Y0 at stock lower-left, Z0 at stock top",
    };
    for (const Tool& t : m_program.tools)
        if (m_post.tool_changes || t.number == m_tool || m_tool < 0)
            lines.push_back("tool T" + std::to_string(t.number) + ": " + t.description + " D" +
                            plain(t.diameter_mm) + " mm");
    lines.push_back("estimated time: " + format_duration(m_program.estimated_seconds));
    std::string out;
    for (const std::string& line : lines)
        out += m_blocks.comment_text(line) + "\n";
    return out;
}

std::string ProgramWriter::value(std::string_view name) const
{
    const Tool* tool = find_tool(m_tool);
    if (name == "program_name")
        return m_program.name;
    if (name == "program_number")
        return std::to_string(m_post.program_number);
    if (name == "units_word")
        return m_post.units == OutputUnits::inch ? m_post.inch_word : m_post.mm_word;
    if (name == "units")
        return m_post.units == OutputUnits::inch ? "inch" : "mm";
    if (name == "blending") {
        if (!m_post.blending.enabled)
            return "";
        return m_post.blending.word + m_post.separator + m_post.blending.letter +
               number(m_post.blending.letter.empty() ? 'P' : m_post.blending.letter[0],
                      m_post.blending.tolerance_mm);
    }
    if (name == "stock_x")
        return number('X', m_program.stock.x_mm);
    if (name == "stock_y")
        return number('Y', m_program.stock.y_mm);
    if (name == "stock_z")
        return number('Z', m_program.stock.z_mm);
    if (name == "safe_z")
        return number('Z', m_program.safe_z_mm);
    if (name == "estimated_time")
        return format_duration(m_program.estimated_seconds);
    if (name == "tool")
        return std::to_string(m_tool < 0 ? 0 : m_tool);
    if (name == "tool_description")
        return tool ? tool->description : "";
    if (name == "tool_diameter")
        return tool ? number('X', tool->diameter_mm) : "";
    if (name == "tool_comment")
        return tool_comment();
    if (name == "header_comments")
        return header_comments();
    if (name == "program_end")
        return m_post.program_end;
    if (name == "spindle_off" || name == "coolant_off") {
        const std::string& text =
            name == "spindle_off" ? m_post.templates.spindle_off : m_post.templates.coolant_off;
        return detail::expand_template(text, [this](std::string_view n) { return value(n); });
    }
    if (name == "rpm") {
        const NumberFormat& f = m_post.word('S');
        std::string out;
        append_number(out, m_rpm * f.scale, f.decimals(m_post.units), f);
        return out;
    }
    if (name == "operation")
        return m_operation ? m_operation->name : "";
    if (name == "operation_comment")
        return m_operation ? m_blocks.comment_text("operation: " + m_operation->name) : "";
    return ""; // placeholders were checked when the post was loaded
}

void ProgramWriter::emit_template(const std::string& name, const std::string& text)
{
    const std::string expanded =
        detail::expand_template(text, [this](std::string_view n) { return value(n); });
    std::size_t start = 0;
    try {
        while (start <= expanded.size()) {
            std::size_t end = expanded.find('\n', start);
            if (end == std::string::npos)
                end = expanded.size();
            m_blocks.template_line(std::string_view(expanded).substr(start, end - start));
            start = end + 1;
        }
    } catch (const JobError& e) { // e.g. a line longer than the post allows
        throw JobError(std::string(e.what()) + " (from its " + name + " template)");
    }
}

void ProgramWriter::begin_file(int tool)
{
    m_text.clear();
    // Growing a large string by doubling costs more than writing it: reserve
    // about what a typical block takes per move (capped: the guess may be per
    // file of several).
    std::size_t moves = 0;
    for (const Operation& op : m_program.operations)
        moves += op.path.size();
    m_text.reserve(std::min<std::size_t>(moves * 24 + 4096, std::size_t(1) << 30));
    m_blocks.start_file(m_text);
    m_emitter.reset_modal();
    m_tool = tool;
    m_file_tool = tool;
    m_moved = false;
    emit_template("header", m_post.templates.header);
}

void ProgramWriter::end_file()
{
    emit_template("footer", m_post.templates.footer);
    m_files.push_back({m_file_tool, std::move(m_text), m_blocks.lines()});
    m_text = std::string();
}

void ProgramWriter::tool_change(int number)
{
    if (!find_tool(number))
        throw InputError("toolpath", "tool change",
                         "T" + std::to_string(number) + " is not in the program's tools");
    if (!m_post.tool_changes) {
        if (number == m_tool && !m_moved)
            return;
        // One file per tool: the new file restores what carries over.
        end_file();
        const Coolant coolant = m_coolant;
        begin_file(number);
        m_coolant = Coolant::off;
        m_spindle = {SpindleDirection::off, 0.0};
        if (coolant != Coolant::off)
            this->coolant(coolant);
        return;
    }
    m_tool = number;
    emit_template("tool_change", m_post.templates.tool_change);
    m_spindle = {SpindleDirection::off, 0.0};
    m_emitter.reset_modal(); // the change may have moved the machine
}

void ProgramWriter::spindle(const SpindleChange& change)
{
    if (change.direction != SpindleDirection::off &&
        !(change.rpm > 0.0 && std::isfinite(change.rpm)))
        throw InputError("toolpath", "spindle", "speed must be a finite number > 0 rev/min");
    if (change.direction == m_spindle.direction && change.rpm == m_spindle.rpm)
        return;
    m_spindle = change;
    m_rpm = change.rpm;
    switch (change.direction) {
    case SpindleDirection::clockwise:
        emit_template("spindle_cw", m_post.templates.spindle_cw);
        break;
    case SpindleDirection::counterclockwise:
        emit_template("spindle_ccw", m_post.templates.spindle_ccw);
        break;
    case SpindleDirection::off:
        emit_template("spindle_off", m_post.templates.spindle_off);
        break;
    }
}

void ProgramWriter::coolant(Coolant coolant)
{
    if (coolant == m_coolant)
        return;
    m_coolant = coolant;
    const Templates& t = m_post.templates;
    emit_template("coolant", coolant == Coolant::flood  ? t.coolant_flood
                             : coolant == Coolant::mist ? t.coolant_mist
                                                        : t.coolant_off);
}

void ProgramWriter::move(const Move& m)
{
    if (detail::is_motion(m)) {
        m_moved = detail::write_motion(m, m_emitter, m_blocks) || m_moved;
        return;
    }
    std::visit(
        [this](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, toolpath::ToolChange>)
                tool_change(v.number);
            else if constexpr (std::is_same_v<T, toolpath::SpindleChange>)
                spindle(v);
            else if constexpr (std::is_same_v<T, toolpath::CoolantChange>)
                coolant(v.coolant);
        },
        m);
}

/// The piece written ahead that begins at `move`, if it was written from the
/// state the writer is in: its text is the moves' text, and `move` goes past it.
bool ProgramWriter::take_piece(std::size_t operation, std::size_t& move)
{
    const detail::Piece* piece = m_ahead.take({operation, move}, m_emitter.modal());
    if (!piece)
        return false;
    m_blocks.append_piece(piece->text, piece->line_ends, piece->lines);
    if (piece->error)
        std::rethrow_exception(piece->error);
    m_emitter.resume(piece->finish);
    m_moved = m_moved || piece->moved;
    move = piece->end;
    m_ahead.release(*piece);
    return true;
}

int first_tool(const Program& program)
{
    for (const Operation& op : program.operations)
        for (const Move& m : op.path.moves)
            if (const auto* t = std::get_if<ToolChange>(&m))
                return t->number;
    return -1;
}

void ProgramWriter::write_operation(std::size_t index)
{
    const Operation& op = m_program.operations[index];
    m_operation = &op;
    // Without tool changes a leading ToolChange starts a new file: the
    // operation's start belongs in that file.
    bool started = m_post.tool_changes;
    if (started)
        emit_template("operation_start", m_post.templates.operation_start);
    const std::vector<Move>& moves = op.path.moves;
    for (std::size_t i = 0; i < moves.size();) {
        if (!started && !std::holds_alternative<ToolChange>(moves[i])) {
            emit_template("operation_start", m_post.templates.operation_start);
            started = true;
        }
        if (!take_piece(index, i))
            move(moves[i++]);
    }
    if (!started)
        emit_template("operation_start", m_post.templates.operation_start);
    emit_template("operation_end", m_post.templates.operation_end);
}

std::vector<GcodeFile> ProgramWriter::run()
{
    const int first = first_tool(m_program);
    begin_file(m_post.tool_changes ? -1 : first);
    if (m_post.tool_changes)
        m_tool = first; // for the header's {tool}; the ToolChange itself is written in place
    for (std::size_t k = 0; k < m_program.operations.size(); ++k)
        write_operation(k);
    end_file();
    return std::move(m_files);
}

} // namespace

std::vector<GcodeFile> write_gcode(const Program& program, const Post& post,
                                   const WriteOptions& options)
{
    ProgramWriter writer(program, post, options);
    std::vector<GcodeFile> files = writer.run();
    if (options.pieces)
        *options.pieces = writer.ahead().pieces();
    if (options.pieces_taken)
        *options.pieces_taken = writer.ahead().taken();
    return files;
}

std::vector<std::filesystem::path> gcode_file_paths(const std::filesystem::path& requested,
                                                    const std::vector<GcodeFile>& files)
{
    if (files.size() == 1)
        return {requested};
    std::vector<std::filesystem::path> paths;
    for (const GcodeFile& f : files)
        paths.push_back(requested.parent_path() /
                        (requested.stem().string() + "_T" + std::to_string(f.tool) +
                         requested.extension().string()));
    return paths;
}

std::string format_duration(double seconds)
{
    if (!(seconds >= 0.0) || !std::isfinite(seconds))
        return "unknown";
    const long total = std::lround(seconds);
    const long h = total / 3600, m = total / 60 % 60, s = total % 60;
    std::string out;
    if (h > 0)
        out += std::to_string(h) + " h ";
    if (h > 0 || m > 0)
        out += std::to_string(m) + " min ";
    return out + std::to_string(s) + " s";
}

} // namespace basso::gcode

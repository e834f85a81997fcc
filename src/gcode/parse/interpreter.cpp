#include "interpreter.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <filesystem>

namespace basso::gcode::detail {

namespace {

char upper(char c)
{
    return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
}

bool starts_with_code(std::string_view text, std::size_t pos, std::string_view code)
{
    if (text.substr(pos, code.size()) != code)
        return false;
    const std::size_t after = pos + code.size();
    return after >= text.size() ||
           !((text[after] >= '0' && text[after] <= '9') || text[after] == '.');
}

} // namespace

Interpreter::Interpreter(std::string_view text, const std::string& source,
                         const InterpOptions& options)
    : m_machine(source), m_options(options), m_numbered(max_parameter, 0.0)
{
    const std::filesystem::path folder = std::filesystem::path(source).parent_path();
    m_folder = folder.empty() ? "." : folder.string();
    auto file = std::make_unique<SourceFile>();
    file->name = source;
    file->text = text;
    file->scan();
    m_at.file = m_current_file = file.get();
    m_files.push_back(std::move(file));
    m_frames.emplace_back();
    m_numbered[5220] = 1.0; // the G54 system is the current one
    for (const auto& [index, value] : m_options.parameters)
        if (index < 1 || index >= max_parameter)
            throw InputError(source, "parameter #" + std::to_string(index) +
                                         " given by the controller is out of range (1-5601)");
    m_machine.attach(m_numbered, m_options);
    m_machine.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
}

void Interpreter::fail(const std::string& problem) const
{
    throw InputError(m_current_file->name, line_label(m_current.line), problem);
}

Program Interpreter::run()
{
    while (!m_machine.finished()) {
        const std::string_view text = m_at.file->text;
        if (m_at.pos > text.size()) {
            if (m_frames.size() > 1) { // named at the sub's first line
                const Frame& f = m_frames.back();
                m_current_file = f.body.file;
                m_current.line = f.body.line - 1;
                fail(f.m98 ? "subprogram O" + f.label + " has no M99"
                           : "O-word 'o" + f.label + " sub' without 'endsub'");
            }
            m_machine.end_program(); // the end of the program file
            break;
        }
        const std::size_t newline = text.find('\n', m_at.pos);
        const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
        m_current_file = m_at.file;
        m_current.pos = m_at.pos;
        m_current.next = end + 1;
        m_current.line = m_at.line;
        m_at.pos = end + 1;
        ++m_at.line;
        if (++m_blocks > m_options.max_blocks)
            fail("stopped after " + std::to_string(m_options.max_blocks) +
                 " blocks, the limit on executed blocks (--max-blocks): an endless loop?");
        read_line(text.substr(m_current.pos, end - m_current.pos), m_current);
    }
    return m_machine.take_program();
}

void Interpreter::read_line(std::string_view raw, const OLine& where)
{
    const SourceFile& file = *m_at.file;
    clean_line(raw, m_clean, file.name, where.line);
    if (m_clean.percent) {
        if (m_files.front().get() != &file)
            return; // '%' framing of a subroutine file
        if (!m_started) {
            m_started = m_percent_open = true;
            return;
        }
        if (!m_percent_open)
            fail("'%' inside a program that did not open with a '%' line");
        m_machine.finish(); // the closing '%'
        return;
    }
    if (m_clean.text.empty())
        return;
    m_started = true;
    m_machine.set_line(where.line);
    LineReader reader(m_clean.text, *this, file.name, where.line);
    reader.set_pos(block_start(m_clean.text));
    const char first = reader.peek();
    if (first == 'o') {
        OLine o = where;
        read_oword(m_clean.text, o);
        reader.set_pos(o.rest);
        return run_oword(o, reader);
    }
    if (first == 'm' && starts_with_code(m_clean.text, reader.pos(), "m98"))
        return m98(reader);
    if (first == 'm' && starts_with_code(m_clean.text, reader.pos(), "m99")) {
        if (m_frames.size() == 1) {
            m_machine.end_program(); // the end of a main program (LinuxCNC stops there, as at M2)
            return;
        }
        return end_call(nullptr);
    }
    run_block(reader);
}

void Interpreter::run_block(LineReader& reader)
{
    m_words.clear();
    m_settings.clear();
    m_named_settings.clear();
    const std::string_view text = reader.text();
    while (!reader.at_end()) {
        const char c = reader.peek();
        if (c == '#') {
            reader.set_pos(reader.pos() + 1);
            std::string name;
            int index = 0;
            if (reader.peek() == '<')
                name = reader.name();
            else
                index = reader.parameter_index();
            if (!reader.accept("="))
                reader.fail("parameter setting without '='");
            const double value = reader.real_value('#');
            if (name.empty())
                m_settings.emplace_back(index, value);
            else
                m_named_settings.emplace_back(std::move(name), value);
            continue;
        }
        if ((c < 'a' || c > 'z') && c != '@' && c != '^') {
            const std::string shown =
                c >= 0x20 && c < 0x7f ? std::string("'") + c + "'" : std::string("a control byte");
            reader.fail("unexpected character " + shown);
        }
        reader.set_pos(reader.pos() + 1);
        const std::size_t start = reader.pos();
        Word word;
        word.letter = upper(c);
        word.value = reader.real_value(c);
        if (word.letter == 'N')
            continue; // a line number, also where LinuxCNC would not have one
        word.text.reserve(1 + reader.pos() - start);
        word.text += word.letter;
        for (std::size_t i = start; i < reader.pos(); ++i)
            word.text += upper(text[i]);
        m_words.push_back(std::move(word));
    }
    set_parameters();
    if (!m_words.empty())
        m_machine.execute(m_words, m_current.line);
}

// LinuxCNC sets a line's parameters after reading the whole line, before
// executing its words: #1=1 #2=[#1+1] sets #2 from the old #1.
void Interpreter::set_parameters()
{
    for (const auto& [index, value] : m_settings)
        m_numbered[static_cast<std::size_t>(index)] = value;
    for (auto& [name, value] : m_named_settings) {
        if (name[0] == '_') {
            if (!m_globals.count(name) && exists(name))
                fail("#<" + name + "> is read-only");
            m_globals[name] = value;
        } else {
            m_frames.back().locals[name] = value;
        }
    }
}

double Interpreter::numbered(int index)
{
    if (index >= 5420 && index <= 5428 && m_machine.compensation_on())
        fail("cannot read the current position (#5420-#5428) with cutter radius compensation on");
    switch (index) {
    case 5400:
        return m_machine.tool();
    case 5401:
        return m_machine.tool_offset().x;
    case 5402:
        return m_machine.tool_offset().y;
    case 5403:
        return m_machine.tool_offset().z;
    case 5210:
        return m_machine.g92_on() ? 1.0 : 0.0;
    case 5211:
        return m_machine.g92_offset().x;
    case 5212:
        return m_machine.g92_offset().y;
    case 5213:
        return m_machine.g92_offset().z;
    case 5420:
        return m_machine.units_position().x;
    case 5421:
        return m_machine.units_position().y;
    case 5422:
        return m_machine.units_position().z;
    default:
        if (index > 5422 && index <= 5428)
            return 0.0; // A B C U V W do not move
        return m_numbered[static_cast<std::size_t>(index)];
    }
}

namespace {

/// LinuxCNC's read-only globals that programs read, or -1e300 if `name` is not one.
double system_parameter(const Machine& m, std::string_view name)
{
    const double scale = m.inches() ? 1.0 / 25.4 : 1.0;
    const int plane = m.plane() == Plane::xy ? 170 : m.plane() == Plane::zx ? 180 : 190;
    const std::pair<std::string_view, double> table[] = {
        {"_x", m.units_position().x},
        {"_y", m.units_position().y},
        {"_z", m.units_position().z},
        {"_metric", m.inches() ? 0.0 : 1.0},
        {"_imperial", m.inches() ? 1.0 : 0.0},
        {"_absolute", m.incremental() ? 0.0 : 1.0},
        {"_incremental", m.incremental() ? 1.0 : 0.0},
        {"_feed", m.feed() * scale},
        {"_rpm", m.rpm()},
        {"_current_tool", static_cast<double>(m.tool())},
        {"_selected_tool", static_cast<double>(m.next_tool())},
        {"_plane", plane},
        {"_motion_mode", m.motion_mode() < 0 ? 800.0 : m.motion_mode()},
        {"_coord_system", m.coordinate_system() <= 6 ? 530.0 + 10.0 * m.coordinate_system()
                                                     : 583.0 + m.coordinate_system()},
        {"_a", 0.0},
        {"_b", 0.0},
        {"_c", 0.0}};
    for (const auto& [key, value] : table)
        if (key == name)
            return value;
    return -1e300;
}

} // namespace

double Interpreter::named(std::string_view name)
{
    if (name[0] == '_') {
        if (const auto it = m_globals.find(name); it != m_globals.end())
            return it->second;
        if (name == "_value" || name == "_value_returned")
            return 0.0;
        const double v = system_parameter(m_machine, name);
        if (v != -1e300)
            return v;
    } else if (const auto it = m_frames.back().locals.find(name);
               it != m_frames.back().locals.end()) {
        return it->second;
    }
    fail("unknown parameter #<" + std::string(name) + "> read before it was set");
}

bool Interpreter::exists(std::string_view name)
{
    if (name[0] != '_')
        return m_frames.back().locals.count(name) > 0;
    return m_globals.count(name) > 0 || name == "_value" || name == "_value_returned" ||
           system_parameter(m_machine, name) != -1e300;
}

} // namespace basso::gcode::detail

namespace basso::gcode {

Program interpret(std::string_view text, const std::string& source, const InterpOptions& options)
{
    return detail::Interpreter(text, source, options).run();
}

} // namespace basso::gcode

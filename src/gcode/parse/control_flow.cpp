// O-word control flow: subroutines, branches and loops, by jumping to the
// O-word lines the file's scan found (source_file.hpp).
#include "interpreter.hpp"

#include "basso/core/error.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace basso::gcode::detail {

namespace {

/// LinuxCNC allows this many nested calls (INTERP_SUB_ROUTINE_LEVELS).
constexpr std::size_t max_call_depth = 10;

std::string shown(const std::string& label)
{
    const bool number = label.find_first_not_of("0123456789") == std::string::npos;
    return number ? "o" + label : "o<" + label + ">";
}

const char* command(OKind kind)
{
    static const char* const names[] = {
        "",         "sub", "endsub", "call", "return", "do",    "while",    "repeat", "endrepeat",
        "endwhile", "if",  "elseif", "else", "endif",  "break", "continue", "?",      "?"};
    return names[static_cast<int>(kind)];
}

std::string quoted(const OLine& o)
{
    // Appended piece by piece: GCC 12's -Wrestrict misfires on "'" + string.
    std::string s(1, '\'');
    s += shown(o.label);
    s += ' ';
    s += command(o.kind);
    s += '\'';
    return s;
}

} // namespace

void Interpreter::run_oword(const OLine& o, LineReader& reader)
{
    switch (o.kind) {
    case OKind::bare:
        break; // a program number (O1000), or an M98 subprogram's first line
    case OKind::dynamic:
        fail("O-word labels must be a number or a <name>");
    case OKind::unknown:
        fail("unknown O-word command in '" + std::string(reader.text()) + "'");
    case OKind::sub:
        // A definition met in the flow of the program: run past it.
        jump(find_after(o, {OKind::endsub}, "endsub"), false);
        break;
    case OKind::endsub:
    case OKind::return_:
        if (m_frames.size() == 1)
            fail(quoted(o) + " outside a subroutine");
        return end_call(&reader);
    case OKind::call:
        return call(o, reader);
    case OKind::if_:
    case OKind::elseif:
    case OKind::else_:
    case OKind::endif:
        return branch(o, reader);
    case OKind::break_:
    case OKind::continue_:
        leave_loop(o);
        break;
    default:
        return loop(o, reader);
    }
    if (!reader.at_end())
        fail("unexpected text after " + quoted(o));
}

const OLine& Interpreter::find_after(const OLine& o, std::initializer_list<OKind> kinds,
                                     const char* missing) const
{
    const OLine* found = m_current_file->find(o.next, o.label, kinds);
    if (!found)
        fail("O-word " + quoted(o) + " without '" + missing + "'");
    return *found;
}

void Interpreter::jump(const OLine& target, bool read_it)
{
    m_at.pos = read_it ? target.pos : target.next;
    m_at.line = read_it ? target.line : target.line + 1;
}

Interpreter::Control* Interpreter::top(const OLine& o, OKind kind)
{
    if (m_controls.size() <= m_frames.back().controls)
        return nullptr;
    Control& c = m_controls.back();
    return c.kind == kind && c.label == o.label ? &c : nullptr;
}

namespace {

double condition(LineReader& reader, const std::string& what)
{
    if (reader.peek() != '[')
        reader.fail(what + " needs a condition in [ ]");
    const double v = reader.expression();
    if (!reader.at_end())
        reader.fail("unexpected text after " + what);
    return v;
}

} // namespace

void Interpreter::branch(const OLine& o, LineReader& reader)
{
    const auto next_branch = [&] {
        jump(find_after(o, {OKind::elseif, OKind::else_, OKind::endif}, "endif"), true);
    };
    if (o.kind == OKind::if_) {
        const bool taken = condition(reader, quoted(o)) != 0.0;
        m_controls.push_back({OKind::if_, o.label, {}, 0, taken});
        if (!taken)
            next_branch();
        return;
    }
    Control* c = top(o, OKind::if_);
    if (!c)
        fail(quoted(o) + " without 'if'");
    if (o.kind == OKind::endif) {
        m_controls.pop_back();
    } else if (c->taken) {
        jump(find_after(o, {OKind::endif}, "endif"), true);
        return;
    } else if (o.kind == OKind::else_) {
        c->taken = true;
    } else if (condition(reader, quoted(o)) != 0.0) {
        c->taken = true;
        return;
    } else {
        return next_branch();
    }
    if (!reader.at_end())
        fail("unexpected text after " + quoted(o));
}

void Interpreter::loop(const OLine& o, LineReader& reader)
{
    const Cursor body{m_current_file, o.next, o.line + 1};
    switch (o.kind) {
    case OKind::do_:
        m_controls.push_back({OKind::do_, o.label, body, 0, false});
        break;
    case OKind::while_:
        if (Control* d = top(o, OKind::do_)) { // the end of a do loop
            if (condition(reader, quoted(o)) != 0.0)
                m_at = d->start;
            else
                m_controls.pop_back();
            return;
        }
        if (condition(reader, quoted(o)) != 0.0)
            m_controls.push_back({OKind::while_, o.label, {m_current_file, o.pos, o.line}, 0, 0});
        else
            jump(find_after(o, {OKind::endwhile}, "endwhile"), false);
        return;
    case OKind::repeat: {
        const double n = condition(reader, quoted(o));
        const double count = std::floor(n + 0.5);
        if (count > 0.0)
            m_controls.push_back(
                {OKind::repeat, o.label, body, static_cast<int>(std::min(count, 2.0e9)), 0});
        else
            jump(find_after(o, {OKind::endrepeat}, "endrepeat"), false);
        return;
    }
    case OKind::endwhile:
    case OKind::endrepeat: {
        const OKind start = o.kind == OKind::endwhile ? OKind::while_ : OKind::repeat;
        Control* c = top(o, start);
        if (!c)
            fail(quoted(o) + " without '" + command(start) + "'");
        if (start == OKind::while_) {
            m_at = c->start; // read the while line again
            m_controls.pop_back();
        } else if (--c->count > 0) {
            m_at = c->start;
        } else {
            m_controls.pop_back();
        }
        break;
    }
    default:
        break;
    }
    if (!reader.at_end())
        fail("unexpected text after " + quoted(o));
}

// break and continue: LinuxCNC allows them in while and do loops only.
void Interpreter::leave_loop(const OLine& o)
{
    std::size_t i = m_controls.size();
    const std::size_t base = m_frames.back().controls;
    while (i > base &&
           !((m_controls[i - 1].kind == OKind::while_ || m_controls[i - 1].kind == OKind::do_) &&
             m_controls[i - 1].label == o.label))
        --i;
    if (i == base)
        fail(quoted(o) + " outside a while or do loop " + shown(o.label));
    const Control loop = m_controls[i - 1];
    if (o.kind == OKind::break_) {
        m_controls.resize(i - 1);
        if (loop.kind == OKind::while_)
            jump(find_after(o, {OKind::endwhile}, "endwhile"), false);
        else
            jump(find_after(o, {OKind::while_}, "while"), false);
    } else if (loop.kind == OKind::while_) {
        m_controls.resize(i - 1);
        m_at = loop.start;
    } else {
        m_controls.resize(i);
        jump(find_after(o, {OKind::while_}, "while"), true);
    }
}

void Interpreter::call(const OLine& o, LineReader& reader)
{
    std::array<double, 30> args{};
    std::size_t count = 0;
    while (reader.peek() == '[') {
        if (count == args.size())
            fail(quoted(o) + " with more than 30 arguments");
        args[count++] = reader.expression();
    }
    if (!reader.at_end())
        fail("unexpected text after " + quoted(o) + " (arguments are written [value])");
    const auto [file, sub] = find_sub(o.label);
    Frame frame;
    frame.label = o.label;
    frame.back = m_at;
    frame.controls = m_controls.size();
    for (std::size_t i = 0; i < args.size(); ++i) {
        frame.saved[i] = m_numbered[i + 1];
        m_numbered[i + 1] = args[i];
    }
    push_frame(std::move(frame), file, *sub);
}

void Interpreter::push_frame(Frame frame, const SourceFile* file, const OLine& body)
{
    if (m_frames.size() > max_call_depth)
        fail("subroutine calls nested more than " + std::to_string(max_call_depth) + " deep");
    frame.body = {file, body.next, body.line + 1};
    m_at = frame.body;
    m_frames.push_back(std::move(frame));
    m_machine.set_source(file->name);
}

void Interpreter::end_call(LineReader* value)
{
    if (value) {
        const bool given = value->peek() == '[';
        m_globals["_value"] = given ? value->expression() : 0.0;
        m_globals["_value_returned"] = given ? 1.0 : 0.0;
        if (!value->at_end())
            fail("unexpected text after the return value");
    }
    Frame& f = m_frames.back();
    m_controls.resize(f.controls);
    if (f.m98 && f.repeats > 0) {
        --f.repeats;
        m_at = f.body;
        return;
    }
    if (!f.m98)
        for (std::size_t i = 0; i < f.saved.size(); ++i)
            m_numbered[i + 1] = f.saved[i];
    m_at = f.back;
    m_frames.pop_back();
    m_machine.set_source(m_at.file->name);
}

void Interpreter::m98(LineReader& reader)
{
    reader.set_pos(reader.pos() + 3);
    int p = -1, l = 1;
    while (!reader.at_end()) {
        const char c = reader.peek();
        if (c != 'p' && c != 'l')
            fail("M98 takes P (the O number) and L (repeats) only");
        reader.set_pos(reader.pos() + 1);
        (c == 'p' ? p : l) = reader.integer_value(c);
    }
    if (p < 0)
        fail("M98 with no P word (the subprogram's O number)");
    if (l < 0)
        fail("M98 L (repeats) must be 0 or more");
    if (l == 0)
        return;
    const std::string label = std::to_string(p);
    const SourceFile* file = m_current_file;
    const OLine* target = file->find(0, label, {OKind::bare});
    if (!target) {
        file = m_files.front().get();
        target = file->find(0, label, {OKind::bare});
    }
    if (!target)
        fail("M98 P" + label + ": no subprogram O" + label + " in the program");
    Frame frame;
    frame.label = label;
    frame.back = m_at;
    frame.controls = m_controls.size();
    frame.m98 = true;
    frame.repeats = l - 1;
    push_frame(std::move(frame), file, *target);
}

std::pair<const SourceFile*, const OLine*> Interpreter::find_sub(const std::string& label)
{
    if (const OLine* s = m_current_file->find(0, label, {OKind::sub}))
        return {m_current_file, s};
    for (const auto& file : m_files)
        if (const OLine* s = file->find(0, label, {OKind::sub}))
            return {file.get(), s};
    const SourceFile* file = load_sub_file(label);
    const OLine* s = file->find(0, label, {OKind::sub});
    if (!s)
        fail(file->name + " does not define '" + shown(label) + " sub'");
    return {file, s};
}

const SourceFile* Interpreter::load_sub_file(const std::string& label)
{
    std::vector<std::string> folders{m_folder};
    folders.insert(folders.end(), m_options.subroutine_path.begin(),
                   m_options.subroutine_path.end());
    for (const std::string& folder : folders) {
        const std::filesystem::path path = std::filesystem::path(folder) / (label + ".ngc");
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error))
            continue;
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        if (in.bad())
            fail("cannot read " + path.string());
        auto file = std::make_unique<SourceFile>();
        file->name = path.string();
        file->owned = text.str();
        file->text = file->owned;
        file->scan();
        m_files.push_back(std::move(file));
        return m_files.back().get();
    }
    fail("subroutine " + shown(label) + " is not defined in the program nor in " + label +
         ".ngc in its folder or the subroutine path");
}

} // namespace basso::gcode::detail

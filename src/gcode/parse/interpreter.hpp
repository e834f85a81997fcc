#pragma once
// Internal to the interpreter: reads lines (from the program and subroutine
// files), sets parameters, runs O-word control flow and hands each block's
// words to the Machine (parser_block.hpp).
#include "basso/gcode/interp.hpp"
#include "line_reader.hpp"
#include "parser_block.hpp"
#include "source_file.hpp"

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace basso::gcode::detail {

class Interpreter final : public ParameterSource {
public:
    Interpreter(std::string_view text, const std::string& source, const InterpOptions& options);
    Program run();

    double numbered(int index) override;
    double named(std::string_view name) override;
    bool exists(std::string_view name) override;

private:
    /// The next line to read: its file, offset and 1-based number.
    struct Cursor {
        const SourceFile* file = nullptr;
        std::size_t pos = 0;
        int line = 1;
    };
    /// An open if or loop.
    struct Control {
        OKind kind = OKind::if_;
        std::string label;
        Cursor start;       ///< the while line (re-read to loop), or the body (do, repeat)
        int count = 0;      ///< repeats left
        bool taken = false; ///< an if: a branch ran
    };
    /// A subroutine call (frame 0 is the program itself).
    struct Frame {
        std::string label;
        Cursor back;              ///< where the caller continues
        Cursor body;              ///< first line of the body (M98 L repeats)
        std::size_t controls = 0; ///< control stack size at the call
        bool m98 = false;         ///< M98 shares #1-#30 with its caller
        int repeats = 0;          ///< M98 L: runs left after this one
        std::array<double, 30> saved{};
        std::map<std::string, double, std::less<>> locals;
    };

    void read_line(std::string_view raw, const OLine& where);
    void run_block(LineReader& reader);
    void set_parameters();
    [[noreturn]] void fail(const std::string& problem) const;

    // control_flow.cpp
    void run_oword(const OLine& o, LineReader& reader);
    void branch(const OLine& o, LineReader& reader);
    void loop(const OLine& o, LineReader& reader);
    void leave_loop(const OLine& o);
    void call(const OLine& o, LineReader& reader);
    void m98(LineReader& reader);
    void end_call(LineReader* value);
    std::pair<const SourceFile*, const OLine*> find_sub(const std::string& label);
    const SourceFile* load_sub_file(const std::string& label);
    const OLine& find_after(const OLine& o, std::initializer_list<OKind> kinds,
                            const char* missing) const;
    void jump(const OLine& target, bool read_it);
    Control* top(const OLine& o, OKind kind);
    void push_frame(Frame frame, const SourceFile* file, const OLine& body);

    Machine m_machine;
    InterpOptions m_options;
    std::string m_folder;
    std::vector<std::unique_ptr<SourceFile>> m_files;
    Cursor m_at;
    const SourceFile* m_current_file = nullptr;
    OLine m_current; // where the line being run is
    std::vector<Control> m_controls;
    std::vector<Frame> m_frames;
    std::vector<double> m_numbered;
    std::map<std::string, double, std::less<>> m_globals;
    std::uint64_t m_blocks = 0;
    bool m_started = false;      // a line with something on it was read
    bool m_percent_open = false; // the program opened with a '%' line

    CleanLine m_clean;
    std::vector<Word> m_words;
    std::vector<std::pair<int, double>> m_settings;
    std::vector<std::pair<std::string, double>> m_named_settings;
};

} // namespace basso::gcode::detail

#pragma once
// Internal to the parser: the modal state machine that executes blocks.
#include "basso/gcode/interp.hpp"
#include "cutter_comp.hpp"
#include "parser_words.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace basso::gcode::detail {

/// One block's words sorted out: value words by letter, G and M codes (G in
/// tenths: G90.1 = 901).
struct Block {
    int line = 0;
    std::array<std::optional<double>, 26> values{};
    std::array<const Word*, 26> words{}; // the value words as written, for messages
    std::vector<int> g_codes;
    std::vector<int> m_codes;
    std::array<bool, 26> used{};
    std::optional<double> radius, theta; // polar @ and ^
    const Word* radius_word = nullptr;
    const Word* theta_word = nullptr;

    bool has(char letter) const { return values[letter - 'A'].has_value(); }
    /// The word as written ("F0"); the letter must be present.
    const std::string& text(char letter) const { return words[letter - 'A']->text; }
    /// The value, and marks the word as used.
    double take(char letter);
    bool has_axis() const
    {
        return has('X') || has('Y') || has('Z') || has('A') || has('B') || has('C') || radius ||
               theta;
    }
    bool has_g(int code) const;
    bool has_m(int code) const;
};

/// Turns (x, y) by `degrees` counter-clockwise, as LinuxCNC's Interp::rotate.
void rotate(double& x, double& y, double degrees);

/// The modal state machine: executes one block's words in RS274/NGC order
/// and appends the canonical motions to its program.
class Machine {
public:
    explicit Machine(const std::string& source) : m_source(&source) {}

    /// The controller's state: numbered parameters (#5161.. in machine
    /// units, kept by the interpreter), tool lengths, units. Call once, before
    /// the first block.
    void attach(std::vector<double>& parameters, const InterpOptions& options);

    void execute(const std::vector<Word>& words, int line_number);
    bool finished() const noexcept { return m_finished; }
    void finish() noexcept { m_finished = true; }
    /// The end of the program where M2 would be (M99 in the main program,
    /// the end of the file): cutter compensation's queued moves go out.
    void end_program();
    void reserve(std::size_t motions) { m_program.motions.reserve(motions); }
    Program take_program() { return std::move(m_program); }
    /// The file that later messages name (a subroutine's file while it runs).
    void set_source(const std::string& source) noexcept { m_source = &source; }
    void set_line(int line) noexcept { m_line = line; }

    // State that parameters (#5400, #5420.., #<_x>, ...) read.
    const Vec3& position() const noexcept { return m_pos; } ///< mm
    /// The position in program units, as LinuxCNC keeps it (#5420 ...).
    const Vec3& units_position() const noexcept { return m_units_pos; }
    /// G92: the offset in program units (#5211-#5213) and whether it applies (#5210).
    const Vec3& g92_offset() const noexcept { return m_g92_saved; }
    int coordinate_system() const noexcept { return m_system; } ///< 1 (G54) .. 9 (G59.3)
    const Vec3& tool_offset() const noexcept { return m_tlo; }  ///< G43's, program units
    bool g92_on() const noexcept { return m_g92_on; }
    bool inches() const noexcept { return m_inches; }
    bool incremental() const noexcept { return m_incremental; }
    Plane plane() const noexcept { return m_plane; }
    int motion_mode() const noexcept { return m_motion; } ///< G code x 10, -1 after G80
    double feed() const noexcept { return m_feed; }       ///< mm/min
    double rpm() const noexcept { return m_rpm; }
    int tool() const noexcept { return m_tool; }
    int next_tool() const noexcept { return m_next_tool; }
    bool spindle_on() const noexcept { return m_spindle == 3 || m_spindle == 4; }
    bool compensation_on() const noexcept { return m_comp.on(); } ///< G41/G42 in effect

private:
    [[noreturn]] void fail(const std::string& problem) const;
    Block collect(const std::vector<Word>& words, int line_number) const;
    void check_g(int code, const std::string& text) const;
    void apply_settings(Block& block);
    void apply_m_codes(Block& block);
    void run_motion(Block& block);
    void check_unused(const Block& block) const;
    void append(const Motion& motion); // out, the position in program units aside

    // parser_comp.cpp: cutter radius compensation (cutter_comp.hpp)
    void cutter_compensation(Block& block, int code);
    double comp_radius(Block& block, int code) const; // program units
    /// Fails with "cannot `what` with cutter radius compensation on" while it is.
    void refuse_with_comp(const char* what) const;
    CompPoint comp_point(const Vec3& u) const;    // program -> compensation plane
    Vec3 program_point(const CompPoint& c) const; // and back
    Vec3 to_machine(const Vec3& u) const;         // program units and system -> mm, checked
    void comp_straight(const Motion& m, bool rapid);
    void comp_arc(Block& block, const Motion& m, const std::string& name);
    void comp_stop(); // M0 M1 M2 M30 M60
    void emit_comp();

    // parser_motion.cpp
    double length(double value) const; // program units -> mm, range-checked
    Vec3 target(Block& block) const;   // X Y Z words in the current distance mode
    Motion base_motion(MotionKind kind) const;
    void push(Motion motion);
    // A move to `u` (program units, current system): pushed, or only the
    // position set when it does not move.
    void move_to(const Motion& motion, const Vec3& u);
    void straight(Block& block, bool rapid);
    void arc(Block& block, bool clockwise);
    int arc_turns(Block& block, const std::string& name) const; // P, 1 without
    void spline(Block& block);
    void dwell(Block& block);
    void machine_retract(Block& block, bool home);
    void set_g92(Block& block, int code);
    void check_rotary(Block& block) const;
    void polar(const Block& block, Vec3& u) const;
    // mm/min in the feed mode; `name` for messages
    double motion_feed(const Motion& m, const Block& block, const std::string& name) const;

    // parser_cycles.cpp
    void canned_cycle(Block& block, int motion, int previous);
    void cycle_move(bool feed, const Vec3& u, const Block& block, int motion);

    // parser_offsets.cpp
    // A point in program coordinates to the machine frame, both in program
    // units, as LinuxCNC's canon maps it: G92 added, the sum turned by the
    // system's XY rotation (G10 L2 R), then G5x and the tool offset added.
    Vec3 machine_units(const Vec3& u) const;
    Vec3 program_units(const Vec3& w) const; // the inverse
    bool rotated() const noexcept { return m_rotation != 0.0; }
    void select_system(int system);
    void set_g10(Block& block);
    void set_tool_entry(Block& block, int l); // parser_tools.cpp: G10 L1 / L10 / L11
    void machine_move(Block& block);
    void home(Block& block, bool g30);
    void store_home(bool g30);
    void tool_length(Block& block, int code);
    double machine_unit() const;               // program units per machine unit
    void check_position(const Vec3& mm) const; // within max_coordinate_mm

    const std::string* m_source;
    Program m_program;
    std::vector<double>* m_params = nullptr;
    const InterpOptions* m_options = nullptr;
    std::vector<ToolTableEntry> m_tools; // the tool table (G10 L1 writes it)
    int m_system = 1;                    // G54 .. G59.3: 1 .. 9
    Vec3 m_g5x;                          // the coordinate system's offset (program units)
    double m_rotation = 0.0;             // its XY rotation, degrees (#5210 + 20 n)
    Vec3 m_tlo;                          // G43's tool length offset (program units)
    double m_tool_length = 0.0;          // mm: the table's length of the tool in the spindle
    int m_feed_mode = 940;         // G93 inverse time, G94 per minute, G95 per revolution (x 10)
    bool m_retract_r_plane = true; // G99 (rs274's start); G98 retracts to the initial level
    bool m_cycle_il_flag = false;  // the cycles' initial level is set
    double m_cycle_il = 0.0;       // that level along the plane's normal (program units)
    double m_cycle_r = 0.0, m_cycle_cc = 0.0, m_cycle_p = 0.0, m_cycle_q = 0.0;
    double m_cycle_i = 0.0, m_cycle_j = 0.0, m_cycle_k = 0.0;
    double m_feed_units = 0.0; // F as written in G93/G95 (program units)
    int m_line = 0;
    bool m_finished = false;

    int m_motion = 0; // G0 until a program says otherwise; -1 after G80
    Plane m_plane = Plane::xy;
    bool m_inches = false;
    bool m_incremental = false;
    bool m_arc_incremental = true;
    double m_feed = 0.0; // mm/min
    double m_rpm = 0.0;
    bool m_rpm_given = false;
    int m_spindle = 5; // 3, 4 or 5
    int m_tool = 0;
    int m_next_tool = 0;
    Vec3 m_pos;
    Vec3 m_units_pos; // the position in program coordinates and units
    Vec3 m_g92;       // the G92 offset that applies (program units)
    Vec3 m_g92_saved; // #5211-#5213: G92.2 keeps them, G92.3 restores them
    bool m_g92_on = false;
    mutable Vec3 m_target_units;           // the last target(), in program units
    mutable bool m_target_pending = false; // push() takes m_target_units
    double m_highest_z = 0.0;
    CutterComp m_comp;
    int m_spindle_tool = -1;     // LinuxCNC's tool in the spindle (M6, M61): -1 none yet
    bool m_spline_chain = false; // the last motion was a G5
    Vec3 m_spline_tangent;       // end minus second control point of that G5
};

} // namespace basso::gcode::detail

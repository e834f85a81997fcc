#pragma once
/// Post: a G-code dialect, read from a TOML file in postprocessors/ (or any
/// path). postprocessors/README.md documents every key; the defaults below are
/// what a key takes when no file in the `inherits` chain sets it.
#include "basso/gcode/machine.hpp"

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace basso::gcode {

enum class OutputUnits { mm, inch };
enum class ArcMode { none, ijk, r };
enum class SplineMode { none, g5 };
enum class DwellUnits { seconds, milliseconds };

/// How one address word (X, F, S, ...) is written.
struct NumberFormat {
    int decimals_mm = 3;               ///< digits after the point for mm output
    int decimals_inch = 4;             ///< ... for inch output
    bool forced_decimal_point = false; ///< "10." rather than "10"
    bool trailing_zeros = false;       ///< "1.500" rather than "1.5"
    bool leading_zero = true;          ///< "0.5" rather than ".5"
    double scale = 1.0;                ///< multiplies the value (after unit conversion)
    bool modal = false;                ///< written only when its text changes
    int decimals(OutputUnits u) const noexcept
    {
        return u == OutputUnits::mm ? decimals_mm : decimals_inch;
    }
};

struct LineNumbers {
    bool enabled = false;
    std::string prefix = "N";
    long start = 10;
    long step = 10;
    long max = 99999;                      ///< wraps to `start` beyond this
    std::vector<std::string> skip = {"%"}; ///< lines starting with these get no number
};

struct Comments {
    bool enabled = true;
    std::string prefix = "(";
    std::string suffix = ")";
    std::string forbidden = "()";           ///< removed unless `substitute` maps them
    std::map<char, std::string> substitute; ///< character -> replacement text
    int max_length = 0;                     ///< of the text inside; 0 = unlimited
    bool uppercase = false;
};

/// Template text with {placeholders}; see template_placeholders().
/// Multi-line; a line that is empty after expansion is not written.
struct Templates {
    std::string header = "{header_comments}\n{units_word} G90 G17\n{blending}";
    std::string footer = "M5\n{coolant_off}\n{program_end}";
    std::string tool_change = "M5\nT{tool} M6";
    std::string spindle_cw = "M3 S{rpm}";
    std::string spindle_ccw = "M4 S{rpm}";
    std::string spindle_off = "M5";
    std::string coolant_flood = "M8";
    std::string coolant_mist = "M7";
    std::string coolant_off = "M9";
    std::string operation_start = "{operation_comment}";
    std::string operation_end;
};

/// The G words of motions and planes.
struct Codes {
    std::string rapid = "G0";
    std::string line = "G1";
    std::string arc_cw = "G2";
    std::string arc_ccw = "G3";
    std::string spline = "G5";
    std::string plane_xy = "G17";
    std::string plane_xz = "G18";
    std::string plane_yz = "G19";
    std::string dwell = "G4";
};

struct Arcs {
    ArcMode mode = ArcMode::ijk;
    bool plane_xy = true;
    bool plane_xz = true;
    bool plane_yz = true;
    bool helical = true;
    double max_sweep_deg = 180.0;          ///< longer arcs are split into equal pieces
    double min_radius_mm = 0.05;           ///< smaller arcs are written as lines
    double max_radius_mm = 10000.0;        ///< larger arcs are linearized
    double tolerance_mm = 0.002;           ///< |end radius - start radius| after rounding
    double linearize_tolerance_mm = 0.002; ///< chord error when written as lines
};

struct Splines {
    SplineMode mode = SplineMode::none;
    double linearize_tolerance_mm = 0.002;
};

struct Blending {
    bool enabled = false;
    std::string word = "G64";
    std::string letter = "P";
    double tolerance_mm = 0.01;
};

struct Dwell {
    std::string letter = "P";
    DwellUnits units = DwellUnits::seconds;
    int decimals = 3;
};

/// A resolved post-processor (every `inherits` merged in).
struct Post {
    std::string name;
    std::string description;
    std::string extension = "nc";
    std::string end_of_line = "\n";
    std::filesystem::path source;      ///< the file it was loaded from
    std::vector<std::string> inherits; ///< chain of parents, nearest first

    OutputUnits units = OutputUnits::mm;
    std::string mm_word = "G21";
    std::string inch_word = "G20";
    std::string separator = " ";        ///< between words of a block
    std::array<NumberFormat, 26> words; ///< indexed by letter - 'A'
    bool modal_motion = true;           ///< G0/G1/G2/G3/G5 only when changed
    bool modal_plane = true;            ///< G17/G18/G19 only when changed
    LineNumbers line_numbers;
    Comments comments;
    Templates templates;
    Codes codes;
    Arcs arcs;
    Splines splines;
    Blending blending;
    Dwell dwell;
    MachineLimits machine; ///< [machine]: for the time estimate only (machine.hpp)
    std::string program_end = "M30";
    int program_number = 1;
    int max_line_length = 0;  ///< 0 = unlimited
    bool tool_changes = true; ///< false: one file per tool

    Post();
    const NumberFormat& word(char letter) const noexcept { return words[letter - 'A']; }
    NumberFormat& word(char letter) noexcept { return words[letter - 'A']; }
};

/// Loads `name_or_path`: a path (contains '/' or ends in ".toml") or the name
/// of a post in one of `search_dirs` (NAME.toml). `inherits = "X"` names a
/// post in the same folder as the file, then in `search_dirs`, or a path
/// relative to the file. Throws InputError(file, key, problem) for a missing
/// file, bad TOML, an unknown key, a wrong type or value, an unknown
/// placeholder or a cyclic `inherits`; InputError("post", ...) for a name no
/// folder has.
Post load_post(const std::string& name_or_path,
               const std::vector<std::filesystem::path>& search_dirs);

/// Loads a post from TOML text; `source` names it in errors and is the folder
/// base for a relative `inherits`. Throws as load_post.
Post parse_post(const std::string& toml_text, const std::filesystem::path& source,
                const std::vector<std::filesystem::path>& search_dirs);

/// One line of `basso posts`.
struct PostSummary {
    std::string name;
    std::string extension;
    std::string description;
    std::filesystem::path path;
};
/// Every *.toml in `dir`, sorted by name, each loaded (so a broken shipped
/// post throws InputError rather than being listed).
std::vector<PostSummary> list_posts(const std::filesystem::path& dir,
                                    const std::vector<std::filesystem::path>& search_dirs);

/// The placeholders each template accepts, e.g. for "tool_change":
/// {"tool", "tool_description", "tool_diameter", "tool_comment", "safe_z", ...}.
const std::vector<std::string>& template_placeholders(const std::string& template_name);

/// The resolved post as TOML text (every key, defaults included), for
/// `basso posts --show`.
std::string describe_post(const Post& post);

/// The coarsest step (mm) in which the post writes an X, Y or Z coordinate:
/// 10^-decimals of the word in the post's units, divided by the word's scale.
double coordinate_resolution_mm(const Post& post);

/// Throws InputError("tolerance", ...) when `tolerance_mm` is finer than
/// coordinate_resolution_mm: a program cannot hold a path to a tolerance
/// below the step its coordinates are written in.
void require_writable_tolerance(const Post& post, double tolerance_mm);

/// Throws InputError("stepover", ...) when `stepover_mm` is finer than
/// coordinate_resolution_mm: neighbouring passes would be written at the
/// same coordinate (and their number, not the surface, would set the
/// program's size and planning time).
void require_writable_stepover(const Post& post, double stepover_mm);

} // namespace basso::gcode

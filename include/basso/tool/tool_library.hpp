#pragma once
/// Tool library: named cutters with their suggested cutting data, read from a
/// TOML file (examples/tools.toml shows every key).
///
///   [[tool]]
///   name = "taper-0.5"            # required, unique
///   shape = "taper"               # flat | ball | bull | vbit | taper (required)
///   diameter = 6.35               # mm: flat, ball, bull, vbit; shank for taper
///   corner_radius = 1.0           # mm: bull
///   angle = 5.0                   # deg: vbit included angle, taper half-angle
///   tip_diameter = 0.5            # mm: vbit flat tip (optional), taper ball
///   flute_length = 20.0           # mm (optional)
///   feed = 1500.0                 # mm/min (optional)
///   plunge = 500.0                # mm/min (optional)
///   rpm = 18000                   # (optional)
///   description = "..."           # (optional)
///   number = 3                    # T number, for `simulate --tool-table` (optional)
///   length = 42.5                 # mm: the length G43 applies (optional)
///
/// Instead of shape + sizes a tool may give `spec = "ball:3.175"`.
#include "basso/tool/cutter.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace basso::tool {

/// One tool of a library. Cutting data of 0 means "not given".
struct ToolEntry {
    std::string name;
    Cutter cutter;
    double feed = 0.0;         ///< mm/min
    double plunge = 0.0;       ///< mm/min
    double rpm = 0.0;          ///< spindle revolutions per minute
    double flute_length = 0.0; ///< mm (also set on `cutter`)
    std::string description;
    int number = 0;      ///< T number in a machine's tool table (0: none)
    double length = 0.0; ///< mm: its tool length offset
};

class ToolLibrary {
public:
    ToolLibrary() = default;

    /// The tool called `name` (exact match), or nullptr.
    const ToolEntry* find(const std::string& name) const noexcept;
    /// Like find(), but throws InputError(source, ...) listing the known names.
    const ToolEntry& at(const std::string& name, const std::string& source) const;

    const std::vector<ToolEntry>& entries() const noexcept { return m_entries; }
    /// The file it was read from ("" if built in code).
    const std::filesystem::path& path() const noexcept { return m_path; }

    /// Adds a tool. Throws InputError(path, name, ...) if the name is taken.
    void add(ToolEntry entry);
    void set_path(std::filesystem::path path) { m_path = std::move(path); }

private:
    std::filesystem::path m_path;
    std::vector<ToolEntry> m_entries;
};

/// Reads a tool library. Throws InputError(path, "line N", ...) naming the key
/// for a file that cannot be read or parsed, an unknown key, a value of the
/// wrong type, a missing or duplicate name, or an invalid shape.
ToolLibrary load_tool_library(const std::filesystem::path& path);

/// `spec_or_name` is a tool SPEC (it contains ':') or the name of a tool in
/// `library` (may be nullptr). A SPEC gives an entry without cutting data,
/// named by the SPEC. Throws InputError(source, ...) for a bad SPEC or an
/// unknown name.
ToolEntry resolve_tool(const std::string& spec_or_name, const ToolLibrary* library,
                       const std::string& source = "tool");

/// The comma-separated SPECs or names of `list` ("ball:3.175,ball-1"), each
/// as resolve_tool. Throws InputError(source, ...) for an empty item too.
std::vector<ToolEntry> resolve_tool_list(const std::string& list, const ToolLibrary* library,
                                         const std::string& source);

} // namespace basso::tool

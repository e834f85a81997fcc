#pragma once
// The report page of a simulated program (html_report.hpp): `basso simulate
// --html` and `basso view PROGRAM.nc`.
#include "app.hpp"
#include "html_report.hpp"

#include "basso/sim/deviation.hpp"
#include "basso/sim/simulate.hpp"

#include <optional>
#include <string>

namespace basso::cli {

struct SimulationView {
    std::string prefix; ///< put before the labels ("" or the program's name)
    const gcode::Program* program = nullptr;
    const sim::SimResult* result = nullptr;
    const sim::StockSpec* stock = nullptr;
    Vec3 origin;                               ///< the stock's lower-left top corner (program mm)
    const HeightField* target = nullptr;       ///< optional, placed (machine Z)
    const sim::Deviation* deviation = nullptr; ///< with the target
};

/// Adds the cut (and, with a target, the target and the deviation) and one
/// path set per tool the program uses to `page`; fields it derives are kept
/// in page.keep. The pointers of `view` must outlive the page.
void add_simulation(const SimulationView& view, PageInput& page);

/// `basso view PROGRAM.nc`: what `basso simulate` needs to simulate it.
struct ProgramView {
    std::string program;
    std::string tool;       ///< SPEC (or empty with a tool table)
    std::string tool_table; ///< LinuxCNC .tbl, optional
    std::string stock = "auto";
    std::optional<double> pixel;
    std::string prefix; ///< label prefix
};

/// Simulates the program as `basso simulate` does (simulate_command.cpp) and
/// adds it to `page` (add_simulation). Throws InputError, JobError.
void add_program_view(const ProgramView& view, const GlobalOptions& global, PageInput& page);

} // namespace basso::cli

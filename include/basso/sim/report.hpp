#pragma once
/// The simulation report (--report R.json): times, lengths, material,
/// warnings and, with a target, the deviation statistics and gouging lines.
#include "basso/sim/deviation.hpp"
#include "basso/sim/simulate.hpp"

#include <string>

namespace basso::sim {

struct ReportInput {
    std::string program_name;
    const SimResult* result = nullptr;    ///< required
    const tool::Cutter* cutter = nullptr; ///< required
    const StockSpec* stock = nullptr;     ///< required
    const SimOptions* options = nullptr;  ///< required
    const Deviation* deviation = nullptr; ///< optional
    std::size_t max_gouge_lines = 200;    ///< longest list of gouging lines written
    /// Members appended to the report's object as they are (`"key": value`,
    /// comma-separated, no trailing comma), for what other modules measure.
    std::string extra_json;
};

/// The report as a JSON object (UTF-8 text, keys in a fixed order; lengths
/// in mm, times in s, volumes in mm^3, rates in mm/min and mm/s^2).
std::string report_json(const ReportInput& input);

} // namespace basso::sim

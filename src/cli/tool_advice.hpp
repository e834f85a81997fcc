#pragma once
// Tool advice (issue 16): for each candidate finishing tool, how much of a
// relief's detail its cut keeps and how long a finishing pass takes, so a
// user can choose a tool before cutting. Shared by `basso relief
// --compare-tools` and a job's report.
#include "basso/core/height_field.hpp"
#include "basso/gcode/post.hpp"
#include "basso/relief/detail.hpp"
#include "basso/tool/tool_library.hpp"

#include <optional>
#include <string>
#include <vector>

namespace basso::cli {

struct AdviceSettings {
    double scallop_mm = 0.01;          ///< stepover from this scallop height (not flat tools)
    std::optional<double> stepover_mm; ///< given: this stepover for every tool instead
    double tolerance_mm = 0.01;
};

struct ToolAdvice {
    std::string tool;          ///< the name or SPEC as given
    relief::DetailMeasure cut; ///< the detail measure of the tool's ideal cut (its opening)
    double kept = 0.0;         ///< cut shade gain / the relief's
    double stepover_mm = 0.0;  ///< raster spacing used for the time
    double finishing_s = 0.0;  ///< one zigzag finishing pass over the relief, as written
    double cut_length_mm = 0.0;
};

/// Throws what advise_tools would for these tools before any work is done.
void check_advice(const std::vector<tool::ToolEntry>& tools, const AdviceSettings& settings);

/// Advice for each tool on `relief` (heights in mm, background 0) made from
/// `source` (the same grid), whose own detail measure against it is
/// `relief_detail` (what `kept` divides by). The time is the one estimate (estimate_seconds)
/// of a zigzag finishing at 0 deg over the whole relief on the stock of its
/// size, with the tool's cutting data (or the defaults) and `post`. Throws
/// InputError("compare tools", ...) for a flat end mill without a stepover
/// (it leaves no scallop to size one by).
std::vector<ToolAdvice> advise_tools(const HeightField& relief, const HeightField& source,
                                     const relief::DetailMeasure& relief_detail,
                                     const std::vector<tool::ToolEntry>& tools,
                                     const AdviceSettings& settings, const gcode::Post& post);

/// One line per tool, for the terminal.
std::string advice_text(const std::vector<ToolAdvice>& advice,
                        const relief::DetailMeasure& relief_detail);

/// [{"tool":..,"cut_shade_gain":..,...}, ...] for a report.
std::string advice_json(const std::vector<ToolAdvice>& advice);

} // namespace basso::cli

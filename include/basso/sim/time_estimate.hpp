#pragma once
/// The one machining-time estimate of basso: the G-code header (`basso mill`,
/// `basso run`), their summaries, the job report and the simulation report all
/// come from estimate_time on the parsed program, so they agree. It lives in
/// sim (ARCHITECTURE.md: "sim: ... the one time estimate"); the CLI, which
/// reaches every module, emits a toolpath, parses it and calls it.
///
/// Both the plain feed-rate figure and an acceleration-aware one (trapezoidal
/// speed profiles with GRBL-style junction-deviation cornering and look-ahead
/// over the whole program). Every motion is measured by its true path: helices
/// with their axial travel, arcs and splines by their length (not chords).
#include "basso/gcode/machine.hpp"
#include "basso/gcode/parser.hpp"

namespace basso::sim {

/// The machine the estimate assumes (rapid rate, acceleration, junction
/// deviation): a post's [machine] table, a job's [machine] table, or
/// `basso simulate`'s options.
using TimeOptions = gcode::MachineLimits;

struct TimeEstimate {
    double feed_s = 0.0;        ///< feed moves at their programmed feed rate
    double rapid_s = 0.0;       ///< rapid moves at the rapid rate
    double dwell_s = 0.0;       ///< G4
    double total_s = 0.0;       ///< feed + rapid + dwell
    double accelerated_s = 0.0; ///< with acceleration and cornering, dwells included
    double feed_mm = 0.0;       ///< path length of feed, arc and spline moves
    double rapid_mm = 0.0;      ///< path length of rapid moves
};

/// Every motion starts and ends at rest only where it must: at the program's
/// start and end, before a dwell and on a reversal; a corner of angle theta
/// between two moves is taken at GRBL's junction speed
/// v = sqrt(a d sin(theta'/2) / (1 - sin(theta'/2))), theta' = pi - theta,
/// d the junction deviation, capped by both moves' speeds; arcs and splines
/// are followed as 10 um chords joined the same way (so a tight curve slows
/// down). Throws InputError("rapid rate" / "acceleration" / "junction
/// deviation", ...) unless the limits are finite and > 0.
TimeEstimate estimate_time(const gcode::Program& program, const TimeOptions& options);

} // namespace basso::sim

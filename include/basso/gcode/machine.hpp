#pragma once
/// MachineLimits: what the machine can do, for the one time estimate
/// (sim/time_estimate.hpp). A post-processor's [machine] table sets them
/// (post.hpp), a job file's [machine] table overrides them, and `basso
/// simulate` takes them from its options. Header-only and part of the G-code
/// parser's target, so both the writer side (posts) and the simulator (core,
/// tool and the parser only) can hold them.
namespace basso::gcode {

struct MachineLimits {
    double rapid_mm_min = 5000.0;        ///< G0 speed, mm/min, every axis alike
    double acceleration_mm_s2 = 500.0;   ///< mm/s^2, every axis alike
    double junction_deviation_mm = 0.01; ///< GRBL's cornering parameter, mm
};

} // namespace basso::gcode

// libFuzzer target for the G-code interpreter (tests/fuzz/run_parser_fuzz.sh).
// Any input must either be interpreted or throw InputError; never crash, hang
// or blow up memory. Motions are also linearized and measured, since absurd
// arcs and splines are where a hang would hide. The block limit is lower than
// the default so that an endless O-word loop stops well within the timeout.
#include "basso/core/error.hpp"
#include "basso/gcode/interp.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    basso::gcode::InterpOptions options;
    options.max_blocks = 100000;
    // A tool table, so that G41/G42 D, G43 H and G10 L1 have tools to read
    // (a negative diameter puts compensation on the other side).
    for (const auto& [number, diameter] : {std::pair{1, 6.0}, {2, 3.0}, {3, -2.0}, {4, 0.0}}) {
        basso::gcode::ToolTableEntry tool;
        tool.number = tool.pocket = number;
        tool.diameter_mm = diameter;
        tool.length_mm = 10.0 * number;
        options.tools.push_back(tool);
    }
    try {
        const basso::gcode::Program program = basso::gcode::interpret(text, "fuzz.nc", options);
        for (const basso::gcode::Motion& motion : program.motions) {
            (void)basso::gcode::linearize(motion, 0.001, 1 << 12);
            (void)basso::gcode::path_length(motion);
        }
    } catch (const basso::InputError&) {
        // Bad input is expected: it must be reported, which it was.
    }
    return 0;
}

// The interpreter against LinuxCNC's own (rs274 -g): the programs of
// tests/data/ngc and seeded random programs must move the same, move by move;
// the programs of tests/data/ngc/errors must be refused by both.
// Without rs274 the tests are skipped, except under CI=true where they fail.
#include "canon_compare.hpp"
#include "comp_generator.hpp"
#include "ngc_generator.hpp"
#include "rs274_support.hpp"
#include "test_support.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/interp.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

using namespace basso;
namespace fs = std::filesystem;

namespace {

/// tests/data/ngc copied to a scratch folder (rs274 writes beside the programs).
fs::path copy_suite(const test::TempDir& dir)
{
    const fs::path to = dir / "ngc";
    fs::copy(test::data_path("ngc"), to, fs::copy_options::recursive);
    test::write_file(dir / "rs274.ini",
                     "[RS274NGC]\nSUBROUTINE_PATH = " + (to / "subs").string() + "\n");
    return to;
}

gcode::InterpOptions options_for(const fs::path& folder)
{
    gcode::InterpOptions o;
    o.subroutine_path = {(folder / "subs").string()};
    return o;
}

/// NAME.tbl and NAME.var beside NAME.ngc: its tool table and parameter file,
/// given to both (in inches: the standalone rs274's machine units).
struct ControllerFiles {
    std::string table, var;
};

ControllerFiles controller_files(const fs::path& program)
{
    ControllerFiles f;
    fs::path p = program;
    if (fs::exists(p.replace_extension(".tbl")))
        f.table = test::read_file(p);
    if (fs::exists(p.replace_extension(".var")))
        f.var = test::read_file(p);
    return f;
}

gcode::InterpOptions options_for(const fs::path& folder, const ControllerFiles& files)
{
    gcode::InterpOptions o = options_for(folder);
    // The standalone rs274's machine unit: its external length unit is
    // 0.03937007874016 inch a mm, not 1/25.4 (the difference shows in the
    // last bits, and the random programs' MOD and ACOS make it larger).
    o.machine_unit_mm = 1.0 / 0.03937007874016;
    const std::string table = files.table.empty() ? test::default_tool_table() : files.table;
    o.tools = gcode::read_tool_table(table, "tools.tbl", o.machine_unit_mm);
    if (!files.var.empty())
        o.parameters = gcode::read_parameter_file(files.var, "rs274.var");
    return o;
}

/// "" or why basso and rs274 differ on `file` (in `folder`).
std::string compare_program(const std::string& rs274, const fs::path& folder,
                            const std::string& file, const std::string& ini)
{
    const ControllerFiles files = controller_files(folder / file);
    const test::Rs274Result theirs =
        test::run_rs274_in(rs274, folder, file, ini, files.table, files.var);
    if (theirs.exit_code != 0 || !theirs.errors.empty())
        return "rs274 refused it (exit " + std::to_string(theirs.exit_code) + "): " + theirs.errors;
    gcode::Program ours;
    try {
        const fs::path path = folder / file;
        ours = gcode::interpret(test::read_file(path), path.string(), options_for(folder, files));
    } catch (const InputError& e) {
        return std::string("basso refused it: ") + e.what();
    }
    // rs274 prints 4 decimals of the program's units, for the coordinates and
    // for the offsets that make them machine coordinates (G5x, G92, tool
    // length): four roundings.
    const double tolerance = (ours.uses_inches ? 25.4 : 1.0) * 2.2e-4;
    return test::compare_moves(test::basso_moves(ours, tolerance),
                               test::rs274_moves(theirs.commands, tolerance), tolerance);
}

std::vector<std::string> programs_in(const fs::path& folder)
{
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        // lib_*.ngc are subroutine files the programs call
        if (entry.is_regular_file() && entry.path().extension() == ".ngc" &&
            name.rfind("lib_", 0) != 0)
            out.push_back(name);
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST_CASE("the ngc programs move as in rs274", "[rs274]")
{
    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    test::TempDir dir;
    const fs::path folder = copy_suite(dir);
    const std::vector<std::string> programs = programs_in(folder);
    CHECK(programs.size() >= 30);
    for (const std::string& program : programs) {
        INFO(program);
        CHECK(compare_program(rs274, folder, program, (dir / "rs274.ini").string()) == "");
    }
}

TEST_CASE("programs rs274 refuses are refused at their line", "[rs274]")
{
    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    test::TempDir dir;
    const fs::path folder = copy_suite(dir) / "errors";
    const std::vector<std::string> programs = programs_in(folder);
    CHECK(programs.size() >= 8);
    for (const std::string& program : programs) {
        INFO(program);
        const ControllerFiles files = controller_files(folder / program);
        const test::Rs274Result theirs =
            test::run_rs274_in(rs274, folder, program, "", files.table, files.var);
        CHECK((theirs.exit_code != 0 || !theirs.errors.empty()));
        const fs::path path = folder / program;
        std::string error;
        try {
            gcode::interpret(test::read_file(path), path.string(), options_for(folder, files));
        } catch (const InputError& e) {
            error = e.what();
        }
        INFO("rs274: " << theirs.errors);
        CHECK(error.find(":line ") != std::string::npos);
        // rs274 prints the text of the line it refuses: basso names that line
        // (except where rs274 only notices at the end of the file).
        if (program == "sub_without_endsub.ngc" || program == "unknown_sub.ngc")
            continue;
        const std::string errors = theirs.errors.substr(0, theirs.errors.size() - 1);
        const std::string refused = errors.substr(errors.rfind('\n') + 1);
        std::istringstream lines(test::read_file(path));
        int number = 0;
        for (std::string line; std::getline(lines, line);)
            if (++number && line == refused)
                break;
        CHECK(error.find(":line " + std::to_string(number) + ":") != std::string::npos);
    }
}

namespace {

/// Seeds 1..BASSO_NGC_SEEDS (default `seeds`) of the generator, each
/// program and its controller's offsets run through both interpreters.
void compare_random_programs(const std::string& rs274, bool rotations, std::uint32_t seeds)
{
    test::TempDir dir;
    // BASSO_NGC_SEEDS=N runs N seeds instead (a longer look by hand).
    const char* env = std::getenv("BASSO_NGC_SEEDS");
    const std::uint32_t last = env ? static_cast<std::uint32_t>(std::atoi(env)) : seeds;
    const std::string prefix = rotations ? "turned_" : "random_";
    for (std::uint32_t seed = 1; seed <= last; ++seed) {
        test::NgcGenerator generator(seed, rotations);
        const std::string text = generator.program(60);
        const std::string name = prefix + std::to_string(seed);
        test::write_file(dir / (name + ".ngc"), text);
        // The controller's offsets, for both (controller_files reads it back).
        const std::string var = generator.parameter_file();
        test::write_file(dir / (name + ".var"), var);
        // BASSO_KEEP_FAILED=DIR keeps the programs for a look with rs274 by hand.
        if (const char* keep = std::getenv("BASSO_KEEP_FAILED")) {
            test::write_file(fs::path(keep) / (name + ".var"), var);
            test::write_file(fs::path(keep) / (name + ".ngc"), text);
        }
        const std::string difference = compare_program(rs274, dir.path(), name + ".ngc", "");
        INFO("seed " << seed << ": " << difference << "\n" << text);
        CHECK(difference.empty());
    }
}

} // namespace

TEST_CASE("random programs move as in rs274", "[rs274]")
{
    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    compare_random_programs(rs274, false, 60);
}

TEST_CASE("random programs in turned coordinate systems move as in rs274", "[rs274]")
{
    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    compare_random_programs(rs274, true, 40);
}

namespace {

/// The text of line `number` (1-based) of `text`.
std::string line_text(const std::string& text, int number)
{
    std::istringstream lines(text);
    std::string line;
    for (int i = 1; std::getline(lines, line); ++i)
        if (i == number)
            return line;
    return "";
}

} // namespace

TEST_CASE("random compensated profiles move as in rs274 or both refuse them", "[rs274]")
{
    const std::string rs274 = test::find_rs274();
    if (rs274.empty())
        return;
    test::TempDir dir;
    const char* seeds = std::getenv("BASSO_COMP_SEEDS");
    const std::uint32_t last = seeds ? static_cast<std::uint32_t>(std::atoi(seeds)) : 80u;
    int accepted = 0;
    for (std::uint32_t seed = 1; seed <= last; ++seed) {
        test::CompGenerator generator(seed);
        const std::string text = generator.program(3);
        const std::string file = "comp_" + std::to_string(seed) + ".ngc";
        test::write_file(dir / file, text);
        test::write_file(dir / ("comp_" + std::to_string(seed) + ".tbl"), generator.table());
        if (std::getenv("BASSO_KEEP_FAILED")) {
            const fs::path keep = std::getenv("BASSO_KEEP_FAILED");
            test::write_file(keep / file, text);
            test::write_file(keep / ("comp_" + std::to_string(seed) + ".tbl"), generator.table());
        }
        const ControllerFiles files = controller_files(dir / file);
        const test::Rs274Result theirs =
            test::run_rs274_in(rs274, dir.path(), file, "", files.table, files.var);
        INFO("seed " << seed << "\n" << text << "rs274: " << theirs.errors);
        if (theirs.exit_code == 0 && theirs.errors.empty()) {
            ++accepted;
            CHECK(compare_program(rs274, dir.path(), file, "") == "");
            continue;
        }
        std::string error;
        try {
            gcode::interpret(text, (dir / file).string(), options_for(dir.path(), files));
        } catch (const InputError& e) {
            error = e.what();
        }
        INFO("basso: " << error);
        const std::size_t at = error.find(":line ");
        REQUIRE(at != std::string::npos);
        const int number = std::atoi(error.c_str() + at + 6);
        const std::string errors = theirs.errors.substr(0, theirs.errors.size() - 1);
        CHECK(line_text(text, number) == errors.substr(errors.rfind('\n') + 1));
    }
    // Most of them are valid programs: the comparison is of motion, mostly.
    CHECK(accepted * 2 > static_cast<int>(last));
}

// The interpreter's own rules that rs274 cannot show (limits, options,
// messages); its motion is compared with rs274's in interp_rs274_test.cpp.
#include "basso/core/error.hpp"
#include "basso/gcode/interp.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace basso;
using namespace basso::gcode;

namespace {

std::string error_of(const std::string& text, const InterpOptions& options = {})
{
    try {
        interpret(text, "p.nc", options);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("an endless loop stops at the block limit with one line naming it")
{
    InterpOptions options;
    options.max_blocks = 1000;
    const std::string loop = "F100\no1 while [1]\nG91 G1 X1\no1 endwhile\nM2\n";
    CHECK(error_of(loop, options).find("stopped after 1000 blocks") != std::string::npos);
    CHECK(error_of(loop, options).find("--max-blocks") != std::string::npos);
    options.max_blocks = 100000;
    const Program p =
        interpret("F100\no1 repeat [300]\nG91 G1 X1\no1 endrepeat\nM2\n", "p.nc", options);
    CHECK(p.motions.size() == 300);
    CHECK(p.motions.back().end.x == Approx(300));
}

TEST_CASE("subroutine files come from the program's folder, then the subroutine path")
{
    test::TempDir dir;
    std::filesystem::create_directories(dir / "lib");
    test::write_file(dir / "lib" / "far.ngc", "o<far> sub\nG1 X#1 F100\no<far> endsub\n");
    test::write_file(dir / "near.ngc", "o<near> sub\nG1 Y#1 F100\no<far> call [#1]\no<near> "
                                       "endsub\n");
    const std::string program = "o<near> call [3]\nM2\n";
    const std::string path = (dir / "main.ngc").string();
    CHECK_THROWS_WITH(interpret(program, path),
                      Catch::Contains("subroutine o<far> is not defined in the program"));
    InterpOptions options;
    options.subroutine_path = {(dir / "lib").string()};
    const Program p = interpret(program, path, options);
    REQUIRE(p.motions.size() == 2);
    CHECK(p.motions[0].end.y == 3);
    CHECK(p.motions[1].end.x == 3);
    CHECK(p.motions[1].line == 2); // lines of the file the move is in
}

TEST_CASE("errors in a subroutine file name that file and its line")
{
    test::TempDir dir;
    test::write_file(dir / "bad.ngc", "o<bad> sub\nG1 X#<unset> F100\no<bad> endsub\n");
    CHECK_THROWS_WITH(interpret("G0 X1\no<bad> call\nM2\n", (dir / "main.ngc").string()),
                      Catch::EndsWith("bad.ngc:line 2: unknown parameter #<unset> read before "
                                      "it was set"));
}

TEST_CASE("program framing: % lines, O program numbers, M99 and M2 end it")
{
    CHECK(interpret("%\nO1000 (NAME)\nG0 X1\n%\nG0 X2\n", "p").motions.size() == 1);
    CHECK(interpret("O0000(NAME)\nG0 X1\nM99\nG0 X2\n", "p").motions.size() == 1);
    CHECK(interpret("G0 X1\nM30\nG0 X2 (not read)\nG38.2\n", "p").motions.size() == 1);
    CHECK(error_of("G0 X1\n%\n") ==
          "p.nc:line 2: '%' inside a program that did not open with a '%' line");
}

TEST_CASE("O-word errors say which word and what is missing")
{
    CHECK(error_of("o1 if [1]\nG0 X1\nM2\no1 else\n") == "no error"); // M2 comes first
    CHECK(error_of("o1 if [0]\nG0 X1\nM2\n") == "p.nc:line 1: O-word 'o1 if' without 'endif'");
    CHECK(error_of("o2 while [0]\nM2\n") == "p.nc:line 1: O-word 'o2 while' without 'endwhile'");
    CHECK(error_of("o<x> sub\nG0 X1\n") == "p.nc:line 1: O-word 'o<x> sub' without 'endsub'");
    CHECK(error_of("o3 return\n") == "p.nc:line 1: 'o3 return' outside a subroutine");
    CHECK(error_of("o4 frobnicate\n").find("unknown O-word command") != std::string::npos);
    CHECK(error_of("o5 if 1\n").find("needs a condition in [ ]") != std::string::npos);
    CHECK(error_of("o6 sub\no6 call\no6 endsub\no6 call\n").find("nested more than 10") !=
          std::string::npos);
    CHECK(error_of("M98 P5 L2\nM30\nO5\nG0 X1\n") == "p.nc:line 3: subprogram O5 has no M99");
}

TEST_CASE("expressions: messages for what LinuxCNC refuses")
{
    CHECK(error_of("G0 X[1 +]\n").find("expression has no number") != std::string::npos);
    CHECK(error_of("G0 X[2 ^ 3]\n").find("unknown operator") != std::string::npos);
    CHECK(error_of("G0 X[[-8] ** 0.5]\n").find("negative number to a non-integer power") !=
          std::string::npos);
    CHECK(error_of("G0 X[ACOS[2]]\n").find("out of range") != std::string::npos);
    CHECK(error_of("G0 X[ATAN[1]]\n").find("atan[y]/[x]") != std::string::npos);
    CHECK(error_of("G0 X[EXISTS[#1]]\n").find("named parameter") != std::string::npos);
    CHECK(error_of("#1 2\n").find("without '='") != std::string::npos);
    CHECK(error_of("#<_x> = 2\n") == "p.nc:line 1: #<_x> is read-only");
    CHECK(error_of("G0 X[EXP[1000]]\n").find("not finite") != std::string::npos);
    CHECK(error_of("G0 X" + std::string(300, '[') + "1" + std::string(300, ']') + "\n")
              .find("nested too deeply") != std::string::npos);
}

#include "basso/tool/tool_library.hpp"

#include "basso/core/error.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

using basso::InputError;
using basso::test::TempDir;
using basso::test::write_file;
using namespace basso::tool;
using Catch::Matchers::Contains;

namespace {
std::string load_error(const std::string& text)
{
    TempDir dir;
    write_file(dir / "t.toml", text);
    try {
        load_tool_library(dir / "t.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}
} // namespace

TEST_CASE("the example tool library loads", "[tool_library]")
{
    const ToolLibrary library =
        load_tool_library(std::string(BASSO_SOURCE_DIR) + "/examples/tools.toml");
    REQUIRE(library.entries().size() >= 5);
    const ToolEntry* taper = library.find("taper-1");
    REQUIRE(taper);
    CHECK(taper->cutter.shape() == Shape::tapered_ball);
    CHECK(taper->cutter.tip_radius() == Approx(0.5));
    CHECK(taper->cutter.angle() == Approx(3.6));
    CHECK(taper->cutter.diameter() == Approx(6.35));
    CHECK(taper->feed == 1500.0);
    CHECK(taper->rpm == 18000.0);
    CHECK(taper->flute_length == 32.0);
    CHECK(taper->cutter.flute_length() == 32.0);
    CHECK(library.find("nope") == nullptr);
    CHECK_THROWS_WITH(library.at("nope", "--tool"), Contains("--tool") && Contains("taper-1"));
}

TEST_CASE("resolve_tool takes a SPEC or a name", "[tool_library]")
{
    const ToolLibrary library =
        load_tool_library(std::string(BASSO_SOURCE_DIR) + "/examples/tools.toml");
    CHECK(resolve_tool("ball:3", nullptr).cutter.spec() == "ball:3");
    CHECK(resolve_tool("ball:3", &library).feed == 0.0);
    CHECK(resolve_tool("ball-6", &library).cutter.spec() == "ball:6");
    CHECK_THROWS_AS(resolve_tool("ball-6", nullptr), InputError);
    CHECK_THROWS_WITH(resolve_tool("ball-7", &library, "--tool"), Contains("--tool"));
    CHECK_THROWS_WITH(resolve_tool("ball:-7", &library, "--tool"), Contains("--tool"));
}

TEST_CASE("resolve_tool_list takes comma-separated SPECs and names", "[tool_library]")
{
    const ToolLibrary library =
        load_tool_library(std::string(BASSO_SOURCE_DIR) + "/examples/tools.toml");
    const auto tools = resolve_tool_list("ball:3,ball-6,taper:0.5:10", &library, "--x");
    REQUIRE(tools.size() == 3);
    CHECK(tools[0].cutter.spec() == "ball:3");
    CHECK(tools[1].name == "ball-6");
    CHECK(tools[2].name == "taper:0.5:10");
    CHECK(resolve_tool_list("ball:3", nullptr, "--x").size() == 1);
    for (const char* bad : {"", "ball:3,", ",ball:3", "ball:3,,ball:1"})
        CHECK_THROWS_WITH(resolve_tool_list(bad, &library, "--x"), Contains("empty tool"));
    CHECK_THROWS_WITH(resolve_tool_list("ball:3,nope", &library, "--x"), Contains("nope"));
}

TEST_CASE("tool files: spec key and minimal entries", "[tool_library]")
{
    TempDir dir;
    write_file(dir / "t.toml",
               "[[tool]]\nname = \"a\"\nspec = \"bull:6:1\"\n"
               "[[tool]]\nname = \"b\"\nshape = \"vbit\"\ndiameter = 10\nangle = 90\n");
    const ToolLibrary library = load_tool_library(dir / "t.toml");
    REQUIRE(library.entries().size() == 2);
    CHECK(library.find("a")->cutter.corner_radius() == 1.0);
    CHECK(library.find("b")->cutter.height_at(2.0) == Approx(2.0));
    CHECK(load_tool_library(dir / "t.toml").path() == dir / "t.toml");
}

TEST_CASE("tool file errors name the file, the line and the key", "[tool_library]")
{
    CHECK_THAT(load_error("[[tool]]\nname = \"a\"\nshape = \"ball\"\ndiameter = 3\nfeeed = 3\n"),
               Contains("t.toml:5:") && Contains("unknown key 'feeed'"));
    CHECK_THAT(load_error("[[tool]]\nname = \"a\"\nshape = \"ball\"\ndiameter = \"3\"\n"),
               Contains("t.toml:4:") && Contains("'diameter' must be a number"));
    CHECK_THAT(load_error("[[tool]]\nname = 3\n"), Contains("'name' must be a string"));
    CHECK_THAT(load_error("[[tool]]\nshape = \"ball\"\n"), Contains("no key 'name'"));
    CHECK_THAT(load_error("[[tool]]\nname = \"a\"\nshape = \"ball\"\n"),
               Contains("needs key 'diameter'"));
    CHECK_THAT(load_error("[[tool]]\nname = \"a\"\nshape = \"cone\"\ndiameter = 3\n"),
               Contains("'shape' is 'cone'"));
    CHECK_THAT(
        load_error("[[tool]]\nname = \"a\"\nshape = \"bull\"\ndiameter = 3\ncorner_radius = 2\n"),
        Contains("t.toml:") && Contains("corner radius"));
    CHECK_THAT(load_error("[[tool]]\nname = \"a\"\nspec = \"ball:x\"\n"), Contains("t.toml:3"));
    CHECK_THAT(load_error("[[tool]]\nname = \"a\"\nspec = \"ball:1\"\n[[tool]]\nname = \"a\"\nspec "
                          "= \"ball:2\"\n"),
               Contains("duplicate tool name 'a'"));
    CHECK_THAT(load_error("[tools]\n"), Contains("unknown key 'tools'"));
    CHECK_THAT(load_error("tool = 3\n"), Contains("array of tables"));
    CHECK_THAT(load_error("[[tool]\nname = \"a\""), Contains("t.toml:1"));
    CHECK_THROWS_WITH(load_tool_library("/nonexistent/tools.toml"),
                      Contains("/nonexistent/tools.toml"));
}

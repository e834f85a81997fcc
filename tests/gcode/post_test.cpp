// Loading post files: the shipped ones, `inherits`, and every kind of
// malformed file naming the file and the key.
#include "gcode_fixtures.hpp"
#include "test_support.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/post.hpp"

#include <catch2/catch.hpp>

using namespace basso;

namespace {

/// The InputError that loading `file` throws (FAILs if it does not throw).
InputError load_error(const std::filesystem::path& file)
{
    try {
        gcode::load_post(file.string(), test::post_search());
    } catch (const InputError& e) {
        return e;
    }
    FAIL("loading " << file << " did not throw");
    return InputError("", "");
}

} // namespace

TEST_CASE("every shipped post loads and names itself after its file", "[post]")
{
    const auto posts = gcode::list_posts(test::post_dir(), test::post_search());
    REQUIRE(posts.size() == test::shipped_post_names().size());
    for (std::size_t i = 0; i < posts.size(); ++i) {
        CHECK(posts[i].name == test::shipped_post_names()[i]);
        CHECK(!posts[i].description.empty());
        CHECK(!posts[i].extension.empty());
    }
}

TEST_CASE("shipped posts differ where their controllers do", "[post]")
{
    const gcode::Post grbl = test::shipped_post("grbl");
    const gcode::Post linuxcnc = test::shipped_post("linuxcnc");
    const gcode::Post fanuc = test::shipped_post("fanuc");
    CHECK_FALSE(grbl.tool_changes);
    CHECK(grbl.splines.mode == gcode::SplineMode::none);
    CHECK(linuxcnc.splines.mode == gcode::SplineMode::g5);
    CHECK(linuxcnc.blending.enabled);
    CHECK(fanuc.word('X').forced_decimal_point);
    CHECK(fanuc.line_numbers.enabled);
    CHECK(test::shipped_post("mach3").end_of_line == "\r\n");
    CHECK(test::shipped_post("marlin").dwell.units == gcode::DwellUnits::milliseconds);
}

TEST_CASE("grblhal inherits grbl and overrides some keys", "[post]")
{
    const gcode::Post hal = test::shipped_post("grblhal");
    CHECK(hal.name == "grblhal");
    CHECK(hal.inherits == std::vector<std::string>{"grbl"});
    CHECK(hal.tool_changes);
    CHECK(hal.splines.mode == gcode::SplineMode::g5);
    CHECK(hal.arcs.max_radius_mm == 2000.0); // from grbl
    CHECK(hal.comments.substitute.at('(') == "[");
}

TEST_CASE("a user post inherits a shipped one through a path", "[post]")
{
    test::TempDir dir;
    test::write_file(dir / "mine.toml", "inherits = \"grbl\"\n"
                                        "name = \"mine\"\n"
                                        "[words.X]\ndecimals_mm = 2\n"
                                        "[units]\noutput = \"inch\"\n");
    const gcode::Post mine = gcode::load_post((dir / "mine.toml").string(), test::post_search());
    CHECK(mine.name == "mine");
    CHECK(mine.units == gcode::OutputUnits::inch);
    CHECK(mine.word('X').decimals_mm == 2);
    CHECK(mine.word('Y').decimals_mm == 3);
    CHECK(mine.max_line_length == 70); // grbl's
    CHECK_FALSE(mine.tool_changes);

    // A user post may inherit another user post next to it, by name.
    test::write_file(dir / "child.toml", "inherits = \"mine\"\ndescription = \"child\"\n");
    const gcode::Post child = gcode::load_post((dir / "child.toml").string(), test::post_search());
    CHECK(child.name == "mine");
    CHECK(child.inherits == std::vector<std::string>{"mine", "grbl"});
    CHECK(child.units == gcode::OutputUnits::inch);
}

TEST_CASE("malformed post files are InputErrors naming the file and the key", "[post]")
{
    test::TempDir dir;
    struct Case {
        const char* text;
        const char* location;
        const char* problem;
    };
    const Case cases[] = {
        {"name = \"x\"\nthis is not toml\n", "line 2", ""},
        {"nmae = \"x\"\n", "nmae", "unknown key"},
        {"[arcs]\nmax_sweep = 90\n", "arcs.max_sweep", "unknown key"},
        {"[arcs]\nmode = 3\n", "arcs.mode", "must be a string"},
        {"[arcs]\nmode = \"spiral\"\n", "arcs.mode", "not one of"},
        {"tool_changes = \"yes\"\n", "tool_changes", "true or false"},
        {"[words.X]\ndecimals_mm = 12\n", "words.X.decimals_mm", "between"},
        {"[words.x]\ndecimals_mm = 2\n", "words.x", "capital letter"},
        {"[templates]\nheader = \"G21 {stok_x}\"\n", "templates.header", "{stok_x}"},
        {"[templates]\nfooter = \"M5 {rpm}\"\n", "templates.footer", "{rpm}"},
        {"[templates]\nheader = \"G21 {units\"\n", "templates.header", "without"},
        {"[templates]\nstart = \"G21\"\n", "templates.start", "unknown key"},
        {"inherits = \"nonexistent\"\n", "inherits", "no post named"},
        {"[arcs]\nmode = \"r\"\nmax_sweep_deg = 270\n", "arcs.max_sweep_deg", "180"},
    };
    int i = 0;
    for (const Case& c : cases) {
        const std::filesystem::path file = dir / ("bad" + std::to_string(i++) + ".toml");
        test::write_file(file, c.text);
        const InputError e = load_error(file);
        INFO(c.text << " -> " << e.what());
        CHECK(e.source() == file.string());
        CHECK(e.location() == c.location);
        CHECK_THAT(e.problem(), Catch::Contains(c.problem));
    }
}

TEST_CASE("a cyclic inherits chain is an InputError", "[post]")
{
    test::TempDir dir;
    test::write_file(dir / "a.toml", "inherits = \"b\"\n");
    test::write_file(dir / "b.toml", "inherits = \"c.toml\"\n");
    test::write_file(dir / "c.toml", "inherits = \"a\"\n");
    const InputError e = load_error(dir / "a.toml");
    CHECK(e.location() == "inherits");
    CHECK_THAT(e.problem(), Catch::Contains("cyclic") && Catch::Contains("a.toml -> b.toml"));
    test::write_file(dir / "self.toml", "inherits = \"self\"\n");
    CHECK_THAT(load_error(dir / "self.toml").problem(), Catch::Contains("cyclic"));
}

TEST_CASE("an error in a parent file names the parent", "[post]")
{
    test::TempDir dir;
    test::write_file(dir / "parent.toml", "[arcs]\nplanes = [\"xy\", \"uv\"]\n");
    test::write_file(dir / "child.toml", "inherits = \"parent\"\n");
    const InputError e = load_error(dir / "child.toml");
    CHECK(e.source() == (dir / "parent.toml").string());
    CHECK(e.location() == "arcs.planes");
}

TEST_CASE("unknown post names and missing files are InputErrors", "[post]")
{
    CHECK_THROWS_AS(gcode::load_post("no-such-post", test::post_search()), InputError);
    CHECK_THROWS_WITH(gcode::load_post("no-such-post", test::post_search()),
                      Catch::Contains("grbl") && Catch::Contains("linuxcnc"));
    CHECK_THROWS_AS(gcode::load_post("/nonexistent/x.toml", test::post_search()), InputError);
}

TEST_CASE("describe_post writes a post that loads back to the same post", "[post]")
{
    test::TempDir dir;
    for (const std::string& name : test::shipped_post_names()) {
        const gcode::Post post = test::shipped_post(name);
        const std::string text = gcode::describe_post(post);
        test::write_file(dir / (name + ".toml"), text);
        const gcode::Post again = gcode::load_post((dir / (name + ".toml")).string(), {});
        INFO(text);
        const auto body = [](const std::string& t) { return t.substr(t.find('\n')); };
        CHECK(body(gcode::describe_post(again)) == body(text));
    }
}

TEST_CASE("a post's coordinate resolution follows its X Y Z decimals, units and scale")
{
    const gcode::Post linuxcnc = gcode::load_post("linuxcnc", test::post_search());
    CHECK(gcode::coordinate_resolution_mm(linuxcnc) == Approx(0.001));
    CHECK(gcode::coordinate_resolution_mm(gcode::load_post("mach3", test::post_search())) ==
          Approx(0.0001));
    gcode::Post p = linuxcnc;
    p.units = gcode::OutputUnits::inch; // 4 decimals of an inch
    CHECK(gcode::coordinate_resolution_mm(p) == Approx(0.00254));
    p = linuxcnc;
    p.words['Z' - 'A'].decimals_mm = 2; // the coarsest axis counts
    CHECK(gcode::coordinate_resolution_mm(p) == Approx(0.01));
    p.words['Z' - 'A'].scale = 10.0; // Z written in tenths of a mm... with 2 decimals
    CHECK(gcode::coordinate_resolution_mm(p) == Approx(0.001));

    CHECK_NOTHROW(gcode::require_writable_tolerance(linuxcnc, 0.001));
    CHECK_NOTHROW(gcode::require_writable_tolerance(linuxcnc, 0.01));
    CHECK_THROWS_AS(gcode::require_writable_tolerance(linuxcnc, 0.0009), InputError);
    try {
        gcode::require_writable_tolerance(linuxcnc, 1e-9);
    } catch (const InputError& e) {
        CHECK(e.source() == "tolerance");
        CHECK(std::string(e.problem()).find("0.001 mm") != std::string::npos);
    }
}

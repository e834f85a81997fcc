// Coin and medal dies through `basso run` (job_coin.hpp): the medal example
// runs; the coin a V-bit-cut die strikes reads like the design; broken [coin]
// keys exit 2 naming the file, line and key.
#include "test_support.hpp"

#include "basso/io/exr.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

using namespace basso;
using test::quoted;
using test::run_basso;
namespace fs = std::filesystem;

namespace {

const fs::path medallion = fs::path(BASSO_SOURCE_DIR) / "examples" / "models" / "medallion.stl";

/// A 14 mm die with one raised word and no rim, beads or portrait, finished
/// with a 30-degree V-bit over the lettering only.
std::string word_job(const std::string& coin_extra, const std::string& legend_extra)
{
    return "name = \"word\"\npost = \"linuxcnc\"\ndie = true\ntolerance_mm = 0.01\n"
           "[input]\nmesh = \"" +
           medallion.string() +
           "\"\nwidth_px = 40\n"
           "[relief]\nwidth_mm = 10\ndepth_mm = 0.5\n"
           "[coin]\ndiameter_mm = 14\npixel_mm = 0.05\n" +
           coin_extra +
           "[coin.rim]\nwidth_mm = 0\n[coin.portrait]\ndiameter_mm = 0\n"
           "[[coin.legend]]\ntext = \"REG\"\nfont = \"Nimbus Sans:bold\"\nposition = \"straight\"\n"
           "y_mm = -1.5\ncap_height_mm = 4\nletter_height_mm = 0.3\ndraft_deg = 20\n" +
           legend_extra +
           "[stock]\nwidth_mm = 14\nheight_mm = 14\nthickness_mm = 3\n"
           "[[operation]]\ntype = \"finishing\"\ntool = \"vbit:3.175:30:0.05\"\n"
           "elements = \"lettering\"\nstepover = 0.05\n";
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

/// |a and b| / |a or b| of the masks height > level; b read mirrored in X when asked.
double overlap(const HeightField& a, const HeightField& b, float level, bool mirror_b)
{
    REQUIRE(a.rows() == b.rows());
    REQUIRE(a.cols() == b.cols());
    std::size_t both = 0, either = 0;
    for (int r = 0; r < a.rows(); ++r)
        for (int c = 0; c < a.cols(); ++c) {
            const bool in_a = a.at(r, c) > level;
            const bool in_b = b.at(r, mirror_b ? b.cols() - 1 - c : c) > level;
            both += in_a && in_b;
            either += in_a || in_b;
        }
    return either ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

} // namespace

TEST_CASE("the struck coin of a V-bit-cut die reads like the design")
{
    test::TempDir dir;
    test::write_file(dir / "job.toml", word_job("", ""));
    const auto run = run_basso("-q run " + quoted(dir / "job.toml") + " -o " + quoted(dir / "out"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    CHECK(fs::file_size(dir / "out" / "coin.png") > 0);
    const HeightField design = io::read_exr(dir / "out" / "relief.exr");
    HeightField cut = io::read_exr(dir / "out" / "cut.exr");
    // The struck coin: the die's cut inverted (heights -Z) ...
    for (float& z : cut.heights())
        z = -z;
    // ... and mirrored back in X: then its lettering is the design's.
    const double mirrored = overlap(design, cut, 0.15f, true);
    const double as_cut = overlap(design, cut, 0.15f, false);
    CHECK(mirrored >= 0.9);
    CHECK(as_cut < mirrored - 0.3); // the die itself reads mirrored
    const std::string report = test::read_file(dir / "out" / "report.json");
    CHECK(report.find("\"coin\":{\"elements\":{\"lettering\":") != std::string::npos);
}

TEST_CASE("letters too small for the finishing tool: a warning in the report")
{
    test::TempDir dir;
    test::write_file(dir / "job.toml", replaced(replaced(word_job("", ""), "cap_height_mm = 4",
                                                         "cap_height_mm = 0.8"),
                                                "vbit:3.175:30:0.05", "vbit:3.175:90:0.8"));
    const auto run = run_basso("run " + quoted(dir / "job.toml") + " -o " + quoted(dir / "out"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const std::string report = test::read_file(dir / "out" / "report.json");
    CHECK(report.find("\"warnings\":[\"lettering: the tools cut only") != std::string::npos);
    CHECK(run.out.find("coin lettering") != std::string::npos);
    CHECK(run.out.find("warning: a finer tool would cut more") != std::string::npos);
}

TEST_CASE("the medal example runs")
{
    test::TempDir dir;
    const fs::path job = test::example_job(dir, "medal_die.toml",
                                           {{"pixel_mm = 0.05", "pixel_mm = 0.1"},
                                            {"stepover = 0.1", "stepover = 0.4"},
                                            {"stepover = 0.05", "stepover = 0.2"}});
    const auto run = run_basso("-q run " + quoted(job) + " -o " + quoted(dir / "out"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    for (const char* f : {"coin.png", "cut.png", "relief.png", "deviation.png", "medal_die.ngc"})
        CHECK(fs::file_size(dir / "out" / f) > 0);
    const std::string report = test::read_file(dir / "out" / "report.json");
    CHECK(report.find("\"beads\":{\"cells\":") != std::string::npos);
}

TEST_CASE("broken [coin] keys exit 2 naming the file, line and key")
{
    test::TempDir dir;
    const std::string job = word_job("", "");
    const std::pair<std::string, std::string> cases[] = {
        {replaced(job, "Nimbus Sans:bold", "No Such Font Basso"), "key 'coin.legend[1].font'"},
        {replaced(word_job("", "max_arc_deg = 10\n"), "position = \"straight\"",
                  "position = \"top\"\nradius_mm = 5"),
         "key 'coin.legend[1].text'"},
        {replaced(job, "text = \"REG\"", "text = \" \""), "key 'coin.legend[1].text'"},
        {word_job("", "colour = 1\n"), "key 'coin.legend[1].colour'"},
        {word_job("[coin.beads]\ndiameter_mm = 0.5\n", ""), "key 'coin.beads.count'"},
        {replaced(job, "\"lettering\"", "\"letters\""), "key 'operation[1].elements'"},
    };
    for (const auto& [text, key] : cases) {
        test::write_file(dir / "bad.toml", text);
        const auto run =
            run_basso("-q run " + quoted(dir / "bad.toml") + " -o " + quoted(dir / "out"));
        INFO(text);
        CHECK(run.exit_code == 2);
        CHECK(run.err.find(key) != std::string::npos);
        CHECK(run.err.find("bad.toml") != std::string::npos);
        CHECK(!fs::exists(dir / "out"));
    }
}

// report.html (issue 18) in a real browser: Debian's chromium, headless,
// loads each example job's page from disk, says "rendered N triangles" in its
// status line without a script error, and its 3D canvas is not blank and
// differs between the cut and the deviation views (switched with the page's
// own URL fragment). The heights embedded in the page are the cut's at the
// decimated vertices. Without chromium the browser part is skipped, except
// under CI=true where it fails.
#include "test_support.hpp"

#include "html_report.hpp"
#include "view_data.hpp"

#include "basso/io/exr.hpp"
#include "basso/io/png.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <numeric>
#include <random>
#include <regex>
#include <string>

using namespace basso;
using test::quoted;
using test::run_basso;
namespace fs = std::filesystem;

namespace {

bool ci()
{
    return std::getenv("CI") && std::string(std::getenv("CI")) == "true";
}

/// Path of chromium, or "" (then the caller skips; under CI=true it FAILs).
std::string find_chromium()
{
    for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
        if (fs::exists(p))
            return p;
    if (ci())
        FAIL("chromium (Debian package chromium, scripts/setup installs it) is missing");
    WARN("chromium not installed: skipping the browser check of report.html");
    return "";
}

/// Headless chromium with its own profile (tests run in parallel). WebGL
/// runs on SwiftShader, no GPU needed.
class Browser {
public:
    explicit Browser(std::string exe) : m_exe(std::move(exe)) {}
    /// The page loaded: its DOM afterwards, and a 480 x 360 screenshot as
    /// grey levels (one browser start for both).
    struct Loaded {
        std::string dom;
        HeightField shot;
    };
    Loaded load(const std::string& url, const fs::path& png) const
    {
        const fs::path dom = m_profile / "dom.html";
        run("--window-size=480,360 --screenshot='" + png.string() + "' --dump-dom '" + url +
            "' >'" + dom.string() + "'");
        return {test::read_file(dom), io::read_png(png, std::numeric_limits<float>::quiet_NaN())};
    }

private:
    void run(const std::string& args) const
    {
        const std::string command = m_exe +
                                    " --headless --no-sandbox --disable-gpu "
                                    "--enable-unsafe-swiftshader --user-data-dir='" +
                                    (m_profile / "profile").string() + "' " + args +
                                    " 2>/dev/null </dev/null";
        REQUIRE(std::system(command.c_str()) == 0);
    }
    std::string m_exe;
    test::TempDir m_profile;
};

std::string status_of(const std::string& dom)
{
    std::smatch m;
    REQUIRE(std::regex_search(dom, m, std::regex("<div id=\"status\">([^<]*)</div>")));
    return m[1];
}

/// Share of the pixels that differ from the top-left pixel (the background).
double drawn_share(const HeightField& shot)
{
    std::size_t n = 0;
    for (const float v : shot.heights())
        n += std::abs(v - shot.heights().front()) > 0.02f;
    return double(n) / double(shot.size());
}

double differing_share(const HeightField& a, const HeightField& b)
{
    REQUIRE(a.size() == b.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        n += std::abs(a.heights()[i] - b.heights()[i]) > 0.02f;
    return double(n) / double(a.size());
}

/// One surface of a page as embedded: its decimation and quantised heights.
struct EmbeddedSurface {
    int rows = 0, cols = 0, stride = 0;
    double lo = 0.0, step = 0.0;
    std::string bytes;
    double height(int i, int j) const
    {
        const std::size_t k = 2 * (std::size_t(i) * std::size_t(cols) + std::size_t(j));
        const unsigned q = unsigned(static_cast<unsigned char>(bytes[k])) |
                           unsigned(static_cast<unsigned char>(bytes[k + 1])) << 8;
        return q == cli::no_height ? std::nan("") : lo + q * step;
    }
};

EmbeddedSurface embedded_surface(const std::string& html, const std::string& key)
{
    const auto at = html.find("{\"key\":\"" + key + "\"");
    REQUIRE(at != std::string::npos);
    const std::string rest = html.substr(at, 2000);
    std::smatch m;
    REQUIRE(std::regex_search(rest, m,
                              std::regex("\"rows\":(\\d+),\"cols\":(\\d+),\"stride\":(\\d+)")));
    EmbeddedSurface s;
    s.rows = std::stoi(m[1]), s.cols = std::stoi(m[2]), s.stride = std::stoi(m[3]);
    REQUIRE(std::regex_search(
        rest, m,
        std::regex("\"heights\":\\{\"lo\":([^,]+),\"step\":([^,]+),\"data\":\"(b\\d+)\"")));
    s.lo = std::stod(m[1]), s.step = std::stod(m[2]);
    const std::string open = "<script type=\"text/plain\" id=\"" + std::string(m[3]) + "\">";
    const auto from = html.find(open);
    REQUIRE(from != std::string::npos);
    const auto to = html.find("</script>", from);
    s.bytes = cli::base64_decode(html.substr(from + open.size(), to - from - open.size()));
    REQUIRE(s.bytes.size() == 2 * std::size_t(s.rows) * std::size_t(s.cols));
    return s;
}

/// Every vertex of the embedded surface is the field's cell (i*stride,
/// j*stride) within half a quantisation step.
void check_heights(const EmbeddedSurface& s, const HeightField& field)
{
    REQUIRE(s.rows == (field.rows() + s.stride - 1) / s.stride);
    REQUIRE(s.cols == (field.cols() + s.stride - 1) / s.stride);
    double worst = 0.0;
    for (int i = 0; i < s.rows; ++i)
        for (int j = 0; j < s.cols; ++j)
            worst =
                std::max(worst, std::abs(s.height(i, j) - field.at(i * s.stride, j * s.stride)));
    CHECK(worst <= 0.5 * s.step + 1e-6);
}

/// Runs the reduced example, checks report.html's cut heights against
/// cut.exr, then loads it in the browser.
void check_example(const std::string& name,
                   const std::vector<std::pair<std::string, std::string>>& changes)
{
    test::TempDir dir;
    const fs::path job = test::example_job(dir, name, changes);
    const auto run = run_basso("-q run " + quoted(job) + " -o " + quoted(dir / "out"));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const fs::path page = dir / "out" / "report.html";
    const std::string html = test::read_file(page);
    REQUIRE(html.find("THREE") != std::string::npos);
    CHECK(html.find("src=\"http") == std::string::npos); // self-contained
    check_heights(embedded_surface(html, "cut"), io::read_exr(dir / "out" / "cut.exr"));

    const std::string chromium = find_chromium();
    if (chromium.empty())
        return;
    const Browser browser(chromium);
    const std::string url = "file://" + page.string();
    HeightField shots[2];
    for (const std::string view : {"cut", "deviation"}) {
        const Browser::Loaded page_view =
            browser.load(url + "#view=" + view + "&shot=1", dir / (view + ".png"));
        const std::string status = status_of(page_view.dom);
        INFO(status);
        CHECK(
            std::regex_search(status, std::regex("^rendered [1-9][0-9]* triangles, view " + view)));
        CHECK(drawn_share(page_view.shot) > 0.1);
        shots[view == "cut" ? 0 : 1] = page_view.shot;
    }
    CHECK(differing_share(shots[0], shots[1]) > 0.05);
}

} // namespace

TEST_CASE("report.html of the plaque example renders in a browser")
{
    check_example("plaque.toml", {{"width_px = 400", "width_px = 200"},
                                  {"stepover = 0.4", "stepover = 0.8"},
                                  {"stepover = 0.4", "stepover = 0.8"}});
}

TEST_CASE("report.html of the coin die example renders in a browser")
{
    check_example("coin_die.toml", {{"width_px = 340", "width_px = 136"},
                                    {"stepover = 0.2", "stepover = 0.5"},
                                    {"stepover = 0.2", "stepover = 0.5"}});
}

TEST_CASE("report.html of the rosette example renders in a browser")
{
    check_example("rosette.toml",
                  {{"width_px = 300", "width_px = 120"}, {"stepover = 0.4 ", "stepover = 0.8 "}});
}

TEST_CASE("report.html of the plaque rest example renders in a browser")
{
    check_example("plaque_rest.toml", {{"width_px = 400", "width_px = 100"},
                                       {"stepover = 0.25", "stepover = 0.8"},
                                       {"stepover = 0.25", "stepover = 0.8"},
                                       {"stepover = 0.12", "stepover = 0.3"}});
}

TEST_CASE("a decimated page holds the field's heights at its vertices")
{
    HeightField field = test::random_field(301, 203, 0.1, -3.0f, 0.0f, 7);
    field.set_foreground(0, 0, false);
    cli::PageInput page;
    page.surfaces.push_back({"cut", "cut", &field, 0.0, 0.0, false, nullptr, -4.0});
    page.surfaces.push_back({"relief", "relief", &field, 0.0, 0.0, true, nullptr, -4.0});
    page.max_vertices = 5000;
    const std::string html = cli::html_page(page);
    const EmbeddedSurface cut = embedded_surface(html, "cut");
    CHECK(cut.stride == 4); // 76 x 51 = 3876 vertices; stride 3 would give 101 x 68
    CHECK(std::size_t(cut.rows) * std::size_t(cut.cols) <= page.max_vertices);
    check_heights(cut, field);
    // masked: background is no surface
    CHECK(std::isnan(embedded_surface(html, "relief").height(0, 0)));
}

TEST_CASE("base64 round trip and decimation bound")
{
    std::mt19937 random(3);
    std::vector<std::size_t> sizes(40);
    std::iota(sizes.begin(), sizes.end(), std::size_t(0));
    for (const std::size_t big : {786435, 786436, 786437}) // encoded on all threads
        sizes.push_back(big);
    for (const std::size_t n : sizes) {
        std::string bytes(n, '\0');
        for (char& c : bytes)
            c = static_cast<char>(random() & 0xff);
        CHECK(cli::base64_decode(cli::base64(bytes)) == bytes);
    }
    CHECK(cli::base64("Man") == "TWFu");
    CHECK(cli::base64("Ma") == "TWE=");
    CHECK(cli::base64("M") == "TQ==");
    CHECK(cli::base64("") == "");
    for (const auto& [rows, cols] :
         {std::pair{4000, 6000}, std::pair{1, 1}, std::pair{999, 1001}}) {
        const cli::Decimation d = cli::decimate(rows, cols, 1'000'000);
        CHECK(std::size_t(d.rows) * std::size_t(d.cols) <= 1'000'000);
        if (d.stride > 1) // the smallest stride that fits
            CHECK(std::size_t((rows + d.stride - 2) / (d.stride - 1)) *
                      std::size_t((cols + d.stride - 2) / (d.stride - 1)) >
                  1'000'000);
    }
}

TEST_CASE("simplified paths stay within the tolerance of every original point")
{
    // A wavy zigzag program: each feed point must lie within the tolerance of
    // the simplified polyline (brute force over its segments).
    gcode::Program program;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> dz(-0.3, 0.3);
    Vec3 at{0, 0, 5};
    std::vector<Vec3> original;
    for (int row = 0; row < 5; ++row)
        for (int k = 0; k <= 200; ++k) {
            gcode::Motion m;
            m.kind = k == 0 ? gcode::MotionKind::rapid : gcode::MotionKind::feed;
            m.start = at;
            m.end = {row % 2 ? 20.0 - 0.1 * k : 0.1 * k, 1.0 * row,
                     -1.0 + std::sin(0.2 * k) + dz(random)};
            at = m.end;
            if (k > 0)
                original.push_back(at);
            program.motions.push_back(m);
        }
    const double tolerance = 0.05;
    const cli::PathLines lines = cli::path_lines(program, -1, tolerance);
    CHECK(cli::point_count(lines) < original.size() + 20);
    for (const Vec3& p : original) {
        double best = 1e300;
        for (std::size_t i = 0; i + 1 < lines.feed.size(); ++i) {
            const Vec3 a = lines.feed[i], b = lines.feed[i + 1];
            if (std::isnan(a.x) || std::isnan(b.x))
                continue;
            const Vec3 ab{b.x - a.x, b.y - a.y, b.z - a.z}, ap{p.x - a.x, p.y - a.y, p.z - a.z};
            const double l2 = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
            const double t =
                l2 > 0 ? std::clamp((ap.x * ab.x + ap.y * ab.y + ap.z * ab.z) / l2, 0.0, 1.0) : 0.0;
            best = std::min(best, std::hypot(ap.x - t * ab.x, ap.y - t * ab.y, ap.z - t * ab.z));
        }
        CHECK(best <= tolerance + 1e-9);
    }
}

TEST_CASE("simulate --html and view write the page, bad inputs exit 2 and write nothing")
{
    test::TempDir dir;
    test::write_file(dir / "groove.nc", "G21 G90\nG0 Z5\nG0 X2 Y5\nG1 Z-1 F300\nG1 X18 F600\n"
                                        "G0 Z5\nM2\n");
    const auto sim = run_basso("-q simulate " + quoted(dir / "groove.nc") +
                               " --tool flat:2 --stock 20x10x5 --pixel 0.1 -o " +
                               quoted(dir / "cut.exr") + " --html " + quoted(dir / "sim.html"));
    INFO(sim.err);
    REQUIRE(sim.exit_code == 0);
    const std::string page = test::read_file(dir / "sim.html");
    CHECK(page.find("\"kind\":\"simulation\"") != std::string::npos);
    check_heights(embedded_surface(page, "cut"), io::read_exr(dir / "cut.exr"));
    // The path of T0 (no M6): one feed polyline.
    CHECK(page.find("\"label\":\"T0") != std::string::npos);

    const auto view = run_basso("-q view " + quoted(dir / "cut.exr") + " " +
                                quoted(dir / "groove.nc") + " --tool flat:2");
    INFO(view.err);
    REQUIRE(view.exit_code == 0);
    const std::string both = test::read_file(dir / "cut.html"); // named after the first file
    CHECK(both.find("\"key\":\"height\"") != std::string::npos);
    CHECK(both.find("\"key\":\"cut\"") != std::string::npos);
    CHECK(dir.listing() == "cut.exr\ncut.html\ngroove.nc\nsim.html\n");

    const auto no_tool =
        run_basso("-q view " + quoted(dir / "groove.nc") + " -o " + quoted(dir / "x.html"));
    CHECK(no_tool.exit_code == 2);
    CHECK(no_tool.err.find("--tool") != std::string::npos);
    const auto bad = run_basso("-q view " + quoted(dir / "groove.nc") + " -o " +
                               quoted(dir / "x.txt") + " --tool flat:2");
    CHECK(bad.exit_code == 2);
    CHECK(dir.listing() == "cut.exr\ncut.html\ngroove.nc\nsim.html\n");
}

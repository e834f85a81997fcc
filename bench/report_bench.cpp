// report.html benchmark (issue 18): the page of a 6000 x 4000 job (cut,
// relief, deviation on 0.1 mm cells, a zigzag finishing program of 1000
// lines), its size and build time, and (with chromium installed) the time
// the page's script takes to decode and render it headless. Prints one JSON
// line: {"bench":"report","rows":..,"cols":..,"motions":..,"html_bytes":..,
// "build_s":..,"vertices":..,"page_status":".."}
#include "html_report.hpp"

#include "basso/core/output_file.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace basso;

namespace {

float relief_at(int r, int c)
{
    return static_cast<float>(-1.5 + std::sin(0.004 * c) * std::cos(0.005 * r) +
                              0.2 * std::sin(0.05 * (r + c)));
}

gcode::Program zigzag(int rows, int cols, double pixel, int lines, int step)
{
    gcode::Program p;
    Vec3 at{0, 0, 5};
    for (int l = 0; l < lines; ++l) {
        const int r = l * rows / lines;
        for (int k = 0; k * step < cols; ++k) {
            const int c = l % 2 ? cols - 1 - k * step : k * step;
            gcode::Motion m;
            m.kind = k == 0 ? gcode::MotionKind::rapid : gcode::MotionKind::feed;
            m.start = at;
            m.end = {(c + 0.5) * pixel, (rows - r - 0.5) * pixel, relief_at(r, c)};
            m.feed = 1000;
            at = m.end;
            p.motions.push_back(m);
        }
    }
    return p;
}

/// The page's status line after headless chromium loaded it ("" without chromium).
std::string browser_status(const std::filesystem::path& page)
{
    if (!std::filesystem::exists("/usr/bin/chromium"))
        return "";
    const std::string dom =
        (std::filesystem::temp_directory_path() / "report_bench_dom.html").string();
    const std::string command = "/usr/bin/chromium --headless --no-sandbox --disable-gpu "
                                "--enable-unsafe-swiftshader --dump-dom 'file://" +
                                page.string() + "' >'" + dom + "' 2>/dev/null";
    if (std::system(command.c_str()) != 0)
        return "chromium failed";
    std::ifstream in(dom);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    const auto at = s.find("<div id=\"status\">");
    return at == std::string::npos ? "" : s.substr(at + 17, s.find('<', at + 17) - at - 17);
}

} // namespace

int main()
{
    const int rows = 4000, cols = 6000;
    const double pixel = 0.1;
    HeightField relief(rows, cols, pixel), cut(rows, cols, pixel), deviation(rows, cols, pixel);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            relief.at(r, c) = relief_at(r, c);
            deviation.at(r, c) = static_cast<float>(0.05 * std::max(0.0, std::sin(0.01 * r)));
            cut.at(r, c) = relief.at(r, c) + deviation.at(r, c);
        }
    const gcode::Program program = zigzag(rows, cols, pixel, 1000, 4);
    cli::PageInput page;
    page.title = "report_bench";
    page.kind = "view";
    page.surfaces.push_back({"cut", "Simulated cut", &cut, 0, 0, false, nullptr, -3.0});
    page.surfaces.push_back({"relief", "Relief as designed", &relief, 0, 0, false, nullptr, -3.0});
    page.surfaces.push_back({"deviation", "Deviation", &cut, 0, 0, false, &deviation, -3.0});
    page.paths.push_back({"finishing", &program, -1});
    const auto start = std::chrono::steady_clock::now();
    const std::string html = cli::html_page(page);
    const double build_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto path = std::filesystem::temp_directory_path() / "report_bench.html";
    write_text_file(path, html);
    const std::string status = browser_status(path);
    std::printf("{\"bench\":\"report\",\"rows\":%d,\"cols\":%d,\"motions\":%zu,\"html_bytes\":%zu,"
                "\"build_s\":%.3f,\"page_status\":\"%s\"}\n",
                rows, cols, program.motions.size(), html.size(), build_s, status.c_str());
    std::filesystem::remove(path);
    return 0;
}

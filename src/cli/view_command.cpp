// basso view: the report page (html_report.hpp) for height fields and
// programs, for users who are not running a job.
#include "app.hpp"
#include "common.hpp"
#include "html_report.hpp"
#include "simulation_html.hpp"

#include "basso/core/error.hpp"
#include "basso/io/depth_image.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

namespace basso::cli {

namespace {

namespace fs = std::filesystem;

struct ViewOptions {
    std::vector<std::string> inputs;
    std::string output;
    bool open = false;
    GridSizeOptions grid;
    std::optional<double> depth;
    ProgramView program; ///< --tool, --tool-table, --stock, --pixel of the programs
};

bool is_program(const fs::path& p)
{
    const std::string ext = p.extension().string();
    for (const char* e : {".nc", ".ngc", ".gcode", ".tap", ".cnc", ".txt"})
        if (ext == e)
            return true;
    return false;
}

/// A height image as a surface: its grid as the options say (without a
/// known pixel size 100 mm wide), heights as stored unless --depth.
void add_image(const ViewOptions& o, const fs::path& path, const std::string& prefix,
               PageInput& page)
{
    auto field = std::make_shared<HeightField>(io::read_depth_image(path));
    o.grid.apply(*field);
    if (!field->pixel_known())
        field->set_pixel(100.0 / field->cols());
    if (o.depth)
        rescale_to_depth(*field, *o.depth);
    float lo = 1e30f, hi = -1e30f;
    for (const float h : field->heights())
        if (std::isfinite(h))
            lo = std::min(lo, h), hi = std::max(hi, h);
    const double base = lo <= hi ? lo - std::max(0.15 * (hi - lo), 0.5) : -1.0;
    page.surfaces.push_back(
        {"height", prefix + path.filename().string(), field.get(), 0.0, 0.0, false, nullptr, base});
    page.keep.push_back(field);
}

/// Opens the page with $BROWSER or xdg-open, in the background.
void open_page(const fs::path& page)
{
    const char* browser = std::getenv("BROWSER");
    std::string quoted = "'";
    for (const char ch : fs::absolute(page).string())
        quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    quoted += "'";
    const std::string command = std::string(browser && *browser ? browser : "xdg-open") + " " +
                                quoted + " >/dev/null 2>&1 &";
    if (std::system(command.c_str()) != 0)
        std::fprintf(stderr, "basso: could not open %s (set BROWSER)\n", page.c_str());
}

int run_view(ViewOptions o, const GlobalOptions& global)
{
    const fs::path first(o.inputs.front());
    const fs::path output =
        o.output.empty() ? fs::path(first).replace_extension(".html") : fs::path(o.output);
    check_output(output, {".html"});
    PageInput page;
    page.kind = "view";
    const bool several = o.inputs.size() > 1;
    for (const std::string& input : o.inputs) {
        const fs::path path(input);
        page.title += (page.title.empty() ? "" : ", ") + path.filename().string();
        const std::string prefix = several ? path.filename().string() + ": " : "";
        if (io::is_depth_image(path)) {
            add_image(o, path, prefix, page);
        } else if (is_program(path)) {
            ProgramView program = o.program;
            program.program = input;
            program.prefix = prefix;
            add_program_view(program, global, page);
        } else {
            throw InputError(input, "is neither a height field (.exr .png .pfm) nor a G-code "
                                    "program (.nc .ngc .gcode .tap .cnc)");
        }
    }
    write_html_page(output, page);
    if (!global.quiet)
        std::printf("wrote %s\n", output.c_str());
    if (o.open)
        open_page(output);
    return 0;
}

} // namespace

Command add_view_command(CLI::App& parent, const GlobalOptions& global)
{
    CLI::App* app = parent.add_subcommand(
        "view", "a self-contained HTML page with height fields and programs in 3D");
    auto o = std::make_shared<ViewOptions>();
    app->add_option("FILES", o->inputs,
                    "height fields (.exr .png .pfm) and G-code programs (.nc .ngc ...; simulated "
                    "as basso simulate does, shown with their toolpaths)")
        ->required();
    app->add_option("-o,--output", o->output, "the page (.html; default: the first FILE's name)");
    app->add_flag("--open", o->open, "open the page ($BROWSER, else xdg-open)");
    o->grid.add_to(*app);
    app->add_option("--depth", o->depth, "rescale height fields to this depth (mm)");
    app->add_option("--tool", o->program.tool, "programs: cutter SPEC (see basso simulate)");
    app->add_option("--tool-table", o->program.tool_table, "programs: LinuxCNC tool table");
    app->add_option("--stock", o->program.stock,
                    "programs: stock WxHxT (mm) or auto (default: the cuts' extent)");
    app->add_option("--sim-pixel", o->program.pixel, "programs: z-map cell size (mm, default 0.1)");
    return {app, [o, &global] { return run_view(*o, global); }};
}

} // namespace basso::cli

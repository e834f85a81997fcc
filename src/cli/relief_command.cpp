// basso relief: compress a model's depth into a bas-relief (relief-method.md).
#include "app.hpp"
#include "common.hpp"
#include "relief_input.hpp"
#include "tool_advice.hpp"

#include "basso/core/error.hpp"
#include "basso/core/units.hpp"
#include "basso/design/tool_aware.hpp"
#include "basso/io/depth_image.hpp"
#include "basso/io/png.hpp"
#include "basso/io/preview.hpp"
#include "basso/io/stl_export.hpp"
#include "basso/relief/compress.hpp"
#include "basso/relief/detail.hpp"
#include "basso/tool/tool_library.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace basso::cli {

namespace {

struct ReliefOptions {
    ReliefInputOptions input;
    std::string output;
    std::string method = "gradient";
    std::optional<double> ratio;
    std::optional<double> depth;
    std::string tau = "auto";
    std::optional<double> alpha;
    relief::ReliefParams params;
    std::string png;
    std::string preview;
    bool preview_compare = false;
    std::string stl;
    double stl_base = 2.0;
    std::string tool;          ///< tool-aware relief for this finishing tool
    std::string tools;         ///< tool library for named tools
    double tolerance = 0.01;   ///< mm
    std::string compare_tools; ///< T1,T2,...
    std::optional<double> scallop;
    std::optional<double> stepover;
    std::string post = "linuxcnc";
};

/// What the relief solver and the input loader name -> this command's options.
const SettingNames relief_flags = {
    {"method", "--method"},         {"ratio", "--ratio"},
    {"depth", "--depth"},           {"tau", "--tau"},
    {"alpha", "--alpha"},           {"sigma1", "--sigma1"},
    {"sigma2", "--sigma2"},         {"b", "--b"},
    {"a frac", "--a-frac"},         {"view", "--view"},
    {"background", "--background"}, {"width", "--width-px"},
    {"pixel", "--pixel"},           {"size", "--size-mm"},
    {"tolerance", "--tolerance"},   {"compare tools", "--compare-tools"},
};

void add_options(CLI::App& app, ReliefOptions& o)
{
    app.add_option("INPUT", o.input.path,
                   "mesh (.stl .obj .off .ply) or depth image (.exr .png .pfm)")
        ->required();
    app.add_option("-o,--output", o.output, "relief height field, heights in mm (.exr, .pfm, .png)")
        ->required();
    app.add_option("--method", o.method, "gradient (default) | laplacian | linear")
        ->check(CLI::IsMember({"gradient", "laplacian", "linear"}));
    auto* ratio =
        app.add_option("--ratio", o.ratio, "relief range / input range, in (0, 1] (default 0.02)");
    auto* depth = app.add_option("--depth", o.depth, "relief depth in mm (instead of --ratio)");
    ratio->excludes(depth);
    app.add_option("--tau", o.tau,
                   "gradient threshold in height units per pixel, or 'auto' (default): 4 x the "
                   "90th percentile of the non-zero slopes, so the rule is scale-free; 'inf' keeps "
                   "every step");
    app.add_option("--alpha", o.alpha, "detail boost, > 0 (default 6; laplacian 100)");
    app.add_option("--sigma1", o.params.sigma1,
                   "coarse/fine split blur, in pixels at 640 px across the model (default 4)");
    app.add_option("--sigma2", o.params.sigma2, "noise blur, same units (default 1, 0 = off)");
    app.add_option("--b", o.params.b, "attenuation exponent in (0, 1] (default 0.9)");
    app.add_option("--a-frac", o.params.a_frac,
                   "attenuation threshold as a fraction of the mean slope (default 0.1)");
    app.add_option("--width-px", o.input.width_px,
                   "columns: meshes are rasterized this wide (default 800), images resampled");
    app.add_option("--view", o.input.view, "mesh viewing axis: +z (default) -z +x -x +y -y");
    app.add_option("--background", o.input.background,
                   "depth images: this value is background (PNG default 0)");
    o.input.grid.add_to(app);
    app.add_option("--png", o.png, "16-bit grayscale PNG of the relief (0 = background)");
    app.add_option("--preview", o.preview, "shaded preview PNG");
    app.add_flag("--preview-compare", o.preview_compare,
                 "preview: the linear rescaling beside the relief, to see what the method bought");
    app.add_option("--stl", o.stl, "printable STL of the relief on a base");
    app.add_option("--stl-base", o.stl_base, "STL base thickness in mm (default 2)");
    app.add_option("--tool", o.tool,
                   "tool-aware relief for this finishing tool (SPEC or a name from --tools): "
                   "detail it cannot follow is made shallower, the result is machinable by it");
    app.add_option("--tools", o.tools, "tool library (TOML) for named tools");
    app.add_option("--tolerance", o.tolerance,
                   "mm the tool may leave above the relief (default 0.01)");
    app.add_option("--compare-tools", o.compare_tools,
                   "T1,T2,...: per tool, the detail its cut keeps and a finishing pass's time");
    app.add_option("--scallop", o.scallop,
                   "--compare-tools: stepover from this scallop height, mm (default 0.01)");
    app.add_option("--stepover", o.stepover,
                   "--compare-tools: this stepover (mm) for every tool instead");
    app.add_option("--post", o.post,
                   "--compare-tools: post-processor for the time (default linuxcnc)");
}

relief::ReliefParams make_params(const ReliefOptions& o)
{
    relief::ReliefParams params = o.params;
    params.method = relief::parse_method(o.method);
    params.ratio = o.ratio;
    params.depth_mm = o.depth;
    params.alpha = o.alpha;
    if (o.tau == "auto")
        params.tau.reset();
    else if (o.tau == "inf")
        params.tau = std::numeric_limits<double>::infinity();
    else
        params.tau = parse_number(o.tau, "--tau");
    relief::validate(params);
    return params;
}

void check_outputs(const ReliefOptions& o)
{
    check_output(o.output, {".exr", ".pfm", ".png"});
    if (!o.png.empty())
        check_output(o.png, {".png"});
    if (!o.preview.empty())
        check_output(o.preview, {".png"});
    if (!o.stl.empty())
        check_output(o.stl, {".stl"});
    if (!(o.tolerance > 0) || !std::isfinite(o.tolerance))
        throw InputError("--tolerance", "must be > 0 mm");
    if (o.scallop && !(*o.scallop > 0 && std::isfinite(*o.scallop)))
        throw InputError("--scallop", "must be > 0 mm");
    if (o.stepover && !(*o.stepover > 0 && std::isfinite(*o.stepover)))
        throw InputError("--stepover", "must be > 0 mm");
    if ((o.scallop || o.stepover) && o.compare_tools.empty())
        throw InputError(o.scallop ? "--scallop" : "--stepover", "needs --compare-tools");
    if (o.scallop && o.stepover)
        throw InputError("--scallop", "give --scallop or --stepover, not both");
    if (o.preview_compare && o.preview.empty())
        throw InputError("--preview-compare", "needs --preview FILE.png");
    if (!std::isfinite(o.stl_base) || o.stl_base < 0.0)
        throw InputError("--stl-base", "must be a thickness of 0 mm or more");
}

void write_previews(const ReliefOptions& o, const HeightField& input, const HeightField& result,
                    const relief::ReliefParams& params)
{
    const io::PreviewOptions look = relief_preview_options(result);
    io::Image image = io::render_shaded(result, look);
    if (o.preview_compare) {
        relief::ReliefParams linear = params;
        linear.method = relief::Method::linear;
        linear.ratio.reset();
        linear.depth_mm = result.foreground_range().span();
        image = io::side_by_side(io::render_shaded(relief::compress(input, linear), look), image);
    }
    io::write_image_png(o.preview, image);
}

int run_relief(const ReliefOptions& o, const GlobalOptions& global)
{
    const auto start = std::chrono::steady_clock::now();
    const relief::ReliefParams params =
        naming_settings(relief_flags, [&] { return make_params(o); });
    check_outputs(o);
    const Progress progress = console_progress(global.quiet);
    ReliefInputOptions input_options = o.input;
    input_options.memory = {global.max_memory_gb, global.quiet};
    input_options.relief_bytes = [&params](double cells) {
        return relief::estimated_peak_bytes(cells, params.method);
    };
    HeightField input =
        naming_settings(relief_flags, [&] { return load_relief_input(input_options, progress); });
    std::optional<tool::ToolLibrary> library;
    if (!o.tools.empty())
        library = tool::load_tool_library(o.tools);
    const tool::ToolLibrary* lib = library ? &*library : nullptr;
    std::optional<tool::ToolEntry> finish;
    if (!o.tool.empty())
        finish = tool::resolve_tool(o.tool, lib, "--tool");
    const std::vector<tool::ToolEntry> compared =
        o.compare_tools.empty() ? std::vector<tool::ToolEntry>{}
                                : tool::resolve_tool_list(o.compare_tools, lib, "--compare-tools");
    AdviceSettings advice_settings;
    if (o.scallop)
        advice_settings.scallop_mm = *o.scallop;
    advice_settings.stepover_mm = o.stepover;
    advice_settings.tolerance_mm = o.tolerance;
    naming_settings(relief_flags, [&] { check_advice(compared, advice_settings); });
    std::optional<gcode::Post> post;
    if (!compared.empty())
        post = naming_settings(relief_flags, [&] {
            return gcode::load_post(o.post, {BASSO_POST_DIR, BASSO_INSTALLED_POST_DIR});
        });

    relief::ReliefStats stats;
    design::ToolAwareStats aware;
    HeightField result;
    try {
        if (finish) {
            if (!input.pixel_known())
                throw InputError("--tool", "a tool-aware relief needs the relief's size: give "
                                           "--size-mm W or --pixel MM");
            design::ToolAwareOptions options;
            options.tolerance_mm = o.tolerance;
            result =
                design::tool_aware_relief(input, params, finish->cutter, options, progress, &aware);
            stats = aware.relief;
        } else {
            result = relief::compress(input, params, progress, &stats);
        }
    } catch (const InputError& e) {
        if (e.source() != "input")
            rethrow_named(e, relief_flags);
        throw InputError(o.input.path.string(), e.location(), e.problem());
    }

    // Everything that can fail on the input comes before the first output.
    HeightField source = input;
    source.set_pixel(result.pixel());
    const relief::DetailMeasure detail = relief::measure_detail(result, source);
    std::vector<ToolAdvice> advice;
    if (!compared.empty())
        advice = naming_settings(relief_flags, [&] {
            return advise_tools(result, source, detail, compared, advice_settings, *post);
        });

    io::write_height_field(o.output, result);
    if (!o.png.empty())
        io::write_png16(o.png, result, 0.0, std::max(1e-6f, result.foreground_range().max));
    if (!o.preview.empty())
        write_previews(o, input, result, params);
    if (!o.stl.empty()) {
        io::StlOptions stl;
        stl.base_thickness = o.stl_base;
        io::write_stl(o.stl, result, stl);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("relief: %s, %dx%d cells of %.4g mm (%.1f x %.1f mm), depth %.4g mm "
                "(ratio %.4g), %s -> %s\n",
                relief::method_name(params.method), result.cols(), result.rows(), result.pixel(),
                result.width_mm(), result.height_mm(), result.foreground_range().max,
                stats.input_range > 0 ? result.foreground_range().max / stats.input_range : 0.0,
                format_seconds(seconds).c_str(), o.output.c_str());
    if (detail.valid())
        std::printf("detail: shade gain %.2f (linear relief 1), shade fidelity %.2f\n",
                    detail.shade_gain, detail.shade_fidelity);
    if (finish)
        std::printf("tool-aware for %s: the ordinary relief's cut missed %.1f %% of the "
                    "foreground by more than %s mm; this relief is machinable by it (its lowest "
                    "point %.3g mm above the background)\n",
                    finish->name.c_str(), 100.0 * aware.unfollowed_before,
                    number_text(o.tolerance).c_str(), result.foreground_range().min);
    if (!advice.empty()) {
        const std::string basis =
            o.stepover ? "stepover " + number_text(*o.stepover) + " mm"
                       : "scallop " + number_text(advice_settings.scallop_mm) + " mm";
        std::printf("tools (zigzag finishing, %s):\n%s", basis.c_str(),
                    advice_text(advice, detail).c_str());
    }
    return 0;
}

} // namespace

Command add_relief_command(CLI::App& parent, const GlobalOptions& global)
{
    CLI::App* app = parent.add_subcommand(
        "relief", "compress a model's depth into a bas-relief (heights in mm, background 0)");
    auto options = std::make_shared<ReliefOptions>();
    add_options(*app, *options);
    return {app, [options, &global]() { return run_relief(*options, global); }};
}

} // namespace basso::cli

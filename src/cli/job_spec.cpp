#include "job_spec.hpp"
#include "tool_advice.hpp"

#include "job_coin.hpp"
#include "job_plan.hpp"
#include "job_reader.hpp"

#include "basso/core/error.hpp"
#include "basso/core/units.hpp"
#include "basso/io/depth_image.hpp"
#include "basso/io/rasterize.hpp"
#include "basso/toolpath/scallop.hpp"

#include <cmath>
#include <limits>

namespace basso::cli {

namespace fs = std::filesystem;

std::string JobOperation::label() const
{
    std::string text = (kind == OperationKind::roughing ? "roughing " : "finishing ") + tool.name;
    if (kind == OperationKind::finishing && pattern != toolpath::FinishPattern::contour &&
        angle_deg != 0.0) {
        char angle[32];
        std::snprintf(angle, sizeof angle, " at %g deg", angle_deg);
        text += angle;
    }
    if (rest)
        text += " (rest)";
    return text;
}

namespace {

/// Reads the whole job; one method per table keeps each piece short.
class JobLoader {
public:
    explicit JobLoader(const fs::path& file)
        : m_file(file.string()), m_folder(file.parent_path()), m_root(parse_job_toml(m_file))
    {
    }
    JobSpec load();

private:
    fs::path resolve(const std::string& path) const
    {
        const fs::path p(path);
        return p.is_absolute() || m_folder.empty() ? p : m_folder / p;
    }
    fs::path existing_file(JobTable& t, std::string_view key, const std::string& path) const
    {
        const fs::path resolved = resolve(path);
        std::error_code ec;
        if (!fs::is_regular_file(resolved, ec))
            t.fail(key, "file " + resolved.string() + " does not exist");
        return resolved;
    }
    /// A required sub-table, checked for unknown keys by `read`.
    template <typename Read>
    void section(JobTable& root, std::string_view key, bool required, Read read)
    {
        const toml::table* table = root.table(key);
        if (!table) {
            if (required)
                root.fail("", "the table [" + std::string(key) + "] is missing");
            return;
        }
        JobTable t(*table, m_file, std::string(key));
        read(t);
        t.check_unknown();
    }
    void read_input(JobTable& t);
    void read_relief(JobTable& t);
    void read_stock(JobTable& t);
    void read_boundary(JobTable& t);
    void read_output(JobTable& t);
    void read_machine(JobTable& t);
    void read_root(JobTable& t);
    void read_operations(JobTable& root);
    JobOperation read_operation(JobTable& t, const tool::ToolLibrary* library);
    /// Feeds and speeds, and the flute length against the depth.
    void read_cutting_data(JobTable& t, JobOperation& op) const;
    /// JobTable::fail for a key given in full ("operation[2].stepover").
    [[noreturn]] void fail_at(const std::string& full_key, const std::string& problem) const;

    std::string m_file;
    fs::path m_folder;
    toml::table m_root;
    JobSpec m_job;
    std::optional<tool::ToolLibrary> m_library;
};

void JobLoader::read_input(JobTable& t)
{
    const auto mesh = t.text("mesh");
    const auto image = t.text("image");
    if (mesh.has_value() == image.has_value())
        t.fail(mesh ? "image" : "",
               "give exactly one of 'mesh' (a 3D model) or 'image' (a depth image)");
    const std::string_view key = mesh ? "mesh" : "image";
    m_job.input.path = existing_file(t, key, mesh ? *mesh : *image);
    if (io::is_depth_image(m_job.input.path) != image.has_value())
        t.fail(key, mesh ? "is a depth image: use 'image'"
                         : "is not a depth image (.exr .png .pfm): use 'mesh'");
    if (const auto view = t.text("view")) {
        if (image)
            t.fail("view", "applies to meshes; a depth image has its own view");
        try {
            io::parse_view(*view, "view");
        } catch (const InputError& e) {
            t.fail("view", e.problem());
        }
        m_job.input.view = *view;
    }
    m_job.input.width_px = t.integer("width_px", 2, 30000);
    if (const auto background = t.number("background")) {
        if (mesh)
            t.fail("background", "applies to depth images, not to meshes");
        m_job.input.background = static_cast<float>(*background);
    }
    m_job.input.grid.pixel_mm = t.positive("pixel_mm");
    if (m_job.input.grid.pixel_mm && mesh && m_job.input.width_px)
        t.fail("pixel_mm", "give 'width_px' or 'pixel_mm', not both");
}

void JobLoader::read_relief(JobTable& t)
{
    relief::ReliefParams& p = m_job.relief;
    if (const auto method = t.text("method")) {
        if (*method != "gradient" && *method != "laplacian" && *method != "linear")
            t.fail("method", "'" + *method + "' is not gradient, laplacian or linear");
        p.method = relief::parse_method(*method);
    }
    const auto depth = t.positive("depth_mm");
    if (!depth)
        t.fail("", "key 'relief.depth_mm' (the relief depth in mm) is missing");
    m_job.depth_mm = *depth;
    p.depth_mm = *depth;
    if (const auto width = t.positive("width_mm")) {
        if (m_job.input.grid.pixel_mm)
            t.fail("width_mm", "give relief.width_mm or input.pixel_mm, not both");
        m_job.input.grid.size_mm = *width;
    }
    if (const auto tau = t.text_or_number("tau")) {
        if (*tau == "inf")
            p.tau = std::numeric_limits<double>::infinity();
        else if (*tau != "auto")
            p.tau = parse_number(*tau, "tau");
    }
    const auto aware = t.boolean("tool_aware");
    if (aware && *aware && m_job.die)
        t.fail("tool_aware", "is for a relief, not a die (the tool cuts a die's inverse)");
    m_job.tool_aware = aware.value_or(!m_job.die);
    if (const auto list = t.text("compare_tools")) {
        try {
            m_job.compare_tools =
                tool::resolve_tool_list(*list, m_library ? &*m_library : nullptr, "compare_tools");
        } catch (const InputError& e) {
            t.fail("compare_tools", e.problem());
        }
    }
    m_job.compare_scallop_mm = t.positive("compare_scallop_mm").value_or(0.01);
    try {
        AdviceSettings settings;
        settings.scallop_mm = m_job.compare_scallop_mm;
        check_advice(m_job.compare_tools, settings);
    } catch (const InputError& e) {
        t.fail("compare_tools", e.problem());
    }
    p.alpha = t.positive("alpha");
    p.sigma1 = t.positive("sigma1").value_or(p.sigma1);
    p.sigma2 = t.positive("sigma2", true).value_or(p.sigma2);
    p.b = t.positive("b").value_or(p.b);
    p.a_frac = t.positive("a_frac").value_or(p.a_frac);
    try {
        relief::validate(p);
    } catch (const InputError& e) {
        // relief::validate's settings -> keys of [relief]
        static const SettingNames keys = {
            {"depth", "depth_mm"}, {"tau", "tau"}, {"alpha", "alpha"},   {"sigma1", "sigma1"},
            {"sigma2", "sigma2"},  {"b", "b"},     {"a frac", "a_frac"}, {"method", "method"}};
        const auto found = keys.find(e.source());
        t.fail(found != keys.end() ? found->second : "", e.problem());
    }
}

void JobLoader::read_stock(JobTable& t)
{
    m_job.stock_width_mm = t.positive("width_mm").value_or(0.0);
    m_job.stock_height_mm = t.positive("height_mm").value_or(0.0);
    m_job.top_mm = t.positive("top_mm", true).value_or(0.0);
    m_job.stock_thickness_mm = t.positive("thickness_mm").value_or(0.0);
    if (m_job.stock_thickness_mm > 0 && m_job.stock_thickness_mm < m_job.depth_mm + m_job.top_mm)
        t.fail("thickness_mm", "is thinner than the relief depth plus top_mm");
}

void JobLoader::read_boundary(JobTable& t)
{
    toolpath::BoundaryParams& b = m_job.boundary;
    if (const auto shape = t.text("shape")) {
        if (*shape == "stock")
            b.kind = toolpath::BoundaryKind::stock;
        else if (*shape == "silhouette")
            b.kind = toolpath::BoundaryKind::silhouette;
        else if (*shape == "circle")
            b.kind = toolpath::BoundaryKind::circle;
        else
            t.fail("shape", "'" + *shape + "' is not stock, silhouette or circle");
    }
    b.circle_diameter_mm = t.positive("diameter_mm").value_or(0.0);
    if (b.circle_diameter_mm > 0 && b.kind != toolpath::BoundaryKind::circle)
        t.fail("diameter_mm", "only means something with shape = \"circle\"");
    b.margin_mm = t.number("margin_mm").value_or(0.0);
}

void JobLoader::read_output(JobTable& t)
{
    m_job.write_stl = t.boolean("stl").value_or(true);
    m_job.stl_base_mm = t.positive("stl_base_mm").value_or(2.0);
    m_job.stl_max_cells = t.integer("stl_max_cells", 100, 100000000).value_or(m_job.stl_max_cells);
    m_job.sim_pixel_mm = t.positive("sim_pixel_mm");
}

/// [machine]: the post's machine limits for the time estimate, overridden.
void JobLoader::read_machine(JobTable& t)
{
    gcode::MachineLimits& m = m_job.post.machine;
    m.rapid_mm_min = t.positive("rapid_mm_min").value_or(m.rapid_mm_min);
    m.acceleration_mm_s2 = t.positive("acceleration_mm_s2").value_or(m.acceleration_mm_s2);
    m.junction_deviation_mm = t.positive("junction_deviation_mm").value_or(m.junction_deviation_mm);
}

void JobLoader::read_root(JobTable& t)
{
    m_job.name = t.text("name").value_or(fs::path(m_file).stem().string());
    if (m_job.name.empty() || m_job.name.find_first_of("/\\") != std::string::npos)
        t.fail("name", "must be a plain file name (no folders)");
    const auto post = t.text("post");
    if (!post)
        t.fail("", "key 'post' (the post-processor: a name such as \"linuxcnc\", or FILE.toml) is "
                   "missing");
    const bool is_path =
        post->find('/') != std::string::npos || fs::path(*post).extension() == ".toml";
    try {
        m_job.post = gcode::load_post(is_path ? resolve(*post).string() : *post,
                                      {BASSO_POST_DIR, BASSO_INSTALLED_POST_DIR});
    } catch (const InputError& e) {
        t.fail("post", e.source() == "post" ? e.problem() : e.what()); // a file says where
    }
    if (const auto tools = t.text("tools")) {
        const fs::path path = existing_file(t, "tools", *tools);
        try {
            m_library = tool::load_tool_library(path);
        } catch (const InputError& e) {
            t.fail("tools", e.what());
        }
    }
    m_job.tolerance_mm = t.positive("tolerance_mm").value_or(m_job.tolerance_mm);
    try {
        gcode::require_writable_tolerance(m_job.post, m_job.tolerance_mm);
    } catch (const InputError& e) {
        t.fail("tolerance_mm", e.problem());
    }
    m_job.safe_z_mm = t.positive("safe_z_mm").value_or(m_job.safe_z_mm);
    if (const auto surface = t.text("surface")) {
        if (*surface != "points" && *surface != "triangles")
            t.fail("surface", "must be \"points\" or \"triangles\", got \"" + *surface + "\"");
        m_job.surface =
            *surface == "triangles" ? toolpath::Surface::triangles : toolpath::Surface::points;
    }
    m_job.max_memory_gb = t.positive("max_memory_gb").value_or(0.0);
    m_job.max_gcode_mb = t.positive("max_gcode_mb").value_or(m_job.max_gcode_mb);
    m_job.grid_mm = t.positive("grid_mm");
    m_job.die = t.boolean("die").value_or(false);
    m_job.arcs = t.boolean("arcs").value_or(true);
}

void JobLoader::read_cutting_data(JobTable& t, JobOperation& op) const
{
    // The job's, else the tool library's, else basso's defaults.
    op.cutting = toolpath::cutting_data(
        {t.positive("feed"), t.positive("plunge"), t.positive("rpm")}, op.tool);
    const bool force = t.boolean("force").value_or(false);
    try {
        if (!force)
            toolpath::require_flute_reach(op.tool.cutter, m_job.depth_mm + m_job.top_mm, "tool");
    } catch (const InputError& e) {
        t.fail("tool", e.problem() + " (force = true to cut anyway)");
    }
}

JobOperation JobLoader::read_operation(JobTable& t, const tool::ToolLibrary* library)
{
    JobOperation op;
    op.key = t.prefix();
    const auto type = t.text("type");
    if (!type || (*type != "roughing" && *type != "finishing"))
        t.fail("type", "must be \"roughing\" or \"finishing\"");
    op.kind = *type == "roughing" ? OperationKind::roughing : OperationKind::finishing;
    const auto tool = t.text("tool");
    if (!tool)
        t.fail("", "key '" + t.full_key("tool") +
                       "' (a name from the tool library or a SPEC) is missing");
    try {
        op.tool = tool::resolve_tool(*tool, library, "tool");
    } catch (const InputError& e) {
        t.fail("tool", e.problem());
    }
    const bool rough = op.kind == OperationKind::roughing;
    if (const auto strategy = t.text("strategy")) {
        if (rough)
            t.fail("strategy", "roughing cuts constant-Z layers; the strategy is for finishing");
        try {
            op.pattern = toolpath::parse_pattern(*strategy);
        } catch (const InputError& e) {
            t.fail("strategy", e.problem());
        }
    }
    op.angle_deg = t.number("angle_deg").value_or(0.0);
    if (const auto direction = t.text("direction")) {
        if (*direction != "climb" && *direction != "conventional")
            t.fail("direction", "must be \"climb\" or \"conventional\"");
        op.climb = *direction == "climb";
    }
    const double percent =
        rough ? toolpath::default_rough_stepover_percent : toolpath::default_stepover_percent;
    const auto given_stepover = t.text_or_number("stepover");
    if (const auto scallop = t.positive("scallop_mm")) {
        if (rough)
            t.fail("scallop_mm", "is for finishing; roughing takes a stepover");
        if (given_stepover)
            t.fail("scallop_mm", "give either scallop_mm or stepover, not both");
        try {
            op.stepover_mm = toolpath::stepover_for_scallop(op.tool.cutter, *scallop);
            op.scallop_mm = *scallop;
        } catch (const InputError& e) {
            t.fail("scallop_mm", e.problem());
        }
        try {
            gcode::require_writable_stepover(m_job.post, op.stepover_mm);
        } catch (const InputError& e) {
            t.fail("scallop_mm", e.problem());
        }
    } else {
        const std::string stepover = given_stepover.value_or(number_text(percent) + "%");
        try {
            op.stepover_mm =
                parse_length_or_percent(stepover, "stepover").resolve(op.tool.cutter.diameter());
            gcode::require_writable_stepover(m_job.post, op.stepover_mm);
        } catch (const InputError& e) {
            t.fail("stepover", e.problem());
        }
    }
    op.stepdown_mm = t.positive("stepdown_mm");
    if (const auto allowance = t.positive("allowance_mm", true)) {
        if (!rough)
            t.fail("allowance_mm", "only roughing leaves an allowance");
        op.allowance_mm = *allowance;
    }
    op.rest = t.boolean("rest").value_or(false);
    op.rest_min_mm = t.positive("rest_min_mm", true);
    op.rest_margin_mm = t.positive("rest_margin_mm", true);
    if (rough && op.rest)
        t.fail("rest", "roughing cannot be a rest operation; rest = true is for finishing");
    if (!op.rest && (op.rest_min_mm || op.rest_margin_mm))
        t.fail(op.rest_min_mm ? "rest_min_mm" : "rest_margin_mm", "needs rest = true");
    if (!op.rest && op.pattern == toolpath::FinishPattern::pencil)
        t.fail("strategy",
               "pencil follows the creases the earlier tools left: it needs rest = true");
    read_cutting_data(t, op);
    op.coin_elements = read_coin_elements(t, m_job.coin.has_value());
    if (op.rest && !op.coin_elements.empty())
        t.fail("elements", "a rest operation has its own region: give rest or elements");
    return op;
}

void JobLoader::read_operations(JobTable& root)
{
    const toml::array* list = root.table_array("operation");
    if (!list || list->empty())
        root.fail("", "no [[operation]] given: a job needs at least one finishing operation");
    const tool::ToolLibrary* library = m_library ? &*m_library : nullptr;
    for (std::size_t k = 0; k < list->size(); ++k) {
        JobTable t(*list->get(k)->as_table(), m_file, "operation[" + std::to_string(k + 1) + "]");
        m_job.operations.push_back(read_operation(t, library));
        t.check_unknown();
        const JobOperation& op = m_job.operations.back();
        const JobOperation* before = k > 0 ? &m_job.operations[k - 1] : nullptr;
        if (before && before->kind == OperationKind::roughing && op.kind == OperationKind::roughing)
            t.fail("type", "a roughing operation must be followed by a finishing one");
        if (before && before->kind == OperationKind::roughing &&
            op.pattern == toolpath::FinishPattern::contour && op.stepdown_mm != before->stepdown_mm)
            t.fail("stepdown_mm",
                   "contour finishing after roughing shares its stepdown_mm: give both the same");
        if (op.rest && (!before || before->kind == OperationKind::roughing))
            t.fail("rest", "a rest operation needs a finishing operation just before it");
    }
    if (m_job.operations.back().kind == OperationKind::roughing)
        root.fail("operation",
                  "the last operation is roughing: add a finishing operation after it");
    // The rules of plan_mill, now, before any work starts.
    for (std::size_t k = 0; k < m_job.operations.size(); ++k) {
        if (m_job.operations[k].kind == OperationKind::roughing)
            continue;
        try {
            toolpath::validate_mill_job(mill_job(m_job, k, 0.0));
        } catch (const InputError& e) {
            const std::string key = job_key(e.source(), m_job, k);
            fail_at(key.empty() ? m_job.operations[k].key : key, e.problem());
        }
    }
}

void JobLoader::fail_at(const std::string& full_key, const std::string& problem) const
{
    // "operation[2].stepover", "boundary.margin_mm", "tolerance_mm", "operation[1]"
    std::string prefix, key = full_key; // the table's key path, the key in it
    if (const auto dot = full_key.rfind('.'); dot != std::string::npos) {
        prefix = full_key.substr(0, dot);
        key = full_key.substr(dot + 1);
    } else if (full_key.rfind("operation[", 0) == 0) { // the operation as a whole
        prefix = full_key;
        key.clear();
    }
    const toml::table* table = &m_root;
    if (prefix.rfind("operation[", 0) == 0) {
        const std::size_t n = std::stoul(prefix.substr(10));
        table = m_root["operation"][n - 1].as_table();
    } else if (!prefix.empty()) {
        table = m_root[prefix].as_table();
    }
    if (!table) // a default the job does not spell out (e.g. no [boundary])
        throw InputError(m_file, "", "key '" + full_key + "': " + problem);
    JobTable(*table, m_file, prefix).fail(key, problem);
}

JobSpec JobLoader::load()
{
    m_job.file = m_file;
    JobTable root(m_root, m_file, "");
    read_root(root);
    section(root, "input", true, [&](JobTable& t) { read_input(t); });
    section(root, "relief", true, [&](JobTable& t) { read_relief(t); });
    section(root, "stock", false, [&](JobTable& t) { read_stock(t); });
    section(root, "boundary", false, [&](JobTable& t) { read_boundary(t); });
    section(root, "output", false, [&](JobTable& t) { read_output(t); });
    section(root, "machine", false, [&](JobTable& t) { read_machine(t); });
    section(root, "coin", false, [&](JobTable& t) { m_job.coin = read_coin(t, m_folder); });
    read_operations(root);
    root.check_unknown();
    return std::move(m_job);
}

} // namespace

JobSpec load_job(const fs::path& file)
{
    return JobLoader(file).load();
}

} // namespace basso::cli

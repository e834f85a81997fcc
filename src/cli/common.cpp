#include "common.hpp"

#include "basso/core/error.hpp"
#include "basso/core/resources.hpp"
#include "basso/core/units.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <unistd.h>

#include <sys/resource.h>

#include <omp.h>

namespace basso::cli {

namespace fs = std::filesystem;

void check_output(const fs::path& path, std::initializer_list<const char*> extensions)
{
    const std::string name = path.string();
    if (name.empty())
        throw InputError("output", "no file name given");
    if (extensions.size() > 0) {
        std::string ext = path.extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
        const bool known = std::any_of(extensions.begin(), extensions.end(),
                                       [&](const char* allowed) { return ext == allowed; });
        if (!known) {
            std::string list;
            for (const char* allowed : extensions)
                list += std::string(list.empty() ? "" : ", ") + allowed;
            throw InputError(name, "unsupported output extension '" + ext + "' (use " + list + ")");
        }
    }
    fs::path folder = path.parent_path();
    if (folder.empty())
        folder = ".";
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError(name, "output folder " + folder.string() + " does not exist");
    if (fs::is_directory(path, ec))
        throw InputError(name, "is a folder, not a file");
    if (::access(folder.c_str(), W_OK) != 0)
        throw InputError(name, "output folder " + folder.string() + " is not writable");
}

void GridSizeOptions::add_to(CLI::App& app)
{
    auto* pixel = app.add_option("--pixel", pixel_mm, "size of one input cell in mm");
    auto* size = app.add_option("--size-mm", size_mm, "width of the whole grid in mm");
    pixel->excludes(size);
}

void GridSizeOptions::apply(HeightField& field) const
{
    if (pixel_mm) {
        field.set_pixel(require_positive(*pixel_mm, "--pixel"));
        field.set_pixel_known(true);
    } else if (size_mm) {
        field.set_pixel(require_positive(*size_mm, "--size-mm") / field.cols());
        field.set_pixel_known(true);
    }
}

void rescale_to_depth(HeightField& field, double depth_mm)
{
    require_positive(depth_mm, "--depth");
    const auto range = field.foreground_range();
    if (!(range.span() > 0.0f))
        throw InputError("--depth", "the heights are flat: there is no depth to rescale");
    const double scale = depth_mm / range.span();
    auto& heights = field.heights();
    const auto& mask = field.mask();
    for (std::size_t i = 0; i < heights.size(); ++i)
        if (mask[i])
            heights[i] = static_cast<float>((heights[i] - range.min) * scale);
}

io::PreviewOptions relief_preview_options(const HeightField& relief)
{
    io::PreviewOptions options;
    const double span = relief.foreground_range().span();
    if (span > 0.0)
        options.vertical_exaggeration = std::max(1.0, 0.08 * relief.width_mm() / span);
    return options;
}

void rethrow_named(const InputError& e, const SettingNames& names)
{
    const auto found = names.find(e.source());
    if (found == names.end())
        throw e;
    throw InputError(found->second, e.location(), e.problem());
}

std::string number_text(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string format_seconds(double seconds)
{
    char text[32];
    if (seconds < 1.0)
        std::snprintf(text, sizeof text, "%.0f ms", seconds * 1000.0);
    else
        std::snprintf(text, sizeof text, "%.2f s", seconds);
    return text;
}

void run_in_parallel(const std::vector<std::function<void()>>& tasks,
                     const std::function<void(std::size_t done)>& on_done, int most_threads)
{
    std::vector<std::exception_ptr> errors(tasks.size());
    std::size_t done = 0;
    const auto n = static_cast<std::ptrdiff_t>(tasks.size());
    const int threads = most_threads > 0 ? std::min(most_threads, thread_count()) : thread_count();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        try {
            tasks[k]();
        } catch (...) {
            errors[k] = std::current_exception();
        }
#pragma omp critical(basso_run_in_parallel)
        on_done(++done);
    }
    for (const std::exception_ptr& e : errors)
        if (e)
            std::rethrow_exception(e);
}

int core_count()
{
    return std::max(1, omp_get_num_procs());
}

int thread_count()
{
    return std::max(1, omp_get_max_threads());
}

void share_cores_with_load()
{
    if (std::getenv("OMP_NUM_THREADS") != nullptr)
        return;
    const int cores = core_count();
    omp_set_num_threads(cores + std::min(other_runnable_tasks(), cores));
}

void require_memory(const MemoryBudget& budget, double bytes, const std::string& setting,
                    const std::string& what, const std::function<std::string(double)>& fits)
{
    const double limit = budget.max_gb > 0 ? budget.max_gb * 1e9 : memory_limit_bytes();
    const double held = resident_bytes();
    const std::string has = budget.max_gb > 0 ? "the limit set is " + format_bytes(limit)
                                              : "this machine has " + format_bytes(limit);
    if (limit > 0 && held + bytes > limit) {
        // 5 % of the room kept back: the estimates are within about 30 %.
        const double share = std::max(0.0, 0.95 * (limit - held) / bytes);
        throw InputError(setting, what + " needs about " + format_bytes(held + bytes) +
                                      " of memory; " + has + ": " + fits(share));
    }
    if (!budget.quiet && bytes > 1e9)
        std::fprintf(stderr, "basso: %s: about %s of memory (%s)\n", what.c_str(),
                     format_bytes(held + bytes).c_str(), has.c_str());
}

void check_program_size(double bytes, double max_mb, const std::string& setting,
                        const std::string& drivers, bool quiet)
{
    if (bytes > max_mb * 1e6)
        throw InputError(
            setting, "the program would be " + format_bytes(bytes) + ", more than the " +
                         format_bytes(max_mb * 1e6) + " allowed; its size comes from " + drivers +
                         ": a coarser tolerance or a larger stepover makes it smaller");
    if (!quiet && bytes > 50e6)
        std::fprintf(stderr, "basso: writing a program of %s (%s)\n", format_bytes(bytes).c_str(),
                     drivers.c_str());
}

std::string cells_text(double cols, double rows)
{
    return std::to_string(static_cast<long long>(cols)) + " x " +
           std::to_string(static_cast<long long>(rows)) + " cells";
}

std::string coarser_pixel(double pixel_mm, double share)
{
    const double p = pixel_mm / std::sqrt(std::max(share, 1e-12));
    const double unit = std::pow(10.0, std::floor(std::log10(p)) - 1.0);
    return number_text(std::ceil(p / unit - 1e-9) * unit);
}

double peak_memory_mb()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

} // namespace basso::cli

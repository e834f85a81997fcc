#pragma once
/// Pieces the subcommands share: checking output paths before any work is
/// done, giving a grid its physical size, rescaling heights to a depth.
#include "basso/core/error.hpp"
#include "basso/core/height_field.hpp"
#include "basso/io/preview.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace basso::cli {

/// Throws InputError(path, ...) unless `path` can be written later: its folder
/// exists and is writable, it is not a folder, its extension is one of
/// `extensions` (e.g. {".exr", ".pfm", ".png"}; empty = any).
/// Checked before the work starts, so a bad path fails in a second, not after
/// the whole computation.
void check_output(const std::filesystem::path& path,
                  std::initializer_list<const char*> extensions = {});

/// The physical size options of a grid: --pixel MM (one input cell) or
/// --size-mm W (width of the whole grid).
struct GridSizeOptions {
    std::optional<double> pixel_mm;
    std::optional<double> size_mm;
    /// Registers --pixel and --size-mm (mutually exclusive) on `app`.
    void add_to(CLI::App& app);
    /// Sets field's pixel from the options, if given. Throws InputError.
    void apply(HeightField& field) const;
};

/// Rescales foreground heights linearly onto [0, depth_mm]: the foreground
/// minimum goes to 0, the background's level (a depth image's floor), so
/// the whole relief is depth_mm deep however the image stored its levels
/// (a 16-bit PNG whose object starts at level 8000 included). Throws InputError("--depth", ...) for
/// a non-positive depth or a flat field.
void rescale_to_depth(HeightField& field, double depth_mm);

/// Shading for a relief preview: shallow reliefs look flat in true
/// proportion, so the depth is exaggerated to read as ~8 % of the width.
io::PreviewOptions relief_preview_options(const HeightField& relief);

/// The library names a bad setting in neutral words (InputError("stepover",
/// ...)); each command says it its own way: one table per command, from the
/// library's setting to the command's name for it ({"stepover", "--stepover"}).
using SettingNames = std::map<std::string, std::string, std::less<>>;

/// `e` again, its source renamed by `names` when it is one of their settings.
[[noreturn]] void rethrow_named(const InputError& e, const SettingNames& names);

/// Calls f(); an InputError it throws is rethrown with the setting renamed
/// by `names` (rethrow_named). Wrap only library calls, so that a file that
/// happens to be called like a setting keeps its name.
template <typename F> decltype(auto) naming_settings(const SettingNames& names, F&& f)
{
    try {
        return std::forward<F>(f)();
    } catch (const InputError& e) {
        rethrow_named(e, names);
    }
}

/// A number in its shortest form ("1000", "0.01"), for help texts of defaults.
std::string number_text(double value);

/// A "12.3 ms"/"1.23 s" style duration for humans.
std::string format_seconds(double seconds);

/// Runs every task once, on all OpenMP threads or at most `most_threads`
/// of them (one task at a time each, in order of the list), calling
/// `on_done(count)` (serialised) after each one finishes. When tasks throw,
/// the others still run and the first exception (in list order) is rethrown
/// after all have finished.
void run_in_parallel(const std::vector<std::function<void()>>& tasks,
                     const std::function<void(std::size_t done)>& on_done, int most_threads = 0);

/// The cores this process may use (at least 1).
int core_count();

/// The threads a parallel step started now gets (share_cores_with_load).
int thread_count();

/// Sets the OpenMP threads of the steps that follow to the cores this
/// process may use plus one for each other task ready to run, up to twice the
/// cores; a user's OMP_NUM_THREADS is kept. Called before each step: a fair
/// scheduler shares the cores by thread, so on a machine busy with other
/// work two threads get one core of two where four get 1.33, while on an
/// idle one the count stays at the cores.
void share_cores_with_load();

/// The memory a command may use: a limit the user set (GB; --max-memory,
/// a job's max_memory_gb), else the machine's or its cgroup's.
struct MemoryBudget {
    double max_gb = 0.0; ///< 0: no limit set
    bool quiet = false;  ///< no estimate on stderr
};

/// Before a big step: throws InputError(setting, ...) when the process's
/// resident memory now plus `bytes` (the step's estimated peak) exceeds the
/// budget, saying "<what> needs about 31 GB of memory; this machine has
/// 23 GB: <fits(a)>", where a < 1 is the share of the step's cells that
/// would fit and fits(a) says what would ("at most 20600 px wide fits"). An estimate above 1 GB
/// that fits is printed on stderr first (unless quiet).
void require_memory(const MemoryBudget& budget, double bytes, const std::string& setting,
                    const std::string& what, const std::function<std::string(double)>& fits);

/// A program of `bytes` (all its files) against the limit `max_mb`: above
/// it, throws InputError(setting, ...) saying what drives the size
/// (`drivers`, e.g. "tolerance 0.001 mm, stepover 0.05 mm"); above 50 MB
/// that fits, says its size on stderr before it is written (unless quiet).
void check_program_size(double bytes, double max_mb, const std::string& setting,
                        const std::string& drivers, bool quiet);

/// Default limit of a program's size (MB): --max-gcode-mb, max_gcode_mb.
constexpr double default_max_gcode_mb = 2000.0;

/// "COLS x ROWS cells", for the memory messages.
std::string cells_text(double cols, double rows);

/// The cell size (mm, two significant figures, rounded up) at which a grid
/// of `pixel_mm` cells has `share` of its cells: pixel / sqrt(share).
std::string coarser_pixel(double pixel_mm, double share);

/// The process's largest resident memory so far (MB, getrusage's ru_maxrss).
double peak_memory_mb();

} // namespace basso::cli

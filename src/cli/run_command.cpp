// basso run: the whole pipeline from one job file (README.md, "Job files").
#include "app.hpp"
#include "job_outputs.hpp"
#include "job_pipeline.hpp"
#include "job_spec.hpp"

#include "basso/core/error.hpp"

#include <filesystem>
#include <memory>
#include <system_error>
#include <unistd.h>

namespace basso::cli {

namespace {

namespace fs = std::filesystem;

struct RunOptions {
    std::string job;
    std::string outdir;
};

/// The outputs are written into a hidden staging folder inside OUTDIR and
/// moved into place only when the whole job succeeded, so a failed run
/// leaves nothing behind (not even OUTDIR, if this run created it).
class Staging {
public:
    explicit Staging(const fs::path& outdir) : m_outdir(outdir)
    {
        std::error_code ec;
        if (fs::exists(outdir, ec) && !fs::is_directory(outdir, ec))
            throw InputError(outdir.string(), "exists and is not a folder");
        if (!fs::exists(outdir, ec)) {
            if (!fs::create_directories(outdir, ec))
                throw InputError(outdir.string(),
                                 "cannot create the output folder: " + ec.message());
            m_created = true;
        }
        if (::access(outdir.c_str(), W_OK) != 0)
            throw InputError(outdir.string(), "the output folder is not writable");
        m_folder = outdir / (".basso-run-" + std::to_string(::getpid()));
        fs::remove_all(m_folder, ec);
        if (!fs::create_directory(m_folder, ec))
            throw InputError(outdir.string(), "cannot create a staging folder: " + ec.message());
    }
    ~Staging()
    {
        std::error_code ec;
        fs::remove_all(m_folder, ec);
        if (!m_committed && m_created)
            fs::remove(m_outdir, ec); // only if still empty
    }
    Staging(const Staging&) = delete;
    Staging& operator=(const Staging&) = delete;

    const fs::path& folder() const noexcept { return m_folder; }
    void commit(const std::vector<std::string>& names)
    {
        for (const std::string& name : names) {
            std::error_code ec;
            fs::rename(m_folder / name, m_outdir / name, ec);
            if (ec)
                throw InputError((m_outdir / name).string(),
                                 "cannot move into place: " + ec.message());
        }
        m_committed = true;
    }

private:
    fs::path m_outdir;
    fs::path m_folder;
    bool m_created = false;
    bool m_committed = false;
};

int run_job(const RunOptions& o, const GlobalOptions& global)
{
    JobSpec job = load_job(o.job);
    if (global.max_memory_gb > 0) // the command line wins over the job file
        job.max_memory_gb = global.max_memory_gb;
    const fs::path outdir = o.outdir.empty() ? fs::path("out") / job.name : fs::path(o.outdir);
    Staging staging(outdir); // checks OUTDIR before the work starts
    const Progress progress = console_progress(global.quiet);
    JobResult result = compute_job(job, progress);
    const std::vector<std::string> names =
        write_job_outputs(job, result, staging.folder(), progress);
    staging.commit(names);
    print_job_summary(job, result, outdir);
    return 0;
}

} // namespace

Command add_run_command(CLI::App& parent, const GlobalOptions& global)
{
    CLI::App* app = parent.add_subcommand(
        "run", "the whole pipeline from one job file: relief, toolpaths, G-code, simulation");
    auto options = std::make_shared<RunOptions>();
    app->add_option("JOB", options->job, "job file (.toml, see README.md \"Job files\")")
        ->required();
    app->add_option("-o,--output", options->outdir,
                    "output folder (default out/NAME, NAME = the job's name); created if missing");
    return {app, [options, &global] { return run_job(*options, global); }};
}

} // namespace basso::cli

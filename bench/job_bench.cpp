// Whole-job benchmark: `basso run` of the shipped plaque job (examples/plaque.toml)
// at the resolutions carvers use, timed step by step as the job reports them.
//
//   job_bench [--busy N] [--threads LIST] [--repeat K] [--surface S] [CASE...]
//
// CASE is a width in pixels: 400 (the job as shipped, 0.2 mm cells), 1600
// (the 80 mm plaque at 0.05 mm cells, simulated at 0.05 mm) or 6000 (a
// 300 mm panel at 0.05 mm cells); default 400 1600. --busy N starts N
// busy-looping processes beside the job (a machine doing other work); they
// stop themselves when the benchmark ends or after 15 minutes. --threads
// takes a comma-separated list of modes, each run in turn: default (basso's
// own choice: the cores, plus one for each other task ready to run when a
// step starts, up to twice the cores), cores (OMP_NUM_THREADS = the cores,
// the choice before 2026-12-25's fourth session) and 1 (OMP_NUM_THREADS=1);
// "both" is default,1. Without it: default.
// --surface points|triangles sets the job's `surface` key (the job's
// default, triangles, without it); the case's name then ends in "-S".
//
// One JSON line per run on stdout:
//   {"bench":"job","case":"plaque1600","width_px":1600,"cells":...,"busy":0,
//    "threads":"default","wall_s":...,"cpu_s":...,"peak_rss_mb":...,"steps":{"relief":...},
//    "step_threads":{"relief":2,...},"exit":0}
// wall_s is the whole process (reading the mesh to writing report.json);
// cpu_s its user + system CPU seconds: beside N busy processes on C cores
// its threads get at most C / (N + threads) of the cores each, so cpu_s
// bounds how fast a loaded run can be whatever the threading;
// peak_rss_mb is the job process's maximum resident set (getrusage).
// Before and after the runs (busy processes included) one line
//   {"bench":"job","case":"calibration","when":"before","spin_s":...}
// times a fixed scalar loop on one core (spin_s) and a 64 MB copy (copy_gbs):
// a virtual machine's speed drifts by up to 1.5x within minutes, and figures
// compare only at about equal calibrations.
#include "basso_process.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

struct JobCase {
    std::string name;
    int width_px = 400;
    double width_mm = 80;    // relief width
    double sim_pixel_mm = 0; // 0: the relief's pixel (the job's default)
    std::string surface;     // the job's surface key; "": its default
};

JobCase job_case(int width_px, const std::string& surface)
{
    JobCase c{"plaque" + std::to_string(width_px), width_px, 80, 0, surface};
    if (width_px == 6000)
        c = {"panel6000", 6000, 300, 0.05, surface};
    else if (width_px != 400)
        c.sim_pixel_mm = 80.0 / width_px;
    if (!surface.empty())
        c.name += "-" + surface;
    return c;
}

std::string read_text(const fs::path& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The shipped plaque job with its resolution (and, for the panel, its size)
// changed and every path made absolute.
std::string job_text(const JobCase& c)
{
    const fs::path examples = BASSO_SOURCE_EXAMPLES_DIR;
    std::string t = read_text(examples / "plaque.toml");
    const double scale = c.width_mm / 80.0;
    auto replace = [&t](const std::string& pattern, const std::string& with) {
        t = std::regex_replace(t, std::regex(pattern), with);
    };
    replace(R"(tools = "tools.toml")", "tools = \"" + (examples / "tools.toml").string() + "\"");
    replace(R"(mesh = "models/medallion.stl")",
            "mesh = \"" + (examples / "models" / "medallion.stl").string() + "\"");
    replace(R"(width_px = 400.*)", "width_px = " + std::to_string(c.width_px));
    replace(R"(\nwidth_mm = 80)", "\nwidth_mm = " + std::to_string(c.width_mm));
    replace(R"(width_mm = 84.*)", "width_mm = " + std::to_string(c.width_mm + 4));
    replace(R"(height_mm = 75)", "height_mm = " + std::to_string(75 * scale));
    if (!c.surface.empty()) // a top-level key: before the first table
        t = "surface = \"" + c.surface + "\"\n" + t;
    if (c.sim_pixel_mm > 0)
        t += "\n[output]\nsim_pixel_mm = " + std::to_string(c.sim_pixel_mm) + "\n";
    return t;
}

// Busy loops beside the job: children that spin until the parent is gone,
// the benchmark kills them, or 15 minutes have passed.
std::vector<pid_t> start_busy(int n)
{
    std::vector<pid_t> pids;
    const pid_t parent = getpid();
    for (int i = 0; i < n; ++i) {
        const pid_t pid = fork();
        if (pid == 0) {
            const auto end = clock_type::now() + std::chrono::minutes(15);
            volatile unsigned long spin = 0;
            while (getppid() == parent && clock_type::now() < end)
                for (int k = 0; k < 1000000; ++k)
                    spin = spin + 1;
            _exit(0);
        }
        if (pid > 0)
            pids.push_back(pid);
    }
    return pids;
}

void stop_busy(const std::vector<pid_t>& pids)
{
    for (pid_t pid : pids)
        kill(pid, SIGKILL);
    for (pid_t pid : pids)
        waitpid(pid, nullptr, 0);
}

// {"relief":0.5,...} from the report's
// "steps":[{"name":"relief","seconds":0.5,"threads":2},...], or with
// `threads` {"relief":2,...}.
std::string steps_json(const std::string& report, bool threads = false)
{
    const std::size_t at = report.find("\"steps\":[");
    if (at == std::string::npos)
        return "{}";
    const std::string tail = report.substr(at, report.find(']', at) - at);
    const std::regex step(
        R"re(\{"name":"([^"]*)","seconds":([-0-9.eE+]+)(?:,"threads":([0-9]+))?\})re");
    std::string out = "{";
    for (auto it = std::sregex_iterator(tail.begin(), tail.end(), step);
         it != std::sregex_iterator(); ++it)
        if (!threads || (*it)[3].matched)
            out += (out.size() > 1 ? ",\"" : "\"") + (*it)[1].str() +
                   "\":" + (*it)[threads ? 3 : 2].str();
    return out + "}";
}

/// OMP_NUM_THREADS for a --threads mode ("default": none).
std::vector<std::string> thread_env(const std::string& mode)
{
    if (mode == "1")
        return {"OMP_NUM_THREADS=1"};
    if (mode == "cores")
        return {"OMP_NUM_THREADS=" + std::to_string(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)))};
    return {};
}

void run_case(const JobCase& c, int busy, const std::string& threads)
{
    const fs::path dir = fs::temp_directory_path() / "basso_job_bench" / c.name;
    fs::create_directories(dir);
    const fs::path job = dir / "job.toml";
    std::ofstream(job) << job_text(c);
    const fs::path out = dir / "out";
    fs::remove_all(out);
    const bench::ProcessResult r =
        bench::run_basso({"run", job.string(), "-o", out.string()}, thread_env(threads));
    const std::string report = read_text(out / "report.json");
    std::smatch m;
    long cells = 0;
    if (std::regex_search(report, m, std::regex(R"re("cols":([0-9]+),"rows":([0-9]+))re")))
        cells = std::stol(m[1]) * std::stol(m[2]);
    std::printf(
        "{\"bench\":\"job\",\"case\":\"%s\",\"width_px\":%d,\"cells\":%ld,\"busy\":%d,"
        "\"threads\":\"%s\",\"wall_s\":%.3f,\"cpu_s\":%.3f,\"peak_rss_mb\":%.0f,\"steps\":%s,"
        "\"step_threads\":%s,\"exit\":%d}\n",
        c.name.c_str(), c.width_px, cells, busy, threads.c_str(), r.wall_s, r.cpu_s, r.peak_rss_mb,
        steps_json(report).c_str(), steps_json(report, true).c_str(), r.exit);
    std::fflush(stdout);
}

/// "default,1" -> {"default", "1"}.
std::vector<std::string> split_modes(const std::string& list)
{
    std::vector<std::string> out;
    std::size_t at = 0;
    while (at <= list.size()) {
        const std::size_t end = std::min(list.find(',', at), list.size());
        out.push_back(list.substr(at, end - at));
        at = end + 1;
    }
    return out;
}

bool valid_modes(const std::string& list)
{
    if (list == "both")
        return true;
    for (const std::string& mode : split_modes(list))
        if (mode != "default" && mode != "cores" && mode != "1")
            return false;
    return true;
}

} // namespace

/// Seconds of a fixed chain of 400 M dependent additions (one core).
double spin_seconds()
{
    const auto start = std::chrono::steady_clock::now();
    volatile double sink = 0.0;
    double x = 0.0;
    for (long i = 0; i < 400'000'000; ++i)
        x += 1e-9 * static_cast<double>(i);
    sink = x;
    (void)sink;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// GB/s of copying a 64 MB buffer into another, 16 times (memory-bound, as
/// most of a job's steps are).
double copy_gbs()
{
    std::vector<char> a(64 << 20, 1), b(a.size(), 0);
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 16; ++k) {
        std::copy(a.begin(), a.end(), b.begin());
        a[static_cast<std::size_t>(k)] = b[a.size() - 1 - static_cast<std::size_t>(k)];
    }
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return 16.0 * static_cast<double>(a.size()) / s / 1e9;
}

/// In a process of its own: the jobs' peak memory (their maximum resident
/// set counts what a forked child starts with) must not hold the copy's
/// buffers.
void print_calibration(const char* when)
{
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid == 0) {
        const double spin = spin_seconds();
        std::printf("{\"bench\":\"job\",\"case\":\"calibration\",\"when\":\"%s\","
                    "\"spin_s\":%.3f,\"copy_gbs\":%.2f}\n",
                    when, spin, copy_gbs());
        std::fflush(stdout);
        _exit(0);
    }
    if (pid > 0)
        waitpid(pid, nullptr, 0);
}

int main(int argc, char** argv)
{
    int busy = 0, repeat = 1;
    std::string surface;
    std::vector<std::string> modes = {"default"};
    std::vector<int> widths;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--busy" && i + 1 < argc)
            busy = std::atoi(argv[++i]);
        else if (a == "--threads" && i + 1 < argc && valid_modes(argv[i + 1]))
            modes = std::string(argv[++i]) == "both" ? std::vector<std::string>{"default", "1"}
                                                     : split_modes(argv[i]);
        else if (a == "--repeat" && i + 1 < argc)
            repeat = std::max(1, std::atoi(argv[++i]));
        else if (a == "--surface" && i + 1 < argc)
            surface = argv[++i];
        else if (a == "400" || a == "1600" || a == "6000")
            widths.push_back(std::atoi(a.c_str()));
        else {
            std::fprintf(
                stderr, "usage: job_bench [--busy N] [--threads default,cores,1|both] [--repeat K] "
                        "[--surface points|triangles] [400|1600|6000]...\n");
            return 2;
        }
    }
    if (widths.empty())
        widths = {400, 1600};
    const std::vector<pid_t> busy_pids = start_busy(busy);
    print_calibration("before");
    for (int w : widths)
        for (int k = 0; k < repeat; ++k) {
            for (const std::string& mode : modes)
                run_case(job_case(w, surface), busy, mode);
        }
    print_calibration("after");
    stop_busy(busy_pids);
    return 0;
}

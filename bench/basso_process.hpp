#pragma once
// Benchmarks that time the basso executable as a user runs it: one process,
// its exit status, wall time and peak memory. Its stdout (the command's
// summary) goes to /dev/null so that it cannot break the benchmark's JSON
// lines; its stderr (progress) too unless `show_progress`.
#include <chrono>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

namespace bench {

struct ProcessResult {
    int exit = 0;           ///< exit status; 128 killed, or posix_spawn's error
    double wall_s = 0.0;    ///< from spawn to exit
    double peak_rss_mb = 0; ///< the process's maximum resident set
    double cpu_s = 0.0;     ///< user + system CPU seconds of the process
};

/// Runs BASSO_EXE with `args` (without the program name), the environment
/// of this process with `env` entries ("NAME=value") replacing or adding
/// variables of the same name.
inline ProcessResult run_basso(const std::vector<std::string>& args,
                               const std::vector<std::string>& env = {}, bool show_progress = false)
{
    std::vector<std::string> env_text;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        bool replaced = false;
        for (const std::string& mine : env)
            replaced =
                replaced || entry.compare(0, mine.find('=') + 1, mine, 0, mine.find('=') + 1) == 0;
        if (!replaced)
            env_text.push_back(entry);
    }
    env_text.insert(env_text.end(), env.begin(), env.end());
    std::vector<std::string> arg_text = {BASSO_EXE};
    arg_text.insert(arg_text.end(), args.begin(), args.end());
    std::vector<char*> argv, envp;
    for (std::string& a : arg_text)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    for (std::string& e : env_text)
        envp.push_back(e.data());
    envp.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    if (!show_progress)
        posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    ProcessResult r;
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    r.exit = posix_spawn(&pid, BASSO_EXE, &actions, nullptr, argv.data(), envp.data());
    if (r.exit == 0) {
        int status = 0;
        rusage usage{};
        wait4(pid, &status, 0, &usage);
        r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
        r.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
        const auto seconds = [](const timeval& t) {
            return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
        };
        r.cpu_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    posix_spawn_file_actions_destroy(&actions);
    return r;
}

} // namespace bench

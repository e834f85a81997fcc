#pragma once
/// The basso command line: one CLI11 App with a subcommand per job
/// (ARCHITECTURE.md, "Command line"). run() parses, dispatches, catches every
/// basso error, prints it as one line and returns the exit code:
/// 0 success, 1 the job failed on valid input, 2 bad input or usage.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace basso::cli {

/// Options every subcommand shares.
struct GlobalOptions {
    bool quiet = false;
    double max_memory_gb = 0.0; ///< --max-memory; 0: the machine's (or cgroup's) memory
};

/// A subcommand registers its options on `app` and returns the action to run
/// when it was chosen; the action returns the exit code.
using Action = std::function<int()>;
struct Command {
    CLI::App* app = nullptr;
    Action action;
};

Command add_relief_command(CLI::App& parent, const GlobalOptions& global);
Command add_machinable_command(CLI::App& parent, const GlobalOptions& global);
Command add_mill_command(CLI::App& parent, const GlobalOptions& global);
Command add_simulate_command(CLI::App& parent, const GlobalOptions& global);
Command add_run_command(CLI::App& parent, const GlobalOptions& global);
Command add_posts_command(CLI::App& parent, const GlobalOptions& global);
Command add_view_command(CLI::App& parent, const GlobalOptions& global);

int run(int argc, char** argv);

} // namespace basso::cli

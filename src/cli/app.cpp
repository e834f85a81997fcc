#include "app.hpp"
#include "common.hpp"

#include "basso/core/error.hpp"

#include <cstdio>
#include <exception>
#include <new>

namespace basso::cli {

namespace {

int report(const char* kind, const std::string& message, int code)
{
    std::fprintf(stderr, "basso: %s%s\n", kind, message.c_str());
    return code;
}

} // namespace

int run(int argc, char** argv)
{
    CLI::App app{"basso: bas-reliefs from 3D models and depth images, milled on CNC machines.\n"
                 "Units are millimetres (mm, mm/min) unless an option says otherwise."};
    app.set_version_flag("--version", std::string("basso ") + BASSO_VERSION);
    app.require_subcommand(1);
    GlobalOptions global;
    app.add_flag("-q,--quiet", global.quiet, "no progress output on stderr");
    app.add_option("--max-memory", global.max_memory_gb,
                   "refuse work estimated to need more memory than this (GB; default: the "
                   "machine's, or its cgroup limit)")
        ->check(CLI::PositiveNumber);

    std::vector<Command> commands = {
        add_relief_command(app, global), add_machinable_command(app, global),
        add_mill_command(app, global),   add_simulate_command(app, global),
        add_run_command(app, global),    add_posts_command(app, global),
        add_view_command(app, global),
    };
    for (Command& command : commands)
        if (!command.app->get_allow_extras()) // placeholders swallow everything
            command.app->fallthrough();       // --quiet may stand after the subcommand

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // CLI11's own message is one line; make it say basso and exit 2.
        return report("", std::string(e.what()) + " (see basso --help)", 2);
    }

    try {
        share_cores_with_load();
        for (Command& command : commands)
            if (command.app->parsed())
                return command.action();
    } catch (const InputError& e) {
        return report("", e.what(), 2);
    } catch (const JobError& e) {
        return report("", e.what(), 1);
    } catch (const NumericalError& e) {
        return report("numerical failure: ", e.what(), 1);
    } catch (const std::bad_alloc&) {
        return report("", "out of memory", 1);
    } catch (const std::exception& e) {
        return report("internal error: ", e.what(), 1);
    }
    return 2;
}

} // namespace basso::cli

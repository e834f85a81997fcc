#include "basso/core/resources.hpp"

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using namespace basso;

namespace {

/// Children that spin until killed (or for at most 20 s, should the test die).
std::vector<pid_t> start_spinning(int n)
{
    std::vector<pid_t> pids;
    for (int i = 0; i < n; ++i) {
        const pid_t pid = fork();
        if (pid == 0) {
            alarm(20);
            volatile unsigned long spin = 0;
            for (;;)
                spin = spin + 1;
        }
        REQUIRE(pid > 0);
        pids.push_back(pid);
    }
    return pids;
}

void stop(const std::vector<pid_t>& pids)
{
    for (const pid_t pid : pids)
        kill(pid, SIGKILL);
    for (const pid_t pid : pids)
        waitpid(pid, nullptr, 0);
}

} // namespace

TEST_CASE("other_runnable_tasks counts processes that are ready to run")
{
    if (!std::filesystem::exists("/proc/stat")) {
        WARN("no /proc/stat: nothing to count");
        CHECK(other_runnable_tasks() == 0);
        return;
    }
    CHECK(other_runnable_tasks() >= 0);
    const std::vector<pid_t> busy = start_spinning(2);
    usleep(50000); // let them start
    // Both stay runnable (running or queued) for as long as they live, so
    // every look sees them, whatever else the machine runs.
    const int seen = other_runnable_tasks();
    stop(busy);
    CHECK(seen >= 2);
}

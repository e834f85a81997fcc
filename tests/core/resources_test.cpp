#include "basso/core/resources.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace basso;

TEST_CASE("other_runnable_tasks counts processes that are ready to run")
{
    if (!std::filesystem::exists("/proc/stat")) {
        WARN("no /proc/stat: nothing to count");
        CHECK(other_runnable_tasks() == 0);
        return;
    }
    CHECK(other_runnable_tasks() >= 0);
    int seen = 0;
    {
        const test::BusyProcesses busy(2);
        // Both stay runnable (running or queued) for as long as they live,
        // so every look sees them, whatever else the machine runs.
        seen = other_runnable_tasks();
    }
    CHECK(seen >= 2);
}

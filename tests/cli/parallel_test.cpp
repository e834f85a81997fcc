// run_in_parallel, which writes a job's outputs side by side: every task runs
// exactly once, progress counts up to the number of tasks, a task that
// throws neither stops the others nor gets lost, and a cap on the threads holds.
#include "common.hpp"

#include "basso/core/error.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <omp.h>

using basso::cli::run_in_parallel;

TEST_CASE("run_in_parallel runs every task once and counts them done", "[cli]")
{
    for (int n : {0, 1, 2, 7, 100}) {
        std::vector<std::atomic<int>> runs(static_cast<std::size_t>(n));
        std::vector<std::function<void()>> tasks;
        for (int i = 0; i < n; ++i)
            tasks.push_back([&runs, i] { ++runs[static_cast<std::size_t>(i)]; });
        std::vector<std::size_t> seen;
        run_in_parallel(tasks, [&](std::size_t done) { seen.push_back(done); });
        for (const auto& r : runs)
            CHECK(r == 1);
        REQUIRE(seen.size() == static_cast<std::size_t>(n));
        for (std::size_t k = 0; k < seen.size(); ++k)
            CHECK(seen[k] == k + 1);
    }
}

TEST_CASE("run_in_parallel rethrows the first failure after the others ran", "[cli]")
{
    std::atomic<int> ran{0};
    std::vector<std::function<void()>> tasks = {
        [&] { ++ran; },
        [&] {
            ++ran;
            throw basso::InputError("a.png", "first");
        },
        [&] { ++ran; },
        [&] {
            ++ran;
            throw basso::InputError("b.png", "second");
        },
        [&] { ++ran; },
    };
    try {
        run_in_parallel(tasks, [](std::size_t) {});
        FAIL("no exception");
    } catch (const basso::InputError& e) {
        CHECK(std::string(e.what()).find("first") != std::string::npos);
    }
    CHECK(ran == 5);
}

namespace {

/// The most tasks that ran at once among 12 that sleep 5 ms each.
int most_at_once(int most_threads)
{
    std::atomic<int> running{0}, highest{0};
    std::vector<std::function<void()>> tasks(12, [&] {
        const int now = ++running;
        int seen = highest.load();
        while (now > seen && !highest.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        --running;
    });
    run_in_parallel(
        tasks, [](std::size_t) {}, most_threads);
    return highest.load();
}

} // namespace

TEST_CASE("run_in_parallel keeps to most_threads tasks at a time", "[cli]")
{
    omp_set_num_threads(4); // more threads than the caps, even on one core
    CHECK(most_at_once(1) == 1);
    const int two = most_at_once(2);
    CHECK((two >= 1 && two <= 2));
    CHECK(most_at_once(0) > 2); // no cap: the four threads overlap
}

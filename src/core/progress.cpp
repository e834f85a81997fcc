#include "basso/core/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <unistd.h>

namespace basso {

void Progress::update(std::string_view task, double fraction) const
{
    if (!m_callback)
        return;
    if (!(fraction >= 0.0)) // also catches NaN
        fraction = 0.0;
    m_callback(task, std::min(fraction, 1.0));
}

Progress Progress::part(double from, double to) const
{
    if (!m_callback)
        return {};
    Callback parent = m_callback;
    return Progress([parent, from, to](std::string_view task, double fraction) {
        parent(task, from + (to - from) * fraction);
    });
}

namespace {

/// Shared state of one console reporter: which task is showing and how far.
struct ConsoleState {
    bool tty = false;
    std::string task;
    int last_step = -1; // last printed step: percent on a TTY, quarter otherwise
    std::chrono::steady_clock::time_point last_draw{};
    std::chrono::steady_clock::time_point task_start{};
};

/// "about 1 min 20 s left" once a task has run 2 s and done 2 %: the time
/// so far scaled by what remains (work spread evenly over the fraction).
std::string time_left(const ConsoleState& state, double fraction)
{
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - state.task_start).count();
    if (elapsed < 2.0 || fraction < 0.02 || fraction >= 1.0)
        return {};
    const long left = std::lround(elapsed * (1.0 - fraction) / fraction);
    char text[48];
    if (left >= 3600)
        std::snprintf(text, sizeof text, "about %ld h %02ld min left", left / 3600, left / 60 % 60);
    else if (left >= 60)
        std::snprintf(text, sizeof text, "about %ld min %02ld s left", left / 60, left % 60);
    else
        std::snprintf(text, sizeof text, "about %ld s left", left);
    return text;
}

void start_task(ConsoleState& state, std::string_view task)
{
    if (task != state.task)
        state.task_start = std::chrono::steady_clock::now();
}

void draw_bar(ConsoleState& state, std::string_view task, double fraction)
{
    const int percent = static_cast<int>(fraction * 100.0);
    const auto now = std::chrono::steady_clock::now();
    const bool new_task = task != state.task;
    if (!new_task && percent == state.last_step)
        return;
    // Redraw at most 20 times a second, but always draw 100 %.
    if (!new_task && percent < 100 && now - state.last_draw < std::chrono::milliseconds(50))
        return;
    if (new_task && !state.task.empty() && state.last_step < 100)
        std::fputc('\n', stderr);
    start_task(state, task);
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%-28.*s [%s] %3d%% %-24s", static_cast<int>(task.size()), task.data(),
                 bar.c_str(), percent, time_left(state, fraction).c_str());
    if (percent >= 100)
        std::fputc('\n', stderr);
    std::fflush(stderr);
    state.task = std::string(task);
    state.last_step = percent;
    state.last_draw = now;
}

void print_line(ConsoleState& state, std::string_view task, double fraction)
{
    const int quarter = static_cast<int>(fraction * 4.0);
    if (task == state.task && quarter == state.last_step)
        return;
    start_task(state, task);
    const std::string left = time_left(state, fraction);
    std::fprintf(stderr, "%.*s: %d%%%s%s%s\n", static_cast<int>(task.size()), task.data(),
                 static_cast<int>(fraction * 100.0), left.empty() ? "" : " (", left.c_str(),
                 left.empty() ? "" : ")");
    state.task = std::string(task);
    state.last_step = quarter;
}

} // namespace

Progress console_progress(bool quiet)
{
    if (quiet)
        return {};
    auto state = std::make_shared<ConsoleState>();
    state->tty = isatty(STDERR_FILENO) != 0;
    return Progress([state](std::string_view task, double fraction) {
        if (state->tty)
            draw_bar(*state, task, fraction);
        else
            print_line(*state, task, fraction);
    });
}

} // namespace basso

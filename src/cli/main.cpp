// The basso executable: main() only hands over to the command-line layer,
// after making OpenMP's idle threads sleep instead of spin.
#include "app.hpp"

#include <cstdlib>

#include <unistd.h>

namespace {

// libgomp's idle threads spin for up to ~0.3 ms at every barrier before they
// sleep. On a machine doing other work that spinning takes the cores the
// remaining work needs: measured on 2 cores beside two busy processes, a
// 1000 x 1000 relief took 0.73 s with the default policy, 0.24 s with
// OMP_WAIT_POLICY=passive and 0.24 s on one thread (idle: 0.15, 0.14, 0.17 s).
// libgomp reads the policy once, when it is loaded, before main() runs, so
// the only way to change it is to set it and start again. A user's own
// setting is kept; if the re-exec fails, basso runs with the default policy.
void sleep_when_idle(char** argv)
{
    if (std::getenv("OMP_WAIT_POLICY") != nullptr)
        return;
    if (setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0)
        return;
    execv("/proc/self/exe", argv);
}

} // namespace

int main(int argc, char** argv)
{
    sleep_when_idle(argv);
    return basso::cli::run(argc, argv);
}

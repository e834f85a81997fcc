// The basso executable: main() only hands over to the command-line layer,
// after making OpenMP's idle threads sleep instead of spin and telling the
// allocator to keep the memory it is given.
#include "app.hpp"

#include <cstdlib>

#include <malloc.h>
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

// A job allocates and frees per-cell arrays of tens of MB at every step.
// glibc maps large blocks of their own (from 128 kB; the threshold rises
// only as such blocks are freed), returns each to the kernel when it is
// freed, and the next one is faulted in again, 4 kB at a time. Blocks up to
// 32 MB (glibc's ceiling for this setting) therefore come from the heap, which
// is never trimmed: freed memory serves the next array without a fault. (On a
// virtual machine, faults are dear: measured here, 1.9 GB/s for 4 kB pages and
// 0.43 GB/s for transparent huge pages the first time the process touches
// them, which is why no buffer asks for huge pages any more.)
void keep_freed_memory()
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, -1); // -1: never trim
#endif
}

} // namespace

int main(int argc, char** argv)
{
    sleep_when_idle(argv);
    keep_freed_memory();
    return basso::cli::run(argc, argv);
}

#pragma once
/// What the machine gives this process, for estimates made before big work.
#include <string>

namespace basso {

/// Bytes of memory this process may use: the machine's physical memory, or
/// the limit of its control group (cgroup v2 memory.max, v1
/// memory.limit_in_bytes) where one is set and lower.
double memory_limit_bytes();

/// The process's resident memory now (bytes, /proc/self/statm; 0 if unknown).
double resident_bytes();

/// Tasks on the machine that are ready to run besides the calling thread:
/// /proc/stat's procs_running less one, the least of three looks one after
/// another (a thread that is just going to sleep is not counted), about
/// 20 us each on 2 cores (no look waits: on a busy machine a thread that
/// sleeps may wait for a core to run again). 0 where it cannot be read.
int other_runnable_tasks();

/// "31 GB", "850 MB", "12 kB": two significant figures, decimal units.
std::string format_bytes(double bytes);

} // namespace basso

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

/// "31 GB", "850 MB", "12 kB": two significant figures, decimal units.
std::string format_bytes(double bytes);

} // namespace basso

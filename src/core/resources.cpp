#include "basso/core/resources.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace basso {

namespace {

/// A limit file's number of bytes; 0 for "max", a missing file or junk.
double cgroup_limit(const char* path)
{
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max")
        return 0.0;
    try {
        return std::stod(text);
    } catch (...) {
        return 0.0;
    }
}

} // namespace

double memory_limit_bytes()
{
    const double physical =
        static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
    double limit = physical > 0 ? physical : 0.0;
    for (const char* path :
         {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
        const double cgroup = cgroup_limit(path);
        // cgroup v1 reports "no limit" as a huge number: only a lower one counts.
        if (cgroup > 0 && (limit == 0.0 || cgroup < limit))
            limit = cgroup;
    }
    return limit;
}

double resident_bytes()
{
    std::ifstream in("/proc/self/statm");
    double total = 0, resident = 0;
    if (!(in >> total >> resident))
        return 0.0;
    return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

int other_runnable_tasks()
{
    int least = -1;
    for (int look = 0; look < 3; ++look) {
        std::ifstream in("/proc/stat");
        std::string line;
        int running = -1;
        while (std::getline(in, line))
            if (line.rfind("procs_running ", 0) == 0) {
                running = std::atoi(line.c_str() + 14);
                break;
            }
        if (running < 1)
            return 0;
        least = least < 0 ? running - 1 : std::min(least, running - 1);
    }
    return std::max(least, 0);
}

std::string format_bytes(double bytes)
{
    const char* units[] = {"B", "kB", "MB", "GB", "TB"};
    int u = 0;
    while (u < 4 && bytes >= 1000.0) {
        bytes /= 1000.0;
        ++u;
    }
    char text[32];
    std::snprintf(text, sizeof text, bytes < 10.0 && u > 0 ? "%.1f %s" : "%.0f %s", bytes,
                  units[u]);
    return text;
}

} // namespace basso

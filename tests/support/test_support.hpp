#pragma once
/// Helpers shared by the test executables: paths to fixtures, temporary
/// folders, seeded random height fields, running the basso executable.
#include "basso/core/error.hpp"
#include "basso/core/height_field.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace basso::test {

/// tests/data/<name>
std::filesystem::path data_path(const std::string& name);
/// A model unpacked from Debian's libcgal-demo (armadillo.off, bunny00.off,
/// elephant.off, sphere.off). FAILs with a clear message when it is missing:
/// scripts/setup installs the package.
std::filesystem::path cgal_data_path(const std::string& name);

/// A fresh, empty folder under the system temp folder, removed when the
/// object dies.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const noexcept { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }
    /// Names of the files in the folder, one a line, sorted (to check for
    /// stray output).
    std::string listing() const;

private:
    std::filesystem::path m_path;
};

/// rows x cols heights uniform in [lo, hi], all foreground, fixed seed.
HeightField random_field(int rows, int cols, double pixel, float lo, float hi, std::uint32_t seed);

/// Result of running the basso executable.
struct RunResult {
    int exit_code = -1;
    std::string out; // stdout
    std::string err; // stderr
};
/// Runs `basso <args>` through /bin/sh (quote as needed) with stdin closed;
/// `env` goes before the command ("OMP_NUM_THREADS=1", "env -u VAR").
RunResult run_basso(const std::string& args, const std::string& env = "");

/// Child processes that each spin on a core until this object goes (or for
/// at most 60 s, should the test die): a machine busy with other work.
class BusyProcesses {
public:
    explicit BusyProcesses(int count);
    ~BusyProcesses();
    BusyProcesses(const BusyProcesses&) = delete;
    BusyProcesses& operator=(const BusyProcesses&) = delete;

private:
    std::vector<int> m_pids;
};

/// `path` in single quotes, for run_basso's shell (paths hold no quotes).
inline std::string quoted(const std::filesystem::path& path)
{
    // Appended, not "'" + s + "'": GCC 12's -Wrestrict misfires on that at -O3.
    std::string out(1, '\'');
    out += path.string();
    out += '\'';
    return out;
}

/// Reads a whole file as bytes ("" if it does not exist).
std::string read_file(const std::filesystem::path& path);
/// Writes bytes to a file (plain, not atomic: for fixtures).
void write_file(const std::filesystem::path& path, const std::string& bytes);

/// The example job examples/<name> with its relative paths (mesh, image,
/// tools) made absolute and each `from` text replaced by `to` (REQUIREs that
/// the example still has it), written as dir/<name>.
std::filesystem::path example_job(const TempDir& dir, const std::string& name,
                                  const std::vector<std::pair<std::string, std::string>>& changes);

/// What `field` reads of the InputError `f` throws, "other" for any other
/// exception, "" when it throws nothing.
template <typename F, typename Field> std::string input_error_field(F&& f, Field field)
{
    try {
        f();
    } catch (const InputError& e) {
        return field(e);
    } catch (...) {
        return "other";
    }
    return "";
}

/// The source() of the InputError `f` throws ("stepover", "--stock", ...).
template <typename F> std::string error_source(F&& f)
{
    return input_error_field(f, [](const InputError& e) { return std::string(e.source()); });
}

/// The location() of the InputError `f` throws ("coin.rim.width_mm", ...).
template <typename F> std::string error_location(F&& f)
{
    return input_error_field(f, [](const InputError& e) { return std::string(e.location()); });
}

} // namespace basso::test

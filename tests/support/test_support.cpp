#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace basso::test {

namespace fs = std::filesystem;

fs::path data_path(const std::string& name)
{
    return fs::path(BASSO_TEST_DATA_DIR) / name;
}

fs::path cgal_data_path(const std::string& name)
{
    // The archive unpacks into nested folders; find the file wherever it is.
    const fs::path root(BASSO_CGAL_DATA_DIR);
    std::error_code ec;
    if (fs::is_directory(root, ec)) {
        for (const auto& entry : fs::recursive_directory_iterator(root, ec))
            if (entry.path().filename() == name)
                return entry.path();
    }
    FAIL("test model " << name << " not found under " << root
                       << " (install Debian's libcgal-demo: scripts/setup)");
    return {};
}

TempDir::TempDir()
{
    std::string pattern = (fs::temp_directory_path() / "basso-test-XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (!mkdtemp(buffer.data()))
        throw std::runtime_error("cannot create a temporary folder");
    m_path = buffer.data();
}

TempDir::~TempDir()
{
    std::error_code ec;
    fs::remove_all(m_path, ec);
}

std::string TempDir::listing() const
{
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(m_path))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    std::string text;
    for (const auto& name : names)
        text += name + "\n";
    return text;
}

HeightField random_field(int rows, int cols, double pixel, float lo, float hi, std::uint32_t seed)
{
    HeightField field(rows, cols, pixel);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> dist(lo, hi);
    for (float& h : field.heights())
        h = dist(rng);
    return field;
}

std::string read_file(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void write_file(const fs::path& path, const std::string& bytes)
{
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

BusyProcesses::BusyProcesses(int count)
{
    for (int i = 0; i < count; ++i) {
        const pid_t pid = fork();
        if (pid == 0) {
            alarm(60);
            volatile unsigned long spin = 0;
            for (;;)
                spin = spin + 1;
        }
        REQUIRE(pid > 0);
        m_pids.push_back(pid);
    }
    usleep(50000); // let them start
}

BusyProcesses::~BusyProcesses()
{
    for (const int pid : m_pids)
        kill(pid, SIGKILL);
    for (const int pid : m_pids)
        waitpid(pid, nullptr, 0);
}

RunResult run_basso(const std::string& args, const std::string& env)
{
    TempDir capture;
    const fs::path out = capture / "stdout";
    const fs::path err = capture / "stderr";
    const std::string command = env + " '" + BASSO_EXE + "' " + args + " </dev/null >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    RunResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_file(out);
    result.err = read_file(err);
    return result;
}

fs::path example_job(const TempDir& dir, const std::string& name,
                     const std::vector<std::pair<std::string, std::string>>& changes)
{
    const fs::path examples = fs::path(BASSO_SOURCE_DIR) / "examples";
    std::string text = read_file(examples / name);
    REQUIRE(!text.empty());
    for (const auto& [from, to] : changes) {
        const auto at = text.find(from);
        INFO("the example " << name << " no longer has '" << from << "'");
        REQUIRE(at != std::string::npos);
        text.replace(at, from.size(), to);
    }
    for (const std::string key : {"mesh = \"", "image = \"", "tools = \""}) {
        const auto at = text.find(key);
        if (at != std::string::npos)
            text.insert(at + key.size(), examples.string() + "/");
    }
    const fs::path job = dir / name;
    write_file(job, text);
    return job;
}

} // namespace basso::test

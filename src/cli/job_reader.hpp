#pragma once
// Reading one table of a job file (TOML) so that every error names the job
// file, the line and the full key ("operation[2].stepover"), and every key
// the job does not know is an error instead of being silently ignored.
#include <toml++/toml.h>

#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace basso::cli {

class JobTable {
public:
    /// `table` of job file `file`; `prefix` is its key path ("stock", "" for
    /// the root), used in messages.
    JobTable(const toml::table& table, std::string file, std::string prefix);

    /// A number (integer or float), finite. Throws InputError naming the key
    /// for a wrong type or a non-finite value.
    std::optional<double> number(std::string_view key);
    /// number() that must be > 0 (or >= 0 with `allow_zero`).
    std::optional<double> positive(std::string_view key, bool allow_zero = false);
    std::optional<std::string> text(std::string_view key);
    std::optional<bool> boolean(std::string_view key);
    std::optional<int> integer(std::string_view key, int min, int max);
    /// A string, or a number written as a string with a unit ("10%"); numbers
    /// are returned in their shortest text form.
    std::optional<std::string> text_or_number(std::string_view key);
    /// A sub-table (nullptr if absent); throws if the key is not a table.
    const toml::table* table(std::string_view key);
    /// An array of tables (nullptr if absent).
    const toml::array* table_array(std::string_view key);
    /// Marks `key` as known without reading it.
    void allow(std::string_view key) { m_seen.insert(std::string(key)); }

    /// Throws InputError for the first key that was never asked for.
    void check_unknown() const;

    /// "prefix.key" (or "key" at the root).
    std::string full_key(std::string_view key) const;
    /// Throws InputError(file, line of `key` (or of the table), "key 'full': problem").
    [[noreturn]] void fail(std::string_view key, const std::string& problem) const;
    const std::string& file() const noexcept { return m_file; }
    const std::string& prefix() const noexcept { return m_prefix; }

private:
    const toml::node* get(std::string_view key);

    const toml::table& m_table;
    std::string m_file;
    std::string m_prefix;
    std::set<std::string, std::less<>> m_seen;
};

/// Parses a TOML file; throws InputError(file, line, problem) on a syntax error
/// or a file that cannot be read.
toml::table parse_job_toml(const std::string& file);

} // namespace basso::cli

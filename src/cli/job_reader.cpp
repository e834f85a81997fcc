#include "job_reader.hpp"

#include "basso/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace basso::cli {

JobTable::JobTable(const toml::table& table, std::string file, std::string prefix)
    : m_table(table), m_file(std::move(file)), m_prefix(std::move(prefix))
{
}

std::string JobTable::full_key(std::string_view key) const
{
    return m_prefix.empty() ? std::string(key) : m_prefix + "." + std::string(key);
}

void JobTable::fail(std::string_view key, const std::string& problem) const
{
    const toml::node* node = key.empty() ? nullptr : m_table.get(key);
    const auto& where = node ? node->source() : m_table.source();
    const std::string line = where.begin.line > 0 ? std::to_string(where.begin.line) : "";
    const std::string name = key.empty() ? (m_prefix.empty() ? "job" : m_prefix) : full_key(key);
    throw InputError(m_file, line, "key '" + name + "': " + problem);
}

const toml::node* JobTable::get(std::string_view key)
{
    m_seen.insert(std::string(key));
    return m_table.get(key);
}

std::optional<double> JobTable::number(std::string_view key)
{
    const toml::node* node = get(key);
    if (!node)
        return std::nullopt;
    if (!node->is_number())
        fail(key, "must be a number");
    const double value = node->value<double>().value_or(NAN);
    if (!std::isfinite(value))
        fail(key, "must be a finite number");
    return value;
}

std::optional<double> JobTable::positive(std::string_view key, bool allow_zero)
{
    const auto value = number(key);
    if (value && !(*value > 0.0 || (allow_zero && *value == 0.0)))
        fail(key, allow_zero ? "must be 0 or more" : "must be greater than 0");
    return value;
}

std::optional<std::string> JobTable::text(std::string_view key)
{
    const toml::node* node = get(key);
    if (!node)
        return std::nullopt;
    if (!node->is_string())
        fail(key, "must be a string");
    return node->value<std::string>();
}

std::optional<bool> JobTable::boolean(std::string_view key)
{
    const toml::node* node = get(key);
    if (!node)
        return std::nullopt;
    if (!node->is_boolean())
        fail(key, "must be true or false");
    return node->value<bool>();
}

std::optional<int> JobTable::integer(std::string_view key, int min, int max)
{
    const toml::node* node = get(key);
    if (!node)
        return std::nullopt;
    if (!node->is_integer())
        fail(key, "must be a whole number");
    const auto value = node->value<long long>().value_or(0);
    if (value < min || value > max)
        fail(key, "must be between " + std::to_string(min) + " and " + std::to_string(max));
    return static_cast<int>(value);
}

std::optional<std::string> JobTable::text_or_number(std::string_view key)
{
    const toml::node* node = m_table.get(key);
    if (node && node->is_number()) {
        const double value = *number(key);
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.17g", value);
        return std::string(buffer);
    }
    if (node && !node->is_string())
        fail(key, "must be a number (mm) or a string such as \"10%\"");
    return text(key);
}

const toml::table* JobTable::table(std::string_view key)
{
    const toml::node* node = get(key);
    if (node && !node->is_table())
        fail(key, "must be a table ([" + full_key(key) + "])");
    return node ? node->as_table() : nullptr;
}

const toml::array* JobTable::table_array(std::string_view key)
{
    const toml::node* node = get(key);
    if (!node)
        return nullptr;
    const toml::array* array = node->as_array();
    if (!array || !array->is_array_of_tables())
        fail(key, "must be a list of tables ([[" + full_key(key) + "]])");
    return array;
}

void JobTable::check_unknown() const
{
    for (const auto& [key, node] : m_table)
        if (m_seen.find(key.str()) == m_seen.end()) {
            (void)node;
            fail(key.str(), "unknown key (see README.md, \"Job files\")");
        }
}

toml::table parse_job_toml(const std::string& file)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(file, "the job file does not exist or is not a file");
    try {
        return toml::parse_file(file);
    } catch (const toml::parse_error& e) {
        throw InputError(file, std::to_string(e.source().begin.line), std::string(e.description()));
    }
}

} // namespace basso::cli

#include "basso/core/error.hpp"

namespace basso {

namespace {
std::string format_input_error(const std::string& source, const std::string& location,
                               const std::string& problem)
{
    std::string text = source;
    if (!location.empty())
        text += ":" + location;
    return text + ": " + problem;
}
} // namespace

InputError::InputError(std::string source, std::string location, std::string problem)
    : Error(format_input_error(source, location, problem)), m_source(std::move(source)),
      m_location(std::move(location)), m_problem(std::move(problem))
{
}

} // namespace basso

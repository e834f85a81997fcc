#pragma once
/// The one exception hierarchy of basso. Library code throws these; only the
/// command-line tool catches them, prints one line and maps them to an exit code:
///   InputError       -> 2  (bad file, parameter or usage)
///   everything else  -> 1  (the job failed on valid input)
#include <stdexcept>
#include <string>

namespace basso {

/// Base of every basso error.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Bad input: a file that cannot be read or is malformed, a parameter out of
/// range. `source` names the file or the option ("--ratio", "job.toml"),
/// `location` the line, key or field inside it (may be empty).
/// what() reads "source:location: problem" (or "source: problem").
class InputError : public Error {
public:
    InputError(std::string source, std::string location, std::string problem);
    InputError(std::string source, std::string problem)
        : InputError(std::move(source), std::string(), std::move(problem))
    {
    }

    const std::string& source() const noexcept { return m_source; }
    const std::string& location() const noexcept { return m_location; }
    const std::string& problem() const noexcept { return m_problem; }

private:
    std::string m_source;
    std::string m_location;
    std::string m_problem;
};

/// A numerical method did not converge or produced non-finite values.
class NumericalError : public Error {
public:
    explicit NumericalError(const std::string& message) : Error(message) {}
};

/// Valid input, but the job cannot be done (e.g. the tool cannot reach, the
/// relief is deeper than the flute length).
class JobError : public Error {
public:
    explicit JobError(const std::string& message) : Error(message) {}
};

} // namespace basso

// Errors that carry enough context to become one clear message, and the
// exit codes they map to at the top of the CLI.
#pragma once

#include <stdexcept>
#include <string>

namespace gc {

enum class ExitCode : int {
    Ok = 0,
    Failure = 1,       // the work itself failed (a run diverged, a tool is missing)
    Usage = 2,         // the command line is malformed: unknown command or option
    InvalidInput = 3,  // well-formed, but a value is out of range or inconsistent
    Busy = 75,         // a case is being run by another process (EX_TEMPFAIL: try again later)
    Interrupted = 130,
};

// Malformed command line; `usage` is the usage line to print with it.
class UsageError : public std::runtime_error {
public:
    UsageError(const std::string& message, std::string usage = {})
        : std::runtime_error(message), usage_(std::move(usage)) {}
    const std::string& usage() const { return usage_; }

private:
    std::string usage_;
};

// A value out of its allowed range, a missing input file, an inconsistent spec.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The requested work could not be done.
class Failure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Another process is doing it: a campaign folder or case directory is locked.
class Busy : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace gc

// Boost.Program_options glue shared by the command handlers: --help,
// parse errors as UsageError, range checks as InputError.
#pragma once

#include "cli/Command.hpp"

#include <boost/program_options.hpp>

#include <optional>
#include <string>

namespace gc::cli {

namespace po = boost::program_options;

// Parses args against desc (to which --help is added). Returns nullopt when
// --help was asked for and printed. `usage` is the command's usage line.
std::optional<po::variables_map> parseOptions(
    po::options_description desc, const Args& args, const std::string& usage, Context& ctx,
    const po::positional_options_description& positional = {});

// Throws InputError "<option> = <value> is out of range: allowed <allowed>"
// unless ok.
void requireInRange(bool ok, const std::string& option, double value, const std::string& allowed);

}  // namespace gc::cli

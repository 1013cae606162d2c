#include "cli/Command.hpp"

#include "common/Errors.hpp"
#include "common/Suggest.hpp"

#include <fmt/ostream.h>

#include <ostream>

namespace gc::cli {

namespace {

void printHelp(const std::vector<Command>& table, const std::string& program, std::ostream& os) {
    fmt::print(os, "usage: {} <command> [options]\n\ncommands:\n", program);
    for (const auto& c : table) fmt::print(os, "  {:<12} {}\n", c.name, c.summary);
    fmt::print(os, "\n'{} <command> --help' shows a command's options; '@FILE' anywhere stands for\n"
                   "the arguments written in FILE (one or more a line, '#' starts a comment line).\n",
               program);
}

std::vector<std::string> namesOf(const std::vector<Command>& table) {
    std::vector<std::string> names;
    for (const auto& c : table) names.push_back(c.name);
    return names;
}

}  // namespace

int dispatch(const std::vector<Command>& table, const std::string& program, const Args& args,
             Context& ctx) {
    if (args.empty()) {
        printHelp(table, program, ctx.err);
        throw UsageError(fmt::format("{}: a command is required", program));
    }
    const std::string& name = args.front();
    if (name == "--help" || name == "-h" || name == "help") {
        printHelp(table, program, ctx.out);
        return static_cast<int>(ExitCode::Ok);
    }
    for (const auto& c : table) {
        if (c.name == name) return c.handler(Args(args.begin() + 1, args.end()), ctx);
    }
    std::string message = fmt::format("{}: unknown command '{}'", program, name);
    if (auto guess = closestMatch(name, namesOf(table))) {
        message += fmt::format(" (did you mean '{}'?)", *guess);
    }
    throw UsageError(message, fmt::format("'{} --help' lists the commands", program));
}

}  // namespace gc::cli

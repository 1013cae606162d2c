// The subcommand table: {name, summary, handler}, which also prints the
// help (as ninja's tool table does). A command with subcommands dispatches
// through a table of its own.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace gc::cli {

struct Context {
    std::ostream& out;
    std::ostream& err;
};

using Args = std::vector<std::string>;
using Handler = std::function<int(const Args& args, Context& ctx)>;

struct Command {
    std::string name;
    std::string summary;
    Handler handler;
};

// Runs the command named by args[0] of `table`. `program` is the command
// path for help and errors ("collapse", "collapse closures").
int dispatch(const std::vector<Command>& table, const std::string& program, const Args& args,
             Context& ctx);

}  // namespace gc::cli

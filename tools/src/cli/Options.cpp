#include "cli/Options.hpp"

#include "common/Errors.hpp"

#include <fmt/ostream.h>

namespace gc::cli {

std::optional<po::variables_map> parseOptions(
    po::options_description desc, const Args& args, const std::string& usage, Context& ctx,
    const po::positional_options_description& positional) {
    desc.add_options()("help,h", "show this help");
    po::variables_map vm;
    try {
        po::store(po::command_line_parser(args).options(desc).positional(positional).run(), vm);
        if (vm.count("help")) {
            fmt::print(ctx.out, "usage: {}\n\n{}", usage, fmt::streamed(desc));
            return std::nullopt;
        }
        po::notify(vm);
    } catch (const po::error& e) {
        throw UsageError(e.what(), "usage: " + usage);
    }
    return vm;
}

void requireInRange(bool ok, const std::string& option, double value, const std::string& allowed) {
    if (!ok) {
        throw InputError(
            fmt::format("{} = {:g} is out of range: allowed {}", option, value, allowed));
    }
}

}  // namespace gc::cli

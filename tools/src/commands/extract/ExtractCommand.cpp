#include "commands/extract/ExtractCommand.hpp"

#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "results/Extraction.hpp"

#include <fmt/ostream.h>

namespace gc::cli {

int extract(const Args& args, Context& ctx) {
    const std::string usage = "collapse extract CASE_DIR... [--out FILE.h5]";
    std::vector<std::string> cases;
    std::string out;
    po::options_description desc("options");
    desc.add_options()
        ("case", po::value(&cases)->required()->multitoken(), "run directories")
        ("out", po::value(&out), "output file, for a single run (default: <case>/results.h5)");
    po::positional_options_description positional;
    positional.add("case", -1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;
    if (!out.empty() && cases.size() != 1) {
        throw UsageError("--out names one file: give a single run", "usage: " + usage);
    }
    for (const auto& c : cases) {
        const std::filesystem::path file =
            out.empty() ? std::filesystem::path(c) / "results.h5" : std::filesystem::path(out);
        extractRun(c, file);
        fmt::print(ctx.out, "wrote {}\n", file.string());
    }
    return 0;
}

}  // namespace gc::cli

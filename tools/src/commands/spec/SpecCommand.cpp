#include "commands/spec/SpecCommand.hpp"

#include "cli/Options.hpp"
#include "spec/CaseSpec.hpp"

#include <fmt/ostream.h>

#include <algorithm>

namespace gc::cli {

namespace {

// Pipes would split a Markdown table's cell.
std::string cell(const std::string& text) {
    std::string out;
    for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
}

void printMarkdown(std::ostream& out) {
    fmt::print(out,
               "# Case spec keys\n\n"
               "Every key of a case spec (`cases/*.ini`, and `--set key=value` on the\n"
               "command line): its type, its default when a spec leaves it out, the values\n"
               "it allows, what it means and where the generated case carries it. The\n"
               "table is the one the spec is checked by; this page is written by\n"
               "`collapse spec --markdown > docs/spec-keys.md`, and a test holds it to\n"
               "the code. A key may be given bare (`b`) where one section has it.\n\n"
               "| key | type | default | allowed | meaning | in the case |\n"
               "|---|---|---|---|---|---|\n");
    for (const auto& k : specKeys()) {
        fmt::print(out, "| `{}` | {} | {} | {} | {} | {} |\n", k.name, k.type, cell(k.defaultValue),
                   cell(k.allowed), cell(k.meaning), k.entry.empty() ? "" : "`" + k.entry + "`");
    }
}

void printText(std::ostream& out) {
    std::size_t width = 0;
    for (const auto& k : specKeys()) width = std::max(width, k.name.size());
    for (const auto& k : specKeys()) {
        fmt::print(out, "{:<{}}  {:<7}  default {:<10}  allowed {}\n{:<{}}  {}\n", k.name, width, k.type,
                   k.defaultValue, k.allowed, "", width, k.meaning);
    }
}

}  // namespace

int spec(const Args& args, Context& ctx) {
    const std::string usage = "collapse spec [--markdown]";
    po::options_description desc("options");
    desc.add_options()("markdown", "print the table as docs/spec-keys.md");
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    if (vm->count("markdown")) {
        printMarkdown(ctx.out);
    } else {
        printText(ctx.out);
    }
    return 0;
}

}  // namespace gc::cli

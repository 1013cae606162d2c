// `collapse figures`: the paper's Figs. 4 and 5 for one run, at the
// experiment's measured times by default.
#include "commands/figures/FiguresCommand.hpp"

#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "report/FieldFigures.hpp"

#include <fmt/ostream.h>

namespace gc::cli {

int figures(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse figures RUN_DIR --out DIR [--times T...] [--color p_d|c|us|slip] "
        "[--packing loose|dense --experiments DIR] [--reference-data DIR]";
    FieldFigureRequest request;
    std::string run, out, packing, experiments, referenceData = GC_REFERENCE_DATA_DEFAULT;
    po::options_description desc("options");
    desc.add_options()
        ("run", po::value(&run)->required(), "a run directory with written times")
        ("out", po::value(&out)->required(), "folder for the PNGs")
        ("times", po::value(&request.times)->multitoken(),
         "times to draw, the written time nearest each (default: the experiment's, else every written time)")
        ("color", po::value(&request.colour)->default_value(request.colour), "colour map: p_d, c, us (|u_s|), slip (|u_f - u_s|)")
        ("packing", po::value(&packing), "loose or dense: draws the experiment's free surfaces")
        ("experiments", po::value(&experiments), "folder of the digitized Rondon et al. (2011) files")
        ("reference-data", po::value(&referenceData)->default_value(referenceData), "the project's reference-data folder");
    po::positional_options_description positional;
    positional.add("run", 1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;
    if (packing.empty() != experiments.empty()) {
        throw UsageError("--packing and --experiments go together", "usage: " + usage);
    }
    if (!packing.empty() && packing != "loose" && packing != "dense") {
        throw InputError(fmt::format("--packing {}: allowed loose, dense", packing));
    }

    request.run = run;
    request.out = out;
    request.title = std::filesystem::path(run).filename().string();
    if (!packing.empty()) {
        request.surfaces = profilesOf(
            loadExperiments(experiments, std::filesystem::path(referenceData) / "rondon2011.ini"), packing);
    }
    if (request.times.empty()) {
        for (const auto& s : request.surfaces) request.times.push_back(s.time);
        if (request.times.empty()) request.times = writtenTimes(run);
    }
    for (const auto& f : drawFieldFigures(request)) {
        fmt::print(ctx.out, "wrote {} (t = {:g} s)\n", f.png.string(), f.time);
    }
    return 0;
}

int animate(const Args& args, Context& ctx) {
    const std::string usage = "collapse animate RUN_DIR --out FILE.mp4 [--color p_d|c|us|slip] [--fps N]";
    FieldFigureRequest request;
    std::string run, out;
    int fps = 8;
    po::options_description desc("options");
    desc.add_options()
        ("run", po::value(&run)->required(), "a run directory with written times")
        ("out", po::value(&out)->required(), "the MP4 file; its frames go to <file>.frames/")
        ("color", po::value(&request.colour)->default_value(request.colour), "colour map: p_d, c, us (|u_s|), slip (|u_f - u_s|)")
        ("fps", po::value(&fps)->default_value(fps), "frames (written times) per second of video, 1 to 60");
    po::positional_options_description positional;
    positional.add("run", 1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;
    if (fps < 1 || fps > 60) throw InputError(fmt::format("--fps {} is out of range: allowed 1 to 60", fps));
    request.run = run;
    request.out = out + ".frames";
    request.title = std::filesystem::path(run).filename().string();
    drawAnimation(request, out, fps);
    fmt::print(ctx.out, "wrote {}\n", out);
    return 0;
}

}  // namespace gc::cli

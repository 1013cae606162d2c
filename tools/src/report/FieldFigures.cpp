#include "report/FieldFigures.hpp"

#include "common/Errors.hpp"
#include "common/Process.hpp"
#include "common/Table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace gc {

namespace fs = std::filesystem;

namespace {

std::string figureScript() {
    const char* configured = std::getenv("GC_FIELD_FIGURES_SCRIPT");
    return configured ? configured : GC_FIELD_FIGURES_SCRIPT_DEFAULT;
}

fs::path foamFileOf(const fs::path& run) {
    for (const auto& entry : fs::directory_iterator(run)) {
        if (entry.path().extension() == ".foam") return entry.path();
    }
    throw Failure(fmt::format("{}: no <case>.foam file (cases written by collapse generate have one)",
                              run.string()));
}

// Each measured surface as a CSV of x, h [m] for the script; "TIME=CSV" arguments.
std::vector<std::string> surfaceArguments(const FieldFigureRequest& r) {
    std::vector<std::string> args;
    for (const auto& s : r.surfaces) {
        Table table{{"x", "h"}, {}};
        for (const auto& p : s.points) table.rows.push_back({p.x, p.y});
        const fs::path csv = r.out / fmt::format("experiment_t{:g}.csv", s.time);
        writeCsvFile(table, csv);
        args.push_back(fmt::format("{:.17g}={}", s.time, fs::absolute(csv).string()));
    }
    return args;
}

void requireProgram(const std::string& program, const std::string& why) {
    if (!programAvailable(program)) throw Failure(fmt::format("'{}' not found: {}", program, why));
}

// The script's "<time> <png>" lines.
std::vector<FieldFigure> figuresListedIn(const fs::path& log) {
    std::vector<FieldFigure> figures;
    std::istringstream lines(readTextFile(log));
    for (std::string line; std::getline(lines, line);) {
        std::istringstream fields(line);
        FieldFigure f;
        std::string png;
        if (fields >> f.time >> png && png.size() > 4 && png.compare(png.size() - 4, 4, ".png") == 0) {
            f.png = png;
            figures.push_back(std::move(f));
        }
    }
    return figures;
}

// Runs the figure script on the run of `r` with `mode` arguments (the times,
// or --animate); the figures it drew, in order.
std::vector<FieldFigure> runFigureScript(const FieldFigureRequest& r, const std::vector<std::string>& mode) {
    requireProgram("pvpython", "field figures need ParaView's Python (Debian packages paraview and "
                               "python3-paraview; scripts/setup installs them)");
    const auto& colours = fieldFigureColours();
    if (std::find(colours.begin(), colours.end(), r.colour) == colours.end()) {
        throw InputError(fmt::format("--color {}: allowed {}", r.colour, fmt::join(colours, ", ")));
    }
    const fs::path foam = foamFileOf(r.run);
    // A parallel run still going (or not reconstructed) has its times in processor*/ only.
    const bool reconstructed = hasWrittenTimes(r.run);
    const bool decomposed = !reconstructed && hasWrittenTimes(r.run / "processor0");
    if (!reconstructed && !decomposed) {
        throw Failure(fmt::format("{}: no written time to draw", r.run.string()));
    }
    fs::create_directories(r.out);
    std::vector<std::string> argv{"pvpython", figureScript(), "--foam", fs::absolute(foam).string(),
                                  "--out", fs::absolute(r.out).string(), "--color", r.colour, "--title", r.title};
    if (decomposed) argv.push_back("--decomposed");
    argv.insert(argv.end(), mode.begin(), mode.end());
    // The figures are read back from this run's log alone (runProcess appends).
    const fs::path log = r.out / "figures.log";
    fs::remove(log);
    const auto result = runProcess(argv, r.out, log);
    if (result.exitCode != 0) {
        throw Failure(fmt::format("pvpython failed drawing the fields of {} (exit {}):\n{}", r.run.string(),
                                  result.exitCode, tailOfFile(log, 12)));
    }
    return figuresListedIn(log);
}

}  // namespace

const std::vector<std::string>& fieldFigureColours() {
    static const std::vector<std::string> colours{"p_d", "c", "us", "slip"};
    return colours;
}

std::vector<FieldFigure> drawFieldFigures(const FieldFigureRequest& r) {
    fs::create_directories(r.out);
    std::vector<std::string> mode{"--times"};
    for (double t : r.times) mode.push_back(fmt::format("{:.17g}", t));
    mode.push_back("--experiment");
    for (auto& a : surfaceArguments(r)) mode.push_back(std::move(a));
    return runFigureScript(r, mode);
}

void drawAnimation(const FieldFigureRequest& r, const fs::path& video, int framesPerSecond) {
    requireProgram("ffmpeg", "the animation needs ffmpeg (Debian package ffmpeg; scripts/setup installs it)");
    const auto frames = runFigureScript(r, {"--animate"});
    if (frames.empty()) throw Failure(fmt::format("{}: no frame drawn", r.run.string()));
    // Encoded beside the target and renamed: a killed encoding leaves no half video.
    const fs::path tmp = temporaryFor(video);
    const fs::path log = r.out / "ffmpeg.log";
    const auto result = runProcess(
        {"ffmpeg", "-y", "-loglevel", "error", "-framerate", std::to_string(framesPerSecond), "-i",
         (fs::absolute(r.out) / "frame_%04d.png").string(), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
         "-c:v", "libx264", "-pix_fmt", "yuv420p", "-f", "mp4", fs::absolute(tmp).string()},
        r.out, log);
    if (result.exitCode != 0) {
        abandonWrite(tmp, video, fmt::format("ffmpeg failed (exit {}):\n{}", result.exitCode, tailOfFile(log, 12)));
    }
    replaceWith(tmp, video);
}

std::vector<FieldFigure> reportFieldFigures(const fs::path& run, const std::string& name,
                                            const std::vector<MeasuredSeries>& profiles,
                                            const fs::path& reportDir) {
    if (!hasWrittenTimes(run)) return {};
    FieldFigureRequest request;
    request.run = run;
    request.out = reportDir / ("fields-" + name);
    request.title = name;
    request.surfaces = profiles;
    for (const auto& s : profiles) request.times.push_back(s.time);
    auto figures = drawFieldFigures(request);
    for (auto& f : figures) f.png = fs::relative(f.png, reportDir);
    return figures;
}

std::string reportAnimation(const fs::path& run, const std::string& name, const fs::path& reportDir) {
    if (!hasWrittenTimes(run)) return {};
    FieldFigureRequest request;
    request.run = run;
    request.out = reportDir / ("fields-" + name) / "frames";
    request.title = name;
    drawAnimation(request, reportDir / (name + ".mp4"), 8);
    return name + ".mp4";
}

}  // namespace gc

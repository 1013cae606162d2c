#include "run/Remap.hpp"

#include "casegen/CaseWriter.hpp"
#include "common/Errors.hpp"
#include "common/Process.hpp"
#include "run/TimeDirectories.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace gc {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRemapLog = "log.remap";

std::string listOf(const std::vector<double>& times) {
    return times.empty() ? "none" : fmt::format("{:g}", fmt::join(times, ", "));
}

void runUtility(const std::vector<std::string>& command, const fs::path& out) {
    if (runProcess(command, out, out / kRemapLog).exitCode == 0) return;
    throw Failure(fmt::format("{}: {} failed; the end of {}:\n{}", out.string(), command.front(),
                              kRemapLog, tailOfFile(out / kRemapLog, 20)));
}

void requireSameTank(const CaseSpec& spec, const fs::path& source) {
    const CaseSpec run = readCaseSpec(source / "case-spec.ini", {});
    const auto& to = spec.geometry;
    const auto& from = run.geometry;
    if (to.tankLength == from.tankLength && to.tankHeight == from.tankHeight) return;
    throw InputError(fmt::format("geometry.tank_length, tank_height = {:g}, {:g} m: allowed only the run's "
                                 "{:g}, {:g} m (the walls' values beyond its tank would be mapped as 0)",
                                 to.tankLength, to.tankHeight, from.tankLength, from.tankHeight));
}

}  // namespace

std::string sourceTimeName(const fs::path& source, double time) {
    const auto dir = timeDirectoryAt(source, time);
    if (!dir) {
        throw InputError(fmt::format("{}: no written time t = {:g}; it has: {}", source.string(), time,
                                     listOf(writtenTimes(source))));
    }
    const std::string name = dir->filename().string();
    if (!fs::exists(*dir / "c")) {
        throw InputError(fmt::format("{}: no fields at t = {:g} in the case directory (a multi-rank run: "
                                     "reconstructPar -time {} first)", source.string(), time, name));
    }
    return name;
}

std::string remapCase(const CaseSpec& spec, const fs::path& source, double time, const fs::path& out) {
    requireSameTank(spec, source);
    const std::string name = sourceTimeName(source, time);
    if (const auto written = writtenTimes(out); !written.empty()) {
        throw InputError(fmt::format("{}: already holds written times ({}); remap into a new directory",
                                     out.string(), listOf(written)));
    }
    writeCase(spec, out);
    runUtility({"blockMesh"}, out);
    // 0 as collapse run would leave it (it meshes a case only once)
    if (fs::exists(out / "system/setFieldsDict")) runUtility({"setFields"}, out);
    // mapFieldsPar maps into the target's latest time: the generated fields,
    // copied to the source's time, which the run then starts from. Cell
    // volume weights keep the grains' volume (the interpolating mapFields
    // of v1912 moves it by tenths of a per cent between 1 and 2 mm).
    fs::copy(out / "0", out / name, fs::copy_options::recursive);
    try {
        runUtility({"mapFieldsPar", fs::absolute(source).string(), "-sourceTime", name, "-consistent",
                    "-mapMethod", "cellVolumeWeight"},
                   out);
    } catch (const Failure&) {
        fs::remove_all(out / name);  // no half-mapped time for a rerun to resume from
        throw;
    }
    // The time's own record (its value, step and index), without which a
    // resume takes the time for one cut short and sets it aside
    if (fs::exists(source / name / "uniform")) {
        fs::copy(source / name / "uniform", out / name / "uniform", fs::copy_options::recursive);
    }
    return name;
}

}  // namespace gc

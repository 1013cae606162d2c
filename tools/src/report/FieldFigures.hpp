// The paper's field figures (Figs. 4 and 5) of one run: contours c = 0.1 and
// 0.5 over a colour map of p_d (or c, |u_s|, the slip |u_f - u_s|), with the
// experiment's free surface as symbols. The fields are read through the
// run's `<case>.foam` by ParaView's OpenFOAM reader, in pvpython (Debian's
// python3-paraview), by tools/paraview/collapse_figures.py.
#pragma once

#include "run/TimeDirectories.hpp"
#include "validation/Experiments.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gc {

struct FieldFigureRequest {
    std::filesystem::path run;          // a case directory with written times
    std::filesystem::path out;          // where the PNGs go
    std::vector<double> times;          // the written time nearest each is drawn
    std::string colour = "p_d";         // p_d | c | us | slip
    std::vector<MeasuredSeries> surfaces;  // measured profiles, drawn at their own time
    std::string title;
};

// One drawn figure and the written time it shows.
struct FieldFigure {
    std::filesystem::path png;
    double time = 0;
};

// The colour fields a figure can show.
const std::vector<std::string>& fieldFigureColours();

// Draws one PNG per time, from the case's written times or, for a parallel
// run not reconstructed yet, from processor*/ (two wanted times nearest the
// same written time give one figure). Throws Failure naming what is missing
// (pvpython, the .foam file, written times) or pvpython's log tail.
std::vector<FieldFigure> drawFieldFigures(const FieldFigureRequest& request);

// An MP4 of the collapse: every written time as a frame (request.out holds
// the frames), one colour scale, the time in each frame's title. Needs ffmpeg.
void drawAnimation(const FieldFigureRequest& request, const std::filesystem::path& video, int framesPerSecond);

// A report's field figures of one run: at the times of `profiles` (drawn
// over them), into <reportDir>/fields-<name>/, their PNGs relative to
// reportDir. None for a run that ended before its first write.
std::vector<FieldFigure> reportFieldFigures(const std::filesystem::path& run, const std::string& name,
                                            const std::vector<MeasuredSeries>& profiles,
                                            const std::filesystem::path& reportDir);

// A report's animation of one run, <reportDir>/<name>.mp4 (frames in
// fields-<name>/frames/); its path relative to reportDir, empty for a run
// that ended before its first write.
std::string reportAnimation(const std::filesystem::path& run, const std::string& name,
                            const std::filesystem::path& reportDir);

}  // namespace gc

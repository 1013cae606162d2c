#include "validation/Validation.hpp"

#include "common/Errors.hpp"
#include "validation/Comparison.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gc {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool covers(const std::vector<Point>& s, double t) {
    return !s.empty() && t >= s.front().x - 1e-9 && t <= s.back().x + 1e-9;
}

// One of the paper's base values against one column of the run.
struct PaperCheck {
    const char* quantity;  // as in reference-data/lee-huang-paper.csv
    const char* column;    // of collapseDiagnostics.dat
    double time;           // [s]
    const char* name;      // the check's name before "@time"
};

const std::vector<PaperCheck>& paperChecks(const std::string& packing) {
    static const std::vector<PaperCheck> loose{
        {"H", "H(c=0.5)", 0.66, "paper_H"},         // Table 3
        {"L", "L(c=0.5)", 0.66, "paper_L"},         // Table 3
        {"L", "L(c=0.5)", 1.32, "paper_L"},         // Sect. 4.2
        {"L_c0.1", "L(c=0.1)", 1.32, "paper_L01"},  // Sect. 4.2
    };
    static const std::vector<PaperCheck> dense{
        {"c_max", "c_max", 0.5, "paper_cmax"},  // Sect. 4.3, Fig. 8b: the dilatancy
        {"H", "H(c=0.5)", 9.0, "paper_H"},      // Sect. 4.6: H stays at H_i
        {"L", "L(c=0.5)", 9.0, "paper_L"},      // Table 4
    };
    return packing == "loose" ? loose : dense;
}

void addPaperCheck(std::vector<Check>& checks, const RunResults& run,
                   const std::vector<PaperValue>& paper, const std::string& packing,
                   const PaperCheck& p) {
    const PaperValue* entry = paperBaseEntry(paper, packing, p.quantity, p.time);
    const auto series = run.series(p.column);
    if (!entry || !covers(series, p.time)) return;
    const double reference = siValue(*entry);
    const double value = interpolate(series, std::min(p.time, series.back().x));
    checks.push_back({fmt::format("{}@{:g}", p.name, p.time),
                      fmt::format("{} at t = {:g} s, paper's base case", p.column, p.time), value,
                      reference, std::abs(value - reference) / reference, "relative",
                      entry->unit == "cm", {}});
}

// The flat top of a measured free surface: its points from the wall on
// while they lie within kFlatBand of its highest; at least three, or none.
std::vector<Point> flatTop(const std::vector<Point>& surface) {
    constexpr double kFlatBand = 0.001;  // [m]: the digitization's scatter on the top
    double top = 0;
    for (const auto& p : surface) top = std::max(top, p.y);
    std::vector<Point> flat;
    for (const auto& p : surface) {
        if (p.y < top - kFlatBand) break;
        flat.push_back(p);
    }
    return flat.size() >= 3 ? flat : std::vector<Point>{};
}

// How well the deposit keeps its top: the mean height of c = 0.5 over the
// measured flat top against the measured mean there, and the point of the
// flat top where the two lie furthest apart (a mean can hide a slumped
// corner behind a standing wall side).
void addTopChecks(std::vector<Check>& checks, const MeasuredSeries& m,
                  const std::vector<diagnostics::ProfilePoint>& profile) {
    const auto flat = flatTop(m.points);
    if (flat.empty()) return;
    double measured = 0;
    double simulated = 0;
    const Point* worst = nullptr;
    double worstHeight = 0;  // the run's h(x) at worst->x
    for (const auto& p : flat) {
        const double h = diagnostics::profileHeightAt(profile, p.x);
        measured += p.y / flat.size();
        simulated += h / flat.size();
        if (!worst || std::abs(h - p.y) > std::abs(worstHeight - worst->y)) {
            worst = &p;
            worstHeight = h;
        }
    }
    const double flatEnd = 100 * flat.back().x;
    checks.push_back({fmt::format("top_height@{:g}", m.time),
                      fmt::format("mean h(x) of c = 0.5 over the measured flat top (x <= {:.2f} cm) at {:g} s",
                                  flatEnd, m.time),
                      simulated, measured, std::abs(simulated - measured), "distance [m]", true, {}});
    checks.push_back({fmt::format("top_worst@{:g}", m.time),
                      fmt::format("h(x) of c = 0.5 where it lies furthest from the measured flat top "
                                  "(x = {:.2f} of <= {:.2f} cm) at {:g} s",
                                  100 * worst->x, flatEnd, m.time),
                      worstHeight, worst->y, std::abs(worstHeight - worst->y), "distance [m]", true, {}});
}

void addExperimentChecks(std::vector<Check>& checks, const RunResults& run,
                         const std::vector<MeasuredSeries>& experiments, const std::string& packing) {
    for (const auto& m : experiments) {
        if (m.packing != packing || m.suspect) continue;
        if (m.kind == MeasuredSeries::Kind::Front) {
            const auto norms = compareTimeSeries(m.points, run.series("L(c=0.1)"));
            if (norms.samples == 0) continue;
            checks.push_back({"front_rms",
                              fmt::format("L(c=0.1) against the visible front ({} times)", norms.samples),
                              kNaN, kNaN, norms.rms, "rms [m]", true, {}});
        } else if (const auto* profile = run.profileNear("0.5", m.time, 0.006)) {
            const auto norms = compareProfile(m.points, *profile);
            checks.push_back({fmt::format("profile_rms@{:g}", m.time),
                              fmt::format("h(x) of c = 0.5 against the free surface at {:g} s", m.time),
                              kNaN, kNaN, norms.rms, "rms [m]", true, {}});
            addTopChecks(checks, m, *profile);
        }
    }
}

// The first measured time from which the front stays within `band` of its
// last measured position: when the experiment's deposit has come to rest.
double restTime(const std::vector<Point>& front, double band) {
    double rest = front.back().x;
    for (auto it = front.rbegin(); it != front.rend() && std::abs(it->y - front.back().y) <= band; ++it) {
        rest = it->x;
    }
    return rest;
}

// Where the deposit ends, once the experiment's has stopped: the run's
// fronts at its end against the experiment's final front, how far the
// c = 0.5 front moves after the experiment is at rest (whole seconds from
// its time of rest to the run's end), and its speed over the last two
// seconds. Only for runs that end after the experiment has stopped.
void addRestChecks(std::vector<Check>& checks, const RunResults& run,
                   const std::vector<MeasuredSeries>& experiments, const std::string& packing) {
    constexpr double kRestBand = 0.003;  // [m]: the digitization's scatter at rest
    const auto L = run.series("L(c=0.5)");
    const auto L01 = run.series("L(c=0.1)");
    for (const auto& m : experiments) {
        if (m.packing != packing || m.kind != MeasuredSeries::Kind::Front || m.points.empty()) continue;
        const double rest = std::ceil(restTime(m.points, kRestBand) - 1e-9);
        const double end = L.back().x;
        if (end < rest + 1.0 - 1e-9) return;
        const double final = m.points.back().y;
        const double Lend = L.back().y;
        checks.push_back({"final_L", fmt::format("L(c=0.5) at the run's end ({:g} s) against the "
                                                 "experiment's final front", end),
                          Lend, final, std::abs(Lend - final), "distance [m]", true, {}});
        checks.push_back({"final_L01", fmt::format("L(c=0.1) at the run's end ({:g} s) against the "
                                                   "experiment's final front", end),
                          L01.back().y, final, std::abs(L01.back().y - final), "distance [m]", true, {}});
        const double moved = Lend - interpolate(L, rest);
        checks.push_back({fmt::format("rest_motion@{:g}-{:g}", rest, end),
                          fmt::format("motion of L(c=0.5) from {:g} s, when the experiment's front has "
                                      "stopped, to {:g} s", rest, end),
                          moved, kNaN, std::abs(moved), "distance [m]", true, {}});
        const double speed = (Lend - interpolate(L, end - 2.0)) / 2.0;
        checks.push_back({"end_speed", fmt::format("speed of L(c=0.5) over {:g}-{:g} s", end - 2.0, end),
                          speed, 0.0, std::abs(speed), "speed [m/s]", false, {}});
        return;
    }
}

// Whether the grains (c >= 0.1) stayed on the fine cells of a graded grid:
// how far the c = 0.1 contour reached past them, failed above 0, since past
// them the run is not on the grid it names.
void addFineMeshCheck(std::vector<Check>& checks, const RunResults& run) {
    if (run.fineLength <= 0 && run.fineHeight <= 0) return;
    const double past = run.reachPastFineCells();
    checks.push_back({"fine_mesh", "reach of the c = 0.1 contour past the fine cells (mesh.fine_length, fine_height)",
                      past, 0.0, past, "distance [m]", true, 0.0});
}

void addMassCheck(std::vector<Check>& checks, const RunResults& run) {
    const auto mass = run.series("solid_mass");
    const double change = std::abs(mass.back().y - mass.front().y) / mass.front().y;
    checks.push_back({"mass", "relative change of the solid mass over the run", mass.back().y,
                      mass.front().y, change, "relative", false, {}});
}

}  // namespace

std::vector<Check> buildChecks(const RunResults& run, const std::vector<MeasuredSeries>& experiments,
                               const std::vector<PaperValue>& paper, const std::string& packing) {
    if (packing != "loose" && packing != "dense") {
        throw InputError(fmt::format("--packing '{}': valid packings are loose, dense", packing));
    }
    std::vector<Check> checks;
    for (const auto& p : paperChecks(packing)) addPaperCheck(checks, run, paper, packing, p);
    addExperimentChecks(checks, run, experiments, packing);
    addRestChecks(checks, run, experiments, packing);
    addFineMeshCheck(checks, run);
    addMassCheck(checks, run);
    return checks;
}

std::string formatValue(const Check& c, double v) {
    if (std::isnan(v)) return "-";
    if (c.errorKind == "speed [m/s]") return fmt::format("{:.2f} mm/s", 1000 * v);
    return c.length ? fmt::format("{:.2f} cm", 100 * v) : fmt::format("{:.6g}", v);
}

std::string formatError(const Check& c, double e) {
    if (std::isnan(e)) return "-";
    if (c.errorKind == "relative") return fmt::format("{:.3g} %", 100 * e);
    if (c.errorKind == "speed [m/s]") return fmt::format("{:.2f} mm/s", 1000 * e);
    return fmt::format("{:.2f} cm", 100 * e);
}

std::string statusOf(const Check& c) { return !c.tolerance ? "report" : c.passed() ? "ok" : "FAIL"; }

void applyTolerances(std::vector<Check>& checks, const std::map<std::string, double>& tolerances) {
    for (const auto& [key, tolerance] : tolerances) {
        bool matched = false;
        for (auto& c : checks) {
            if (c.name == key || c.name.rfind(key + "@", 0) == 0) {
                c.tolerance = tolerance;
                matched = true;
            }
        }
        if (!matched) {
            std::vector<std::string> names;
            for (const auto& c : checks) names.push_back(c.name);
            throw InputError(fmt::format("--tolerance {}: no such check in this run; checks: {}", key,
                                         fmt::join(names, ", ")));
        }
    }
}

}  // namespace gc

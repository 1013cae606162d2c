#include "spec/KeyTable.hpp"

#include "closures/Parameters.hpp"
#include "closures/Regularisation.hpp"
#include "closures/SettledContacts.hpp"
#include "closures/Turbulence.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace gc {

namespace {

using keys::Field;
using keys::Kind;
using keys::NumericKey;
using keys::Range;

Range when(std::function<bool(const CaseSpec&, double)> ok, std::string allowed) {
    return [ok = std::move(ok), allowed = std::move(allowed)](const CaseSpec& s, double v) {
        return ok(s, v) ? std::nullopt : std::optional<std::string>(allowed);
    };
}
Range positive() { return when([](const CaseSpec&, double v) { return v > 0; }, "> 0"); }
Range fraction(const std::string& name) {
    return when([](const CaseSpec&, double v) { return v > 0 && v <= 1; }, "0 < " + name + " <= 1");
}
const Range kClosures;  // the closures check it

// The extent of the fine cells along a side: 0 (the whole side), or from
// the column's extent to the tank's
Range fineExtent(double (*column)(const CaseSpec&), double (*tank)(const CaseSpec&), const std::string& columnKey,
                 const std::string& tankKey) {
    return when([column, tank](const CaseSpec& s, double v) { return v == 0 || (v >= column(s) && v <= tank(s)); },
                fmt::format("0 (the whole tank) or {} <= value <= {}", columnKey, tankKey));
}

}  // namespace

namespace keys {


// Every numeric key in one table: its name, the field it sets, its kind, its
// allowed range, its meaning and where the generated case carries it. The
// ranges of the material, model and regularisation keys are the closures'
// own (closures::validate, shared with the solver); a range that involves
// other keys is checked once all keys are read.

#define GC_FIELD(member) [](CaseSpec& s) -> Field { return &s.member; }
constexpr Kind R = Kind::Real;

const std::vector<NumericKey> kNumericKeys = {
        {"material.rho_f", GC_FIELD(material.rhoF), kClosures, R, "fluid density [kg/m3] (Table 2)",
         "granularProperties: rho_f"},
        {"material.nu_f", GC_FIELD(material.nuF), kClosures, R, "fluid kinematic viscosity [m2/s]",
         "granularProperties: nu_f"},
        {"material.rho_s", GC_FIELD(material.rhoS), kClosures, R, "grain density [kg/m3]",
         "granularProperties: rho_s"},
        {"material.d", GC_FIELD(material.d), kClosures, R, "grain diameter [m]", "granularProperties: d"},
        {"material.g", GC_FIELD(material.g), kClosures, R, "gravity [m/s2], downwards", "g: value"},
        {"model.a", GC_FIELD(model.a), kClosures, R,
         "weight of the inertial number in I = I_v + a I_i^2, Eq. (14) (Table 1)", "granularProperties: a"},
        {"model.b", GC_FIELD(model.b), kClosures, R, "dilatancy coefficient, Eqs. (15), (16)",
         "granularProperties: b"},
        {"model.I_o", GC_FIELD(model.I0), kClosures, R, "I_o of the friction law, Eq. (14)",
         "granularProperties: I_o"},
        {"model.eta_1", GC_FIELD(model.eta1), kClosures, R, "static friction coefficient, Eq. (14)",
         "granularProperties: eta_1"},
        {"model.eta_2", GC_FIELD(model.eta2), kClosures, R, "limiting friction coefficient, Eq. (14)",
         "granularProperties: eta_2"},
        {"model.c_o", GC_FIELD(model.c0), kClosures, R, "onset of enduring contacts, Eq. (13)",
         "granularProperties: c_o"},
        {"model.c_c", GC_FIELD(model.cc), kClosures, R, "critical concentration, Eqs. (15), (16)",
         "granularProperties: c_c"},
        {"model.c_rcp", GC_FIELD(model.crcp), kClosures, R, "random close packing, Eq. (13)",
         "granularProperties: c_rcp"},
        {"model.K", GC_FIELD(model.K), kClosures, R, "contact stiffness of Eq. (13) [Pa]",
         "granularProperties: K"},
        {"model.chi", GC_FIELD(model.chi), kClosures, R, "exponent of Eq. (13)", "granularProperties: chi"},
        {"model.C_e3", GC_FIELD(model.Ce3), kClosures, R, "particle damping of epsilon, Eq. (6)",
         "granularProperties: C_e3"},
        {"model.sigma_c", GC_FIELD(model.sigmaC), kClosures, R,
         "turbulent Schmidt number of the grains, Eqs. (2), (4)-(6)", "granularProperties: sigma_c"},
        {"tau_p.n", GC_FIELD(model.tauP.n), kClosures, R, "Richardson-Zaki exponent, Eq. (20)",
         "granularProperties: n"},
        {"tau_p.a_E", GC_FIELD(model.tauP.aE), kClosures, R, "Engelund's linear coefficient, Eq. (24)",
         "granularProperties: a_E"},
        {"tau_p.b_E", GC_FIELD(model.tauP.bE), kClosures, R, "Engelund's quadratic coefficient, Eq. (24)",
         "granularProperties: b_E"},
        {"tau_p.c_m", GC_FIELD(model.tauP.cm), kClosures, R, "Camenen's maximum concentration, Eq. (25)",
         "granularProperties: c_m"},
        {"geometry.tank_length", GC_FIELD(geometry.tankLength), positive(), R, "length of the tank [m]",
         "blockMeshDict: vertices"},
        {"geometry.tank_height", GC_FIELD(geometry.tankHeight), positive(), R, "height of the tank [m]",
         "blockMeshDict: vertices"},
        {"geometry.column_width", GC_FIELD(geometry.columnWidth),
         when([](const CaseSpec& s, double v) { return v > 0 && v < s.geometry.tankLength; },
              "0 < width < tank_length"),
         R, "width of the column at the left wall [m]", "setFieldsDict: box"},
        {"geometry.column_height", GC_FIELD(geometry.columnHeight),
         when([](const CaseSpec& s, double v) { return v > 0 && v < s.geometry.tankHeight; },
              "0 < height < tank_height"),
         R, "height of the column, or of the pile at the wall [m]", "setFieldsDict: box"},
        {"geometry.c_i", GC_FIELD(geometry.ci),
         [](const CaseSpec& s, double v) -> std::optional<std::string> {
             if (v > 0 && v < s.model.cc) return std::nullopt;
             return fmt::format("0 < c_i < c_c ({:g})", s.model.cc);
         },
         R, "initial concentration of the column (Table 2)", "setFieldsDict: fieldValues"},
        {"geometry.pile_slope", GC_FIELD(geometry.pileSlope),
         [](const CaseSpec& s, double v) -> std::optional<std::string> {
             if (s.geometry.deposit == "pile") return v >= 0 ? std::nullopt : std::optional<std::string>(">= 0");
             return v == 0 ? std::nullopt : std::optional<std::string>("0 unless deposit = pile");
         },
         R, "slope of the pile's surface (dy/dx); 0: a flat bed", "0/c: internalField"},
        {"mesh.cell_size", GC_FIELD(cellSize),
         when([](const CaseSpec& s, double v) {
                  return v > 0 && isMultiple(s.geometry.tankLength, v) && isMultiple(s.geometry.tankHeight, v);
              },
              "> 0, dividing tank_length and tank_height"),
         R, "side of the square cells [m]", "blockMeshDict: blocks"},
        {"mesh.fine_length", GC_FIELD(grading.fineLength),
         fineExtent([](const CaseSpec& s) { return s.geometry.columnWidth; },
                    [](const CaseSpec& s) { return s.geometry.tankLength; }, "column_width", "tank_length"),
         R, "> 0: cells of cell_size over x < fine_length only (in whole cells), growing beyond to coarse_cell_size [m]",
         "blockMeshDict: simpleGrading"},
        {"mesh.fine_height", GC_FIELD(grading.fineHeight),
         fineExtent([](const CaseSpec& s) { return s.geometry.columnHeight; },
                    [](const CaseSpec& s) { return s.geometry.tankHeight; }, "column_height", "tank_height"),
         R, "> 0: cells of cell_size over y < fine_height only (in whole cells), growing above to coarse_cell_size [m]",
         "blockMeshDict: simpleGrading"},
        {"mesh.coarse_cell_size", GC_FIELD(grading.coarseCellSize),
         when([](const CaseSpec&, double v) { return v >= 0; }, ">= 0"),
         R, "largest cell beyond fine_length and fine_height, reached by cells growing 10 % a cell; "
            "not above cell_size: uniform cells [m]",
         "blockMeshDict: simpleGrading"},
        {"time.end", GC_FIELD(time.end), positive(), R, "simulated time at which the run ends [s]",
         "controlDict: endTime"},
        {"time.write_interval", GC_FIELD(time.writeInterval), positive(), R,
         "simulated time between written fields [s]", "controlDict: writeInterval"},
        {"time.diagnostics_interval", GC_FIELD(time.diagnosticsInterval), positive(), R,
         "simulated time between rows of H, L, c_max, p_d and the probes [s]", "controlDict: collapseDiagnostics"},
        {"time.max_co", GC_FIELD(time.maxCo), fraction("max_co"), R, "largest Courant number of a step",
         "controlDict: maxCo"},
        {"time.max_co_dense", GC_FIELD(time.maxCoDense), fraction("max_co_dense"), R,
         "largest Courant number of the solid where c > c_o", "controlDict: maxCoDense"},
        {"time.max_delta_c", GC_FIELD(time.maxDeltaC), fraction("max_delta_c"), R,
         "largest change of c in a step where grains touch (c > c_o, or above their settled onset)",
         "controlDict: maxDeltaC"},
        {"time.max_delta_t", GC_FIELD(time.maxDeltaT),
         when([](const CaseSpec& s, double v) { return v > s.time.minDeltaT && s.time.minDeltaT > 0; },
              "> min_delta_t > 0"),
         R, "largest time step [s]", "controlDict: maxDeltaT"},
        {"time.min_delta_t", GC_FIELD(time.minDeltaT), positive(), R,
         "smallest time step: a run that needs less has diverged and stops [s]", "controlDict: minDeltaT"},
        {"time.outer_correctors", GC_FIELD(time.outerCorrectors), {}, Kind::Count,
         "PIMPLE outer iterations of a step", "fvSolution: nOuterCorrectors"},
        {"time.pressure_correctors", GC_FIELD(time.pressureCorrectors), {}, Kind::Count,
         "pore-pressure solves of each outer iteration", "fvSolution: nCorrectors"},
        {"time.pressure_tolerance", GC_FIELD(time.pressureTolerance),
         when([](const CaseSpec&, double v) { return v > 0 && v <= 1e-4; }, "0 < pressure_tolerance <= 1e-4"),
         R, "absolute tolerance of the pore-pressure solves, on the normalised residual (tolerance of p_rgh)",
         "fvSolution: p_rgh"},
        {"time.quiet_outer_correctors", GC_FIELD(time.quietOuterCorrectors), {}, Kind::CountOrOff,
         "outer iterations of a step after one in which the dense packing changed by less than quiet_delta_c; "
         "0: every step takes outer_correctors",
         "fvSolution: nQuietOuterCorrectors"},
        {"time.quiet_delta_c", GC_FIELD(time.quietDeltaC), fraction("quiet_delta_c"), R,
         "largest change of c in a step, where grains touch, after which a step is quiet", "fvSolution: quietDeltaC"},
        {"time.mixture_predictor", GC_FIELD(time.mixturePredictor), {}, Kind::Switch,
         "1: the mixture momentum predictor with SIMPLEC; 0: neither", "fvSolution: momentumPredictor"},
        {"time.predictor_face_residual", GC_FIELD(time.predictorFaceResidual), {}, Kind::Switch,
         "the residual the mixture predictor reduces: 0, the cells' (reconstructed face forces); 1, the face "
         "system's of the pressure correctors, which converges the step's iteration",
         "fvSolution: predictorResidual"},
        {"time.predictor_relaxation", GC_FIELD(time.predictorRelaxation), fraction("predictor_relaxation"), R,
         "share of the face system's residual the predictor takes (with predictor_face_residual = 1)",
         "fvSolution: predictorRelaxation"},
        {"time.flux_memory", GC_FIELD(time.fluxMemory), {}, Kind::Switch,
         "share of the old face flux a step keeps: 0, 1 - |phi0 - S.u0|/|phi0| (v1912's); 1, 1 - |phi0 - "
         "S.u0| dt/(dx |S|), whose loss vanishes with the step",
         "fvSolution: fluxMemory"},
        {"time.rest_window", GC_FIELD(time.restWindow),
         when([](const CaseSpec& s, double v) { return v == 0 || (v > 0 && v < s.time.end); },
              "0 (off), or 0 < rest_window < time.end"),
         R,
         "the run ends before time.end once no front (L of c = 0.5 and 0.1) has moved by rest_distance over "
         "this last span [s]; 0: it runs to time.end",
         "controlDict: restWindow"},
        {"time.rest_distance", GC_FIELD(time.restDistance), positive(), R,
         "least motion of a front over rest_window that counts as moving [m]",
         "controlDict: restDistance"},
        {"regularisation.D_small", GC_FIELD(regularisation.DSmall), kClosures, R,
         "shear-rate floor of Eqs. (14)-(17) [1/s]", "granularProperties: D_small"},
        {"regularisation.nu_max", GC_FIELD(regularisation.nuMax), kClosures, R,
         "cap of nu_s, Eq. (17): the creep of a resting packing [m2/s]", "granularProperties: nu_max"},
        {"regularisation.c_gap", GC_FIELD(regularisation.cGap), kClosures, R,
         "Eq. (16) is evaluated at c <= c_c - c_gap", "granularProperties: c_gap"},
        {"regularisation.c_residual", GC_FIELD(regularisation.cResidual), kClosures, R,
         "floor of c where the solid momentum equation divides by it", "granularProperties: c_residual"},
        {"regularisation.packing_compression", GC_FIELD(regularisation.packingCompression), kClosures, R,
         "coefficient of the face-zone compression (numerical); 0: off", "granularProperties: packing_compression"},
        {"regularisation.packing_compression_cells", GC_FIELD(regularisation.packingCompressionCells), kClosures,
         Kind::Count, "reach of the face-zone compression beyond a packed cell [cells]",
         "granularProperties: packing_compression_cells"},
        {"settled_contacts.active", GC_FIELD(settledContacts.active), {}, Kind::Switch,
         "1: grains at rest below c_o take Eq. (13) from the c they settled at (not the paper's model)",
         "granularProperties: active"},
        {"settled_contacts.c_settled", GC_FIELD(settledContacts.coeffs.cSettled), kClosures, R,
         "the loosest c at which grains at rest touch", "granularProperties: c_settled"},
        {"settled_contacts.dilation_strain", GC_FIELD(settledContacts.coeffs.dilationStrain),
         when([](const CaseSpec& s, double v) { return v == 0 || (v > 0 && s.settledContacts.active == 1); },
              "0 (off), or > 0 with settled_contacts.active = 1"),
         R,
         "shear strain over which a column loses the contacts it was prepared with (shear dilation, not the "
         "paper's model; the case starts from them, 0/cContactOnset); 0: off",
         "granularProperties: dilation_strain"},
        {"settled_contacts.rest_shear_factor", GC_FIELD(settledContacts.coeffs.restShearFactor), kClosures, R,
         "multiple of the rest shear rate w(c)/d below which grains keep their contacts (1: hindered settling "
         "over one grain)",
         "granularProperties: rest_shear_factor"},
        {"settled_contacts.rest_speed", GC_FIELD(settledContacts.restSpeed), {}, Kind::Switch,
         "1: grains moving over the bed faster than rest_shear_factor w(c) are not at rest either; 0: the "
         "shear alone decides",
         "granularProperties: rest_speed"},
        {"settled_contacts.stiff_onset", GC_FIELD(settledContacts.stiffOnset),
         when([](const CaseSpec& s, double v) { return v == 0 || s.settledContacts.coeffs.dilationStrain > 0; },
              "0, or 1 with settled_contacts.dilation_strain > 0"),
         Kind::Switch,
         "1: a packing above c_o carries Eq. (13)'s increment from its onset, with Eq. (13)'s stiffness at c; "
         "0: Eq. (13) shifted to start at the onset",
         "granularProperties: stiff_onset"},
        {"settled_contacts.rest_lateral_ratio", GC_FIELD(settledContacts.coeffs.restLateralRatio),
         when([](const CaseSpec& s, double v) {
                 return v == 1 || (v > 0 && v < 1 && s.settledContacts.coeffs.dilationStrain > 0);
             },
              "1 (isotropic), or in (0, 1) with settled_contacts.dilation_strain > 0"),
         R,
         "horizontal over vertical contact pressure of a prepared packing, lost over the dilation strain (K_0; "
         "Jaky's 1 - sin(atan(eta_1)) = 0.60), not the paper's model; 1: isotropic, Eq. (13)",
         "granularProperties: rest_lateral_ratio"},
        {"settled_contacts.peak_friction", GC_FIELD(settledContacts.coeffs.peakFriction),
         when([](const CaseSpec& s, double v) {
                 return v == 0 || (v > 0 && s.settledContacts.coeffs.dilationStrain > 0);
             },
              "0 (off), or > 0 with settled_contacts.dilation_strain > 0"),
         R,
         "K_p of the peak friction K_p (c* - c_o) a prepared packing adds to eta(I) of Eq. (14) until it has "
         "dilated (Pailha and Pouliquen's K, about 4), not the paper's model; 0: off",
         "granularProperties: peak_friction"},
        {"settled_contacts.peak_strain", GC_FIELD(settledContacts.coeffs.peakStrain),
         when([](const CaseSpec& s, double v) {
                 return v == 0 || (v > 0 && s.settledContacts.coeffs.peakFriction > 0);
             },
              "0 (off), or > 0 with settled_contacts.peak_friction > 0"),
         R,
         "shear strain gamma_p over which a prepared packing loses its peak friction, exp(-strain / gamma_p) "
         "of it kept, not the paper's model; 0: the peak follows the onset alone",
         "granularProperties: peak_strain"},
        {"film_friction.active", GC_FIELD(filmFriction.active), {}, Kind::Switch,
         "1: grains resting in cells below c_o carry the Coulomb friction of their load (Eq. (17) at a free "
         "surface); 0: none below c_o, Eqs. (13)-(17) on the cell averages as written",
         "granularProperties: active"},
        {"turbulence.tau_c", GC_FIELD(turbulence.coupling.tauC), kClosures, R, "collision time scale of Eq. (7) [s]",
         "granularProperties: tau_c"},
        {"turbulence.k", GC_FIELD(turbulence.k0), positive(), R, "initial turbulent kinetic energy [m2/s2]",
         "0/k: internalField"},
        {"turbulence.epsilon", GC_FIELD(turbulence.epsilon0), positive(), R, "initial dissipation rate [m2/s3]",
         "0/epsilon: internalField"},
};

const std::vector<NumericKey>& numericKeys() { return kNumericKeys; }

#undef GC_FIELD

void setValue(const Field& f, double v) {
    if (const auto* real = std::get_if<double*>(&f)) {
        **real = v;
    } else {
        *std::get<int*>(f) = static_cast<int>(v);
    }
}

double valueOf(const Field& f) {
    return std::visit([](auto* p) { return static_cast<double>(*p); }, f);
}

const std::vector<std::string>& turbulenceModels() {
    static const std::vector<std::string> models{"laminar", "LaunderSharma"};
    return models;
}

const std::vector<std::string>& deposits() {
    static const std::vector<std::string> kinds{"column", "pile"};
    return kinds;
}

std::string bareName(const std::string& key) { return key.substr(key.find('.') + 1); }

std::vector<std::string> allKeys() {
    std::vector<std::string> names{kNameKey, kModelKey, kProbesKey, kTurbulenceKey, kDepositKey};
    for (const auto& k : numericKeys()) names.emplace_back(k.name);
    return names;
}

void validateClosures(const CaseSpec& s) {
    closures::validate(s.material);
    closures::validate(s.model);
    closures::validate(s.regularisation, s.model);
    closures::validate(s.settledContacts.coeffs, s.model);
    closures::validate(s.turbulence.coupling);
}

}  // namespace keys

namespace {

using namespace keys;

// The allowed values of a key the closures check, in their own words: the
// message of closures::validate for a value no range admits (NaN, or an
// infinity where NaN trips an earlier check first).
std::string closuresAllowed(const NumericKey& k) {
    const std::string symbol = bareName(k.name);
    for (const double probe : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()}) {
        CaseSpec s;
        setValue(k.field(s), probe);
        try {
            validateClosures(s);
        } catch (const closures::ParameterError& e) {
            if (e.name() == symbol) return e.allowed();
        }
    }
    throw std::logic_error(fmt::format("the closures check no range of {}", k.name));
}

std::string allowedOf(const NumericKey& k) {
    if (k.kind == Kind::Count) return "a whole number >= 1";
    if (k.kind == Kind::CountOrOff) return "0 (off) or a whole number >= 1";
    if (k.kind == Kind::Switch) return "0 or 1";
    if (!k.range) return closuresAllowed(k);
    const CaseSpec defaults;
    return k.range(defaults, std::numeric_limits<double>::quiet_NaN()).value_or("any");
}

const char* typeOf(Kind kind) {
    switch (kind) {
        case Kind::Real: return "number";
        case Kind::Count:
        case Kind::CountOrOff: return "integer";
        case Kind::Switch: return "switch";
    }
    throw std::logic_error("unnamed Kind");
}

SpecKey describe(const NumericKey& k) {
    CaseSpec defaults;
    return {k.name, typeOf(k.kind), fmt::format("{:g}", valueOf(k.field(defaults))), allowedOf(k), k.meaning,
            k.entry};
}

// The keys that are not numbers, described.
std::vector<SpecKey> otherKeys() {
    const CaseSpec d;
    return {
        {kNameKey, "text", d.name, "letters, digits, '-', '_' and '.', not starting with '.'",
         "the case's name: its directory's .foam file and its label in reports", ""},
        {kModelKey, "choice", closures::toString(d.responseTimeModel),
         fmt::format("{}", fmt::join(closures::responseTimeModelNames(), ", ")),
         "the particle response time: rz Eq. (23), engelund Eq. (24), new Eq. (27), c1 Eq. (C.1)",
         "granularProperties: type"},
        {kDepositKey, "choice", d.geometry.deposit, fmt::format("{}", fmt::join(deposits(), ", ")),
         "column: the collapse of Table 2; pile: a deposit at rest (the static-balance benchmark)", ""},
        {kProbesKey, "list", fmt::format("{}", fmt::join(d.bedProbes, " ")), "each inside (0, tank_length)",
         "x of the pore-pressure probes on the bed [m]", "controlDict: bedProbes"},
        {kTurbulenceKey, "choice", d.turbulence.model, fmt::format("{}", fmt::join(turbulenceModels(), ", ")),
         "the fluid's turbulence: none, or Launder-Sharma k-epsilon with the particle terms, Eqs. (5)-(6)",
         "granularProperties: type"},
    };
}

// Sections in the order of a spec file.
std::size_t sectionRank(const std::string& key) {
    static const std::vector<std::string> order{"case",  "material", "model",          "tau_p",
                                                "geometry", "mesh", "time", "regularisation",
                                                "settled_contacts", "film_friction", "probes",
                                                "turbulence"};
    const auto section = key.substr(0, key.find('.'));
    return static_cast<std::size_t>(std::find(order.begin(), order.end(), section) - order.begin());
}

}  // namespace

const std::vector<SpecKey>& specKeys() {
    static const std::vector<SpecKey> keys = [] {
        std::vector<SpecKey> all = otherKeys();
        for (const auto& k : numericKeys()) all.push_back(describe(k));
        std::stable_sort(all.begin(), all.end(), [](const SpecKey& a, const SpecKey& b) {
            return sectionRank(a.name) < sectionRank(b.name);
        });
        return all;
    }();
    return keys;
}

}  // namespace gc
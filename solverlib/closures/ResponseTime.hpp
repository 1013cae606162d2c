// Particle response time tau_p, the drag parameter of Eqs. (2) and (4):
// the three models of Sect. 2.3 and the piecewise form of Appendix C.
//
// Every function returns the dimensionless tau_p* = tau_p nu_f rho_f /
// (d^2 rho_s) (Sect. 2.3.4); multiply by Material::responseTimeScale() for
// seconds. c is the solid volume fraction, Re the particle Reynolds number
// Re_p = |u_f - u_s| d / nu_f.
#pragma once

#include "Parameters.hpp"

#include <string>
#include <vector>

namespace gc::closures {

enum class ResponseTimeModel {
    RichardsonZaki,      // "rz", Eq. (23)
    Engelund,            // "engelund", Eq. (24)
    LeeHuang,            // "new", Eq. (27) with c_r from Eq. (28)
    LeeHuangPiecewise,   // "c1", Eq. (C.1)
};

// Short names as used on the command line and in case specs.
ResponseTimeModel parseResponseTimeModel(const std::string& name);
std::string toString(ResponseTimeModel model);
std::string equationOf(ResponseTimeModel model);  // "Eq. (23)", ..., "Eq. (C.1)"
std::string openFoamTypeOf(ResponseTimeModel model);  // the solver's model: "RichardsonZaki", ...
const std::vector<std::string>& responseTimeModelNames();

// 18 + (4.5 / (1 + sqrt(Re)) + 0.3) Re: the drag denominator shared by
// Eqs. (23), (26)-(28) and (C.1); it is 3/4 Re C_d of Eq. (22).
double settlingDragDenominator(double Re);

double tauPStarRichardsonZaki(double c, double Re, double n);              // Eq. (23)
double tauPStarEngelund(double c, double Re, double aE, double bE);       // Eq. (24), finite at c = Re = 0
double tauPStarCamenen(double c, double Re, const ResponseTimeParameters& p);  // Eq. (26)

// Roots of Eq. (28) in (0, c_m), ascending: two below Re_p ~ 8.1, one above.
std::vector<double> criticalConcentrations(double Re, const ResponseTimeParameters& p);

// c_r of Eq. (28): the largest root, as Appendix C prescribes.
// Throws std::domain_error when Eq. (28) has no root.
double criticalConcentration(double Re, const ResponseTimeParameters& p);

double tauPStarLeeHuang(double c, double Re, const ResponseTimeParameters& p);  // Eq. (27)
double tauPStarPiecewise(double c, double Re, const ResponseTimeParameters& p); // Eq. (C.1)

double tauPStar(ResponseTimeModel model, double c, double Re, const ResponseTimeParameters& p);

// Dimensional tau_p [s].
double responseTime(ResponseTimeModel model, double c, double Re,
                    const ResponseTimeParameters& p, const Material& m);

}  // namespace gc::closures
